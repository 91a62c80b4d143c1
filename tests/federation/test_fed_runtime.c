/*
 * test_fed_runtime.c - the federate runtime (federates/runtime/fed.h) on
 * loopback:
 *
 *  - two federates of one process join one exercise, each sees the other
 *    join and become READY (the "all joined" synchronisation point), a
 *    third in another exercise of the same domain is never seen, a resign
 *    is seen as a resign and not as a loss;
 *  - a peer built from another object model is refused with a message
 *    naming both federates and both hashes; so is one with another terrain
 *    database when both have one, and not when either has none;
 *  - a peer whose status writer goes away without resigning is reported
 *    lost, and seen to return; a federate process killed with SIGKILL is
 *    reported lost through its lease, one sent SIGTERM resigns cleanly;
 *  - federation control arrives in serial order, repeats dropped, a late
 *    joiner gets the commands already given, STOP stops the federate;
 *  - the status sample carries name, role, state, tick, both hashes and the
 *    counters, to a late reader too, and the heartbeat republishes it;
 *  - join errors (QoS file, exercise name, domain id) are reported;
 *  - every command-line option and every usage error;
 *  - the real-time release never runs ahead of the schedule, is counted
 *    in the statistics, and lockstep does not record or sleep;
 *  - --rt-priority puts the joining thread (only) at SCHED_FIFO, or the
 *    join says SCHED_FIFO was refused; a spun release is never early;
 *  - --cpus puts the joining thread (only) on the CPUs listed;
 *  - --cpu-latency-us holds the kernel's CPU latency request while the
 *    federate is joined and lets it go at the resign (read back from
 *    /dev/cpu_dma_latency), or the join says the file was refused;
 *  - every field of a peer's status is range-checked: a bad one is refused
 *    and counted, nothing of it used.
 *
 * Each DDS test has its own domain id (93 to 101, 124; 125 the SCHED_FIFO
 * one) and exercise names with the process id in them; every wait is bounded in time (5 s, 15 s for a
 * lease to expire across processes) and in count.  The federates that
 * run as separate processes are this program itself started with "child"
 * as its first argument (posix_spawn, then SIGTERM or SIGKILL).
 */
#define _GNU_SOURCE /* CPU_SET, pthread_getaffinity_np */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <errno.h>
#include <pthread.h>
#include <sched.h>
#include <inttypes.h>
#include <math.h>
#include <signal.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <dds/dds.h>

#include "fed.h"
#include "fed_admit.h"
#include "fom.h"
#include "qos.h"

extern char **environ;

/* This program's path, for the child federates (set by main). */
static const char *test_self_path;

#define WAIT_S 5.0
#define LEASE_WAIT_S 15.0
#define POLL_NS 10000000L

/* ---- helpers -------------------------------------------------------------- */

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static int64_t now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000000 + ts.tv_nsec;
}

static void nap(void)
{
    struct timespec ts = {0, POLL_NS};
    nanosleep(&ts, NULL);
}

/* An exercise name unique to this process and test. */
static void exercise_name(char *buf, size_t size, const char *what)
{
    snprintf(buf, size, "t%ld-%s", (long)getpid(), what);
}

static void options(lcac_fed_options *o, const char *role, const char *name, int domain,
                    const char *exercise)
{
    memset(o, 0, sizeof *o);
    snprintf(o->role, sizeof o->role, "%s", role);
    snprintf(o->name, sizeof o->name, "%s", name);
    o->domain_id = domain;
    snprintf(o->exercise, sizeof o->exercise, "%s", exercise);
    o->craft_id = 1;
    o->mode = LCAC_FED_LOCKSTEP;
    snprintf(o->qos_path, sizeof o->qos_path, "%s", LCAC_QOS_FILE_PATH);
    snprintf(o->scenario, sizeof o->scenario, "beach");
    o->timeout_s = 30.0;
}

static lcac_fed *join(const char *role, const char *name, int domain, const char *exercise,
                      uint64_t terrain_hash)
{
    lcac_fed_options o;
    options(&o, role, name, domain, exercise);
    o.terrain_hash = terrain_hash;
    char err[512];
    lcac_fed *f = lcac_fed_join(&o, err, sizeof err);
    if (!f)
        fail_msg("join '%s': %s", name, err);
    return f;
}

/* Poll f's peers; fail the test on a refusal. */
static void poll_ok(lcac_fed *f)
{
    char err[512];
    if (lcac_fed_poll_peers(f, err, sizeof err) != 0)
        fail_msg("unexpected refusal: %s", err);
}

/* Poll f (and g, if given, so that both keep their heartbeat) until f knows
 * peer in state want (-2: any state) with alive as given (-1: either);
 * bounded by timeout_s and a count.  1 when reached. */
static int wait_peer(lcac_fed *f, lcac_fed *g, const char *peer, int want, int alive_want,
                     double timeout_s)
{
    const double end = now_s() + timeout_s;
    const long max_polls = (long)(timeout_s * 1e9 / POLL_NS) + 2;
    for (long k = 0; k < max_polls && now_s() < end; k++) {
        poll_ok(f);
        if (g)
            poll_ok(g);
        int alive;
        int st = lcac_fed_peer_state(f, peer, &alive);
        if (st != -1 && (want == -2 || st == want) && (alive_want == -1 || alive == alive_want))
            return 1;
        nap();
    }
    return 0;
}

/* A plain DDS participant standing for a federate the runtime does not
 * control: a writer on the status topic in the exercise's partition, with
 * the status profile's QoS (optionally changed by tweak). */
typedef struct raw_fed {
    dds_entity_t pp, pub, topic, writer;
} raw_fed;

static void raw_open(raw_fed *r, int domain, const char *exercise, void (*tweak)(dds_qos_t *))
{
    char err[512];
    lcac_qos_library *lib = NULL;
    if (lcac_qos_library_load(LCAC_QOS_FILE_PATH, &lib, err, sizeof err) != 0)
        fail_msg("QoS library: %s", err);
    dds_qos_t *tq = lcac_qos_create(lib, "lcac::status", LCAC_QOS_TOPIC, err, sizeof err);
    dds_qos_t *wq = lcac_qos_create(lib, "lcac::status", LCAC_QOS_WRITER, err, sizeof err);
    lcac_qos_library_free(lib);
    if (!tq || !wq)
        fail_msg("status profile: %s", err);
    if (tweak)
        tweak(wq);
    r->pp = dds_create_participant((dds_domainid_t)domain, NULL, NULL);
    assert_true(r->pp > 0);
    dds_qos_t *pq = dds_create_qos();
    dds_qset_partition1(pq, exercise);
    r->pub = dds_create_publisher(r->pp, pq, NULL);
    dds_delete_qos(pq);
    assert_true(r->pub > 0);
    r->topic = dds_create_topic(r->pp, &lcac_fom_FederateStatus_desc, LCAC_TOPIC_FEDERATE_STATUS, tq, NULL);
    assert_true(r->topic > 0);
    r->writer = dds_create_writer(r->pub, r->topic, wq, NULL);
    assert_true(r->writer > 0);
    dds_delete_qos(tq);
    dds_delete_qos(wq);
}

static void raw_new_writer(raw_fed *r, void (*tweak)(dds_qos_t *))
{
    char err[512];
    lcac_qos_library *lib = NULL;
    if (lcac_qos_library_load(LCAC_QOS_FILE_PATH, &lib, err, sizeof err) != 0)
        fail_msg("QoS library: %s", err);
    dds_qos_t *wq = lcac_qos_create(lib, "lcac::status", LCAC_QOS_WRITER, err, sizeof err);
    lcac_qos_library_free(lib);
    if (!wq)
        fail_msg("status profile: %s", err);
    if (tweak)
        tweak(wq);
    r->writer = dds_create_writer(r->pub, r->topic, wq, NULL);
    dds_delete_qos(wq);
    assert_true(r->writer > 0);
}

static void raw_status(lcac_fom_FederateStatus *s, const char *name, const char *role,
                       lcac_fom_FederateState state, uint64_t fom_hash, uint64_t terrain_hash)
{
    memset(s, 0, sizeof *s);
    snprintf(s->federate, sizeof s->federate, "%s", name);
    snprintf(s->role, sizeof s->role, "%s", role);
    s->state = state;
    s->tick = 0;
    s->fom_hash = fom_hash;
    s->terrain_hash = terrain_hash;
}

static void raw_write(raw_fed *r, const char *name, const char *role, lcac_fom_FederateState state,
                      uint64_t fom_hash, uint64_t terrain_hash)
{
    lcac_fom_FederateStatus s;
    raw_status(&s, name, role, state, fom_hash, terrain_hash);
    assert_int_equal(dds_write(r->writer, &s), DDS_RETCODE_OK);
}

static void raw_dispose(raw_fed *r, const char *name)
{
    lcac_fom_FederateStatus s;
    raw_status(&s, name, "", lcac_fom_RESIGNED, 0, 0);
    assert_int_equal(dds_dispose(r->writer, &s), DDS_RETCODE_OK);
}

static void raw_close(raw_fed *r)
{
    assert_int_equal(dds_delete(r->pp), DDS_RETCODE_OK);
}

/* Poll f's peers (bounded) until it has refused n participants; each
 * poll must succeed: a refused peer never makes f refuse itself. */
static int wait_refusals(lcac_fed *f, long long n, double timeout_s)
{
    const double end = now_s() + timeout_s;
    const long max_polls = (long)(timeout_s * 1e9 / POLL_NS) + 2;
    char err[512];
    for (long k = 0; k < max_polls && now_s() < end; k++) {
        assert_int_equal(lcac_fed_poll_peers(f, err, sizeof err), 0);
        if (lcac_fed_peers_refused(f) >= n)
            return 1;
        nap();
    }
    return 0;
}

static void assert_contains(const char *text, const char *part)
{
    if (!strstr(text, part))
        fail_msg("'%s' does not contain '%s'", text, part);
}

/* ---- join, see each other, partitions, resign ----------------------------- */

static void join_see_each_other_and_resign(void **state)
{
    (void)state;
    char ex[LCAC_FED_NAME_LEN], other[LCAC_FED_NAME_LEN];
    exercise_name(ex, sizeof ex, "join");
    exercise_name(other, sizeof other, "other");
    lcac_fed *a = join("overland", "ov", 93, ex, 0);
    lcac_fed *b = join("motion", "mo", 93, ex, 0);
    lcac_fed *c = join("visual", "vi", 93, other, 0);

    assert_true(wait_peer(a, b, "mo", -2, 1, WAIT_S));
    assert_true(wait_peer(b, a, "ov", -2, 1, WAIT_S));

    lcac_fed_set_state(a, lcac_fom_READY, 0);
    lcac_fed_set_state(b, lcac_fom_READY, 0);
    char err[512];
    const char *const ab[] = {"overland", "motion"};
    if (lcac_fed_wait_for_roles(a, ab, 2, WAIT_S, err, sizeof err) != 0)
        fail_msg("%s", err);
    if (lcac_fed_wait_for_roles(b, ab, 2, WAIT_S, err, sizeof err) != 0)
        fail_msg("%s", err);
    assert_int_equal(lcac_fed_peer_state(a, "mo", NULL), lcac_fom_READY);
    assert_int_equal(lcac_fed_peer_state(a, "ov", NULL), -1); /* its own status is not a peer */

    /* the other exercise, same domain: never seen, either way, for 1 s */
    lcac_fed_set_state(c, lcac_fom_READY, 0);
    const double end = now_s() + 1.0;
    for (int k = 0; k < 1000 && now_s() < end; k++) {
        poll_ok(a);
        poll_ok(b);
        poll_ok(c);
        assert_int_equal(lcac_fed_peer_state(a, "vi", NULL), -1);
        assert_int_equal(lcac_fed_peer_state(b, "vi", NULL), -1);
        assert_int_equal(lcac_fed_peer_state(c, "ov", NULL), -1);
        assert_int_equal(lcac_fed_peer_state(c, "mo", NULL), -1);
        nap();
    }
    /* so a role only the other exercise has is missing, and named */
    const char *const visual[] = {"motion", "visual"};
    assert_int_equal(lcac_fed_wait_for_roles(a, visual, 2, 0.2, err, sizeof err), -1);
    assert_contains(err, "visual");
    assert_null(strstr(err, "motion"));

    /* a resign is a resign: state RESIGNED, not a READY peer gone quiet */
    lcac_fed_resign(b);
    assert_true(wait_peer(a, NULL, "mo", lcac_fom_RESIGNED, 0, WAIT_S));
    /* and it stays so (no later "lost liveliness" rewrites it) */
    for (int k = 0; k < 20; k++) {
        poll_ok(a);
        nap();
    }
    int alive = 1;
    assert_int_equal(lcac_fed_peer_state(a, "mo", &alive), lcac_fom_RESIGNED);
    assert_int_equal(alive, 0);
    assert_int_equal(lcac_fed_peer_state(a, "nobody", &alive), -1);
    lcac_fed_resign(c);
    lcac_fed_resign(a);
}

/* ---- the status sample ----------------------------------------------------- */

/* A plain reader of the status topic in the exercise, with the status QoS. */
static dds_entity_t raw_status_reader_history(dds_entity_t pp, const char *exercise, int keep_all)
{
    char err[512];
    lcac_qos_library *lib = NULL;
    if (lcac_qos_library_load(LCAC_QOS_FILE_PATH, &lib, err, sizeof err) != 0)
        fail_msg("QoS library: %s", err);
    dds_qos_t *tq = lcac_qos_create(lib, "lcac::status", LCAC_QOS_TOPIC, err, sizeof err);
    dds_qos_t *rq = lcac_qos_create(lib, "lcac::status", LCAC_QOS_READER, err, sizeof err);
    lcac_qos_library_free(lib);
    if (!tq || !rq)
        fail_msg("status profile: %s", err);
    if (keep_all) /* every sample written, not the last */
        dds_qset_history(rq, DDS_HISTORY_KEEP_ALL, 0);
    dds_qos_t *sq = dds_create_qos();
    dds_qset_partition1(sq, exercise);
    dds_entity_t sub = dds_create_subscriber(pp, sq, NULL);
    dds_delete_qos(sq);
    assert_true(sub > 0);
    dds_entity_t t = dds_create_topic(pp, &lcac_fom_FederateStatus_desc, LCAC_TOPIC_FEDERATE_STATUS, tq, NULL);
    assert_true(t > 0);
    dds_entity_t rd = dds_create_reader(sub, t, rq, NULL);
    assert_true(rd > 0);
    dds_delete_qos(tq);
    dds_delete_qos(rq);
    return rd;
}

static dds_entity_t raw_status_reader(dds_entity_t pp, const char *exercise)
{
    return raw_status_reader_history(pp, exercise, 0);
}

/* Poll f (its heartbeat) and read rd until a sample of f with the given
 * rejected_samples count arrives; 1 with it in *out. */
static int wait_status(lcac_fed *f, dds_entity_t rd, long long rejected, lcac_fom_FederateStatus *out,
                       double timeout_s)
{
    const double end = now_s() + timeout_s;
    for (int k = 0; k < 1000 && now_s() < end; k++) {
        poll_ok(f);
        lcac_fom_FederateStatus s;
        void *ptr = &s;
        dds_sample_info_t si;
        while (dds_take(rd, &ptr, &si, 1, 1) == 1) {
            if (si.valid_data && s.rejected_samples == rejected) {
                *out = s;
                return 1;
            }
        }
        nap();
    }
    return 0;
}

static void status_sample_carries_identity_and_counters(void **state)
{
    (void)state;
    char ex[LCAC_FED_NAME_LEN];
    exercise_name(ex, sizeof ex, "status");
    const uint64_t terrain = UINT64_C(0x0123456789abcdef);
    lcac_fed *a = join("overland", "ov-1", 100, ex, terrain);
    lcac_fed_set_counters(a, 3, 4, 5);
    lcac_fed_set_state(a, lcac_fom_RUNNING, 42);

    /* a reader that joins after the writes still gets the latest status */
    dds_entity_t pp = dds_create_participant(100, NULL, NULL);
    assert_true(pp > 0);
    dds_entity_t rd = raw_status_reader(pp, ex);
    lcac_fom_FederateStatus s;
    assert_true(wait_status(a, rd, 5, &s, WAIT_S));
    assert_string_equal(s.federate, "ov-1");
    assert_string_equal(s.role, "overland");
    assert_int_equal(s.state, lcac_fom_RUNNING);
    assert_int_equal(s.tick, 42);
    assert_true(s.fom_hash == lcac_fom_hash());
    assert_true(s.terrain_hash == terrain);
    assert_int_equal(s.late_inputs, 3);
    assert_int_equal(s.missed_deadlines, 4);
    assert_int_equal(s.rejected_samples, 5);

    /* counters changed without a state change go out with the heartbeat
     * (at least once a second) */
    lcac_fed_set_counters(a, 6, 7, 8);
    assert_true(wait_status(a, rd, 8, &s, WAIT_S));
    assert_int_equal(s.late_inputs, 6);
    assert_int_equal(s.missed_deadlines, 7);
    assert_int_equal(s.state, lcac_fom_RUNNING);

    assert_int_equal(dds_delete(pp), DDS_RETCODE_OK);
    lcac_fed_resign(a);
}

/* Take every status sample rd holds within timeout_s into ticks[] (at
 * most n), the states into states[]; returns how many. */
static int take_statuses(dds_entity_t rd, long long *ticks, int *states, int n, double timeout_s)
{
    int got = 0;
    const double end = now_s() + timeout_s;
    for (int k = 0; k < 1000 && now_s() < end; k++) {
        lcac_fom_FederateStatus s;
        void *ptr = &s;
        dds_sample_info_t si;
        while (got < n && dds_take(rd, &ptr, &si, 1, 1) == 1)
            if (si.valid_data) {
                ticks[got] = s.tick;
                states[got++] = s.state;
            }
        nap();
    }
    return got;
}

/* A new tick in the same state is not a sample of its own: ticks set in
 * quick succession go out at most every 20 ms, the newest one; a change
 * of state goes out at once; a wait for input of 5 ms publishes the tick
 * held back, a shorter one does not (fed.h, lcac_fed_set_state). */
static void status_ticks_at_most_every_20_ms(void **state)
{
    (void)state;
    char ex[LCAC_FED_NAME_LEN];
    exercise_name(ex, sizeof ex, "status-rate");
    lcac_fed *a = join("overland", "ov-1", 100, ex, 0);
    dds_entity_t pp = dds_create_participant(100, NULL, NULL);
    assert_true(pp > 0);
    dds_entity_t rd = raw_status_reader_history(pp, ex, 1);
    /* matched: the reader holds the JOINING sample (transient local) */
    long long ticks[256];
    int states[256];
    assert_int_equal(take_statuses(rd, ticks, states, 1, WAIT_S), 1);
    assert_int_equal(states[0], lcac_fom_JOINING);

    const double t0 = now_s();
    lcac_fed_set_state(a, lcac_fom_RUNNING, 0); /* a change: out at once */
    for (long long t = 5; t <= 500; t += 5)     /* 100 frames' ticks */
        lcac_fed_set_state(a, lcac_fom_RUNNING, t);
    const double elapsed_ms = (now_s() - t0) * 1e3;
    lcac_fed_waited(a, 0.001); /* a short wait: nothing more */
    int n = take_statuses(rd, ticks, states, 256, 0.3);
    assert_true(n >= 1);
    assert_int_equal(states[0], lcac_fom_RUNNING);
    assert_int_equal(ticks[0], 0);
    /* one sample per 20 ms of the loop at most, besides the change */
    assert_true(n - 1 <= (int)(elapsed_ms / 20.0) + 1);
    const long long last_sent = ticks[n - 1];

    lcac_fed_waited(a, 0.006); /* a wait of 6 ms: the newest tick goes out */
    n = take_statuses(rd, ticks, states, 256, 0.3);
    if (last_sent == 500) /* the loop took 20 ms or more: nothing was held */
        assert_int_equal(n, 0);
    else {
        assert_int_equal(n, 1);
        assert_int_equal(ticks[0], 500);
    }

    lcac_fed_set_state(a, lcac_fom_FROZEN, 505); /* a change, however soon */
    n = take_statuses(rd, ticks, states, 256, 0.3);
    assert_int_equal(n, 1);
    assert_int_equal(states[0], lcac_fom_FROZEN);
    assert_int_equal(ticks[0], 505);

    assert_int_equal(dds_delete(pp), DDS_RETCODE_OK);
    lcac_fed_resign(a);
}

/* ---- hashes --------------------------------------------------------------- */

/* The newcomer from another object model is refused, never the running
 * federate: it is ignored (not a peer, its role not READY), counted, and
 * the federate polls on as before; the message names both hashes. */
static void other_object_model_refused(void **state)
{
    (void)state;
    char ex[LCAC_FED_NAME_LEN];
    exercise_name(ex, sizeof ex, "fom");
    lcac_fed *a = join("overland", "ov", 94, ex, 0);
    raw_fed r;
    raw_open(&r, 94, ex, NULL);
    const uint64_t mine = lcac_fom_hash(), theirs = mine ^ UINT64_C(0x00ff00ff00ff00ff);
    raw_write(&r, "alien", "motion", lcac_fom_READY, theirs, 0);

    assert_true(wait_refusals(a, 1, WAIT_S));
    assert_int_equal(lcac_fed_peer_state(a, "alien", NULL), -1);
    char err[512];
    const char *const motion[] = {"motion"};
    assert_int_equal(lcac_fed_wait_for_roles(a, motion, 1, 0.1, err, sizeof err), -1);
    assert_contains(err, "motion");
    /* logged once, counted once: more of its statuses change nothing */
    raw_write(&r, "alien", "motion", lcac_fom_RUNNING, theirs, 0);
    assert_int_equal(dds_wait_for_acks(r.writer, DDS_SECS(5)), DDS_RETCODE_OK);
    for (int k = 0; k < 20; k++) {
        assert_int_equal(lcac_fed_poll_peers(a, err, sizeof err), 0);
        nap();
    }
    assert_int_equal(lcac_fed_peers_refused(a), 1);
    assert_int_equal(lcac_fed_peer_state(a, "alien", NULL), -1);
    raw_close(&r);
    lcac_fed_resign(a);
}

/* What a refusal says: the hashes, the role and its holder. */
static void refusal_names_the_reason(void **state)
{
    (void)state;
    lcac_fom_FederateStatus s;
    raw_status(&s, "alien", "motion", lcac_fom_READY, UINT64_C(0x1234), UINT64_C(0x99));
    char msg[200], hex[32];
    assert_int_equal(lcac_fed_admit_check(&s, UINT64_C(0xabcd), 0, "ov", "overland", NULL, 0,
                                          msg, sizeof msg), -1);
    assert_contains(msg, "object model");
    snprintf(hex, sizeof hex, "0x%016" PRIx64, UINT64_C(0x1234));
    assert_contains(msg, hex);
    snprintf(hex, sizeof hex, "0x%016" PRIx64, UINT64_C(0xabcd));
    assert_contains(msg, hex);
    s.fom_hash = UINT64_C(0xabcd);
    assert_int_equal(lcac_fed_admit_check(&s, UINT64_C(0xabcd), UINT64_C(0x77), "ov", "overland",
                                          NULL, 0, msg, sizeof msg), -1);
    assert_contains(msg, "terrain");
    assert_int_equal(lcac_fed_admit_check(&s, UINT64_C(0xabcd), 0, "ov", "overland", NULL, 0,
                                          msg, sizeof msg), 0);
    /* motion: two claims (primary and standby); a third is refused */
    const lcac_fed_claim two[] = {{"mo", "motion"}, {"mo-standby", "motion"}};
    assert_int_equal(lcac_fed_admit_check(&s, UINT64_C(0xabcd), 0, "ov", "overland", two, 1,
                                          msg, sizeof msg), 0);
    assert_int_equal(lcac_fed_admit_check(&s, UINT64_C(0xabcd), 0, "ov", "overland", two, 2,
                                          msg, sizeof msg), -1);
    assert_contains(msg, "role 'motion' is held by 'mo-standby'");
    /* the same name again is that federate restarted, not a second claim */
    const lcac_fed_claim self_again[] = {{"alien", "motion"}, {"mo", "motion"}};
    assert_int_equal(lcac_fed_admit_check(&s, UINT64_C(0xabcd), 0, "ov", "overland", self_again,
                                          2, msg, sizeof msg), 0);
    /* one recorder */
    raw_status(&s, "rec2", "recorder", lcac_fom_READY, UINT64_C(0xabcd), 0);
    const lcac_fed_claim rec[] = {{"recorder", "recorder"}};
    assert_int_equal(lcac_fed_admit_check(&s, UINT64_C(0xabcd), 0, "ov", "overland", rec, 1, msg,
                                          sizeof msg), -1);
    raw_status(&s, "x", "rogue", lcac_fom_READY, UINT64_C(0xabcd), 0);
    assert_int_equal(lcac_fed_admit_check(&s, UINT64_C(0xabcd), 0, "ov", "overland", NULL, 0, msg,
                                          sizeof msg), -1);
    assert_contains(msg, "not a role of the federation");
}

/* ---- status samples range-checked ------------------------------- */

/* A plausible status, every field in range. */
static void good_status(lcac_fom_FederateStatus *s, const char *name)
{
    raw_status(s, name, "media", lcac_fom_RUNNING, lcac_fom_hash(), 0);
    s->tick = 45;
    s->first_late_tick = -1;
    s->mean_period_s = 1.0 / 30;
    s->period_p50_error_s = 1e-4;
    s->period_p99_error_s = 2e-3;
    s->period_max_error_s = 5e-3;
}

/* Every field, one fault at a time (bad enums and unterminated strings in
 * memory: no DDS writer can send them from here), and the edges that pass. */
static void status_check_every_field(void **state)
{
    (void)state;
    lcac_fom_FederateStatus s;
    const char *why = "unset";
    good_status(&s, "me");
    assert_int_equal(lcac_fed_status_check(&s, &why), 0);
    assert_null(why);
    /* the edges that pass: before any frame, nothing late, states 0..5 */
    s.tick = -1;
    s.first_late_tick = -1;
    s.mean_period_s = s.period_p50_error_s = s.period_p99_error_s = s.period_max_error_s = 0.0;
    s.fom_hash = UINT64_MAX; /* hashes are compared, not range-checked */
    s.terrain_hash = 0;
    for (int st = lcac_fom_JOINING; st <= lcac_fom_REFUSED; st++) {
        s.state = (lcac_fom_FederateState)st;
        assert_int_equal(lcac_fed_status_check(&s, NULL), 0);
    }

    static const struct {
        int field;
        const char *reason;
    } faults[] = {
        {0, "federate name not terminated"}, {1, "empty federate name"},
        {2, "role not terminated"},          {3, "empty role"},
        {4, "state outside the enum"},       {5, "state outside the enum"},
        {6, "tick below -1"},                {7, "a counter below 0"},
        {8, "a counter below 0"},            {9, "a counter below 0"},
        {10, "a counter below 0"},           {11, "a counter below 0"},
        {12, "first late tick below -1"},    {13, "a period figure not finite or below 0"},
        {14, "a period figure not finite or below 0"},
        {15, "a period figure not finite or below 0"},
        {16, "a period figure not finite or below 0"},
        {17, "a period figure not finite or below 0"},
    };
    for (size_t i = 0; i < sizeof faults / sizeof faults[0]; i++) {
        good_status(&s, "me");
        const int32_t six = 6, minus = -1;
        switch (faults[i].field) {
        case 0: memset(s.federate, 'x', sizeof s.federate); break;
        case 1: s.federate[0] = '\0'; break;
        case 2: memset(s.role, 'y', sizeof s.role); break;
        case 3: s.role[0] = '\0'; break;
        case 4: memcpy(&s.state, &six, sizeof six); break;
        case 5: memcpy(&s.state, &minus, sizeof minus); break;
        case 6: s.tick = -2; break;
        case 7: s.late_inputs = -1; break;
        case 8: s.missed_deadlines = -3; break;
        case 9: s.rejected_samples = INT64_MIN; break;
        case 10: s.freezes = -1; break;
        case 11: s.resets = -1; break;
        case 12: s.first_late_tick = -5; break;
        case 13: s.mean_period_s = NAN; break;
        case 14: s.period_p50_error_s = -1e-9; break;
        case 15: s.period_p99_error_s = INFINITY; break;
        case 16: s.period_max_error_s = -INFINITY; break;
        case 17: s.mean_period_s = -0.5; break;
        default: fail();
        }
        why = NULL;
        if (lcac_fed_status_check(&s, &why) != -1)
            fail_msg("fault %d passed the check", faults[i].field);
        assert_non_null(why);
        assert_string_equal(why, faults[i].reason);
    }
}

/* Over DDS: statuses with a tick below -1, a negative counter and a NaN
 * period are refused - no peer of them, counted - and a good one after
 * them is taken.  Domain 124. */
static void bad_status_refused_and_counted(void **state)
{
    (void)state;
    char ex[LCAC_FED_NAME_LEN];
    exercise_name(ex, sizeof ex, "badstatus");
    lcac_fed *a = join("overland", "ov", 124, ex, 0);
    raw_fed r;
    raw_open(&r, 124, ex, NULL);
    lcac_fom_FederateStatus s;
    good_status(&s, "bad-tick");
    s.tick = -7;
    assert_int_equal(dds_write(r.writer, &s), DDS_RETCODE_OK);
    good_status(&s, "bad-counter");
    s.missed_deadlines = -1;
    assert_int_equal(dds_write(r.writer, &s), DDS_RETCODE_OK);
    good_status(&s, "bad-period");
    s.period_p99_error_s = NAN;
    assert_int_equal(dds_write(r.writer, &s), DDS_RETCODE_OK);
    good_status(&s, "good");
    assert_int_equal(dds_write(r.writer, &s), DDS_RETCODE_OK);
    /* one writer, reliable: the good one arrives after the three bad ones */
    assert_true(wait_peer(a, NULL, "good", lcac_fom_RUNNING, 1, WAIT_S));
    assert_int_equal(lcac_fed_peer_tick(a, "good"), 45);
    assert_int_equal(lcac_fed_peer_state(a, "bad-tick", NULL), -1);
    assert_int_equal(lcac_fed_peer_state(a, "bad-counter", NULL), -1);
    assert_int_equal(lcac_fed_peer_state(a, "bad-period", NULL), -1);
    assert_int_equal(lcac_fed_status_rejected(a), 3);
    /* a known peer's bad sample changes nothing of what is known of it */
    good_status(&s, "good");
    s.tick = 90;
    s.late_inputs = -4;
    assert_int_equal(dds_write(r.writer, &s), DDS_RETCODE_OK);
    assert_int_equal(dds_wait_for_acks(r.writer, DDS_SECS(5)), DDS_RETCODE_OK);
    for (int k = 0; k < 500 && lcac_fed_status_rejected(a) < 4; k++) {
        poll_ok(a);
        nap();
    }
    assert_int_equal(lcac_fed_status_rejected(a), 4);
    assert_int_equal(lcac_fed_peer_tick(a, "good"), 45);
    raw_close(&r);
    lcac_fed_resign(a);
}

static void other_terrain_refused_only_when_both_have_one(void **state)
{
    (void)state;
    char ex[LCAC_FED_NAME_LEN];
    exercise_name(ex, sizeof ex, "terrain");
    const uint64_t t_a = UINT64_C(0x1111222233334444), t_raw = UINT64_C(0x5555666677778888);
    lcac_fed *a = join("overland", "ov", 95, ex, t_a);
    lcac_fed *b = join("motion", "mo", 95, ex, 0); /* no terrain database */
    /* a and b: one terrain hash is 0, no refusal */
    assert_true(wait_peer(a, b, "mo", -2, 1, WAIT_S));
    assert_true(wait_peer(b, a, "ov", -2, 1, WAIT_S));

    raw_fed r, r2;
    raw_open(&r, 95, ex, NULL);
    raw_open(&r2, 95, ex, NULL);
    /* a peer without a terrain database: no refusal */
    raw_write(&r, "plain", "media", lcac_fom_READY, lcac_fom_hash(), 0);
    assert_true(wait_peer(a, b, "plain", lcac_fom_READY, 1, WAIT_S));
    assert_true(wait_peer(b, a, "plain", lcac_fom_READY, 1, WAIT_S));

    /* another terrain database: a (which has one) refuses it and goes on,
     * b (none) admits it */
    raw_write(&r2, "terra", "visual", lcac_fom_READY, lcac_fom_hash(), t_raw);
    assert_true(wait_peer(b, NULL, "terra", lcac_fom_READY, 1, WAIT_S));
    assert_true(wait_refusals(a, 1, WAIT_S));
    assert_int_equal(lcac_fed_peer_state(a, "terra", NULL), -1);
    assert_int_equal(lcac_fed_peers_refused(b), 0);
    assert_int_equal(lcac_fed_peer_state(a, "plain", NULL), lcac_fom_READY);

    raw_close(&r2);
    raw_close(&r);
    lcac_fed_resign(b);
    lcac_fed_resign(a);
}

/* ---- liveliness ----------------------------------------------------------- */

/* A writer that is deleted without disposing its instances, with a short lease. */
static void no_autodispose_short_lease(dds_qos_t *q)
{
    dds_qset_writer_data_lifecycle(q, false);
    dds_qset_liveliness(q, DDS_LIVELINESS_AUTOMATIC, DDS_MSECS(200));
}

static void writer_gone_is_lost_then_returns(void **state)
{
    (void)state;
    char ex[LCAC_FED_NAME_LEN];
    exercise_name(ex, sizeof ex, "lost");
    lcac_fed *a = join("overland", "ov", 96, ex, 0);
    raw_fed r;
    raw_open(&r, 96, ex, no_autodispose_short_lease);
    raw_write(&r, "ghost", "motion", lcac_fom_READY, lcac_fom_hash(), 0);
    assert_true(wait_peer(a, NULL, "ghost", lcac_fom_READY, 1, WAIT_S));

    /* gone without resigning and without disposing: lost, state kept */
    assert_int_equal(dds_delete(r.writer), DDS_RETCODE_OK);
    assert_true(wait_peer(a, NULL, "ghost", lcac_fom_READY, 0, WAIT_S));

    /* back with a new writer: alive again */
    raw_new_writer(&r, no_autodispose_short_lease);
    raw_write(&r, "ghost", "motion", lcac_fom_RUNNING, lcac_fom_hash(), 0);
    assert_true(wait_peer(a, NULL, "ghost", lcac_fom_RUNNING, 1, WAIT_S));

    /* disposed without a resign: gone as well */
    raw_dispose(&r, "ghost");
    assert_true(wait_peer(a, NULL, "ghost", lcac_fom_RUNNING, 0, WAIT_S));
    raw_close(&r);
    lcac_fed_resign(a);
}

/* A federate process: this program with "child" first (see main). */
static pid_t spawn_child(int domain, const char *exercise, const char *name)
{
    char dom[16];
    snprintf(dom, sizeof dom, "%d", domain);
    char *argv[] = {(char *)test_self_path, "child", "--domain", dom, "--exercise", (char *)exercise,
                    "--name", (char *)name, "--qos", LCAC_QOS_FILE_PATH, "--mode", "realtime", NULL};
    pid_t pid;
    int rc = posix_spawn(&pid, test_self_path, NULL, NULL, argv, environ);
    if (rc != 0)
        fail_msg("posix_spawn %s: %s", test_self_path, strerror(rc));
    return pid;
}

/* Reap the child within timeout_s (SIGKILL after); its wait status. */
static int reap_child(pid_t pid, double timeout_s)
{
    int status = 0;
    const double end = now_s() + timeout_s;
    for (long k = 0; k < 100000; k++) {
        pid_t w = waitpid(pid, &status, WNOHANG);
        if (w == pid)
            return status;
        if (w < 0 && errno != EINTR)
            return -1;
        if (now_s() >= end) {
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            return -1;
        }
        nap();
    }
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    return -1;
}

static void killed_process_lost_terminated_resigns(void **state)
{
    (void)state;
    char ex[LCAC_FED_NAME_LEN];
    exercise_name(ex, sizeof ex, "procs");
    lcac_fed *a = join("overland", "ov", 97, ex, 0);

    /* SIGTERM: the child's runtime stops, resigns, and exits 0 */
    pid_t p = spawn_child(97, ex, "kid-term");
    int seen = wait_peer(a, NULL, "kid-term", lcac_fom_READY, 1, LEASE_WAIT_S);
    kill(p, SIGTERM);
    int status = reap_child(p, WAIT_S);
    assert_true(seen);
    assert_true(status != -1 && WIFEXITED(status));
    assert_int_equal(WEXITSTATUS(status), 0);
    assert_true(wait_peer(a, NULL, "kid-term", lcac_fom_RESIGNED, 0, WAIT_S));

    /* SIGKILL: no resign; the lease expires and the child is lost */
    p = spawn_child(97, ex, "kid-kill");
    seen = wait_peer(a, NULL, "kid-kill", lcac_fom_READY, 1, LEASE_WAIT_S);
    kill(p, SIGKILL);
    status = reap_child(p, WAIT_S);
    assert_true(seen);
    assert_true(status != -1 && WIFSIGNALED(status));
    const double t0 = now_s();
    assert_true(wait_peer(a, NULL, "kid-kill", lcac_fom_READY, 0, LEASE_WAIT_S));
    print_message("killed federate reported lost after %.2f s\n", now_s() - t0);
    lcac_fed_resign(a);
}

/* ---- control -------------------------------------------------------------- */

static void write_control(dds_entity_t w, int32_t serial, lcac_fom_ControlCommand c, long long tick)
{
    lcac_fom_FederationControl s;
    memset(&s, 0, sizeof s);
    s.serial = serial;
    s.command = c;
    s.tick = tick;
    snprintf(s.argument, sizeof s.argument, "arg%d", (int)serial);
    assert_int_equal(dds_write(w, &s), DDS_RETCODE_OK);
}

static int wait_control(lcac_fed *f, lcac_fom_FederationControl *cmd)
{
    const double end = now_s() + WAIT_S;
    for (int k = 0; k < 1000 && now_s() < end; k++) {
        if (lcac_fed_next_control(f, cmd))
            return 1;
        nap();
    }
    return 0;
}

/* Nothing comes from a's control queues for a while, and nothing stops a. */
static void assert_no_control(lcac_fed *a)
{
    lcac_fom_FederationControl cmd;
    for (int k = 0; k < 20; k++) {
        assert_int_equal(lcac_fed_next_control(a, &cmd), 0);
        assert_int_equal(lcac_fed_next_request(a, &cmd), 0);
        nap();
    }
    assert_false(lcac_fed_should_stop(a));
}

static dds_entity_t control_writer_of(lcac_fed *f)
{
    const dds_entity_t w = lcac_fed_writer(
        f, lcac_fed_topic(f, &lcac_fom_FederationControl_desc, LCAC_TOPIC_FEDERATION_CONTROL),
        "lcac::control");
    assert_true(w > 0);
    return w;
}

/* A request for a (bounded); no command comes meanwhile. */
static int wait_request(lcac_fed *a, lcac_fom_FederationControl *cmd)
{
    for (int k = 0; k < 500; k++) {
        assert_int_equal(lcac_fed_next_control(a, cmd), 0);
        if (lcac_fed_next_request(a, cmd))
            return 1;
        nap();
    }
    return 0;
}

/* A late joiner gets the commands given (transient-local control), in
 * serial order when they arrive together, up to the STOP of serial last. */
static void late_joiner_gets_the_commands(const char *ex, int32_t last_serial)
{
    lcac_fom_FederationControl cmd;
    lcac_fed *late = join("media", "me", 98, ex, 0);
    int32_t last = 0;
    int got = 0;
    const double end = now_s() + WAIT_S;
    for (int k = 0; k < 1000 && now_s() < end && last != last_serial; k++) {
        if (lcac_fed_next_control(late, &cmd)) {
            assert_true(cmd.serial > last);
            last = cmd.serial;
            got++;
        } else {
            nap();
        }
    }
    assert_int_equal(last, last_serial);
    assert_true(got >= 1);
    assert_true(lcac_fed_should_stop(late));
    lcac_fed_resign(late);
}

static void control_in_serial_order_and_stop(void **state)
{
    (void)state;
    char ex[LCAC_FED_NAME_LEN];
    exercise_name(ex, sizeof ex, "control");
    lcac_fed *a = join("overland", "ov", 98, ex, 0);
    lcac_fed *s = join("scenario", "sc", 98, ex, 0);
    dds_entity_t t = lcac_fed_topic(s, &lcac_fom_FederationControl_desc, LCAC_TOPIC_FEDERATION_CONTROL);
    assert_true(t > 0);
    dds_entity_t w = lcac_fed_writer(s, t, "lcac::control");
    assert_true(w > 0);
    /* an unknown profile is an error, not a default QoS */
    assert_true(lcac_fed_writer(s, t, "lcac::no_such_profile") < 0);
    assert_true(lcac_fed_reader(s, t, "lcac::no_such_profile") < 0);

    /* make sure a's control reader is matched before writing */
    assert_true(wait_peer(s, a, "ov", -2, 1, WAIT_S));
    lcac_fom_FederationControl cmd;
    assert_int_equal(lcac_fed_next_control(a, &cmd), 0);
    write_control(w, 2, lcac_fom_FREEZE, 45);
    write_control(w, 1, lcac_fom_START, 0);
    assert_int_equal(dds_wait_for_acks(w, DDS_SECS(5)), DDS_RETCODE_OK);
    assert_true(wait_control(a, &cmd));
    /* both may not have been taken together; if they were, serial order */
    if (cmd.serial == 1) {
        assert_int_equal(cmd.command, lcac_fom_START);
        assert_true(wait_control(a, &cmd));
    }
    assert_int_equal(cmd.serial, 2);
    assert_int_equal(cmd.command, lcac_fom_FREEZE);
    assert_int_equal(cmd.tick, 45);
    assert_string_equal(cmd.argument, "arg2");
    /* a repeat (or an older serial) is dropped */
    write_control(w, 2, lcac_fom_FREEZE, 45);
    write_control(w, 1, lcac_fom_START, 0);
    assert_int_equal(dds_wait_for_acks(w, DDS_SECS(5)), DDS_RETCODE_OK);
    assert_no_control(a);
    /* bad samples are refused: no command of them, and nothing stops */
    /* (an unknown command cannot be written from here: Cyclone 0.10's
     * serializer refuses an enum value outside the type - and leaks its
     * buffer doing so, which ASan reports - so only another vendor's
     * writer could send one; control_ok refuses it all the same) */
    write_control(w, 11, lcac_fom_STOP, -7);               /* a command's tick < 0 */
    write_control(w, -5, lcac_fom_STOP, 30);               /* a request with a tick */
    write_control(w, 0, lcac_fom_STOP, 30);                /* serial 0 */
    write_control(w, 12, lcac_fom_RUN, 50);                /* off the 45-tick grid */
    write_control(w, 13, lcac_fom_RESET, 0);               /* before the FREEZE at 45 */
    assert_int_equal(dds_wait_for_acks(w, DDS_SECS(5)), DDS_RETCODE_OK);
    assert_no_control(a);
    /* commands from anyone but the instructor are refused (the overland
     * federate's own writer here; test_foreign_writer.sh sends them from a
     * participant with no status at all), and a request from the instructor
     * instead of the console too */
    const dds_entity_t wa = control_writer_of(a);
    write_control(wa, 20, lcac_fom_STOP, 90);
    write_control(w, -6, lcac_fom_FREEZE, -1); /* a request, but from the instructor */
    assert_int_equal(dds_wait_for_acks(wa, DDS_SECS(5)), DDS_RETCODE_OK);
    assert_int_equal(dds_wait_for_acks(w, DDS_SECS(5)), DDS_RETCODE_OK);
    assert_no_control(a);
    /* a request (serial < 0, tick -1) from the console goes to the request
     * queue, not the commands */
    lcac_fed *console = join("instructor-console", "console", 98, ex, 0);
    const dds_entity_t wc = control_writer_of(console);
    assert_true(wait_peer(a, console, "console", -2, 1, WAIT_S));
    write_control(wc, -6, lcac_fom_FREEZE, -1);
    assert_int_equal(dds_wait_for_acks(wc, DDS_SECS(5)), DDS_RETCODE_OK);
    assert_true(wait_request(a, &cmd));
    assert_int_equal(cmd.serial, -6);
    assert_int_equal(cmd.command, lcac_fom_FREEZE);
    lcac_fed_resign(console);
    write_control(w, 3, lcac_fom_STOP, 20);
    assert_true(wait_control(a, &cmd));
    assert_int_equal(cmd.serial, 3);
    assert_int_equal(cmd.command, lcac_fom_STOP);
    assert_true(lcac_fed_should_stop(a));
    assert_false(lcac_fed_should_stop(s));

    late_joiner_gets_the_commands(ex, 3);
    lcac_fed_resign(s);
    lcac_fed_resign(a);
}

/* ---- join errors ---------------------------------------------------------- */

static void join_errors_are_reported(void **state)
{
    (void)state;
    char ex[LCAC_FED_NAME_LEN], err[512];
    exercise_name(ex, sizeof ex, "errors");
    lcac_fed_options o;

    options(&o, "overland", "ov", 101, ex);
    snprintf(o.qos_path, sizeof o.qos_path, "/nonexistent/lcac_qos.xml");
    err[0] = '\0';
    assert_null(lcac_fed_join(&o, err, sizeof err));
    assert_contains(err, "/nonexistent/lcac_qos.xml");

    options(&o, "overland", "ov", 101, "ex*");
    err[0] = '\0';
    assert_null(lcac_fed_join(&o, err, sizeof err));
    assert_contains(err, "ex*");

    options(&o, "overland", "ov", 101, "");
    err[0] = '\0';
    assert_null(lcac_fed_join(&o, err, sizeof err));
    assert_contains(err, "exercise");

    options(&o, "overland", "", 101, ex);
    err[0] = '\0';
    assert_null(lcac_fed_join(&o, err, sizeof err));
    assert_contains(err, "name");

    /* a domain id Cyclone cannot map to ports */
    options(&o, "overland", "ov", 5000, ex);
    err[0] = '\0';
    assert_null(lcac_fed_join(&o, err, sizeof err));
    assert_contains(err, "dds_create_participant");
    assert_contains(err, "5000");

    assert_null(lcac_fed_join(NULL, err, sizeof err));
}

/* ---- time ----------------------------------------------------------------- */

static void release_follows_the_schedule(void **state)
{
    (void)state;
    char ex[LCAC_FED_NAME_LEN];
    exercise_name(ex, sizeof ex, "time");
    lcac_fed_options o;
    char err[512];

    options(&o, "visual", "vi-rt", 99, ex);
    o.mode = LCAC_FED_REALTIME;
    lcac_fed *rt = lcac_fed_join(&o, err, sizeof err);
    if (!rt)
        fail_msg("%s", err);
    lcac_fed_period_stats st;
    lcac_fed_period_stats_get(rt, &st);
    assert_int_equal(st.frames, 0);

    /* 30 ticks from an epoch 20 ms ahead: never released before its time
     * (clock_nanosleep TIMER_ABSTIME), releases in order */
    const int64_t epoch = now_ns() + 20000000;
    lcac_fed_set_epoch_ns(rt, epoch);
    int64_t prev = 0;
    for (long long tick = 0; tick < 30; tick++) {
        lcac_fed_release_tick(rt, tick);
        const int64_t t = now_ns();
        const int64_t scheduled = epoch + tick * 1000000000 / 150;
        if (t < scheduled)
            fail_msg("tick %lld released %" PRId64 " ns early", tick, scheduled - t);
        assert_true(t >= prev);
        prev = t;
    }
    lcac_fed_period_stats_get(rt, &st);
    assert_int_equal(st.frames, 30);
    assert_true(st.mean_period_s > 0.0);
    assert_true(st.p50_error_s >= 0.0);
    assert_true(st.p50_error_s <= st.p99_error_s);
    assert_true(st.p99_error_s <= st.max_error_s);
    print_message("30 real-time ticks: mean period %.6f s (schedule %.6f), error p50 %.1f us p99 %.1f us max %.1f us\n",
                  st.mean_period_s, 1.0 / 150, st.p50_error_s * 1e6, st.p99_error_s * 1e6,
                  st.max_error_s * 1e6);

    /* a tick whose time is long past is released at once, its lateness recorded */
    lcac_fed_set_epoch_ns(rt, now_ns() - 60 * INT64_C(1000000000));
    lcac_fed_release_tick(rt, 0);
    lcac_fed_period_stats_get(rt, &st);
    assert_int_equal(st.frames, 31);
    assert_true(st.max_error_s >= 60.0);

    /* more frames than the statistics keep (4096): all counted, the
     * percentiles over the last 4096 */
    for (long long tick = 1; tick <= 5000; tick++)
        lcac_fed_release_tick(rt, tick); /* 33 s of ticks, all in the past: no sleeping */
    lcac_fed_period_stats_get(rt, &st);
    assert_int_equal(st.frames, 5031);
    assert_true(st.p50_error_s <= st.p99_error_s && st.p99_error_s <= st.max_error_s);
    assert_true(st.p50_error_s >= 20.0); /* the 4096 kept are 27 to 55 s late */
    lcac_fed_resign(rt);

    /* lockstep: released at once, nothing recorded */
    options(&o, "visual", "vi-ls", 99, ex);
    lcac_fed *ls = lcac_fed_join(&o, err, sizeof err);
    if (!ls)
        fail_msg("%s", err);
    lcac_fed_set_epoch_ns(ls, now_ns() + 3600 * INT64_C(1000000000)); /* an hour ahead */
    for (long long tick = 0; tick < 30; tick++)
        lcac_fed_release_tick(ls, tick); /* would take an hour if it slept */
    lcac_fed_period_stats_get(ls, &st);
    assert_int_equal(st.frames, 0);
    assert_true(lcac_fed_options_of(ls)->mode == LCAC_FED_LOCKSTEP);
    assert_string_equal(lcac_fed_options_of(ls)->name, "vi-ls");
    lcac_fed_resign(ls);
}

/* --rt-priority and --spin-us (fed_rt.h), in a thread of its own so that
 * SCHED_FIFO stays off the test's main thread: the joining thread runs at
 * SCHED_FIFO 10 (or the join says it was refused), and a spun release is
 * still never early. */
typedef struct rt_case {
    const char *ex;
    int joined, policy, priority, early;
    char err[512];
} rt_case;

static void *rt_thread(void *arg)
{
    rt_case *c = arg;
    lcac_fed_options o;
    options(&o, "visual", "vi-fifo", 125, c->ex);
    o.mode = LCAC_FED_REALTIME;
    o.rt_priority = 10;
    o.spin_us = 300;
    lcac_fed *f = lcac_fed_join(&o, c->err, sizeof c->err);
    if (!f)
        return NULL;
    c->joined = 1;
    struct sched_param sp;
    pthread_getschedparam(pthread_self(), &c->policy, &sp);
    c->priority = sp.sched_priority;
    const int64_t epoch = now_ns() + 20000000;
    lcac_fed_set_epoch_ns(f, epoch);
    for (long long tick = 0; tick < 15; tick++) {
        lcac_fed_release_tick(f, tick);
        if (now_ns() < epoch + tick * 1000000000 / 150)
            c->early++;
    }
    lcac_fed_period_stats st;
    lcac_fed_period_stats_get(f, &st);
    print_message("15 ticks at SCHED_FIFO 10 with a 300 us spin: error p50 %.1f us max %.1f us\n",
                  st.p50_error_s * 1e6, st.max_error_s * 1e6);
    lcac_fed_resign(f);
    return NULL;
}

/* --cpus (fed_rt.h): the joining thread, and only it, runs on the CPUs
 * listed; a list naming no CPU of this process is refused at the join. */
typedef struct cpus_case {
    const char *ex, *list;
    int joined;
    cpu_set_t set;
    char err[512];
} cpus_case;

static void *cpus_thread(void *arg)
{
    cpus_case *c = arg;
    lcac_fed_options o;
    options(&o, "visual", "vi-cpus", 125, c->ex);
    snprintf(o.cpus, sizeof o.cpus, "%s", c->list);
    lcac_fed *f = lcac_fed_join(&o, c->err, sizeof c->err);
    if (!f)
        return NULL;
    c->joined = 1;
    pthread_getaffinity_np(pthread_self(), sizeof c->set, &c->set);
    lcac_fed_resign(f);
    return NULL;
}

static void cpus_apply_to_the_thread(void **state)
{
    (void)state;
    cpu_set_t mine;
    assert_int_equal(pthread_getaffinity_np(pthread_self(), sizeof mine, &mine), 0);
    int last = -1; /* the highest CPU this process may use */
    for (int k = 0; k < CPU_SETSIZE; k++)
        if (CPU_ISSET(k, &mine))
            last = k;
    assert_true(last >= 0);
    char ex[LCAC_FED_NAME_LEN], list[16];
    exercise_name(ex, sizeof ex, "cpus");
    snprintf(list, sizeof list, "%d", last);
    cpus_case c = {.ex = ex, .list = list};
    pthread_t t;
    assert_int_equal(pthread_create(&t, NULL, cpus_thread, &c), 0);
    pthread_join(t, NULL);
    if (!c.joined)
        fail_msg("the join on CPU %s failed: %s", list, c.err);
    assert_int_equal(CPU_COUNT(&c.set), 1);
    assert_true(CPU_ISSET(last, &c.set));
    cpu_set_t after; /* the main thread kept its CPUs */
    pthread_getaffinity_np(pthread_self(), sizeof after, &after);
    assert_true(CPU_EQUAL(&after, &mine));

    cpus_case none = {.ex = ex, .list = "1023"}; /* no such CPU here */
    if (CPU_ISSET(1023, &mine))
        return;
    assert_int_equal(pthread_create(&t, NULL, cpus_thread, &none), 0);
    pthread_join(t, NULL);
    assert_int_equal(none.joined, 0);
    assert_contains(none.err, "--cpus 1023: ");
}

/* The kernel's CPU latency request now, us: what LCAC_FED_CPU_LATENCY_PATH
 * reads back (the strictest request open); -1 when it cannot be read. */
static long long cpu_latency_now_us(void)
{
    FILE *f = fopen(LCAC_FED_CPU_LATENCY_PATH, "rb");
    int32_t v;
    const int ok = f && fread(&v, sizeof v, 1, f) == 1;
    if (f)
        fclose(f);
    return ok ? v : -1;
}

/* --cpu-latency-us (fed_rt.h): held from the join to the resign.  No other
 * test of this suite asks for one, and federation_hosting (which does)
 * runs alone (RUN_SERIAL), so the request read back is ours. */
static void cpu_latency_held_while_joined(void **state)
{
    (void)state;
    char ex[LCAC_FED_NAME_LEN], err[512];
    exercise_name(ex, sizeof ex, "latency");
    lcac_fed_options o;
    options(&o, "visual", "vi-latency", 125, ex);
    o.hold_cpu_latency = 1;
    o.cpu_latency_us = 11;
    const long long before = cpu_latency_now_us();
    lcac_fed *f = lcac_fed_join(&o, err, sizeof err);
    if (before < 0) { /* not root: the file cannot be opened, and the join says so */
        assert_null(f);
        assert_contains(err, "--cpu-latency-us 11: cannot open /dev/cpu_dma_latency");
        print_message("the CPU latency request is not permitted here: %s\n", err);
        return;
    }
    if (!f)
        fail_msg("the join with --cpu-latency-us 11 failed: %s", err);
    const long long held = cpu_latency_now_us();
    lcac_fed_resign(f);
    const long long after = cpu_latency_now_us();
    print_message("CPU latency request: %lld us before, %lld joined, %lld after the resign\n",
                  before, held, after);
    assert_true(held == (before < 11 ? before : 11));
    assert_true(after == before);

    o.cpu_latency_us = 1000001; /* past the limit: refused before the file is touched */
    assert_null(lcac_fed_join(&o, err, sizeof err));
    assert_contains(err, "--cpu-latency-us 1000001: microseconds 0..1000000");
}

static void rt_priority_applies_to_the_thread(void **state)
{
    (void)state;
    char ex[LCAC_FED_NAME_LEN];
    exercise_name(ex, sizeof ex, "fifo");
    rt_case c = {.ex = ex};
    pthread_t t;
    assert_int_equal(pthread_create(&t, NULL, rt_thread, &c), 0);
    pthread_join(t, NULL);
    if (!c.joined) { /* not permitted here: the message says why */
        assert_contains(c.err, "SCHED_FIFO refused");
        print_message("SCHED_FIFO not permitted here: %s\n", c.err);
        return;
    }
    assert_int_equal(c.policy, SCHED_FIFO);
    assert_int_equal(c.priority, 10);
    assert_int_equal(c.early, 0);
    /* the main thread kept its ordinary scheduling */
    int policy;
    struct sched_param sp;
    pthread_getschedparam(pthread_self(), &policy, &sp);
    assert_int_equal(policy, SCHED_OTHER);
}

/* ---- command line --------------------------------------------------------- */

/* Runs lcac_fed_parse_args with fd 1 and 2 captured into out and errtext. */
static int parse(const char *role, const char *extra, lcac_fed_options *o, char *out, size_t out_size,
                 char *errtext, size_t err_size, ...)
{
    char *argv[32];
    int argc = 0;
    argv[argc++] = "lcac-test";
    va_list ap;
    va_start(ap, err_size);
    for (const char *a; argc < 31 && (a = va_arg(ap, const char *)) != NULL;)
        argv[argc++] = (char *)a;
    va_end(ap);
    argv[argc] = NULL;

    fflush(stdout);
    fflush(stderr);
    FILE *fo = tmpfile(), *fe = tmpfile();
    assert_non_null(fo);
    assert_non_null(fe);
    int saved_out = dup(1), saved_err = dup(2);
    dup2(fileno(fo), 1);
    dup2(fileno(fe), 2);
    int rc = lcac_fed_parse_args(argc, argv, role, extra, o);
    fflush(stdout);
    fflush(stderr);
    dup2(saved_out, 1);
    dup2(saved_err, 2);
    close(saved_out);
    close(saved_err);
    FILE *fs[2] = {fo, fe};
    char *bufs[2] = {out, errtext};
    size_t sizes[2] = {out_size, err_size};
    for (int i = 0; i < 2; i++) {
        rewind(fs[i]);
        size_t n = fread(bufs[i], 1, sizes[i] - 1, fs[i]);
        bufs[i][n] = '\0';
        fclose(fs[i]);
    }
    return rc;
}

#define PARSE(o, ...) parse("visual", "Visual options:\n  --points N  the terrain points\n", (o), out, \
                            sizeof out, errtext, sizeof errtext, __VA_ARGS__, (const char *)NULL)

static void parse_defaults_and_every_option(void **state)
{
    (void)state;
    lcac_fed_options o;
    char out[4096], errtext[1024];

    /* defaults */
    assert_int_equal(parse("visual", NULL, &o, out, sizeof out, errtext, sizeof errtext,
                           (const char *)NULL), 0);
    assert_string_equal(o.name, "visual");
    assert_string_equal(o.role, "visual");
    assert_int_equal(o.domain_id, 0);
    assert_string_equal(o.exercise, "lcac");
    assert_int_equal(o.craft_id, 1);
    assert_true(o.mode == LCAC_FED_LOCKSTEP);
    assert_string_equal(o.qos_path, lcac_qos_default_path());
    assert_string_equal(o.scenario, "beach");
    assert_true(o.timeout_s == 30.0);
    assert_true(o.terrain_hash == 0);
    assert_int_equal(o.quiet, 0);
    assert_int_equal(o.rt_priority, 0); /* ordinary scheduling unless asked */
    assert_int_equal(o.spin_us, 0);
    assert_string_equal(errtext, "");

    /* the real-time scheduling options (fed_rt.h), at their limits */
    assert_int_equal(PARSE(&o, "--rt-priority", "98", "--spin-us", "1000"), 0);
    assert_int_equal(o.rt_priority, 98);
    assert_int_equal(o.spin_us, 1000);
    assert_int_equal(PARSE(&o, "--rt-priority=1", "--spin-us=0"), 0);
    assert_int_equal(o.rt_priority, 1);
    assert_int_equal(o.spin_us, 0);
    assert_string_equal(o.cpus, ""); /* any CPU unless asked */
    assert_int_equal(PARSE(&o, "--cpus", "0,2-3,7"), 0);
    assert_string_equal(o.cpus, "0,2-3,7");
    assert_int_equal(PARSE(&o, "--cpus=1023"), 0);
    assert_string_equal(o.cpus, "1023");
    assert_int_equal(o.hold_cpu_latency, 0); /* no request unless asked */
    assert_int_equal(PARSE(&o, "--cpu-latency-us", "0"), 0);
    assert_int_equal(o.hold_cpu_latency, 1);
    assert_int_equal(o.cpu_latency_us, 0);
    assert_int_equal(PARSE(&o, "--cpu-latency-us=1000000"), 0);
    assert_int_equal(o.cpu_latency_us, 1000000);

    /* every long option */
    assert_int_equal(PARSE(&o, "--name", "vis-2", "--domain", "17", "--exercise", "drill",
                           "--craft", "3", "--mode", "realtime", "--qos", "/tmp/q.xml",
                           "--scenario", "valley", "--timeout", "2.5", "--quiet"), 0);
    assert_string_equal(o.name, "vis-2");
    assert_string_equal(o.role, "visual");
    assert_int_equal(o.domain_id, 17);
    assert_string_equal(o.exercise, "drill");
    assert_int_equal(o.craft_id, 3);
    assert_true(o.mode == LCAC_FED_REALTIME);
    assert_string_equal(o.qos_path, "/tmp/q.xml");
    assert_string_equal(o.scenario, "valley");
    assert_true(o.timeout_s == 2.5);
    assert_int_equal(o.quiet, 1);
    assert_string_equal(errtext, "");

    /* the short forms, the --opt=value form, lockstep, limits */
    assert_int_equal(PARSE(&o, "-n", "v", "-d", "232", "-e", "x", "-c", "0", "-m", "lockstep",
                           "-Q", "q.xml", "-s", "s.yaml", "-t", "1e-3", "-q"), 0);
    assert_string_equal(o.name, "v");
    assert_int_equal(o.domain_id, 232);
    assert_string_equal(o.exercise, "x");
    assert_int_equal(o.craft_id, 0);
    assert_true(o.mode == LCAC_FED_LOCKSTEP);
    assert_string_equal(o.qos_path, "q.xml");
    assert_string_equal(o.scenario, "s.yaml");
    assert_true(o.timeout_s == 1e-3);
    assert_int_equal(o.quiet, 1);
    assert_int_equal(PARSE(&o, "--domain=5", "--name=n5", "-d0"), 0);
    assert_int_equal(o.domain_id, 0);
    assert_string_equal(o.name, "n5");
    /* getopt_long's unambiguous abbreviations */
    assert_int_equal(PARSE(&o, "--dom", "9", "--ex=e9", "--qui"), 0);
    assert_int_equal(o.domain_id, 9);
    assert_string_equal(o.exercise, "e9");
    assert_int_equal(o.quiet, 1);
    /* a name of 47 characters fits (48 with the terminator) */
    assert_int_equal(PARSE(&o, "--name", "abcdefghijabcdefghijabcdefghijabcdefghijabcdefg"), 0);
    assert_int_equal(strlen(o.name), 47);
}

static void parse_help(void **state)
{
    (void)state;
    lcac_fed_options o;
    char out[4096], errtext[1024];
    assert_int_equal(PARSE(&o, "--help"), 1);
    assert_contains(out, "Usage: lcac-test");
    assert_contains(out, "visual federate");
    assert_contains(out, "default: visual"); /* the name defaults to the role */
    const char *opts[] = {"--name", "--domain", "--exercise", "--craft", "--mode", "--qos",
                          "--scenario", "--timeout", "--quiet", "--help", "lockstep", "realtime"};
    for (size_t i = 0; i < sizeof opts / sizeof opts[0]; i++)
        assert_contains(out, opts[i]);
    assert_contains(out, "Visual options:\n  --points N  the terrain points\n");
    assert_string_equal(errtext, "");
    assert_int_equal(PARSE(&o, "-h"), 1);
    assert_contains(out, "Visual options:");
    /* help after other options still helps */
    assert_int_equal(PARSE(&o, "--domain", "3", "--help"), 1);
}

static void parse_errors_name_the_option(void **state)
{
    (void)state;
    lcac_fed_options o;
    char out[4096], errtext[1024];
    static const char *long_name = "abcdefghijabcdefghijabcdefghijabcdefghijabcdefgh"; /* 48 */
    char long_path[300];
    memset(long_path, 'p', sizeof long_path - 1);
    long_path[sizeof long_path - 1] = '\0';
    struct {
        const char *a1, *a2, *named;
    } cases[] = {
        {"--bogus", NULL, "unknown option '--bogus'"},
        {"--bogus=1", NULL, "unknown option '--bogus=1'"},
        {"-x", NULL, "unknown option '-x'"},
        {"--domain", NULL, "option '--domain' needs a value"},
        {"-d", NULL, "option '-d' needs a value"},
        {"--name", NULL, "option '--name' needs a value"},
        {"--quiet=1", NULL, "option '--quiet' takes no value, got '--quiet=1'"},
        {"--help=yes", NULL, "option '--help' takes no value"},
        {"--q", NULL, "ambiguous option '--q'"}, /* --qos or --quiet */
        {"-qd", NULL, "option '-d' needs a value"},
        {"--domain", "abc", "--domain: the domain id must be an integer 0..232, got 'abc'"},
        {"--domain", "-1", "--domain"},
        {"--domain", "233", "--domain"},
        {"--domain", "7x", "--domain"},
        {"-d", "999", "-d: the domain id"},
        {"--craft", "-3", "--craft: the craft id must be an integer >= 0, got '-3'"},
        {"--craft", "two", "--craft"},
        {"--craft", "99999999999", "--craft"},
        {"--mode", "fast", "--mode: the mode must be 'lockstep' or 'realtime', got 'fast'"},
        {"--timeout", "0", "--timeout: the timeout must be a number of seconds > 0, got '0'"},
        {"--timeout", "-1", "--timeout"},
        {"--timeout", "nan", "--timeout"},
        {"--timeout", "inf", "--timeout"},
        {"--timeout", "5s", "--timeout"},
        {"--name", "", "--name: the instance name must be 1 to 47 characters"},
        {"--name", long_name, "--name"},
        {"--exercise", "ex*", "--exercise: the exercise name"},
        {"--exercise", "ex?", "--exercise"},
        {"--exercise", "", "--exercise"},
        {"--exercise", long_name, "--exercise"},
        {"--qos", "", "--qos"},
        {"--qos", long_path, "--qos"},
        {"--rt-priority", "0", "--rt-priority: the priority must be an integer 1..98, got '0'"},
        {"--rt-priority", "99", "--rt-priority"},
        {"--rt-priority", "fifo", "--rt-priority"},
        {"--spin-us", "-1", "--spin-us: the spin must be an integer 0..1000 microseconds"},
        {"--spin-us", "1001", "--spin-us"},
        {"--cpu-latency-us", "-1",
         "--cpu-latency-us: the CPU latency must be an integer 0..1000000 microseconds"},
        {"--cpu-latency-us", "1000001", "--cpu-latency-us"},
        {"--cpu-latency-us", "poll", "--cpu-latency-us"},
        {"--cpus", "", "--cpus: not a list of CPUs 0..1023 such as 1, 0-3 or 0,2-3: ''"},
        {"--cpus", "3-1", "--cpus: not a list of CPUs"},
        {"--cpus", "1024", "--cpus: not a list of CPUs"},
        {"--cpus", "0,,1", "--cpus: not a list of CPUs"},
        {"--cpus", "0,", "--cpus: not a list of CPUs"},
        {"--cpus", "-1", "--cpus: not a list of CPUs"},
        {"--cpus", "1-", "--cpus: not a list of CPUs"},
        {"--cpus", "one", "--cpus: not a list of CPUs"},
        {"--scenario", "", "--scenario"},
        {"--scenario", long_path, "--scenario"},
        {"stray", NULL, "unexpected argument 'stray'"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        int rc = cases[i].a2 ? PARSE(&o, cases[i].a1, cases[i].a2) : PARSE(&o, cases[i].a1);
        if (rc != -1)
            fail_msg("'%s %s' gave %d, not -1", cases[i].a1, cases[i].a2 ? cases[i].a2 : "", rc);
        assert_contains(errtext, "lcac-test: ");
        assert_contains(errtext, cases[i].named);
        assert_string_equal(out, "");
    }
    /* a stray argument after good options */
    assert_int_equal(PARSE(&o, "--domain", "4", "extra"), -1);
    assert_contains(errtext, "'extra'");
    /* no role */
    assert_int_equal(parse(NULL, NULL, &o, out, sizeof out, errtext, sizeof errtext, (const char *)NULL), -1);
    assert_int_equal(parse("", NULL, &o, out, sizeof out, errtext, sizeof errtext, (const char *)NULL), -1);
    assert_contains(errtext, "role");
}

/* getopt's state is global: a parse that stopped inside a group of short
 * options must not leak into the next federate's parse. */
static void parse_one_after_another(void **state)
{
    (void)state;
    lcac_fed_options o;
    char out[4096], errtext[1024];
    assert_int_equal(PARSE(&o, "-qx", "--domain", "3"), -1);
    assert_contains(errtext, "'-x'");
    assert_int_equal(PARSE(&o, "-d", "4", "-q"), 0);
    assert_int_equal(o.domain_id, 4);
    assert_int_equal(o.quiet, 1);
    assert_int_equal(PARSE(&o, "--name", "second"), 0);
    assert_string_equal(o.name, "second");
    assert_int_equal(o.domain_id, 0); /* defaults again, nothing carried over */
    assert_int_equal(o.quiet, 0);
    assert_int_equal(PARSE(&o, "-dq"), -1); /* "q" is not a domain id */
    assert_contains(errtext, "-d");
    assert_int_equal(PARSE(&o, "-e", "solo"), 0);
    assert_string_equal(o.exercise, "solo");
}

/* ---- a federate process, for the SIGTERM / SIGKILL tests ------------------ */

/* A federate as a real main would run one: options, signals, join, READY,
 * poll until stopped (bounded: 20 s), resign.  0 when stopped by a signal. */
static int child_main(int argc, char **argv)
{
    lcac_fed_options o;
    int rc = lcac_fed_parse_args(argc, argv, "media", NULL, &o);
    if (rc != 0)
        return rc < 0 ? 2 : 0;
    lcac_fed_install_signals();
    char err[512];
    lcac_fed *f = lcac_fed_join(&o, err, sizeof err);
    if (!f) {
        fprintf(stderr, "child: %s\n", err);
        return 2;
    }
    lcac_fed_set_state(f, lcac_fom_READY, 0);
    lcac_fed_set_epoch_ns(f, now_ns());
    const double end = now_s() + 20.0;
    long long tick = 0;
    while (!lcac_fed_should_stop(f) && now_s() < end && tick < 20 * 150) {
        lcac_fed_release_tick(f, tick);
        tick += 5;
        if (lcac_fed_poll_peers(f, err, sizeof err) != 0)
            break;
    }
    int stopped = lcac_fed_should_stop(f);
    lcac_fed_resign(f);
    dds_delete(DDS_CYCLONEDDS_HANDLE);
    return stopped ? 0 : 3;
}

int main(int argc, char **argv)
{
    if (argc > 1 && strcmp(argv[1], "child") == 0)
        return child_main(argc - 1, argv + 1);
    test_self_path = argv[0];
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(parse_defaults_and_every_option),
        cmocka_unit_test(parse_help),
        cmocka_unit_test(parse_errors_name_the_option),
        cmocka_unit_test(parse_one_after_another),
        cmocka_unit_test(join_errors_are_reported),
        cmocka_unit_test(join_see_each_other_and_resign),
        cmocka_unit_test(status_sample_carries_identity_and_counters),
        cmocka_unit_test(status_ticks_at_most_every_20_ms),
        cmocka_unit_test(other_object_model_refused),
        cmocka_unit_test(refusal_names_the_reason),
        cmocka_unit_test(other_terrain_refused_only_when_both_have_one),
        cmocka_unit_test(status_check_every_field),
        cmocka_unit_test(bad_status_refused_and_counted),
        cmocka_unit_test(writer_gone_is_lost_then_returns),
        cmocka_unit_test(killed_process_lost_terminated_resigns),
        cmocka_unit_test(control_in_serial_order_and_stop),
        cmocka_unit_test(release_follows_the_schedule),
        cmocka_unit_test(rt_priority_applies_to_the_thread),
        cmocka_unit_test(cpus_apply_to_the_thread),
        cmocka_unit_test(cpu_latency_held_while_joined),
    };
    int failed = cmocka_run_group_tests(tests, NULL, NULL);
    /* tear Cyclone down, so a leak checker sees only what we left */
    dds_delete(DDS_CYCLONEDDS_HANDLE);
    return failed;
}
