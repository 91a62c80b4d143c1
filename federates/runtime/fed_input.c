/*
 * fed_input.c - a federate's input, its samples kept by tick (fed_input.h).
 */
#include "fed_input.h"

#include "fom.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* Slot i of craft k's ring: index k * LCAC_FED_INPUT_SLOTS + i. */
static size_t at(int k, int i)
{
    return (size_t)k * LCAC_FED_INPUT_SLOTS + (size_t)i;
}

static unsigned char *slot(const lcac_fed_input *in, int k, int i)
{
    return in->slots + at(k, i) * in->sample_size;
}

static unsigned char *batch_sample(const lcac_fed_input *in, int j)
{
    return in->batch + (size_t)j * in->sample_size;
}

static long long sample_tick(const lcac_fed_input *in, const void *s)
{
    long long t = 0;
    if (in->tick_offset != LCAC_FED_NO_OFFSET)
        memcpy(&t, (const unsigned char *)s + in->tick_offset, sizeof t);
    return t;
}

static int32_t sample_craft(const lcac_fed_input *in, const void *s)
{
    int32_t c = 0;
    if (in->craft_offset != LCAC_FED_NO_OFFSET)
        memcpy(&c, (const unsigned char *)s + in->craft_offset, sizeof c);
    return c;
}

int lcac_fed_input_init(lcac_fed_input *in, lcac_fed *f, const dds_topic_descriptor_t *desc,
                        const char *topic, const char *profile, size_t sample_size,
                        size_t tick_offset, size_t craft_offset, int craft_id,
                        lcac_fed_validate_fn validate, char *err, size_t err_size)
{
    memset(in, 0, sizeof *in);
    in->fed = f;
    in->desc = desc;
    snprintf(in->topic, sizeof in->topic, "%s", topic);
    in->sample_size = sample_size;
    in->tick_offset = tick_offset;
    in->craft_offset = craft_offset;
    in->craft_id = craft_id;
    const lcac_fed_options *o = lcac_fed_options_of(f);
    in->craft_count = craft_offset == LCAC_FED_NO_OFFSET || !o || o->craft_count < 1
                          ? 1
                          : o->craft_count;
    in->validate = validate;
    const size_t nslots = (size_t)in->craft_count * LCAC_FED_INPUT_SLOTS;
    in->slots = calloc(nslots, sample_size);
    in->slot_tick = malloc(nslots * sizeof *in->slot_tick);
    in->free_slots = malloc((size_t)in->craft_count * sizeof *in->free_slots);
    in->late_by = calloc((size_t)in->craft_count, sizeof *in->late_by);
    in->asked = malloc((size_t)in->craft_count * sizeof *in->asked);
    in->batch = calloc(LCAC_FED_INPUT_SLOTS, sample_size);
    const int made = in->slots && in->slot_tick && in->free_slots && in->late_by && in->asked &&
                     in->batch && lcac_fed_hold_init(&in->hold, desc, sample_size) == 0;
    if (made) {
        for (size_t i = 0; i < nslots; i++)
            in->slot_tick[i] = -1;
        for (int k = 0; k < in->craft_count; k++) {
            in->free_slots[k] = LCAC_FED_INPUT_SLOTS;
            in->asked[k] = -1;
        }
        for (int j = 0; j < LCAC_FED_INPUT_SLOTS; j++)
            in->batch_ptrs[j] = batch_sample(in, j);
    }
    const dds_entity_t t = made ? lcac_fed_topic(f, desc, topic) : 0;
    in->reader = t < 0 ? t : made ? lcac_fed_reader(f, t, profile) : 0;
    if (!made || in->reader < 0) {
        snprintf(err, err_size, "input '%s' (profile %s): %s", topic, profile,
                 made ? dds_strretcode(in->reader) : "out of memory");
        lcac_fed_input_destroy(in);
        return -1;
    }
    /* a waitset on "the reader holds a sample": waits wake on data, not
     * on a polling period (the lockstep's speed, real time's CPU) */
    in->waitset = dds_create_waitset(dds_get_participant(in->reader));
    const dds_entity_t cond =
        in->waitset < 0 ? in->waitset : dds_create_readcondition(in->reader, DDS_ANY_STATE);
    const dds_return_t rc = cond < 0 ? cond : dds_waitset_attach(in->waitset, cond, 0);
    if (rc < 0) {
        snprintf(err, err_size, "input '%s': waitset: %s", topic, dds_strretcode(rc));
        lcac_fed_input_destroy(in);
        return -1;
    }
    return 0;
}

/* Sleep until the reader holds a sample or until_s (CLOCK_MONOTONIC s),
 * in slices of at most 10 ms so that a stop request is seen; the wait
 * began at start_s. */
static void wait_for_data(lcac_fed_input *in, double start_s, double until_s)
{
    lcac_fed_idle(in->fed);
    const double now = lcac_fed_monotonic_s();
    lcac_fed_waited(in->fed, now - start_s);
    double left = until_s - now;
    if (left <= 0.0)
        return;
    if (left > 0.01)
        left = 0.01;
    (void)dds_waitset_wait(in->waitset, NULL, 0, (dds_duration_t)(left * 1e9));
}

int lcac_fed_input_open(lcac_fed_input *in, lcac_fed *f, const dds_topic_descriptor_t *desc,
                        int craft_id, char *err, size_t err_size)
{
    const lcac_fom_topic *t = lcac_fom_topic_of(desc);
    if (!t)
        return lcac_fed_fail(err, err_size, "type %s is no topic of the object model",
                             desc->m_typename);
    return lcac_fed_input_init(in, f, desc, t->name, t->reader_profile, t->size, t->tick_offset,
                               t->craft_offset, craft_id, lcac_fed_validator(desc), err,
                               err_size);
}

int lcac_fed_inputs_open(lcac_fed_input *const *in, const dds_topic_descriptor_t *const *desc,
                         int n, lcac_fed *f, int craft_id, int *made, char *err, size_t err_size)
{
    for (*made = 0; *made < n; (*made)++)
        if (lcac_fed_input_open(in[*made], f, desc[*made], craft_id, err, err_size) != 0)
            return -1;
    return 0;
}

void lcac_fed_input_destroy(lcac_fed_input *in)
{
    if (in->slots && in->slot_tick)
        for (int k = 0; k < in->craft_count; k++)
            for (int i = 0; i < LCAC_FED_INPUT_SLOTS; i++)
                if (in->slot_tick[at(k, i)] >= 0)
                    dds_sample_free(slot(in, k, i), in->desc, DDS_FREE_CONTENTS);
    if (in->batch) /* refused samples keep their sequences in the batch */
        for (int j = 0; j < LCAC_FED_INPUT_SLOTS; j++)
            dds_sample_free(batch_sample(in, j), in->desc, DDS_FREE_CONTENTS);
    lcac_fed_hold_destroy(&in->hold);
    free(in->slots);
    free(in->slot_tick);
    free(in->free_slots);
    free(in->late_by);
    free(in->asked);
    free(in->batch);
    /* the reader and the waitset belong to the participant, deleted when
     * the federate resigns */
    memset(in, 0, sizeof *in);
    in->reader = 0;
}

/* The slot of craft k for a new tick: the one holding it already, an
 * empty one, or the oldest (a ring: a lockstep federate never needs a tick
 * 64 old). */
static int slot_for(const lcac_fed_input *in, int k, long long tick)
{
    const long long *ticks = &in->slot_tick[at(k, 0)];
    int oldest = 0, empty = -1;
    for (int i = 0; i < LCAC_FED_INPUT_SLOTS; i++) {
        if (ticks[i] == tick)
            return i;
        if (ticks[i] < 0 && empty < 0)
            empty = i;
        if (ticks[i] < ticks[oldest])
            oldest = i;
    }
    return empty >= 0 ? empty : oldest;
}

/* Empty the slots of craft k no step will ask for again (a tick this far
 * below the newest asked), so that its free count says how many samples
 * it may take without losing one. */
static void reclaim(lcac_fed_input *in, int k)
{
    if (in->asked[k] < 0)
        return;
    for (int i = 0; i < LCAC_FED_INPUT_SLOTS; i++) {
        long long *t = &in->slot_tick[at(k, i)];
        if (*t >= 0 && *t < in->asked[k] - LCAC_FED_INPUT_KEEP_TICKS) {
            dds_sample_free(slot(in, k, i), in->desc, DDS_FREE_CONTENTS);
            memset(slot(in, k, i), 0, in->sample_size);
            *t = -1;
            in->free_slots[k]++;
        }
    }
}

/* Keep batch sample j, of craft k: it moves into a slot (its sequences
 * with it) and the batch's sample is zeroed for the next take. */
static void file_sample(lcac_fed_input *in, int k, void *s)
{
    const long long tick = sample_tick(in, s);
    const int i = slot_for(in, k, tick);
    if (in->slot_tick[at(k, i)] >= 0)
        dds_sample_free(slot(in, k, i), in->desc, DDS_FREE_CONTENTS);
    else
        in->free_slots[k]--;
    memcpy(slot(in, k, i), s, in->sample_size);
    memset(s, 0, in->sample_size);
    in->slot_tick[at(k, i)] = tick;
}

/* The craft index of sample s, or -1 (refused) when outside the set. */
static int craft_index(const lcac_fed_input *in, const void *s)
{
    if (in->craft_offset == LCAC_FED_NO_OFFSET)
        return 0;
    const long long k = (long long)sample_craft(in, s) - in->craft_id;
    return k >= 0 && k < in->craft_count ? (int)k : -1;
}

static void refuse(lcac_fed_input *in, const char *why)
{
    if (in->rejected++ < 10)
        lcac_fed_log(in->fed, "%s: sample refused: %s", in->topic, why);
}

/* A sample whose writer is not its topic's owner (fed_admit.h). */
static void refuse_unowned(lcac_fed_input *in, const void *s, const char *reason)
{
    char why[200];
    snprintf(why, sizeof why, "%s: craft %d, tick %lld", reason, (int)sample_craft(in, s),
             sample_tick(in, s));
    in->unowned++;
    refuse(in, why);
}

/* A tick no frame of the run's course can ask for: beyond its end by more
 * than the window ahead (a federate a few frames ahead of this one may
 * already be in a course a RESET moved on). */
static int beyond_the_run(const lcac_fed_input *in, long long tick)
{
    const long long end = lcac_fed_run_end(in->fed);
    return end >= 0 && tick > end + LCAC_FED_INPUT_AHEAD_TICKS;
}

/* The checks of a sample from its owner: craft, tick, range. */
static int acceptable(lcac_fed_input *in, const void *s)
{
    char why[160];
    if (craft_index(in, s) < 0) {
        if (in->craft_count == 1)
            snprintf(why, sizeof why, "craft %d, not %d", (int)sample_craft(in, s), in->craft_id);
        else
            snprintf(why, sizeof why, "craft %d, not %d..%d", (int)sample_craft(in, s),
                     in->craft_id, in->craft_id + in->craft_count - 1);
    } else if (in->tick_offset != LCAC_FED_NO_OFFSET && sample_tick(in, s) < 0) {
        snprintf(why, sizeof why, "negative tick %lld", sample_tick(in, s));
    } else if (in->tick_offset != LCAC_FED_NO_OFFSET && beyond_the_run(in, sample_tick(in, s))) {
        snprintf(why, sizeof why, "tick %lld, after the run's course ends at tick %lld",
                 sample_tick(in, s), lcac_fed_run_end(in->fed));

    } else if (in->validate && in->validate(s, why, sizeof why) != 0) {
        /* why filled by the check */
    } else {
        return 1;
    }
    refuse(in, why);
    return 0;
}

/* A held sample decided (fed_hold.h): filed when admitted and acceptable. */
static void decide_held(void *ctx, void *s, const dds_sample_info_t *info,
                        enum lcac_fed_verdict verdict, const char *why)
{
    lcac_fed_input *in = ctx;
    (void)info;
    if (verdict != LCAC_FED_ADMITTED)
        refuse_unowned(in, s, why);
    else if (acceptable(in, s))
        file_sample(in, craft_index(in, s), s);
}

/* Batch sample j: filed, refused or held; 1 when filed. */
static int take_one(lcac_fed_input *in, int j)
{
    void *s = batch_sample(in, j);
    const dds_sample_info_t *si = &in->batch_infos[j];
    if (!si->valid_data)
        return 0;
    dds_guid_t who;
    const char *why = NULL;
    const enum lcac_fed_verdict v =
        lcac_fed_sample_verdict(in->fed, in->reader, in->topic, si->publication_handle, &who, &why);
    if (v == LCAC_FED_UNKNOWN) {
        if (lcac_fed_hold_put(&in->hold, s, si, &who) != 0)
            refuse_unowned(in, s, "from a participant not admitted yet, with every hold taken");
        return 0;
    }
    if (v == LCAC_FED_REFUSED) {
        refuse_unowned(in, s, why);
        return 0;
    }
    if (!acceptable(in, s))
        return 0;
    file_sample(in, craft_index(in, s), s);
    return 1;
}

/* The publisher of the input's topic and what this federate knows of it. */
static void describe_publisher(const lcac_fed_input *in, char *buf, size_t size)
{
    static const char *const states[] = {"JOINING", "READY", "RUNNING", "FROZEN", "RESIGNED",
                                         "REFUSED"};
    const char *role = lcac_fom_topic_publisher(in->topic);
    int alive = 0;
    const int st = role ? lcac_fed_peer_state(in->fed, role, &alive) : -1;
    if (!role)
        snprintf(buf, size, "its publisher");
    else if (st < 0)
        snprintf(buf, size, "%s (never seen)", role);
    else
        snprintf(buf, size, "%s (%s at tick %lld, %s)", role,
                 st < 6 ? states[st] : "?", lcac_fed_peer_tick(in->fed, role),
                 alive ? "alive" : "not alive");
}

/* DDS's count of the reader's missed deadlines taken in: those since the
 * last look go to the freeze when the federate is frozen or just resumed
 * (fed.h).  The deadlines missed while running. */
static long long account_deadlines(lcac_fed_input *in)
{
    dds_requested_deadline_missed_status_t st;
    if (dds_get_requested_deadline_missed_status(in->reader, &st) == DDS_RETCODE_OK &&
        (long long)st.total_count > in->deadlines_seen) {
        if (lcac_fed_frozen_lately(in->fed))
            in->deadlines_frozen += (long long)st.total_count - in->deadlines_seen;
        in->deadlines_seen = (long long)st.total_count;
    }
    return in->deadlines_seen - in->deadlines_frozen;
}

/* A deadline missed on the reader while running is logged when DDS counts it. */
static void report_deadlines(lcac_fed_input *in)
{
    const long long missed = account_deadlines(in);
    if (missed <= in->deadlines_reported)
        return;
    /* the first at once, then at most one line per LCAC_FED_WAIT_REPORT_S
     * (a frozen federation misses a deadline every 3 periods) */
    const double now = lcac_fed_monotonic_s();
    if (in->deadlines_reported > 0 && now - in->deadline_logged_s < LCAC_FED_WAIT_REPORT_S)
        return;
    in->deadline_logged_s = now;
    char who[160];
    describe_publisher(in, who, sizeof who);
    lcac_fed_log(in->fed, "%s: deadline missed (%lld in all): nothing from %s for the deadline",
                 in->topic, missed, who);
    in->deadlines_reported = missed;
}

/* A full ring of craft k without the tick its step waits for gives up the
 * samples it holds beyond the window ahead of that step (refused, counted
 * and logged): no step needs them soon, and a ring full of them would
 * hold back, in the reader, the tick the step waits for. */
static void refuse_ahead(lcac_fed_input *in, int k)
{
    const long long limit = (in->asked[k] < 0 ? 0 : in->asked[k]) + LCAC_FED_INPUT_AHEAD_TICKS;
    for (int i = 0; i < LCAC_FED_INPUT_SLOTS; i++) {
        long long *t = &in->slot_tick[at(k, i)];
        if (*t <= limit)
            continue;
        if (in->rejected++ < 10)
            lcac_fed_log(in->fed, "%s: sample refused: tick %lld beyond %lld, more than %d ticks "
                         "ahead of the step, in a full buffer", in->topic, *t, limit,
                         LCAC_FED_INPUT_AHEAD_TICKS);
        dds_sample_free(slot(in, k, i), in->desc, DDS_FREE_CONTENTS);
        memset(slot(in, k, i), 0, in->sample_size);
        *t = -1;
        in->free_slots[k]++;
    }
}

/* The most samples one take may move without a craft's ring losing one it
 * still needs: the fewest free slots of any craft (all of a batch may be
 * one craft's), at most the batch. */
static int room(lcac_fed_input *in)
{
    int least = LCAC_FED_INPUT_SLOTS;
    for (int k = 0; k < in->craft_count && least > 0; k++) {
        if (in->free_slots[k] < LCAC_FED_INPUT_SLOTS / 4)
            reclaim(in, k);
        if (in->free_slots[k] == 0 && in->tick_offset != LCAC_FED_NO_OFFSET &&
            !lcac_fed_input_get_k(in, k, in->asked[k]))
            refuse_ahead(in, k);
        if (in->free_slots[k] < least)
            least = in->free_slots[k];
    }
    return least;
}

static void ask(lcac_fed_input *in, int k, long long tick)
{
    if (tick > in->asked[k])
        in->asked[k] = tick;
}

int lcac_fed_input_poll(lcac_fed_input *in)
{
    report_deadlines(in);
    if (in->hold.n > 0)
        lcac_fed_hold_review(&in->hold, in->fed, in->topic, decide_held, in);
    int filed = 0;
    for (int guard = 0; guard < 100000; guard++) {
        const int max = room(in);
        if (max <= 0)
            break;
        /* every instance's samples at once: one take for up to max */
        const dds_return_t n = dds_take(in->reader, in->batch_ptrs, in->batch_infos, (size_t)max,
                                        (uint32_t)max);
        if (n <= 0)
            break;
        for (int j = 0; j < n; j++)
            filed += take_one(in, j);
        if (n < max)
            break; /* the reader is empty */
    }
    return filed;
}

static int craft_ok(const lcac_fed_input *in, int k)
{
    return k >= 0 && k < in->craft_count;
}

const void *lcac_fed_input_get_k(const lcac_fed_input *in, int k, long long tick)
{
    if (!craft_ok(in, k))
        return NULL;
    const long long *ticks = &in->slot_tick[at(k, 0)];
    for (int i = 0; i < LCAC_FED_INPUT_SLOTS; i++)
        if (ticks[i] == tick)
            return slot(in, k, i);
    return NULL;
}

const void *lcac_fed_input_get(const lcac_fed_input *in, long long tick)
{
    return lcac_fed_input_get_k(in, 0, tick);
}

const void *lcac_fed_input_latest_k(const lcac_fed_input *in, int k, long long before_tick,
                                    long long *tick)
{
    if (!craft_ok(in, k))
        return NULL;
    const long long *ticks = &in->slot_tick[at(k, 0)];
    int best = -1;
    for (int i = 0; i < LCAC_FED_INPUT_SLOTS; i++)
        if (ticks[i] >= 0 && ticks[i] < before_tick && (best < 0 || ticks[i] > ticks[best]))
            best = i;
    if (best < 0)
        return NULL;
    if (tick)
        *tick = ticks[best];
    return slot(in, k, best);
}

const void *lcac_fed_input_latest(const lcac_fed_input *in, long long before_tick, long long *tick)
{
    return lcac_fed_input_latest_k(in, 0, before_tick, tick);
}

/* " of craft ID" when the federate runs more than one, else "". */
static void craft_label(const lcac_fed_input *in, int k, char *buf, size_t size)
{
    if (in->craft_count > 1)
        snprintf(buf, size, " of craft %d", in->craft_id + k);
    else if (size)
        buf[0] = '\0';
}

const void *lcac_fed_input_wait(lcac_fed_input *in, long long tick, double timeout_s)
{
    return lcac_fed_input_wait_k(in, 0, tick, timeout_s);
}

const void *lcac_fed_input_wait_k(lcac_fed_input *in, int k, long long tick, double timeout_s)
{
    if (!craft_ok(in, k))
        return NULL;
    ask(in, k, tick);
    const double start = lcac_fed_monotonic_s(), end = start + timeout_s;
    double report_at = start + LCAC_FED_WAIT_REPORT_S;
    for (;;) {
        /* held already (an earlier poll moved every craft's samples)? */
        const void *s = lcac_fed_input_get_k(in, k, tick);
        if (!s) {
            lcac_fed_input_poll(in);
            s = lcac_fed_input_get_k(in, k, tick);
        }
        const double now = lcac_fed_monotonic_s();
        if (s || lcac_fed_should_stop(in->fed) || now > end)
            return s;
        if (now >= report_at) { /* a stall: say who the federation waits for */
            char who[160], craft[32];
            describe_publisher(in, who, sizeof who);
            craft_label(in, k, craft, sizeof craft);
            lcac_fed_log_at(in->fed, LCAC_LOG_WARNING,
                            "waiting %.0f s for %s tick %lld%s from %s; giving up after %.0f s",
                            now - start, in->topic, tick, craft, who, timeout_s);
            report_at += LCAC_FED_WAIT_REPORT_S;
            char ignored[256];
            (void)lcac_fed_poll_peers(in->fed, ignored, sizeof ignored); /* their latest state */
        }
        wait_for_data(in, start, end);
    }
}

const void *lcac_fed_input_frame(lcac_fed_input *in, long long tick, enum lcac_fed_mode mode,
                                 double budget_end_s, double timeout_s, char *err,
                                 size_t err_size)
{
    return lcac_fed_input_frame_k(in, 0, tick, mode, budget_end_s, timeout_s, err, err_size);
}

const void *lcac_fed_input_frame_k(lcac_fed_input *in, int k, long long tick,
                                   enum lcac_fed_mode mode, double budget_end_s, double timeout_s,
                                   char *err, size_t err_size)
{
    const void *s = NULL;
    if (!craft_ok(in, k)) {
        snprintf(err, err_size, "%s: craft index %d outside the set of %d", in->topic, k,
                 in->craft_count);
        return NULL;
    }
    ask(in, k, tick);
    if (mode == LCAC_FED_REALTIME) {
        /* held already (an earlier poll moved every craft's samples)? */
        s = lcac_fed_input_get_k(in, k, tick);
        const double start = lcac_fed_monotonic_s();
        while (!s) {
            lcac_fed_input_poll(in);
            s = lcac_fed_input_get_k(in, k, tick);
            if (s || lcac_fed_should_stop(in->fed) || lcac_fed_monotonic_s() > budget_end_s)
                break;
            wait_for_data(in, start, budget_end_s);
        }
        if (!s && !lcac_fed_should_stop(in->fed)) {
            s = lcac_fed_input_latest_k(in, k, tick, NULL);
            if (s) {
                in->late++;
                in->late_by[k]++;
                lcac_fed_note_late(in->fed, tick);
            }
        }
    }
    if (!s)
        s = lcac_fed_input_wait_k(in, k, tick, timeout_s);
    if (!s) {
        char who[160], craft[32];
        describe_publisher(in, who, sizeof who);
        craft_label(in, k, craft, sizeof craft);
        snprintf(err, err_size, "no %s for tick %lld%s within %.1f s: %s stalled or gone",
                 in->topic, tick, craft, timeout_s, who);
    }
    return s;
}

const void *lcac_fed_input_frame_now(lcac_fed_input *in, long long tick, enum lcac_fed_mode mode,
                                     double budget_fraction, long long period_ticks,
                                     double timeout_s, char *err, size_t err_size)
{
    const double budget_end_s =
        lcac_fed_monotonic_s() + budget_fraction * (double)period_ticks / LCAC_FED_TICKS_PER_S;
    return lcac_fed_input_frame(in, tick, mode, budget_end_s, timeout_s, err, err_size);
}

const void *lcac_fed_input_static(lcac_fed_input *in, double timeout_s, char *err,
                                  size_t err_size)
{
    return lcac_fed_input_static_k(in, 0, timeout_s, err, err_size);
}

const void *lcac_fed_input_static_k(lcac_fed_input *in, int k, double timeout_s, char *err,
                                    size_t err_size)
{
    const double end = lcac_fed_monotonic_s() + timeout_s;
    const struct timespec pause = {0, 1000000};
    if (!craft_ok(in, k)) {
        snprintf(err, err_size, "%s: craft index %d outside the set of %d", in->topic, k,
                 in->craft_count);
        return NULL;
    }
    ask(in, k, 0);
    for (;;) {
        const void *s = lcac_fed_input_latest_k(in, k, 1, NULL);
        if (s)
            return s;
        lcac_fed_input_poll(in);
        s = lcac_fed_input_latest_k(in, k, 1, NULL);
        if (s)
            return s;
        if (lcac_fed_should_stop(in->fed) || lcac_fed_monotonic_s() > end) {
            char craft[32];
            craft_label(in, k, craft, sizeof craft);
            snprintf(err, err_size, "no %s%s (tick <= 0) within %.1f s", in->topic, craft,
                     timeout_s);
            return NULL;
        }
        nanosleep(&pause, NULL);
    }
}

void lcac_fed_inputs_report(lcac_fed *f, lcac_fed_input *const *ins, int n, int final)
{
    long long late = 0, missed = 0, rejected = 0;
    for (int i = 0; i < n; i++) {
        late += ins[i]->late;
        rejected += ins[i]->rejected;
        missed += lcac_fed_input_missed_deadlines(ins[i]);
    }
    lcac_fed_set_counters(f, late, missed, rejected);
    if (!final)
        return;
    lcac_fed_log(f, "late inputs %lld, missed deadlines %lld, rejected samples %lld, frozen "
                 "%.2f s", late, missed, rejected, lcac_fed_frozen_s(f));
    if (late == 0 || n == 0 || ins[0]->craft_count <= 1)
        return;
    /* many craft: how the late inputs fall on them (the craft late most) */
    int late_craft = 0, worst = 0;
    long long worst_late = -1;
    for (int k = 0; k < ins[0]->craft_count; k++) {
        long long sum = 0;
        for (int i = 0; i < n; i++)
            sum += k < ins[i]->craft_count ? ins[i]->late_by[k] : 0;
        late_craft += sum > 0;
        if (sum > worst_late) {
            worst_late = sum;
            worst = k;
        }
    }
    lcac_fed_log(f, "late inputs on %d of %d craft; most on craft %d (%lld)", late_craft,
                 ins[0]->craft_count, ins[0]->craft_id + worst, worst_late);
}

long long lcac_fed_input_missed_deadlines(lcac_fed_input *in)
{
    return account_deadlines(in);
}
