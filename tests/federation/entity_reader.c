/*
 * entity_reader - a generic Cyclone DDS reader of the entity view, as a
 * tool that knows the topic's name and type and nothing of the
 * federation's QoS file would make it:
 *
 *   entity_reader DOMAIN EXERCISE CRAFT_COUNT MIN_SAMPLES TIMEOUT_S OUT.csv
 *
 * Its reader on lcac_EntityState has Cyclone's default QoS with two
 * changes only, reliability RELIABLE and durability TRANSIENT_LOCAL; the
 * exercise is its subscriber's partition.  It prints the matched and
 * incompatible-QoS counts, writes every sample as a CSV row
 * (entity_check.c's columns) and ends when each of craft 1..CRAFT_COUNT
 * has MIN_SAMPLES samples, or at the timeout.  Exit 0 when it matched,
 * saw no incompatible QoS and got them all; 1 otherwise; 2 for bad
 * arguments.
 */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include <dds/dds.h>

#include "fom.h"
#include "lcac.h"

#define MAX_CRAFT 64
#define TAKE_BATCH 64

typedef struct tally {
    int craft_count, min_samples;
    long samples[MAX_CRAFT + 1];
    long long first_tick[MAX_CRAFT + 1];
} tally;

static int tally_complete(const tally *t)
{
    for (int c = 1; c <= t->craft_count; c++)
        if (t->samples[c] < t->min_samples)
            return 0;
    return 1;
}

static void print_row(FILE *f, const lcac_fom_EntityState *e)
{
    fprintf(f, "%d,%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%d,%d,%d,%d,%d,"
               "%d.%d.%d.%d.%d.%d.%d,%d,%s\n",
            (int)e->craft_id, (long long)e->tick, e->time_s, e->position_ecef_m[0],
            e->position_ecef_m[1], e->position_ecef_m[2], e->latitude_deg, e->longitude_deg,
            e->height_m, e->orientation_ned_rad[0], e->on_cushion ? 1 : 0, (int)e->appearance,
            (int)e->site_id, (int)e->application_id, (int)e->entity_number, (int)e->force_id,
            (int)e->entity_kind, (int)e->entity_domain, (int)e->entity_country,
            (int)e->entity_category, (int)e->entity_subcategory, (int)e->entity_specific,
            (int)e->entity_extra, (int)e->dead_reckoning_algorithm, e->marking);
}

static void take_all(dds_entity_t reader, FILE *out, tally *t)
{
    void *ptrs[TAKE_BATCH] = {NULL};
    dds_sample_info_t infos[TAKE_BATCH];
    dds_return_t n;
    while ((n = dds_take(reader, ptrs, infos, TAKE_BATCH, TAKE_BATCH)) > 0) {
        for (int i = 0; i < n; i++) {
            const lcac_fom_EntityState *e = ptrs[i];
            if (!infos[i].valid_data)
                continue;
            print_row(out, e);
            if (e->craft_id >= 1 && e->craft_id <= MAX_CRAFT && t->samples[e->craft_id]++ == 0)
                t->first_tick[e->craft_id] = e->tick;
        }
        dds_return_loan(reader, ptrs, n);
    }
}

/* The reader a generic tool makes: the defaults, reliable, transient local. */
static dds_entity_t generic_reader(dds_entity_t participant, const char *exercise)
{
    const dds_entity_t topic = dds_create_topic(participant, &lcac_fom_EntityState_desc,
                                                LCAC_TOPIC_ENTITY_STATE, NULL, NULL);
    dds_qos_t *sq = dds_create_qos();
    dds_qset_partition1(sq, exercise); /* the exercise is the partition */
    const dds_entity_t sub = dds_create_subscriber(participant, sq, NULL);
    dds_delete_qos(sq);
    dds_qos_t *rq = dds_create_qos();
    dds_qset_reliability(rq, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_durability(rq, DDS_DURABILITY_TRANSIENT_LOCAL);
    const dds_entity_t reader = topic < 0 || sub < 0 ? -1 : dds_create_reader(sub, topic, rq, NULL);
    dds_delete_qos(rq);
    if (reader >= 0)
        dds_set_status_mask(reader, DDS_DATA_AVAILABLE_STATUS);
    return reader;
}

static int read_view(dds_entity_t participant, dds_entity_t reader, double timeout_s, FILE *out,
                     tally *t)
{
    const dds_entity_t ws = dds_create_waitset(participant);
    dds_waitset_attach(ws, reader, reader);
    const dds_time_t end = dds_time() + (dds_duration_t)(timeout_s * 1e9);
    while (!tally_complete(t) && dds_time() < end) {
        dds_waitset_wait(ws, NULL, 0, DDS_MSECS(100));
        take_all(reader, out, t);
    }
    dds_subscription_matched_status_t m;
    dds_requested_incompatible_qos_status_t q;
    dds_get_subscription_matched_status(reader, &m);
    dds_get_requested_incompatible_qos_status(reader, &q);
    printf("matched %u writer(s); requested incompatible QoS %u (last policy id %u)\n",
           (unsigned)m.total_count, (unsigned)q.total_count, (unsigned)q.last_policy_id);
    for (int c = 1; c <= MAX_CRAFT; c++)
        if (t->samples[c] > 0)
            printf("craft %d: %ld samples, the first at tick %lld\n", c, t->samples[c],
                   t->first_tick[c]);
    return m.total_count > 0 && q.total_count == 0 && tally_complete(t) ? 0 : 1;
}

int main(int argc, char **argv)
{
    if (argc != 7) {
        fprintf(stderr, "usage: %s DOMAIN EXERCISE CRAFT_COUNT MIN_SAMPLES TIMEOUT_S OUT.csv\n",
                argv[0]);
        return 2;
    }
    tally t = {.craft_count = atoi(argv[3]), .min_samples = atoi(argv[4])};
    const double timeout_s = atof(argv[5]);
    FILE *out = fopen(argv[6], "w");
    if (t.craft_count < 1 || t.craft_count > MAX_CRAFT || t.min_samples < 1 || !(timeout_s > 0) ||
        !out) {
        fprintf(stderr, "%s: bad arguments or cannot write %s\n", argv[0], argv[6]);
        return 2;
    }
    const dds_entity_t participant = dds_create_participant(atoi(argv[1]), NULL, NULL);
    const dds_entity_t reader = participant < 0 ? -1 : generic_reader(participant, argv[2]);
    int rc = 1;
    if (reader < 0)
        fprintf(stderr, "%s: could not create the participant or the reader\n", argv[0]);
    else
        rc = read_view(participant, reader, timeout_s, out, &t);
    fclose(out);
    if (participant >= 0)
        dds_delete(participant);
    return rc;
}
