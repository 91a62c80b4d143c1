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

static unsigned char *slot(const lcac_fed_input *in, int i)
{
    return in->slots + (size_t)i * in->sample_size;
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
    in->validate = validate;
    for (int i = 0; i < LCAC_FED_INPUT_SLOTS; i++)
        in->slot_tick[i] = -1;
    in->asked = -1;
    in->slots = calloc(LCAC_FED_INPUT_SLOTS, sample_size);
    in->scratch = calloc(1, sample_size);
    const dds_entity_t t = lcac_fed_topic(f, desc, topic);
    in->reader = t < 0 ? t : lcac_fed_reader(f, t, profile);
    if (!in->slots || !in->scratch || in->reader < 0) {
        snprintf(err, err_size, "input '%s' (profile %s): %s", topic, profile,
                 in->reader < 0 ? dds_strretcode(in->reader) : "out of memory");
        lcac_fed_input_fini(in);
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
        lcac_fed_input_fini(in);
        return -1;
    }
    return 0;
}

/* Sleep until the reader holds a sample or until_s (CLOCK_MONOTONIC s),
 * in slices of at most 10 ms so that a stop request is seen. */
static void wait_for_data(lcac_fed_input *in, double until_s)
{
    lcac_fed_idle(in->fed);
    double left = until_s - lcac_fed_monotonic_s();
    if (left <= 0.0)
        return;
    if (left > 0.01)
        left = 0.01;
    (void)dds_waitset_wait(in->waitset, NULL, 0, (dds_duration_t)(left * 1e9));
}

void lcac_fed_input_fini(lcac_fed_input *in)
{
    if (in->slots)
        for (int i = 0; i < LCAC_FED_INPUT_SLOTS; i++)
            if (in->slot_tick[i] >= 0)
                dds_sample_free(slot(in, i), in->desc, DDS_FREE_CONTENTS);
    if (in->scratch)
        dds_sample_free(in->scratch, in->desc, DDS_FREE_CONTENTS);
    free(in->slots);
    free(in->scratch);
    /* the reader and the waitset belong to the participant, deleted when
     * the federate resigns */
    memset(in, 0, sizeof *in);
    in->reader = 0;
}

/* The slot for a new tick: the one holding it already, an empty one, or
 * the oldest (a ring: a lockstep federate never needs a tick 64 old). */
static int slot_for(const lcac_fed_input *in, long long tick)
{
    int oldest = 0;
    for (int i = 0; i < LCAC_FED_INPUT_SLOTS; i++) {
        if (in->slot_tick[i] == tick || in->slot_tick[i] < 0)
            return i;
        if (in->slot_tick[i] < in->slot_tick[oldest])
            oldest = i;
    }
    return oldest;
}

/* Keep the scratch sample: it moves into a slot (its sequences with it). */
static void file_sample(lcac_fed_input *in)
{
    const long long tick = sample_tick(in, in->scratch);
    const int i = slot_for(in, tick);
    if (in->slot_tick[i] >= 0)
        dds_sample_free(slot(in, i), in->desc, DDS_FREE_CONTENTS);
    memcpy(slot(in, i), in->scratch, in->sample_size);
    memset(in->scratch, 0, in->sample_size);
    in->slot_tick[i] = tick;
}

static int acceptable(lcac_fed_input *in)
{
    char why[160];
    if (in->craft_offset != LCAC_FED_NO_OFFSET && sample_craft(in, in->scratch) != in->craft_id) {
        snprintf(why, sizeof why, "craft %d, not %d", (int)sample_craft(in, in->scratch),
                 in->craft_id);
    } else if (in->tick_offset != LCAC_FED_NO_OFFSET && sample_tick(in, in->scratch) < 0) {
        snprintf(why, sizeof why, "negative tick %lld", sample_tick(in, in->scratch));
    } else if (in->validate && in->validate(in->scratch, why, sizeof why) != 0) {
        /* why filled by the check */
    } else {
        return 1;
    }
    if (in->rejected++ < 10)
        lcac_fed_log(in->fed, "%s: sample refused: %s", in->topic, why);
    return 0;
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

/* A deadline missed on the reader is logged when DDS counts it. */
static void report_deadlines(lcac_fed_input *in)
{
    dds_requested_deadline_missed_status_t st;
    if (dds_get_requested_deadline_missed_status(in->reader, &st) != DDS_RETCODE_OK ||
        (long long)st.total_count <= in->deadlines_reported)
        return;
    /* the first at once, then at most one line per LCAC_FED_WAIT_REPORT_S
     * (a frozen federation misses a deadline every 3 periods) */
    const double now = lcac_fed_monotonic_s();
    if (in->deadlines_reported > 0 && now - in->deadline_logged_s < LCAC_FED_WAIT_REPORT_S)
        return;
    in->deadline_logged_s = now;
    char who[160];
    describe_publisher(in, who, sizeof who);
    lcac_fed_log(in->fed, "%s: deadline missed (%u in all): nothing from %s for the deadline",
                 in->topic, (unsigned)st.total_count, who);
    in->deadlines_reported = st.total_count;
}

/* A slot free, or holding a tick no step will ask for again. */
static int has_room(const lcac_fed_input *in)
{
    for (int i = 0; i < LCAC_FED_INPUT_SLOTS; i++)
        if (in->slot_tick[i] < 0 ||
            (in->asked >= 0 && in->slot_tick[i] < in->asked - LCAC_FED_INPUT_KEEP_TICKS))
            return 1;
    return 0;
}

static void ask(lcac_fed_input *in, long long tick)
{
    if (tick > in->asked)
        in->asked = tick;
}

int lcac_fed_input_poll(lcac_fed_input *in)
{
    report_deadlines(in);
    int filed = 0;
    for (int guard = 0; guard < 100000 && has_room(in); guard++) {
        void *samples[1] = {in->scratch};
        dds_sample_info_t info;
        const dds_return_t n = dds_take(in->reader, samples, &info, 1, 1);
        if (n <= 0)
            break;
        if (!info.valid_data)
            continue;
        if (acceptable(in)) {
            file_sample(in);
            filed++;
        }
    }
    return filed;
}

const void *lcac_fed_input_get(const lcac_fed_input *in, long long tick)
{
    for (int i = 0; i < LCAC_FED_INPUT_SLOTS; i++)
        if (in->slot_tick[i] == tick)
            return slot(in, i);
    return NULL;
}

const void *lcac_fed_input_latest(const lcac_fed_input *in, long long before_tick, long long *tick)
{
    int best = -1;
    for (int i = 0; i < LCAC_FED_INPUT_SLOTS; i++)
        if (in->slot_tick[i] >= 0 && in->slot_tick[i] < before_tick &&
            (best < 0 || in->slot_tick[i] > in->slot_tick[best]))
            best = i;
    if (best < 0)
        return NULL;
    if (tick)
        *tick = in->slot_tick[best];
    return slot(in, best);
}

double lcac_fed_monotonic_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

const void *lcac_fed_input_wait(lcac_fed_input *in, long long tick, double timeout_s)
{
    ask(in, tick);
    const double start = lcac_fed_monotonic_s(), end = start + timeout_s;
    double report_at = start + LCAC_FED_WAIT_REPORT_S;
    for (;;) {
        lcac_fed_input_poll(in);
        const void *s = lcac_fed_input_get(in, tick);
        const double now = lcac_fed_monotonic_s();
        if (s || lcac_fed_should_stop(in->fed) || now > end)
            return s;
        if (now >= report_at) { /* a stall: say who the federation waits for */
            char who[160];
            describe_publisher(in, who, sizeof who);
            lcac_fed_log(in->fed, "waiting %.0f s for %s tick %lld from %s; giving up after %.0f s",
                         now - start, in->topic, tick, who, timeout_s);
            report_at += LCAC_FED_WAIT_REPORT_S;
            char ignored[256];
            (void)lcac_fed_poll_peers(in->fed, ignored, sizeof ignored); /* their latest state */
        }
        wait_for_data(in, end);
    }
}

const void *lcac_fed_input_frame(lcac_fed_input *in, long long tick, enum lcac_fed_mode mode,
                                 double budget_end_s, double timeout_s, char *err,
                                 size_t err_size)
{
    const void *s = NULL;
    ask(in, tick);
    if (mode == LCAC_FED_REALTIME) {
        for (;;) {
            lcac_fed_input_poll(in);
            s = lcac_fed_input_get(in, tick);
            if (s || lcac_fed_should_stop(in->fed) || lcac_fed_monotonic_s() > budget_end_s)
                break;
            wait_for_data(in, budget_end_s);
        }
        if (!s && !lcac_fed_should_stop(in->fed)) {
            s = lcac_fed_input_latest(in, tick, NULL);
            if (s) {
                in->late++;
                lcac_fed_note_late(in->fed, tick);
            }
        }
    }
    if (!s)
        s = lcac_fed_input_wait(in, tick, timeout_s);
    if (!s) {
        char who[160];
        describe_publisher(in, who, sizeof who);
        snprintf(err, err_size, "no %s for tick %lld within %.1f s: %s stalled or gone", in->topic,
                 tick, timeout_s, who);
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
    const double end = lcac_fed_monotonic_s() + timeout_s;
    const struct timespec pause = {0, 1000000};
    ask(in, 0);
    for (;;) {
        lcac_fed_input_poll(in);
        const void *s = lcac_fed_input_latest(in, 1, NULL);
        if (s)
            return s;
        if (lcac_fed_should_stop(in->fed) || lcac_fed_monotonic_s() > end) {
            snprintf(err, err_size, "no %s (tick <= 0) within %.1f s", in->topic, timeout_s);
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
    if (final)
        lcac_fed_log(f, "late inputs %lld, missed deadlines %lld, rejected samples %lld", late,
                     missed, rejected);
}

long long lcac_fed_input_missed_deadlines(const lcac_fed_input *in)
{
    dds_requested_deadline_missed_status_t st;
    if (dds_get_requested_deadline_missed_status(in->reader, &st) != DDS_RETCODE_OK)
        return 0;
    return (long long)st.total_count;
}
