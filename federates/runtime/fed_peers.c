/*
 * fed_peers.c - the peer table: every other federate's status, admission
 * (fed_admit.h), liveliness, and the waits for roles and ticks (fed.h).
 */
#include "fed_private.h"

#include <errno.h>
#include <inttypes.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fed_ddslog.h"

/* ---- peers ---------------------------------------------------------------- */

static fed_peer *peer_by_name(lcac_fed *f, const char *name)
{
    for (size_t i = 0; i < f->npeers; i++)
        if (strcmp(f->peers[i].name, name) == 0)
            return &f->peers[i];
    return NULL;
}

static fed_peer *peer_by_instance(lcac_fed *f, dds_instance_handle_t ih)
{
    for (size_t i = 0; i < f->npeers; i++)
        if (f->peers[i].instance == ih)
            return &f->peers[i];
    return NULL;
}

static fed_peer *peer_by_writer(lcac_fed *f, dds_instance_handle_t wh)
{
    for (size_t i = 0; i < f->npeers; i++)
        if (f->peers[i].writer == wh)
            return &f->peers[i];
    return NULL;
}

static int peer_active(const fed_peer *p)
{
    return p->alive && !fed_state_is_leaving(p->state);
}

/* The writer of p is gone (no writers, disposed, or its lease expired). */
static void peer_gone(lcac_fed *f, fed_peer *p, const char *how)
{
    if (!p->alive)
        return;
    p->alive = 0;
    if (fed_state_is_leaving(p->state))
        return; /* its resign (or refusal) was logged when it was read */
    p->lost = 1;
    lcac_fed_log_at(f, LCAC_LOG_WARNING, "'%s' (%s) %s", p->name, p->role, how);
}

/* A valid status sample of another federate, admitted, from participant. */
static void peer_update(lcac_fed *f, const lcac_fom_FederateStatus *s, const dds_sample_info_t *si,
                        const dds_guid_t *participant)
{
    fed_peer *p = peer_by_name(f, s->federate);
    int is_new = 0;
    if (!p) {
        if (f->npeers == FED_MAX_PEERS) {
            if (!f->table_full_logged)
                lcac_fed_log_at(f, LCAC_LOG_WARNING,
                                "peer table full (%d federates): ignoring '%s' and any others",
                                FED_MAX_PEERS, s->federate);
            f->table_full_logged = 1;
            return;
        }
        p = &f->peers[f->npeers++];
        memset(p, 0, sizeof *p);
        fed_copy_bounded(p->name, sizeof p->name, s->federate);
        is_new = 1;
    }
    int was_alive = p->alive, was_lost = p->lost;
    lcac_fom_FederateState old_state = p->state;
    if (!is_new && was_alive && p->writer != 0 && si->publication_handle != p->writer &&
        !fed_state_is_leaving(old_state)) {
        /* another writer of this name: the federate was restarted, and the
         * new status reached this reader before the old writer's lapse did
         * (a history of one keeps the last; the liveliness status names the
         * last writer that changed, the new one) */
        peer_gone(f, p, "lost liveliness (restarted: its status has a new writer)");
        was_alive = 0;
        was_lost = 1;
    }
    memcpy(p->role, s->role, sizeof p->role);
    p->role[sizeof p->role - 1] = '\0';
    p->state = s->state;
    p->tick = s->tick;
    p->instance = si->instance_handle;
    p->writer = si->publication_handle;
    p->participant = *participant;
    p->alive = 1;
    p->lost = 0;
    if (!was_alive && was_lost)
        p->returned = 1;

    if (is_new)
        lcac_fed_log(f, "'%s' (%s) joined, %s", p->name, p->role, fed_state_name(p->state));
    else if (!was_alive && was_lost && !fed_state_is_leaving(p->state))
        lcac_fed_log(f, "'%s' (%s) returned, %s", p->name, p->role, fed_state_name(p->state));
    else if (!was_alive && !fed_state_is_leaving(p->state))
        lcac_fed_log(f, "'%s' (%s) rejoined, %s", p->name, p->role, fed_state_name(p->state));
    else if (old_state != p->state) {
        if (p->state == lcac_fom_RESIGNED)
            lcac_fed_log(f, "'%s' (%s) resigned", p->name, p->role);
        else if (p->state == lcac_fom_REFUSED)
            lcac_fed_log(f, "'%s' (%s) refused itself and leaves", p->name, p->role);
        else
            lcac_fed_log(f, "'%s' (%s) is %s", p->name, p->role, fed_state_name(p->state));
    }
    if (p->returned && p->state == lcac_fom_RUNNING) {
        /* back in step after a loss (fed_rejoin.h): its last frame done */
        p->returned = 0;
        lcac_fed_log(f, "'%s' (%s) rejoined the run at tick %lld", p->name, p->role, p->tick);
    }
}

/* Apply an instance state (from a valid or an invalid sample). */
static void peer_instance_state(lcac_fed *f, fed_peer *p, dds_instance_state_t st)
{
    if (!p)
        return;
    if (st == DDS_IST_NOT_ALIVE_NO_WRITERS)
        peer_gone(f, p, "lost liveliness (no writer left)");
    else if (st == DDS_IST_NOT_ALIVE_DISPOSED)
        peer_gone(f, p, "lost liveliness (its status disposed without a resign)");
}

static int refused_before(const lcac_fed *f, const dds_guid_t *participant)
{
    const size_t n = f->nrefused < FED_MAX_REFUSED ? f->nrefused : FED_MAX_REFUSED;
    for (size_t i = 0; i < n; i++)
        if (lcac_fed_guid_equal(&f->refused[i], participant))
            return 1;
    return 0;
}

/* Whether the status s from participant is heard (fed_admit.h): a peer
 * already admitted from that participant is; a refused participant is
 * not; anyone else is checked, and a refusal is remembered, logged once
 * and counted.  This federate goes on either way. */
static int peer_admitted(lcac_fed *f, const lcac_fom_FederateStatus *s, const dds_guid_t *participant)
{
    const fed_peer *known = peer_by_name(f, s->federate);
    if (known && lcac_fed_guid_equal(&known->participant, participant))
        return 1;
    if (refused_before(f, participant))
        return 0;
    lcac_fed_claim claims[FED_MAX_PEERS + 1];
    size_t n = 0;
    if (f->held_role[0])
        claims[n++] = (lcac_fed_claim){f->held_name, f->held_role};
    for (size_t i = 0; i < f->npeers; i++)
        if (peer_active(&f->peers[i]))
            claims[n++] = (lcac_fed_claim){f->peers[i].name, f->peers[i].role};
    char why[200];
    if (lcac_fed_admit_check(s, f->fom_hash, f->opts.terrain_hash, f->opts.name, f->opts.role,
                             claims, n, why, sizeof why) == 0)
        return 1;
    f->refused[f->nrefused++ % FED_MAX_REFUSED] = *participant;
    f->peers_refused++;
    lcac_fed_log_at(f, LCAC_LOG_WARNING,
                    "'%s' (%s) refused, ignored from now on: %s", s->federate, s->role, why);
    return 0;
}

/* The reasons lcac_fed_status_check gives, in the order of its checks
 * (their index is the bit of status_reasons_logged). */
static const char *const status_reasons[] = {
    "federate name not terminated", "empty federate name", "role not terminated",
    "empty role", "state outside the enum", "tick below -1", "a counter below 0",
    "first late tick below -1", "a period figure not finite or below 0",
};

int lcac_fed_status_check(const lcac_fom_FederateStatus *s, const char **why)
{
    const double periods[] = {s->mean_period_s, s->period_p50_error_s, s->period_p99_error_s,
                              s->period_max_error_s};
    const long long counters[] = {s->late_inputs, s->missed_deadlines, s->rejected_samples,
                                  s->freezes, s->resets};
    int bad = -1;
    if (!memchr(s->federate, '\0', sizeof s->federate))
        bad = 0;
    else if (s->federate[0] == '\0')
        bad = 1;
    else if (!memchr(s->role, '\0', sizeof s->role))
        bad = 2;
    else if (s->role[0] == '\0')
        bad = 3;
    else if ((int)s->state < (int)lcac_fom_JOINING || (int)s->state > (int)lcac_fom_REFUSED)
        bad = 4;
    else if (s->tick < -1)
        bad = 5;
    else if (s->first_late_tick < -1)
        bad = 7;
    for (size_t i = 0; bad < 0 && i < sizeof counters / sizeof counters[0]; i++)
        if (counters[i] < 0)
            bad = 6;
    for (size_t i = 0; bad < 0 && i < sizeof periods / sizeof periods[0]; i++)
        if (!isfinite(periods[i]) || periods[i] < 0.0)
            bad = 8;
    if (why)
        *why = bad < 0 ? NULL : status_reasons[bad];
    return bad < 0 ? 0 : -1;
}

/* A status sample is data like any other (the hashes are taken as they
 * are: comparing them is their check): refused, counted, each reason
 * logged once. */
static int status_ok(lcac_fed *f, const lcac_fom_FederateStatus *s)
{
    const char *why = NULL;
    if (lcac_fed_status_check(s, &why) == 0)
        return 1;
    f->status_rejected++;
    f->status.rejected_samples++; /* until the next lcac_fed_set_counters sums it in */
    unsigned bit = 0;
    while (bit < sizeof status_reasons / sizeof status_reasons[0] && status_reasons[bit] != why)
        bit++;
    if (!(f->status_reasons_logged & (1u << bit))) {
        f->status_reasons_logged |= 1u << bit;
        const int named = memchr(s->federate, '\0', sizeof s->federate) != NULL;
        lcac_fed_log_at(f, LCAC_LOG_WARNING,
                        "%s: sample refused: %s (federate '%s', state %d, tick %lld)",
                        LCAC_TOPIC_FEDERATE_STATUS, why, named ? s->federate : "?", (int)s->state,
                        (long long)s->tick);
    }
    return 0;
}

/* The participant of a status sample's writer; a writer gone by now (its
 * federate resigned and left) is known by the peer it wrote as before. */
static int status_writer_participant(lcac_fed *f, const dds_sample_info_t *si, dds_guid_t *who)
{
    if (lcac_fed_writer_participant(&f->writers, f->status_reader, si->publication_handle, who) == 0)
        return 0;
    const fed_peer *p = peer_by_writer(f, si->publication_handle);
    if (!p)
        return -1;
    *who = p->participant;
    return 0;
}

void fed_take_status(lcac_fed *f)
{
    for (size_t i = 0; i < FED_TAKE_BATCH; i++)
        f->status_ptrs[i] = &f->status_buf[i];
    for (int round = 0; round < FED_TAKE_ROUNDS; round++) {
        dds_return_t n = dds_take(f->status_reader, f->status_ptrs, f->status_infos, FED_TAKE_BATCH,
                                  FED_TAKE_BATCH);
        if (n < 0) {
            lcac_fed_log_at(f, LCAC_LOG_ERROR, "dds_take (status): %s", dds_strretcode(n));
            return;
        }
        for (dds_return_t i = 0; i < n; i++) {
            const lcac_fom_FederateStatus *s = &f->status_buf[i];
            const dds_sample_info_t *si = &f->status_infos[i];
            fed_peer *p = NULL;
            if (si->valid_data) {
                if (!status_ok(f, s))
                    continue; /* nothing of it is used, not even its name */
                if (strcmp(s->federate, f->opts.name) == 0)
                    continue; /* our own status */
                dds_guid_t who;
                if (status_writer_participant(f, si, &who) != 0 ||
                    lcac_fed_guid_equal(&who, &f->self_guid) || /* a role we hold */
                    !peer_admitted(f, s, &who))
                    continue;
                peer_update(f, s, si, &who);
                p = peer_by_name(f, s->federate);
            } else {
                /* an instance state change only: the key fields are filled in */
                p = peer_by_instance(f, si->instance_handle);
                if (!p && s->federate[0] && memchr(s->federate, '\0', sizeof s->federate))
                    p = peer_by_name(f, s->federate);
            }
            peer_instance_state(f, p, si->instance_state);
        }
        if (n < FED_TAKE_BATCH)
            return;
    }
}

/* A writer whose lease expired shows in the reader's liveliness-changed
 * status (before its instance state changes, and also when a writer with
 * manual liveliness stops asserting without its instances changing); the
 * last such writer is named by its publication handle.  Several writers
 * lost between two polls name only the last: the instance states catch
 * the others. */
static void check_liveliness(lcac_fed *f)
{
    dds_liveliness_changed_status_t st;
    dds_return_t rc = dds_get_liveliness_changed_status(f->status_reader, &st);
    if (rc != DDS_RETCODE_OK) {
        lcac_fed_log_at(f, LCAC_LOG_ERROR,
                        "dds_get_liveliness_changed_status: %s", dds_strretcode(rc));
        return;
    }
    if (st.not_alive_count_change > 0 && st.last_publication_handle != 0) {
        fed_peer *p = peer_by_writer(f, st.last_publication_handle);
        if (p)
            peer_gone(f, p, "lost liveliness");
    }
}

static void heartbeat(lcac_fed *f)
{
    const int64_t age_ns = lcac_fed_monotonic_ns() - f->last_status_ns;
    if (age_ns < f->heartbeat_ns && !(f->status_pending && age_ns >= FED_STATUS_TICK_NS))
        return;
    if (f->manual_liveliness) {
        dds_return_t rc = dds_assert_liveliness(f->status_writer);
        if (rc != DDS_RETCODE_OK)
            lcac_fed_log_at(f, LCAC_LOG_ERROR,
                            "dds_assert_liveliness (status): %s", dds_strretcode(rc));
    }
    fed_write_status(f);
}

/* Each topic whose samples DDS failed to deserialise, named once. */
static void log_undecodable(lcac_fed *f)
{
    char topic[64];
    long long n;
    while ((n = lcac_fed_ddslog_topic(f->undecodable_logged, topic, sizeof topic)) >= 0) {
        lcac_fed_log_at(f, LCAC_LOG_WARNING,
                        "%s: %lld sample%s failed to deserialise (an enum out of range, a string "
                        "over its bound, or bytes short of the type): dropped by DDS, counted as "
                        "rejected", topic, n, n == 1 ? "" : "s");
        f->undecodable_logged++;
    }
}

int lcac_fed_poll_peers(lcac_fed *f, char *err, size_t err_size)
{
    if (!f) {
        lcac_fed_fail(err, err_size, "lcac_fed_poll_peers: no federate");
        return -1;
    }
    heartbeat(f);
    /* liveliness first: a writer that lost its lease and came back has its
     * new sample taken after, and is seen to return rather than stay lost */
    check_liveliness(f);
    const int64_t now = lcac_fed_monotonic_ns();
    if (now - f->writers_refreshed_ns >= FED_WRITERS_REFRESH_NS) {
        f->writers_refreshed_ns = now;
        lcac_fed_writer_cache_refresh(&f->writers, f->status_reader);
        lcac_fed_writer_cache_refresh(&f->writers, f->control_reader);
    }
    fed_take_status(f);
    log_undecodable(f);
    (void)err;
    (void)err_size;
    return 0;
}

static fed_peer *peer_by_participant(lcac_fed *f, const dds_guid_t *participant)
{
    for (size_t i = 0; i < f->npeers; i++)
        if (lcac_fed_guid_equal(&f->peers[i].participant, participant))
            return &f->peers[i];
    return NULL;
}

/* 1 when role is this federate's or one it holds (lcac_fed_hold_role). */
static int own_role(const lcac_fed *f, const char *role)
{
    return strcmp(role, f->opts.role) == 0 || (f->held_role[0] && strcmp(role, f->held_role) == 0);
}

/* 1 when the admitted participant who (or this federate, self) holds a
 * role that publishes topic; role_only, if not NULL, must be that role. */
int fed_writer_publishes(const lcac_fed *f, const dds_guid_t *who, int self, const char *topic,
                            const char *role_only)
{
    if (self)
        return role_only ? own_role(f, role_only)
                         : lcac_fom_role_publishes(topic, f->opts.role) ||
                               (f->held_role[0] && lcac_fom_role_publishes(topic, f->held_role));
    for (size_t i = 0; i < f->npeers; i++) {
        const fed_peer *p = &f->peers[i];
        if (lcac_fed_guid_equal(&p->participant, who) &&
            (role_only ? strcmp(p->role, role_only) == 0 : lcac_fom_role_publishes(topic, p->role)))
            return 1;
    }
    return 0;
}

enum lcac_fed_verdict lcac_fed_participant_verdict(lcac_fed *f, const dds_guid_t *who,
                                                  const char *topic, double held_s,
                                                  const char **why)
{
    const int self = lcac_fed_guid_equal(who, &f->self_guid);
    if (!self && !peer_by_participant(f, who)) {
        *why = "from a participant not admitted to the exercise";
        if (refused_before(f, who))
            return LCAC_FED_REFUSED;
        if (held_s < (double)FED_ADMIT_GRACE_NS / 1e9)
            return LCAC_FED_UNKNOWN;
        /* silent past the grace: refused like a peer, remembered and counted */
        f->refused[f->nrefused++ % FED_MAX_REFUSED] = *who;
        f->peers_refused++;
        lcac_fed_log_at(f, LCAC_LOG_WARNING,
                        "a participant that writes %s sent no status within %.0f s: refused, "
                        "ignored from now on", topic, (double)FED_ADMIT_GRACE_NS / 1e9);
        return LCAC_FED_REFUSED;
    }
    if (fed_writer_publishes(f, who, self, topic, NULL))
        return LCAC_FED_ADMITTED;
    *why = "from a federate whose role does not publish it";
    return LCAC_FED_REFUSED;
}

enum lcac_fed_verdict lcac_fed_sample_verdict(lcac_fed *f, dds_entity_t reader, const char *topic,
                                              dds_instance_handle_t writer, dds_guid_t *who,
                                              const char **why)
{
    lcac_fed_writer_entry *e = lcac_fed_writer_find(&f->writers, reader, writer);
    if (e && e->admitted) { /* the common case: a writer of every frame */
        *who = e->participant;
        return LCAC_FED_ADMITTED;
    }
    if (lcac_fed_writer_participant(&f->writers, reader, writer, who) != 0) {
        *why = "its writer is not known to DDS";
        return LCAC_FED_REFUSED;
    }
    if (!lcac_fed_guid_equal(who, &f->self_guid) && !peer_by_participant(f, who) &&
        !refused_before(f, who))
        fed_take_status(f); /* its status may be just behind its first sample */
    const enum lcac_fed_verdict v = lcac_fed_participant_verdict(f, who, topic, 0.0, why);
    if (v == LCAC_FED_ADMITTED && (e = lcac_fed_writer_find(&f->writers, reader, writer)) != NULL)
        e->admitted = 1; /* an admitted peer is never refused later */
    return v;
}

int lcac_fed_sample_admitted(lcac_fed *f, dds_entity_t reader, const char *topic,
                             dds_instance_handle_t writer, const char **why)
{
    const char *reason = NULL;
    dds_guid_t who;
    if (lcac_fed_sample_verdict(f, reader, topic, writer, &who, &reason) == LCAC_FED_ADMITTED)
        reason = NULL;
    if (why)
        *why = reason;
    return reason == NULL;
}

int lcac_fed_peer_state(const lcac_fed *f, const char *name, int *alive)
{
    if (alive)
        *alive = 0;
    if (!f || !name)
        return -1;
    for (size_t i = 0; i < f->npeers; i++) {
        if (strcmp(f->peers[i].name, name) == 0) {
            if (alive)
                *alive = f->peers[i].alive;
            return (int)f->peers[i].state;
        }
    }
    return -1;
}

long long lcac_fed_peer_tick(const lcac_fed *f, const char *name)
{
    for (size_t i = 0; f && name && i < f->npeers; i++)
        if (strcmp(f->peers[i].name, name) == 0)
            return f->peers[i].tick;
    return -1;
}

int lcac_fed_peer_at(const lcac_fed *f, size_t i, lcac_fed_peer_view *out)
{
    if (!f || !out || i >= f->npeers)
        return -1;
    const fed_peer *p = &f->peers[i];
    out->name = p->name;
    out->role = p->role;
    out->state = (int)p->state;
    out->tick = p->tick;
    out->alive = p->alive;
    return 0;
}

static int role_ready(const lcac_fed *f, const char *role)
{
    if (strcmp(role, f->opts.role) == 0 &&
        (f->status.state == lcac_fom_READY || f->status.state == lcac_fom_RUNNING))
        return 1;
    for (size_t i = 0; i < f->npeers; i++) {
        const fed_peer *p = &f->peers[i];
        if (p->alive && strcmp(p->role, role) == 0 &&
            (p->state == lcac_fom_READY || p->state == lcac_fom_RUNNING))
            return 1;
    }
    return 0;
}

/* "motion, visual" into buf: the roles not yet READY; 0 when none. */
static size_t missing_roles(const lcac_fed *f, const char *const *roles, size_t n, char *buf, size_t size)
{
    size_t missing = 0, len = 0;
    buf[0] = '\0';
    for (size_t i = 0; i < n; i++) {
        if (!roles[i] || role_ready(f, roles[i]))
            continue;
        int w = snprintf(buf + len, size - len, "%s%s", missing ? ", " : "", roles[i]);
        if (w > 0)
            len = (size_t)w < size - len ? len + (size_t)w : size - 1;
        missing++;
    }
    return missing;
}

/* A wait that polls every period_ns for at most timeout_s (one not >= 0
 * or not finite: 0), bounded in count as well as in time: the polls the
 * timeout holds, plus two. */
typedef struct poll_bound {
    double timeout_s;
    int64_t deadline_ns;
    long max_polls, period_ns;
} poll_bound;

static poll_bound poll_bound_of(double timeout_s, long period_ns)
{
    poll_bound b;
    b.timeout_s = (timeout_s >= 0.0 && isfinite(timeout_s)) ? timeout_s : 0.0;
    b.deadline_ns = lcac_fed_monotonic_ns() + (int64_t)(b.timeout_s * 1e9);
    const double max_polls = b.timeout_s * 1e9 / (double)period_ns + 2.0;
    b.max_polls = max_polls < (double)LONG_MAX ? (long)max_polls : LONG_MAX;
    b.period_ns = period_ns;
    return b;
}

/* 1 when poll k (from 0) was the last the bound allows; else sleeps a period. */
static int poll_bound_over(const poll_bound *b, long k)
{
    if (lcac_fed_monotonic_ns() >= b->deadline_ns || k + 1 >= b->max_polls)
        return 1;
    struct timespec ts = {0, b->period_ns};
    nanosleep(&ts, NULL);
    return 0;
}

/* The lowest tick published by a peer of the role in READY or RUNNING,
 * alive or lost without a resign (starved or stopped past its lease: it
 * may come back), below min_tick; min_tick when there is none. */
static long long lowest_role_tick(const lcac_fed *f, const char *role, long long min_tick)
{
    long long low = min_tick;
    for (size_t i = 0; i < f->npeers; i++) {
        const fed_peer *p = &f->peers[i];
        if ((p->alive || p->lost) && strcmp(p->role, role) == 0 &&
            (p->state == lcac_fom_READY || p->state == lcac_fom_RUNNING) && p->tick < low)
            low = p->tick;
    }
    return low;
}

int lcac_fed_wait_role_tick(lcac_fed *f, const char *role, long long min_tick, double timeout_s,
                            long long *behind, char *err, size_t err_size)
{
    if (!f || !role) {
        lcac_fed_fail(err, err_size, "lcac_fed_wait_role_tick: no federate or no role");
        return -1;
    }
    if (lowest_role_tick(f, role, min_tick) >= min_tick) /* the common case: no poll */
        return 0;
    const poll_bound b = poll_bound_of(timeout_s, FED_ROLE_TICK_SLEEP_NS);
    for (long k = 0;; k++) {
        if (lcac_fed_poll_peers(f, err, err_size) != 0)
            return -1;
        const long long low = lowest_role_tick(f, role, min_tick);
        if (low >= min_tick)
            return 0;
        if (lcac_fed_should_stop(f)) {
            lcac_fed_fail(err, err_size, "stopped while waiting for the %s", role);
            return -1;
        }
        if (poll_bound_over(&b, k)) {
            if (behind)
                *behind = low;
            return 1;
        }
    }
}

/* lcac_fed_wait_for_roles, done as well once the role stand_in (NULL:
 * none) is READY or RUNNING. */
static int wait_roles_or(lcac_fed *f, const char *const *roles, size_t n, const char *stand_in,
                         double timeout_s, char *err, size_t err_size)
{
    if (!f || (n > 0 && !roles)) {
        lcac_fed_fail(err, err_size, "lcac_fed_wait_for_roles: no federate or no roles");
        return -1;
    }
    const poll_bound b = poll_bound_of(timeout_s, FED_WAIT_SLEEP_NS);
    char missing[256];
    for (long k = 0;; k++) {
        if (lcac_fed_poll_peers(f, err, err_size) != 0)
            return -1;
        if (missing_roles(f, roles, n, missing, sizeof missing) == 0 ||
            (stand_in && role_ready(f, stand_in)))
            return 0;
        if (lcac_fed_should_stop(f)) {
            lcac_fed_fail(err, err_size, "stopped while waiting for roles: %s", missing);
            return -1;
        }
        if (poll_bound_over(&b, k)) {
            lcac_fed_fail(err, err_size, "roles not READY after %.1f s: %s", b.timeout_s, missing);
            return -1;
        }
    }
}

int lcac_fed_wait_for_roles(lcac_fed *f, const char *const *roles, size_t n, double timeout_s,
                            char *err, size_t err_size)
{
    return wait_roles_or(f, roles, n, NULL, timeout_s, err, err_size);
}

/* In a replay's exercise the replay (fed_roles.h) stands in for every
 * federate of the run: their samples are its, and it starts the run once
 * its readers (a recorder, lcac-dis) are READY. */
int lcac_fed_wait_all_joined(lcac_fed *f, double timeout_s, char *err, size_t err_size)
{
    return wait_roles_or(f, lcac_fed_roles, LCAC_FED_N_ROLES, LCAC_FED_ROLE_REPLAY, timeout_s, err,
                         err_size);
}

