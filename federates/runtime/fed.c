/*
 * fed.c - the federate runtime: HLA's services on DDS (fed.h); here joining,
 * the federate's own entities and its status.
 *
 * How it works.  A federation execution is a DDS domain plus a partition
 * named after the exercise: lcac_fed_join creates a participant in the
 * domain and one publisher and one subscriber whose partition QoS is the
 * exercise name (the partition belongs to the runtime, never to the QoS
 * profiles), so two exercises in one domain never match each other's
 * readers and writers.  Every topic, reader and writer a federate creates
 * through lcac_fed_topic/_writer/_reader hangs off that participant and
 * gets its QoS from qos/lcac_qos.xml by profile name, so lcac_fed_resign
 * deletes them all with the participant.
 *
 * Join, resign and liveliness are the FederateStatus topic (profile
 * lcac::status), keyed by the federate's instance name.  Each federate
 * writes its own instance on every change of state (JOINING at join,
 * READY, RUNNING, ...), with a new tick at most every 20 ms (or when a
 * wait for input lasts 5 ms), and again as a heartbeat (at least once a
 * second, more often if the profile's liveliness lease is short), so a federate
 * that joins late learns every other federate's state whatever the
 * profile's durability.  It reads every instance and keeps a small table
 * of peers; what DDS tells it maps to HLA's notions as follows:
 *
 *   a first valid sample of an instance          the peer joined
 *   a sample with state RESIGNED (or REFUSED)    the peer resigned
 *   the reader's liveliness-changed status       the writer's lease expired
 *   counts a writer not alive (by its            (the process was killed or
 *   publication handle, kept in the table)       hangs): "lost liveliness"
 *   the instance NOT_ALIVE_NO_WRITERS or         its writer is gone without
 *   NOT_ALIVE_DISPOSED, with no RESIGNED         resigning: "lost liveliness"
 *   before                                       too
 *   a valid sample after either                  the peer returned
 *
 * What Cyclone DDS 0.10 does, checked by tests/federation/test_fed_runtime.c:
 * a process killed with SIGKILL is seen through its writer's lease (the
 * status profile's 0.5 s): the liveliness-changed status counts it
 * not_alive at once and its instance becomes NOT_ALIVE_DISPOSED (the
 * status writer auto-disposes, and Cyclone unregisters the instances of a
 * writer that lost liveliness); a writer deleted with auto-dispose off
 * leaves its instance NOT_ALIVE_NO_WRITERS.  The instance state is read
 * from every sample's info, valid or not, because Cyclone marks the state
 * on an unread sample instead of adding an invalid one.
 *
 * Each status also carries the hash of the object model (lcac_fom_hash(),
 * the IDL text) and of the terrain database; a newcomer whose hashes
 * differ from this federate's, whose role the federation does not have or
 * whose role is held already is refused and ignored from then on, its
 * samples too (fed_admit.h): the federate itself goes on.
 *
 * Threads: one lcac_fed is used by one thread; several lcac_fed in one
 * process (federates hosted as threads) share nothing but the stop flag
 * set by SIGINT/SIGTERM, which is the one global here (fed_options.c says
 * why the command line is parsed before the threads start).
 *
 * The runtime's other files: fed_options.c (the command line), fed_peers.c
 * (the peer table), fed_control.c (the control queue), fed_release.c (the
 * frame release and its statistics), sharing fed_private.h; the clocks
 * are fed_clock.h's.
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
#include <signal.h>

#include "fed_ddslog.h"

/* The process-wide stop flag: set by the SIGINT/SIGTERM handler, read by
 * every federate of the process.  The only global of the runtime. */
static volatile sig_atomic_t fed_stop_signalled = 0;

/* ---- small helpers -------------------------------------------------------- */

int lcac_fed_fail(char *err, size_t err_size, const char *fmt, ...)
{
    if (!err || err_size == 0)
        return -1;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, err_size, fmt, ap);
    va_end(ap);
    return -1;
}

/* Copy src into dst[size] if it fits; -1 (dst untouched) if it does not. */
int fed_copy_bounded(char *dst, size_t size, const char *src)
{
    size_t n = strlen(src);
    if (n >= size)
        return -1;
    memcpy(dst, src, n + 1);
    return 0;
}

const char *fed_state_name(int s)
{
    switch (s) {
    case lcac_fom_JOINING: return "JOINING";
    case lcac_fom_READY: return "READY";
    case lcac_fom_RUNNING: return "RUNNING";
    case lcac_fom_FROZEN: return "FROZEN";
    case lcac_fom_RESIGNED: return "RESIGNED";
    case lcac_fom_REFUSED: return "REFUSED";
    default: return "UNKNOWN";
    }
}

/* RESIGNED and REFUSED both announce that the federate is leaving. */
int fed_state_is_leaving(lcac_fom_FederateState s)
{
    return s == lcac_fom_RESIGNED || s == lcac_fom_REFUSED;
}

/* ---- log ------------------------------------------------------------------ */

/* One line "TIME LEVEL [role name] message" on stderr (lcac/log.h), written
 * with one stdio call so that federates running as threads do not
 * interleave within a line. */
static void log_v(const lcac_fed_options *o, enum lcac_log_level level, int even_quiet,
                  const char *fmt, va_list ap)
{
    if (o && ((o->quiet && !even_quiet) || (int)level > o->log_level))
        return;
    if (!o && level > LCAC_LOG_LEVEL_DEFAULT)
        return;
    lcac_log_vwrite(stderr, level, o ? o->role : "fed", o ? o->name : "-", fmt, ap);
}

void lcac_fed_log_at(const lcac_fed *f, enum lcac_log_level level, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    log_v(f ? &f->opts : NULL, level, 0, fmt, ap);
    va_end(ap);
}

void lcac_fed_log(const lcac_fed *f, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    log_v(f ? &f->opts : NULL, LCAC_LOG_INFO, 0, fmt, ap);
    va_end(ap);
}

void lcac_fed_log_options(const lcac_fed_options *o, enum lcac_log_level level, const char *fmt,
                          ...)
{
    va_list ap;
    va_start(ap, fmt);
    /* the reason a program exits non-zero is never silenced */
    log_v(o, level, level == LCAC_LOG_ERROR, fmt, ap);
    va_end(ap);
}

const lcac_fed_options *lcac_fed_options_of(const lcac_fed *f)
{
    return &f->opts;
}

/* ---- signals and stop ----------------------------------------------------- */

static void fed_on_signal(int sig)
{
    (void)sig;
    fed_stop_signalled = 1;
}

/* SA_RESETHAND: the first SIGINT/SIGTERM asks every federate of the process
 * to resign cleanly; a second one, if a federate hangs, kills the process. */
void lcac_fed_install_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = fed_on_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
}

int lcac_fed_should_stop(const lcac_fed *f)
{
    return fed_stop_signalled || (f && f->stop);
}

void lcac_fed_set_run_end(lcac_fed *f, long long tick)
{
    f->run_end_tick = tick;
}

long long lcac_fed_run_end(const lcac_fed *f)
{
    return f ? f->run_end_tick : -1;
}

/* ---- join and resign ------------------------------------------------------ */

/* Write this federate's status; logs a failure (the next heartbeat retries). */
void fed_write_status(lcac_fed *f)
{
    if (f->frames > 0 && (lcac_fed_monotonic_ns() - f->stats_ns >= FED_HEARTBEAT_NS ||
                          f->status.state != lcac_fom_RUNNING))
        fed_fill_period_stats(f);
    dds_return_t rc = dds_write(f->status_writer, &f->status);
    if (rc == DDS_RETCODE_OK && f->held_role[0]) {
        lcac_fom_FederateStatus held = f->status;
        memcpy(held.federate, f->held_name, sizeof held.federate);
        memcpy(held.role, f->held_role, sizeof held.role);
        rc = dds_write(f->status_writer, &held);
    }
    f->last_status_ns = lcac_fed_monotonic_ns();
    f->status_pending = 0;
    if (rc != DDS_RETCODE_OK)
        lcac_fed_log_at(f, LCAC_LOG_ERROR,
                        "status not published: dds_write: %s", dds_strretcode(rc));
}

/* The heartbeat: the status is written again at least once a second.  With
 * automatic liveliness Cyclone keeps the writer alive from its own threads;
 * with a manual kind the heartbeat also asserts it, three times per lease
 * when the lease is shorter than 3 s. */
static int configure_heartbeat(lcac_fed *f, char *err, size_t err_size)
{
    f->heartbeat_ns = FED_HEARTBEAT_NS;
    f->manual_liveliness = 0;
    dds_qos_t *q = dds_create_qos();
    if (!q) {
        lcac_fed_fail(err, err_size, "out of memory");
        return -1;
    }
    dds_return_t rc = dds_get_qos(f->status_writer, q);
    if (rc != DDS_RETCODE_OK) {
        dds_delete_qos(q);
        lcac_fed_fail(err, err_size, "dds_get_qos (status writer): %s", dds_strretcode(rc));
        return -1;
    }
    dds_liveliness_kind_t kind;
    dds_duration_t lease;
    if (dds_qget_liveliness(q, &kind, &lease)) {
        f->manual_liveliness = kind != DDS_LIVELINESS_AUTOMATIC;
        if (f->manual_liveliness && lease != DDS_INFINITY && lease > 0 && lease / 3 < f->heartbeat_ns)
            f->heartbeat_ns = lease / 3 > 0 ? lease / 3 : 1;
    }
    dds_delete_qos(q);
    return 0;
}

static dds_entity_t create_partitioned(lcac_fed *f, int publisher, char *err, size_t err_size)
{
    dds_qos_t *q = dds_create_qos();
    if (!q) {
        lcac_fed_fail(err, err_size, "out of memory");
        return DDS_RETCODE_OUT_OF_RESOURCES;
    }
    dds_qset_partition1(q, f->opts.exercise);
    dds_entity_t e = publisher ? dds_create_publisher(f->participant, q, NULL)
                               : dds_create_subscriber(f->participant, q, NULL);
    dds_delete_qos(q);
    if (e < 0)
        lcac_fed_fail(err, err_size, "%s in partition '%s': %s",
                 publisher ? "dds_create_publisher" : "dds_create_subscriber", f->opts.exercise,
                 dds_strretcode(e));
    return e;
}

static dds_entity_t create_topic_profile(lcac_fed *f, const dds_topic_descriptor_t *desc,
                                         const char *name, const char *profile, char *err,
                                         size_t err_size)
{
    dds_qos_t *q = lcac_qos_create(f->qos, profile, LCAC_QOS_TOPIC, err, err_size);
    if (!q)
        return DDS_RETCODE_BAD_PARAMETER;
    dds_entity_t t = dds_create_topic(f->participant, desc, name, q, NULL);
    dds_delete_qos(q);
    if (t < 0)
        lcac_fed_fail(err, err_size, "dds_create_topic '%s': %s", name, dds_strretcode(t));
    return t;
}

dds_entity_t fed_create_endpoint(lcac_fed *f, dds_entity_t topic, const char *profile,
                                    enum lcac_qos_entity kind, char *err, size_t err_size)
{
    dds_qos_t *q = lcac_qos_create(f->qos, profile, kind, err, err_size);
    if (!q)
        return DDS_RETCODE_BAD_PARAMETER;
    dds_entity_t e = kind == LCAC_QOS_WRITER ? dds_create_writer(f->publisher, topic, q, NULL)
                                             : dds_create_reader(f->subscriber, topic, q, NULL);
    dds_delete_qos(q);
    if (e < 0)
        lcac_fed_fail(err, err_size, "%s with profile '%s': %s",
                 kind == LCAC_QOS_WRITER ? "dds_create_writer" : "dds_create_reader", profile,
                 dds_strretcode(e));
    return e;
}

static void fed_free(lcac_fed *f)
{
    if (!f)
        return;
    if (f->participant > 0) {
        dds_return_t rc = dds_delete(f->participant);
        if (rc != DDS_RETCODE_OK)
            lcac_fed_log_at(f, LCAC_LOG_ERROR, "dds_delete (participant): %s", dds_strretcode(rc));
    }
    lcac_qos_library_free(f->qos);
    lcac_fed_cpu_latency_release(f->cpu_latency_fd);
    free(f);
}

static int join_entities(lcac_fed *f, char *err, size_t err_size)
{
    const lcac_fed_options *o = &f->opts;
    if (lcac_qos_library_load(o->qos_path, &f->qos, err, err_size) != 0) {
        f->qos = NULL;
        return -1;
    }
    dds_qos_t *pq = dds_create_qos();
    if (!pq) {
        lcac_fed_fail(err, err_size, "out of memory");
        return -1;
    }
    dds_qset_entity_name(pq, o->name); /* what DDS tools show for this participant */
    lcac_fed_ddslog_install(); /* before the participant: its first sample may be undecodable */
    lcac_fed_ddslog_level(o->log_level);
    f->participant = dds_create_participant((dds_domainid_t)o->domain_id, pq, NULL);
    dds_delete_qos(pq);
    if (f->participant < 0) {
        lcac_fed_fail(err, err_size, "dds_create_participant in domain %d: %s", o->domain_id,
                 dds_strretcode(f->participant));
        return -1;
    }
    if (dds_get_guid(f->participant, &f->self_guid) != DDS_RETCODE_OK) {
        lcac_fed_fail(err, err_size, "dds_get_guid of the participant failed");
        return -1;
    }
    if ((f->publisher = create_partitioned(f, 1, err, err_size)) < 0 ||
        (f->subscriber = create_partitioned(f, 0, err, err_size)) < 0)
        return -1;
    f->status_topic = create_topic_profile(f, &lcac_fom_FederateStatus_desc, LCAC_TOPIC_FEDERATE_STATUS,
                                           "lcac::status", err, err_size);
    if (f->status_topic < 0)
        return -1;
    f->status_writer = fed_create_endpoint(f, f->status_topic, "lcac::status", LCAC_QOS_WRITER, err, err_size);
    if (f->status_writer < 0)
        return -1;
    f->status_reader = fed_create_endpoint(f, f->status_topic, "lcac::status", LCAC_QOS_READER, err, err_size);
    if (f->status_reader < 0)
        return -1;
    f->control_topic = create_topic_profile(f, &lcac_fom_FederationControl_desc,
                                            LCAC_TOPIC_FEDERATION_CONTROL, "lcac::control", err, err_size);
    if (f->control_topic < 0)
        return -1;
    f->control_reader = fed_create_endpoint(f, f->control_topic, "lcac::control", LCAC_QOS_READER, err,
                                        err_size);
    if (f->control_reader < 0)
        return -1;
    return configure_heartbeat(f, err, err_size);
}

lcac_fed *lcac_fed_join(const lcac_fed_options *o, char *err, size_t err_size)
{
    if (!o || !o->name[0] || !o->role[0]) {
        lcac_fed_fail(err, err_size, "lcac_fed_join: the federate needs a name and a role");
        return NULL;
    }
    if (memchr(o->name, '\0', sizeof o->name) == NULL || memchr(o->role, '\0', sizeof o->role) == NULL ||
        memchr(o->exercise, '\0', sizeof o->exercise) == NULL) {
        lcac_fed_fail(err, err_size, "lcac_fed_join: name, role or exercise not terminated");
        return NULL;
    }
    if (!fed_exercise_ok(o->exercise)) {
        lcac_fed_fail(err, err_size,
                 "exercise '%s': must be a non-empty DDS partition name without '*', '?', '[', ']' or '\\'",
                 o->exercise);
        return NULL;
    }
    lcac_fed *f = calloc(1, sizeof *f);
    if (!f) {
        lcac_fed_fail(err, err_size, "out of memory");
        return NULL;
    }
    f->opts = *o;
    f->fom_hash = lcac_fom_hash();
    f->cpu_latency_fd = -1;
    f->run_end_tick = -1;
    char rt_warning[200] = "";
    /* before the participant: Cyclone's threads, made with it, inherit
     * the scheduling (fed_rt.h) */
    if ((o->rt_priority > 0 &&
         lcac_fed_rt_apply(o->rt_priority, err, err_size, rt_warning, sizeof rt_warning) != 0) ||
        (o->cpus[0] && lcac_fed_cpus_apply(o->cpus, err, err_size) != 0) ||
        (o->hold_cpu_latency &&
         (f->cpu_latency_fd = lcac_fed_cpu_latency_hold(o->cpu_latency_us, err, err_size)) < 0)) {
        fed_free(f);
        return NULL;
    }
    if (join_entities(f, err, err_size) != 0) {
        fed_free(f);
        return NULL;
    }
    fed_copy_bounded(f->status.federate, sizeof f->status.federate, o->name);
    fed_copy_bounded(f->status.role, sizeof f->status.role, o->role);
    f->status.state = lcac_fom_JOINING;
    f->status.tick = -1;
    f->status.fom_hash = f->fom_hash;
    f->status.terrain_hash = o->terrain_hash;
    f->status.first_late_tick = -1;
    dds_return_t rc = dds_write(f->status_writer, &f->status);
    if (rc != DDS_RETCODE_OK) {
        lcac_fed_fail(err, err_size, "publishing status JOINING: dds_write: %s", dds_strretcode(rc));
        fed_free(f);
        return NULL;
    }
    f->last_status_ns = lcac_fed_monotonic_ns();
    lcac_fed_log(f, "joined exercise '%s' in domain %d (object model 0x%016" PRIx64 ", terrain 0x%016" PRIx64
                 ", %s)",
                 o->exercise, o->domain_id, f->fom_hash, o->terrain_hash,
                 o->mode == LCAC_FED_REALTIME ? "real time" : "lockstep");
    /* the rest of what it runs with, for whoever reads a log at debug */
    lcac_fed_log_at(f, LCAC_LOG_DEBUG,
                    "craft %d..%d, scenario %s%s, input timeout %g s, QoS %s, saves in %s",
                    o->craft_id, o->craft_id + o->craft_count - 1, o->scenario,
                    o->duration_s > 0.0 ? " (--duration given)" : "", o->timeout_s,
                    o->qos_path[0] ? o->qos_path : "built-in", o->save_dir);
    if (o->rt_priority > 0)
        lcac_fed_log(f, "SCHED_FIFO priority %d%s%s", o->rt_priority, rt_warning[0] ? "; " : "",
                     rt_warning);
    if (o->cpus[0])
        lcac_fed_log(f, "on CPUs %s", o->cpus);
    if (o->hold_cpu_latency)
        lcac_fed_log(f, "CPU wake-up latency held at %d us (%s)", o->cpu_latency_us,
                     LCAC_FED_CPU_LATENCY_PATH);
    return f;
}

/* Publish RESIGNED (a federate that refused itself keeps REFUSED), then
 * delete everything.  Deleting a reliable writer lingers until its readers
 * have acknowledged what it wrote (Cyclone's WriterLingerDuration, 1 s by
 * default), so the resign reaches them before the writer goes. */
void lcac_fed_resign(lcac_fed *f)
{
    if (!f)
        return;
    if (f->status.state != lcac_fom_REFUSED) {
        f->status.state = lcac_fom_RESIGNED;
        fed_write_status(f);
    }
    for (size_t i = 0; i < f->nheld; i++)
        fed_control_refuse(f, &f->held[i].c, "from a participant not admitted to the exercise "
                                         "(no status came)");
    lcac_fed_log(f, "resigned");
    fed_free(f);
}

int lcac_fed_hold_role(lcac_fed *f, const char *role)
{
    if (!f || !role || !lcac_fed_admit_role_known(role))
        return -1;
    const int len = snprintf(f->held_name, sizeof f->held_name, "%s.%s", f->opts.name, role);
    if (len < 0 || (size_t)len >= sizeof f->held_name || strlen(role) >= sizeof f->held_role)
        return -1;
    memcpy(f->held_role, role, strlen(role) + 1);
    fed_write_status(f);
    return 0;
}

/* ---- entities for the federate's own topics ------------------------------ */

/* The status and control topics are the runtime's own, created with their
 * profiles' topic QoS; Cyclone refuses a second topic of the same name in
 * one participant with other QoS ("inconsistent policy"), so for those two
 * names the runtime's topic is handed out (it is deleted with the rest at
 * resign: the caller must not delete it). */
dds_entity_t lcac_fed_topic(lcac_fed *f, const dds_topic_descriptor_t *desc, const char *name)
{
    if (!f || !desc || !name)
        return DDS_RETCODE_BAD_PARAMETER;
    if (desc == &lcac_fom_FederateStatus_desc && strcmp(name, LCAC_TOPIC_FEDERATE_STATUS) == 0)
        return f->status_topic;
    if (desc == &lcac_fom_FederationControl_desc && strcmp(name, LCAC_TOPIC_FEDERATION_CONTROL) == 0)
        return f->control_topic;
    dds_entity_t t = dds_create_topic(f->participant, desc, name, NULL, NULL);
    if (t < 0)
        lcac_fed_log_at(f, LCAC_LOG_ERROR, "dds_create_topic '%s': %s", name, dds_strretcode(t));
    return t;
}

static dds_entity_t fed_endpoint(lcac_fed *f, dds_entity_t topic, const char *profile,
                                 enum lcac_qos_entity kind)
{
    if (!f || !profile)
        return DDS_RETCODE_BAD_PARAMETER;
    char err[256];
    err[0] = '\0';
    dds_entity_t e = fed_create_endpoint(f, topic, profile, kind, err, sizeof err);
    if (e < 0)
        lcac_fed_log_at(f, LCAC_LOG_ERROR, "%s", err);
    return e;
}

dds_entity_t lcac_fed_writer(lcac_fed *f, dds_entity_t topic, const char *profile)
{
    return fed_endpoint(f, topic, profile, LCAC_QOS_WRITER);
}

dds_entity_t lcac_fed_reader(lcac_fed *f, dds_entity_t topic, const char *profile)
{
    return fed_endpoint(f, topic, profile, LCAC_QOS_READER);
}

void lcac_fed_wait_acked(lcac_fed *f, dds_entity_t writer, double timeout_s)
{
    if (writer <= 0)
        return;
    const dds_return_t rc = dds_wait_for_acks(writer, (dds_duration_t)(timeout_s * 1e9));
    if (rc == DDS_RETCODE_OK)
        return;
    char topic[64];
    if (dds_get_name(dds_get_topic(writer), topic, sizeof topic) < 0)
        snprintf(topic, sizeof topic, "?");
    lcac_fed_log_at(f, LCAC_LOG_WARNING,
                    "%s: not all readers acknowledged within %.0f s (%s)", topic, timeout_s,
                    dds_strretcode(rc));
}

/* ---- status --------------------------------------------------------------- */

void lcac_fed_set_state(lcac_fed *f, lcac_fom_FederateState state, long long tick)
{
    if (!f)
        return;
    const int changed = state != f->status.state;
    if (changed)
        lcac_fed_log(f, "%s at tick %lld", fed_state_name(state), tick);
    f->status.state = state;
    f->status.tick = tick;
    /* A change of state goes out at once; a new tick alone at most every
     * 20 ms.  A status per frame from every federate was 7 of a lockstep
     * frame's 16 samples and, at 9 readers each, most of its deliveries
     * and wake-ups (tests/bench/README.md).  What reads the tick (the
     * launcher's progress, a rejoining federate's place, a stall report)
     * needs it within a fraction of a second, and a federate held up by a
     * missing input says where it is once the wait lasts 5 ms
     * (lcac_fed_waited), so a stopped federation's ticks are exact. */
    if (changed || lcac_fed_monotonic_ns() - f->last_status_ns >= FED_STATUS_TICK_NS)
        fed_write_status(f);
    else
        f->status_pending = 1;
}

void lcac_fed_waited(lcac_fed *f, double waited_s)
{
    if (f && f->status_pending && waited_s >= FED_STATUS_WAIT_S)
        fed_write_status(f);
}

void lcac_fed_flush_status(lcac_fed *f)
{
    if (f && f->status_pending)
        fed_write_status(f);
}

void lcac_fed_set_counters(lcac_fed *f, long long late_inputs, long long missed_deadlines,
                           long long rejected_samples)
{
    if (!f)
        return;
    f->status.late_inputs = late_inputs;
    f->status.missed_deadlines = missed_deadlines;
    f->status.rejected_samples =
        rejected_samples + f->control_rejected + f->status_rejected + f->peers_refused +
        lcac_fed_ddslog_undecodable();
}

long long lcac_fed_peers_refused(const lcac_fed *f)
{
    return f ? f->peers_refused : 0;
}

long long lcac_fed_status_rejected(const lcac_fed *f)
{
    return f ? f->status_rejected : 0;
}

void lcac_fed_set_idle(lcac_fed *f, void (*fn)(void *ctx), void *ctx)
{
    if (!f)
        return;
    f->idle = fn;
    f->idle_ctx = ctx;
}

void lcac_fed_idle(lcac_fed *f)
{
    if (f && f->idle)
        f->idle(f->idle_ctx);
}

void lcac_fed_note_late(lcac_fed *f, long long tick)
{
    if (f && f->status.first_late_tick < 0)
        f->status.first_late_tick = tick;
}

void lcac_fed_note_resumed(lcac_fed *f, double frozen_s)
{
    f->resumed_ns = lcac_fed_monotonic_ns();
    f->frozen_s += frozen_s;
}

double lcac_fed_frozen_s(const lcac_fed *f)
{
    return f ? f->frozen_s : 0.0;
}

int lcac_fed_frozen_lately(const lcac_fed *f)
{
    if (!f)
        return 0;
    return f->status.state == lcac_fom_FROZEN ||
           (f->resumed_ns > 0 && lcac_fed_monotonic_ns() - f->resumed_ns < FED_FREEZE_GRACE_NS);
}

void lcac_fed_note_commands(lcac_fed *f, long long freezes, long long resets)
{
    if (!f)
        return;
    f->status.freezes = freezes;
    f->status.resets = resets;
}

