/*
 * fed_standby.c - a hot standby's outputs kept and republished (fed_standby.h).
 */
#include "fed_standby.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fed_input.h"

void lcac_fed_standby_init(lcac_fed_standby *sb, lcac_fed *f, int is_standby,
                           const char *primary_name)
{
    memset(sb, 0, sizeof *sb);
    sb->fed = f;
    sb->is_standby = is_standby;
    snprintf(sb->primary, sizeof sb->primary, "%s", primary_name ? primary_name : "");
    sb->delivered = -1;
    sb->delivered_at_republish = -1;
    sb->republished_s = -1.0;
}

void lcac_fed_standby_fini(lcac_fed_standby *sb)
{
    for (int i = 0; i < sb->nw; i++)
        free(sb->w[i].ring);
    sb->nw = 0;
}

int lcac_fed_standby_add_writer(lcac_fed_standby *sb, dds_entity_t writer, size_t sample_size,
                                size_t tick_offset)
{
    if (!sb->is_standby)
        return 0;
    if (sb->nw == LCAC_FED_STANDBY_WRITERS)
        return -1;
    lcac_fed_standby_writer *w = &sb->w[sb->nw];
    w->ring = calloc(LCAC_FED_STANDBY_FRAMES, sample_size);
    if (!w->ring)
        return -1;
    w->writer = writer;
    w->sample_size = sample_size;
    w->tick_offset = tick_offset;
    for (int k = 0; k < LCAC_FED_STANDBY_FRAMES; k++)
        w->tick[k] = -1;
    sb->nw++;
    return 0;
}

dds_return_t lcac_fed_standby_write(lcac_fed_standby *sb, dds_entity_t writer, const void *sample)
{
    const dds_return_t rc = dds_write(writer, sample);
    for (int i = 0; sb->is_standby && i < sb->nw; i++) {
        lcac_fed_standby_writer *w = &sb->w[i];
        if (w->writer != writer)
            continue;
        long long tick;
        memcpy(&tick, (const unsigned char *)sample + w->tick_offset, sizeof tick);
        const int k = (int)((unsigned long long)tick % LCAC_FED_STANDBY_FRAMES);
        memcpy(w->ring + (size_t)k * w->sample_size, sample, w->sample_size);
        w->tick[k] = tick;
    }
    return rc;
}

void lcac_fed_standby_delivered(lcac_fed_standby *sb, long long tick)
{
    if (tick > sb->delivered)
        sb->delivered = tick;
}

/* Every kept sample after the last tick delivered, oldest first. */
static void republish(lcac_fed_standby *sb)
{
    for (int i = 0; i < sb->nw; i++) {
        lcac_fed_standby_writer *w = &sb->w[i];
        int order[LCAC_FED_STANDBY_FRAMES], n = 0;
        for (int k = 0; k < LCAC_FED_STANDBY_FRAMES; k++)
            if (w->tick[k] > sb->delivered)
                order[n++] = k;
        for (int a = 1; a < n; a++) /* insertion sort by tick: at most 64 */
            for (int b = a; b > 0 && w->tick[order[b]] < w->tick[order[b - 1]]; b--) {
                const int t = order[b];
                order[b] = order[b - 1];
                order[b - 1] = t;
            }
        for (int k = 0; k < n; k++) {
            (void)dds_write(w->writer, w->ring + (size_t)order[k] * w->sample_size);
            sb->republished++;
        }
    }
}

void lcac_fed_standby_idle(void *ctx)
{
    lcac_fed_standby *sb = ctx;
    if (!sb || !sb->is_standby || sb->owner)
        return;
    const double now = lcac_fed_monotonic_s();
    if (now - sb->peers_polled_s >= 0.05) { /* learn of the primary's loss soon */
        char ignored[256];
        (void)lcac_fed_poll_peers(sb->fed, ignored, sizeof ignored);
        sb->peers_polled_s = now;
    }
    int alive = 0;
    const int st = lcac_fed_peer_state(sb->fed, sb->primary, &alive);
    if (st < 0 || alive || st == lcac_fom_RESIGNED)
        return; /* the primary is there (or finished cleanly) */
    if (sb->republished_s >= 0.0 && sb->delivered > sb->delivered_at_republish) {
        sb->owner = 1;
        lcac_fed_log(sb->fed, "took over from '%s': delivery went on past tick %lld after %lld "
                     "samples republished", sb->primary, sb->delivered_at_republish,
                     sb->republished);
        return;
    }
    if (sb->republished_s >= 0.0 && now - sb->republished_s < LCAC_FED_STANDBY_RETRY_S)
        return;
    if (sb->republished_s < 0.0)
        lcac_fed_log(sb->fed, "'%s' lost: republishing what this standby computed after tick %lld",
                     sb->primary, sb->delivered);
    sb->delivered_at_republish = sb->delivered;
    republish(sb);
    sb->republished_s = now;
}
