/*
 * fed_batch.c - write batching for many craft (fed_batch.h).
 */
#include "fed_batch.h"

#include <stdlib.h>
#include <string.h>

void lcac_fed_batch_init(lcac_fed_batch *b, dds_entity_t any_entity, int craft_count)
{
    memset(b, 0, sizeof *b);
    const char *off = getenv("LCAC_FED_WRITE_BATCH");
    const char *every = getenv("LCAC_FED_BATCH_CRAFT");
    b->participant = dds_get_participant(any_entity);
    b->on = craft_count > 1 && b->participant > 0 && !(off && strcmp(off, "0") == 0);
    b->every = LCAC_FED_BATCH_CRAFT;
    if (every) {
        const long k = strtol(every, NULL, 10);
        if (k >= 1 && k <= 100000)
            b->every = (int)k;
    }
}

/* dds_write_flush on every writer of the participant: its publishers'
 * children (the participant's other children hold readers, which
 * dds_write_flush refuses and leaves alone, or nothing). */
static void flush_all(const lcac_fed_batch *b)
{
    dds_entity_t kids[64], writers[64];
    const dds_return_t nk = dds_get_children(b->participant, kids, 64);
    for (int i = 0; i < nk && i < 64; i++) {
        const dds_return_t nw = dds_get_children(kids[i], writers, 64);
        for (int j = 0; j < nw && j < 64; j++)
            (void)dds_write_flush(writers[j]); /* a reader's or topic's refusal: nothing held */
    }
}

void lcac_fed_batch_writers(const lcac_fed_batch *b, int creating)
{
    if (b->on)
        dds_write_set_batch(creating != 0);
}

void lcac_fed_batch_begin(lcac_fed_batch *b)
{
    b->pending = 0;
}

void lcac_fed_batch_craft_done(lcac_fed_batch *b)
{
    if (!b->on || ++b->pending < b->every)
        return;
    b->pending = 0;
    flush_all(b);
}

void lcac_fed_batch_end(lcac_fed_batch *b)
{
    if (!b->on)
        return;
    flush_all(b);
    b->pending = 0;
}
