/*
 * fed.h - the federate runtime every federate links: HLA's services on DDS.
 *
 *   federation execution   a DDS domain and a partition named after the
 *                          exercise, so several exercises share a network
 *   join / resign          the FederateStatus topic (status profile), its
 *                          writer's liveliness lease, a clean resign on
 *                          SIGINT or SIGTERM
 *   federate identity      the status carries the object model's hash and
 *                          the terrain database's; a newcomer whose hashes
 *                          differ, or whose role is held, is refused and
 *                          ignored (fed_admit.h), the exercise goes on
 *   synchronisation point  "all joined": wait until every role named is READY
 *   time                   logical ticks of 1/150 s; in real time, frames
 *                          released at absolute CLOCK_MONOTONIC times
 *
 * A federate is a library with a thin main, so a host process can run
 * several as threads: nothing here is global (the stop flag set by the
 * signal handler is the one process-wide thing, shared on purpose).
 */
#ifndef LCAC_FED_H
#define LCAC_FED_H

#include <stddef.h>
#include <stdint.h>

#include <dds/dds.h>

#include "fed_admit.h"
#include "fed_clock.h"
#include "fed_rt.h"
#include "lcac.h"
#include "lcac/log.h"
#include "qos.h"

#define LCAC_FED_NAME_LEN 48
/* The most craft one federate runs (--craft-count): the fleet benchmark's 300
 * with room; each craft costs its federates a ring per input (fed_input.h). */
#define LCAC_FED_MAX_CRAFT 1000
/* The longest run --duration gives (seconds): a day, lcac-sim's bound too. */
#define LCAC_FED_MAX_DURATION_S 86400

enum lcac_fed_mode { LCAC_FED_LOCKSTEP = 0, LCAC_FED_REALTIME = 1 };

/* What every federate is started with (lcac_fed_parse_args reads these). */
typedef struct lcac_fed_options {
    char name[LCAC_FED_NAME_LEN];      /* instance name, unique in the exercise; default: role */
    char role[LCAC_FED_NAME_LEN];      /* overland, motion, visual, media, ... */
    int domain_id;                      /* default 0 */
    char exercise[LCAC_FED_NAME_LEN];  /* the partition; default "lcac" */
    int craft_id;                       /* default 1: the first craft of the set */
    int craft_count;                    /* craft_id .. craft_id + craft_count - 1; default 1 */
    enum lcac_fed_mode mode;            /* default lockstep */
    char qos_path[256];                 /* default lcac_qos_default_path() */
    char scenario[256];                 /* built-in name or file; default "beach" */
    double timeout_s;                   /* lockstep: give up waiting for an input after this; default 30 */
    uint64_t terrain_hash;              /* set by federates that load a terrain database; 0 none */
    char save_dir[256];                 /* where SAVE writes and RESTORE reads; default lcac-saves */
    int rejoin;                         /* --rejoin: restarted mid-run, catch up (fed_rejoin.h) */
    int quiet;                          /* --quiet: no log at all */
    int log_level;                      /* an lcac_log_level: the lines logged; default info */
    double duration_s;                  /* --duration: the run's length, over the scenario's; 0 none */
    int rt_priority;                    /* 0: ordinary scheduling; 1..98: SCHED_FIFO (fed_rt.h) */
    int spin_us;                        /* real time: spin this long before a release; default 0 */
    char cpus[LCAC_FED_CPUS_LEN];       /* --cpus LIST (fed_rt.h); "" any CPU */
    int hold_cpu_latency;               /* --cpu-latency-us given: hold cpu_latency_us (fed_rt.h) */
    int cpu_latency_us;                 /* the CPUs' wake-up latency held while it runs */
} lcac_fed_options;

/*
 * Parse the common options (--name, --domain, --exercise, --craft, --craft-count,
 * --mode lockstep|realtime, --qos, --scenario, --duration, --timeout,
 * --rt-priority, --spin-us, --cpus, --cpu-latency-us, --quiet, --log-level,
 * --help) into o
 * for a federate of role; extra_usage is printed after the common help.
 * (--help and --version print and return 1.)
 * Returns 0 to run, 1 when --help was given (usage printed to stdout), -1
 * for a usage error (lcac_usage_error's message on stderr naming the
 * option; the program exits LCAC_EXIT_USAGE).
 * Uses getopt_long, whose state is global: not thread-safe, call it from
 * main before any federate thread starts; it resets getopt itself, so
 * several federates of one process may parse one after another.
 */
int lcac_fed_parse_args(int argc, char **argv, const char *role, const char *extra_usage,
                        lcac_fed_options *o);

typedef struct lcac_fed lcac_fed;

/*
 * Join the federation execution: participant in o->domain_id, publisher
 * and subscriber in partition o->exercise, the status writer and reader,
 * the control reader, the QoS library loaded.  Publishes status JOINING.
 * Returns NULL with a message in err (bad QoS file, DDS failure).
 */
lcac_fed *lcac_fed_join(const lcac_fed_options *o, char *err, size_t err_size);

/* Resign: status RESIGNED, then every entity deleted. */
void lcac_fed_resign(lcac_fed *f);

/* A topic, writer or reader on the federation's publisher or subscriber
 * with the QoS profile given by name ("lcac::state_30hz").  Negative DDS
 * return code on failure, with the message in the federate's log.  For
 * the status and control topics lcac_fed_topic returns the runtime's own
 * topic (one participant cannot hold two of a name with other QoS); all
 * are deleted by lcac_fed_resign. */
dds_entity_t lcac_fed_topic(lcac_fed *f, const dds_topic_descriptor_t *desc, const char *name);
dds_entity_t lcac_fed_writer(lcac_fed *f, dds_entity_t topic, const char *profile);

/* Wait (at most timeout_s) until every reader matched with writer has
 * acknowledged what it wrote, so that the last samples reach them before
 * the federate resigns; a wait cut short is logged with the topic.  A
 * writer <= 0 (one never made) is not waited on. */
void lcac_fed_wait_acked(lcac_fed *f, dds_entity_t writer, double timeout_s);
dds_entity_t lcac_fed_reader(lcac_fed *f, dds_entity_t topic, const char *profile);

/* This federate's status (state and the last completed tick): published
 * at once when the state changes; a new tick in the same state at most
 * every 20 ms, the newest one (else with lcac_fed_waited, or with the
 * heartbeat of lcac_fed_poll_peers), so a lockstep frame's tick is not a
 * sample to every peer. */
void lcac_fed_set_state(lcac_fed *f, lcac_fom_FederateState state, long long tick);

/* A wait for an input has lasted waited_s: from 5 ms on, a tick set and
 * not yet published goes out (a stopped federation's ticks are exact:
 * fed_rejoin.h reads them). */
void lcac_fed_waited(lcac_fed *f, double waited_s);

/* A tick set and not yet published goes out now (the recorder's, every few
 * frames: a lockstep federation waits for it, lcac_fed_wait_role_tick). */
void lcac_fed_flush_status(lcac_fed *f);

/* The counters carried by the status (late inputs, missed deadlines,
 * rejected samples), published with the next status write (a state change
 * or the heartbeat lcac_fed_poll_peers sends at least once a second). */
void lcac_fed_set_counters(lcac_fed *f, long long late_inputs, long long missed_deadlines,
                           long long rejected_samples);

/*
 * Read the others' status: admits or refuses each new participant
 * (fed_admit.h: a role of the federation, the same object model and
 * terrain database, a role not held already), logs each refusal once,
 * each join, resign and loss of liveliness ("'motion' (motion) joined",
 * "... lost liveliness"), and republishes this federate's status as a
 * heartbeat.  A refused peer is ignored: this federate goes on.  Call it
 * in the federate's loop; it does not block.  0, or -1 (with a message)
 * without a federate.
 */
int lcac_fed_poll_peers(lcac_fed *f, char *err, size_t err_size);

/* What this federate knows of the peer called name: its last published
 * state (an lcac_fom_FederateState), or -1 when it was never seen; *alive
 * (if not NULL) 1 while its status writer is alive.  A peer with alive 0
 * and state RESIGNED resigned; with alive 0 and any other state it lost
 * liveliness (or disposed its status without resigning). */
int lcac_fed_peer_state(const lcac_fed *f, const char *name, int *alive);

/* The tick in the peer's last status (-1 when never seen). */
long long lcac_fed_peer_tick(const lcac_fed *f, const char *name);

/* What this federate knows of its i-th peer (in the order first seen), for
 * a look over all of them (fed_rejoin.c): 0 with *out filled (the strings
 * point into the federate's table, valid until the next poll), or -1 when
 * there is no i-th peer. */
typedef struct lcac_fed_peer_view {
    const char *name, *role;
    int state;      /* an lcac_fom_FederateState */
    long long tick; /* of its last status */
    int alive;
} lcac_fed_peer_view;
int lcac_fed_peer_at(const lcac_fed *f, size_t i, lcac_fed_peer_view *out);

/* The range check every peer's status passes before any field is used:
 * both strings terminated and not empty, the state in the enum, tick and
 * first late tick >= -1, the counters >= 0, the period figures finite and
 * >= 0 (the hashes are compared, not range-checked).  0, or -1 with the
 * reason in *why (a static string). */
int lcac_fed_status_check(const lcac_fom_FederateStatus *s, const char **why);

/*
 * Whether a sample read on reader, written by writer (its sample info's
 * publication_handle), may be used: 1 when the writer belongs to this
 * federate or to an admitted peer whose role publishes topic
 * (fed_admit.h); else 0 with the reason in *why (a static string).  The
 * caller counts and logs the refusal.  Allocates only for a writer not
 * seen before.
 */
int lcac_fed_sample_admitted(lcac_fed *f, dds_entity_t reader, const char *topic,
                             dds_instance_handle_t writer, const char **why);

/* The same, with a third answer: LCAC_FED_UNKNOWN when the writer's
 * participant has sent no status yet (a federate just joining writes its
 * static data at once, and its status may come second).  The caller then
 * holds the sample (fed_hold.h) and asks again with
 * lcac_fed_participant_verdict, giving how long it has held it; past 2 s
 * the participant is refused like a peer.  *who is the participant. */
enum lcac_fed_verdict { LCAC_FED_REFUSED = 0, LCAC_FED_ADMITTED = 1, LCAC_FED_UNKNOWN = 2 };
enum lcac_fed_verdict lcac_fed_sample_verdict(lcac_fed *f, dds_entity_t reader, const char *topic,
                                              dds_instance_handle_t writer, dds_guid_t *who,
                                              const char **why);
enum lcac_fed_verdict lcac_fed_participant_verdict(lcac_fed *f, const dds_guid_t *who,
                                                  const char *topic, double held_s,
                                                  const char **why);

/* Hold role beside this federate's own: a second status of this
 * participant, named NAME.ROLE, in this federate's state, so that no
 * other participant can claim the role while this one is there (the
 * scenario holds "pilot" while its own timeline flies the craft).  0, or
 * -1 for a role the federation does not have or a name too long. */
int lcac_fed_hold_role(lcac_fed *f, const char *role);

/* Participants refused admission so far (fed_admit.h; also in this
 * federate's rejected_samples). */
long long lcac_fed_peers_refused(const lcac_fed *f);

/* Peers' status samples refused so far (also in this federate's
 * rejected_samples). */
long long lcac_fed_status_rejected(const lcac_fed *f);

/* Synchronisation point: wait until every role in roles[0..n) has a
 * federate READY or RUNNING (polling peers), at most timeout_s.  0, or -1
 * with a message listing the roles still missing (or the stop).  A peer
 * refused admission (fed_admit.h) never counts.  This federate's own
 * role counts when its own state is READY or RUNNING. */
int lcac_fed_wait_for_roles(lcac_fed *f, const char *const *roles, size_t n, double timeout_s,
                            char *err, size_t err_size);

/* Lockstep flow control: wait (polling peers every 0.2 ms) until every
 * peer of the role in READY or RUNNING, alive or lost without a resign
 * (stopped or starved past its lease), has published a tick of at least
 * min_tick, at most timeout_s.  0 when none is behind (or there is
 * none), 1 when one still is after timeout_s (*behind its tick), -1 with
 * a message when this federate is told to stop. */
int lcac_fed_wait_role_tick(lcac_fed *f, const char *role, long long min_tick, double timeout_s,
                            long long *behind, char *err, size_t err_size);


/* The synchronisation point "all joined": every role of the federation
 * READY or RUNNING, so that no federate starts a run another would miss
 * the start of.  lcac_fed_wait_for_roles over lcac_fed_roles; in a
 * replay's exercise a replay READY or RUNNING, which stands in for them
 * all (fed_roles.h). */
int lcac_fed_wait_all_joined(lcac_fed *f, double timeout_s, char *err, size_t err_size);

/* The next federation control command not yet returned, by serial (START,
 * FREEZE, RUN, RESET, SAVE, RESTORE, STOP): 1 with *cmd filled, or 0 when
 * there is none.  A command whose serial is not above the last returned is
 * dropped as a repeat.  Taking a STOP makes lcac_fed_should_stop true. */
int lcac_fed_next_control(lcac_fed *f, lcac_fom_FederationControl *cmd);

/* Take every pending control command: STOP ends the run (as
 * lcac_fed_next_control does); the others are logged and dropped (for a
 * federate that has no run to apply them to; the others use fed_run.h). */
void lcac_fed_drain_controls(lcac_fed *f);

/* The next request to the instructor (a FederationControl with serial < 0
 * and tick -1, from lcac-instructor), in arrival order: 1 with *req
 * filled, or 0.  Only the instructor (the scenario federate) acts on them. */
int lcac_fed_next_request(lcac_fed *f, lcac_fom_FederationControl *req);

/* Publish a control command or request (the control writer is made on
 * first use), then, when ack_timeout_s > 0, wait until every matched
 * reader has acknowledged it: a federate's inputs that follow it
 * causally then cannot reach that federate before the command.  0, or -1
 * with a message. */
int lcac_fed_publish_control(lcac_fed *f, const lcac_fom_FederationControl *c, double ack_timeout_s,
                             char *err, size_t err_size);

/* The control writer, made now if it is not yet: the writer, or -1 with
 * a message. */
dds_entity_t lcac_fed_open_control_writer(lcac_fed *f, char *err, size_t err_size);

/* The control writer (0 before the first lcac_fed_publish_control). */
dds_entity_t lcac_fed_control_writer(const lcac_fed *f);

/* Work to do while the federate waits for an input (a standby's
 * republishing, fed_standby.h): fn(ctx) is called by every wait of
 * fed_input about every 10 ms, and by lcac_fed_idle. */
void lcac_fed_set_idle(lcac_fed *f, void (*fn)(void *ctx), void *ctx);
void lcac_fed_idle(lcac_fed *f);

/* For the status: the tick of an input that came late (the first one is
 * kept), and the FREEZE and RESET commands applied so far. */
void lcac_fed_note_late(lcac_fed *f, long long tick);
void lcac_fed_note_commands(lcac_fed *f, long long freezes, long long resets);

/* A FREEZE is no missed deadline.  The run notes each RUN after a FREEZE
 * and how long it held (lcac_fed_note_resumed); the inputs count the
 * deadlines their readers miss while the federate is frozen, or within a
 * grace after the RUN (lcac_fed_frozen_lately), apart from the others
 * (fed_input.h); lcac_fed_frozen_s is the time frozen so far. */
void lcac_fed_note_resumed(lcac_fed *f, double frozen_s);
int lcac_fed_frozen_lately(const lcac_fed *f);
double lcac_fed_frozen_s(const lcac_fed *f);

/* Stop requested (SIGINT, SIGTERM, or a STOP command seen). */
int lcac_fed_should_stop(const lcac_fed *f);

/* The last tick of the run's course: set by the run (fed_run.h) at its
 * start and when RESET or RESTORE moves the course; -1 until then.  The
 * inputs refuse samples for ticks beyond it (fed_input.h). */
void lcac_fed_set_run_end(lcac_fed *f, long long tick);
long long lcac_fed_run_end(const lcac_fed *f);

/* Install the SIGINT/SIGTERM handlers that set the process's stop flag. */
void lcac_fed_install_signals(void);

/* The options the federate joined with. */
const lcac_fed_options *lcac_fed_options_of(const lcac_fed *f);

/* The federate's log on stderr: one line "TIME LEVEL [ROLE NAME] message"
 * (lcac/log.h) when level is at or above its --log-level, nothing with
 * --quiet.  lcac_fed_log logs at info.  f may be NULL ("[fed -]", info). */
void lcac_fed_log_at(const lcac_fed *f, enum lcac_log_level level, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
void lcac_fed_log(const lcac_fed *f, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* The same for a federate not joined (yet, or any more): its options
 * name it and give its level; for the thin mains' last word, so an error
 * here is written even with --quiet (it says why the program failed). */
void lcac_fed_log_options(const lcac_fed_options *o, enum lcac_log_level level, const char *fmt,
                          ...) __attribute__((format(printf, 3, 4)));

/* ---- errors --------------------------------------------------------------- */

/* The runtime's convention, and its federates' and launchers': a function
 * that fails returns -1 (or NULL) with its message in err[err_size].  This
 * prints the message there (nothing when err is NULL) and returns -1. */
int lcac_fed_fail(char *err, size_t err_size, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* ---- time ---------------------------------------------------------------- */

/* Commands apply at multiples of 45 ticks (0.3 s): a 30 Hz frame (5
 * ticks) and a whole cycle of the visual's three rows (3 x 3 ticks), so
 * that after a reset every federate's frames fall as they did from 0
 * (fed_run.h says how a run's commands are scheduled). */
#define LCAC_FED_COMMAND_GRID 45

/*
 * Real time: sleep until the absolute CLOCK_MONOTONIC time of tick (the
 * federation's epoch + tick / 150 s), recording the period error for the
 * statistics; with --spin-us US the sleep ends US early and the rest is
 * spun on the clock.  Lockstep: returns at once.
 */
void lcac_fed_release_tick(lcac_fed *f, long long tick);

/* The epoch: the CLOCK_MONOTONIC time of tick 0, agreed at START. */
void lcac_fed_set_epoch_ns(lcac_fed *f, int64_t epoch_ns);

/* The statistics of the releases (the status carries them too, refreshed
 * at least once a second).  The mean period leaves out the time frozen. */
typedef struct lcac_fed_period_stats {
    long long frames;
    double mean_period_s;
    double p50_error_s, p99_error_s, max_error_s; /* |release - schedule| */
} lcac_fed_period_stats;

void lcac_fed_period_stats_get(const lcac_fed *f, lcac_fed_period_stats *out);

#endif
