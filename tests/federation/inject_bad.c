/*
 * inject_bad - a rogue federate for the bad-samples test
 * (test_bad_samples.sh): joins an exercise as role "rogue" and, for a
 * bounded time, writes samples every federate input must refuse.  "rogue"
 * is no role of the federation: every federate refuses the rogue when its
 * status comes, and each of its samples as not its topic's owner's
 * (fed_admit.h), before any of its values is looked at.
 *
 *   inject_bad --domain N --exercise NAME [--timeout S] [--behind]
 *
 * The topics are the ones without exclusive ownership (idl/README.md), so
 * the rogue's samples reach their readers like anyone's:
 *
 *   topic               read by      bad kinds written
 *   lcac_PilotControls  propulsion   NaN in each control group
 *   lcac_FanFlow        overland     NaN in each of the four numbers
 *   lcac_TerrainMedia   overland     NaN friction, NaN feature fields
 *   lcac_PropulsionForces motion     NaN force and moment components
 *   lcac_TerrainPoints  overland     NaN altitude of a measured point
 *
 * and on every topic three more: craft 77 (unknown), a negative tick, and
 * a tick that is not a frame (30 Hz topics: not a multiple of 5; the 50 Hz
 * points: not a multiple of 3).  Each sample has exactly one fault; the
 * rest of it is a plausible value.  Nothing valid is ever written for the
 * exercise's craft: a sample for craft 1 is NaN somewhere or has a tick no
 * step reads.
 *
 * The NaN samples carry frame ticks ahead of the federation (the newest
 * CraftState tick seen + AHEAD_TICKS), so a federate that let one through
 * would file it where a step will read it, unless the real sample of that
 * tick arrives after it and replaces it.  --behind puts them at ticks the
 * federation has already passed instead: the federates have consumed those
 * ticks, so only a consumer that takes the last sample of each tick (the
 * recorder's CSV export) can be affected; used to show that gap by hand.
 * Start it before the federation: it waits (bounded) until every topic it
 * writes is matched by its federate and the recorder.
 *
 * Round 1 writes every kind once, at most 10 per topic (a federate input
 * logs its first 10 refusals), and prints to stdout one line per sample:
 *   expect TOPIC READER NEEDLE
 * where NEEDLE is text the reader's "TOPIC: sample refused: ..." line must
 * contain (the tick, or "craft 77").  Later rounds, every ROUND_MS, write
 * one kind per topic in turn (few samples per instance, so the readers'
 * keep-last history never loses a real sample to the rogue).  It stops
 * when motion, overland and propulsion have all resigned, on SIGINT or
 * SIGTERM, or after --timeout seconds (default 60).  Exit 0 when it wrote
 * its samples, 1 on a DDS failure or when the federation never came.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fed.h"
#include "fed_fom.h"
#include "fom.h"
#include "lcac.h"
#include "world.h"
#include "fed_input.h"

#define ROGUE_CRAFT_UNKNOWN 77
#define AHEAD_TICKS 450 /* 90 frames ahead of the newest state */
#define ROUND_MS 100
#define RUNNING_TICK 50 /* 10 frames in */
#define KINDS_MAX 8

enum topic_ix { T_CONTROLS, T_FAN, T_MEDIA, T_THRUST, T_POINTS, T_N };

/* What the rogue writes: per topic, the reader federate, the frame of its
 * ticks (5 or 3) and its NaN kinds; every topic also gets the three tick
 * and craft kinds after its NaN kinds. */
typedef struct rogue_topic {
    const char *name, *reader, *profile;
    const dds_topic_descriptor_t *desc;
    int frame;
    int nan_kinds;
    dds_entity_t writer;
} rogue_topic;

enum { K_CRAFT = 0, K_NEGATIVE = 1, K_NOT_FRAME = 2 }; /* after the NaN kinds */

static rogue_topic topics[T_N] = {
    [T_CONTROLS] = {LCAC_TOPIC_PILOT_CONTROLS, "propulsion", "lcac::state_30hz",
                    &lcac_fom_PilotControls_desc, LCAC_FRAME_TICKS, 4, 0},
    [T_FAN] = {LCAC_TOPIC_FAN_FLOW, "overland", "lcac::state_30hz", &lcac_fom_FanFlow_desc,
               LCAC_FRAME_TICKS, 4, 0},
    [T_MEDIA] = {LCAC_TOPIC_TERRAIN_MEDIA, "overland", "lcac::state_30hz",
                 &lcac_fom_TerrainMedia_desc, LCAC_FRAME_TICKS, 4, 0},
    [T_THRUST] = {LCAC_TOPIC_PROPULSION_FORCES, "motion", "lcac::state_30hz",
                  &lcac_fom_PropulsionForces_desc, LCAC_FRAME_TICKS, 3, 0},
    [T_POINTS] = {LCAC_TOPIC_TERRAIN_POINTS, "overland", "lcac::points_50hz",
                  &lcac_fom_TerrainPoints_desc, 3, 1, 0},
};

/* One bad sample of topic t, kind k (0 .. nan_kinds-1: a NaN field; then
 * K_CRAFT, K_NEGATIVE, K_NOT_FRAME relative to nan_kinds), for craft at tick.
 * The fields not at fault are plausible.  Fills *needle with what the
 * refusal must name.  Returns the DDS write's return code. */
static dds_return_t write_bad(const rogue_topic *t, int k, int craft, long long tick,
                              char *needle, size_t needle_size)
{
    const double nan = NAN;
    const int extra = k - t->nan_kinds;
    if (extra == K_CRAFT)
        craft = ROGUE_CRAFT_UNKNOWN;
    else if (extra == K_NEGATIVE)
        tick = -tick - t->frame;
    else if (extra == K_NOT_FRAME)
        tick = tick + 1;
    if (extra == K_CRAFT)
        snprintf(needle, needle_size, "craft %d", ROGUE_CRAFT_UNKNOWN);
    else
        snprintf(needle, needle_size, "tick %lld", tick);

    if (t == &topics[T_CONTROLS]) {
        lcac_fom_PilotControls c = {.craft_id = craft, .tick = tick, .lift_throttle = 0.5};
        if (k == 0) c.lift_throttle = nan;
        if (k == 1) c.prop_pitch[1] = nan;
        if (k == 2) c.bow_thrust[0] = nan;
        if (k == 3) c.bow_azimuth_rad[1] = nan;
        return dds_write(t->writer, &c);
    }
    if (t == &topics[T_FAN]) {
        lcac_fom_FanFlow f = {.craft_id = craft, .tick = tick, .q_cfs = 1000.0,
                              .dq_dp_cfs_per_psf = -1.0, .p_ref_psf = 50.0,
                              .fan_speed_rpm = 1000.0};
        if (k == 0) f.q_cfs = nan;
        if (k == 1) f.dq_dp_cfs_per_psf = nan;
        if (k == 2) f.p_ref_psf = nan;
        if (k == 3) f.fan_speed_rpm = nan;
        return dds_write(t->writer, &f);
    }
    if (t == &topics[T_MEDIA]) {
        lcac_fom_Feature feat = {.base_ned_ft = {10.0, 10.0, 0.0}, .radius_ft = 5.0,
                                 .height_ft = 1.0, .type = 0};
        lcac_fom_TerrainMedia m = {.craft_id = craft, .tick = tick};
        for (int i = 0; i < lcac_fom_SKIRT_SEGMENTS; i++)
            m.friction_coef[i] = 0.5;
        if (k == 0) m.friction_coef[2] = nan;
        if (k == 1) feat.radius_ft = nan;
        if (k == 2) feat.base_ned_ft[1] = nan;
        if (k == 3) feat.height_ft = nan;
        if (k >= 1 && k <= 3) {
            m.features._buffer = &feat;
            m.features._length = m.features._maximum = 1;
            m.features_total = 1;
        }
        return dds_write(t->writer, &m);
    }
    if (t == &topics[T_THRUST]) {
        lcac_fom_PropulsionForces p = {.craft_id = craft, .tick = tick};
        if (k == 0) p.force_body_lbf[0] = nan;
        if (k == 1) p.force_body_lbf[2] = nan;
        if (k == 2) p.moment_body_ftlbf[1] = nan;
        return dds_write(t->writer, &p);
    }
    lcac_fom_TerrainPoints p = {.craft_id = craft, .tick = tick};
    for (int i = 0; i < lcac_fom_TERRAIN_POINTS; i++)
        p.point_tick[i] = tick >= 0 ? tick : -1; /* measured now; a negative tick: never */
    if (k == 0) p.alt_ft[4] = nan;
    return dds_write(t->writer, &p);
}

/* The newest CraftState tick of craft seen so far (in *newest). */
static void track_state(dds_entity_t reader, int craft, long long *newest)
{
    void *ptrs[16] = {NULL};
    dds_sample_info_t infos[16];
    dds_return_t n;
    for (int guard = 0; guard < 1000 && (n = dds_take(reader, ptrs, infos, 16, 16)) > 0; guard++) {
        for (int i = 0; i < n; i++) {
            const lcac_fom_CraftState *s = ptrs[i];
            if (infos[i].valid_data && s->craft_id == craft && s->tick > *newest)
                *newest = s->tick;
        }
        dds_return_loan(reader, ptrs, n);
    }
}

/* The frame tick (a multiple of 15, so a 30 Hz and a 50 Hz frame) where
 * round r's NaN samples go. */
static long long nan_base(long long newest, int behind)
{
    const long long t = behind ? newest - 15 * KINDS_MAX : newest + AHEAD_TICKS;
    return t < 15 ? 15 : t / 15 * 15;
}

static int readers_resigned(const lcac_fed *f)
{
    static const char *const readers[] = {"propulsion", "overland", "motion"};
    for (size_t i = 0; i < sizeof readers / sizeof readers[0]; i++) {
        int alive = 0;
        if (lcac_fed_peer_state(f, readers[i], &alive) < 0 || alive)
            return 0;
    }
    return 1;
}

static int open_endpoints(lcac_fed *f, dds_entity_t *state_reader, char *err, size_t err_size)
{
    for (int i = 0; i < T_N; i++) {
        topics[i].writer = lcac_fed_open_writer(f, topics[i].desc, topics[i].name,
                                                topics[i].profile, err, err_size);
        if (topics[i].writer < 0)
            return -1;
    }
    const dds_entity_t st = lcac_fed_topic(f, &lcac_fom_CraftState_desc, LCAC_TOPIC_CRAFT_STATE);
    *state_reader = st < 0 ? st : lcac_fed_reader(f, st, "lcac::forces_owned_primary");
    if (*state_reader < 0) {
        snprintf(err, err_size, "reader '%s': %s", LCAC_TOPIC_CRAFT_STATE,
                 dds_strretcode(*state_reader));
        return -1;
    }
    return 0;
}

/* Wait for the readers: each topic matched by its federate and the
 * recorder.  A federate creates its inputs before it is READY, so the
 * first round is in their histories before the federation's first frame
 * (a hover run takes about a second once it runs). */
static int wait_for_federation(lcac_fed *f, double timeout_s, char *err, size_t err_size)
{
    for (int i = 0; i < T_N; i++)
        if (lcac_fed_wait_matched(f, topics[i].writer, topics[i].name, 2, timeout_s, err,
                                  err_size) != 0)
            return -1;
    return 0;
}

static int run(lcac_fed *f, int behind, char *err, size_t err_size)
{
    const lcac_fed_options *o = lcac_fed_options_of(f);
    const double end = lcac_fed_monotonic_s() + o->timeout_s;
    dds_entity_t state_reader;
    if (open_endpoints(f, &state_reader, err, err_size) != 0 ||
        wait_for_federation(f, o->timeout_s, err, err_size) != 0)
        return -1;
    long long newest = -1, written = 0;
    char needle[64];
    /* Craft 1's bad samples go out once the federation runs (state at
     * tick RUNNING_TICK or later): the profiles order by source timestamp,
     * so a real sample that reaches a reader after a newer rogue sample of
     * the same instance is dropped by DDS, and at start-up discovery can
     * delay a real sample by milliseconds (see the test's known gaps). */
    for (int guard = 0; guard < 100000 && newest < RUNNING_TICK && lcac_fed_monotonic_s() < end &&
                        !lcac_fed_should_stop(f) && !readers_resigned(f);
         guard++) {
        track_state(state_reader, o->craft_id, &newest);
        lcac_fed_poll_peers(f, err, err_size);
        nanosleep(&(struct timespec){0, 1000000L}, NULL);
    }
    /* Round 1: every kind of every topic once, with its expectation. */
    const long long base = nan_base(newest, behind);
    for (int i = 0; i < T_N; i++) {
        const rogue_topic *t = &topics[i];
        for (int k = 0; k < t->nan_kinds + 3; k++) {
            const dds_return_t rc = write_bad(t, k, o->craft_id, base + 15LL * k, needle,
                                              sizeof needle);
            if (rc < 0) {
                snprintf(err, err_size, "write %s: %s", t->name, dds_strretcode(rc));
                return -1;
            }
            printf("expect %s %s %s\n", t->name, t->reader, needle);
            written++;
        }
    }
    fflush(stdout);
    /* Later rounds: one kind per topic in turn, until the readers resign. */
    const struct timespec pause = {0, ROUND_MS * 1000000L};
    for (int r = 1; r < 100000 && lcac_fed_monotonic_s() < end && !lcac_fed_should_stop(f); r++) {
        nanosleep(&pause, NULL);
        if (lcac_fed_poll_peers(f, err, err_size) != 0)
            return -1;
        if (readers_resigned(f))
            break;
        track_state(state_reader, o->craft_id, &newest);
        const long long b = nan_base(newest, behind);
        for (int i = 0; i < T_N; i++) {
            const rogue_topic *t = &topics[i];
            const int k = r % (t->nan_kinds + 3);
            if (write_bad(t, k, o->craft_id, b + 15LL * k, needle, sizeof needle) >= 0)
                written++;
        }
    }
    lcac_fed_log(f, "wrote %lld bad samples; newest state seen at tick %lld", written, newest);
    printf("written %lld\n", written);
    return 0;
}

int main(int argc, char **argv)
{
    int behind = 0;
    char *args[64];
    int n = 0;
    for (int i = 0; i < argc && n < 63; i++) {
        if (i > 0 && strcmp(argv[i], "--behind") == 0)
            behind = 1;
        else
            args[n++] = argv[i];
    }
    args[n] = NULL;
    lcac_fed_options o;
    const int a = lcac_fed_parse_args(n, args, "rogue",
                                      "  --behind          NaN samples at ticks already passed\n"
                                      "Writes bad samples (NaN, craft 77, bad ticks) for the\n"
                                      "bad-samples test; --timeout bounds the whole run.\n",
                                      &o);
    if (a != 0)
        return a > 0 ? 0 : 2;
    if (o.timeout_s == 30.0)
        o.timeout_s = 60.0;
    lcac_fed_install_signals();
    char err[512];
    lcac_fed *f = lcac_fed_join(&o, err, sizeof err);
    if (!f) {
        fprintf(stderr, "inject_bad: %s\n", err);
        return 1;
    }
    lcac_fed_set_state(f, lcac_fom_READY, -1);
    const int rc = run(f, behind, err, sizeof err);
    if (rc != 0)
        lcac_fed_log(f, "%s", err);
    lcac_fed_resign(f);
    return rc == 0 ? 0 : 1;
}
