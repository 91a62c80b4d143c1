/*
 * fed.c - the federate runtime: HLA's services on DDS (fed.h).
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
 * Time (federates/README.md, the schedule): logical ticks of 1/150 s.  In
 * real time the federate releases each frame at the absolute CLOCK_MONOTONIC time
 * epoch + tick / 150 s (clock_nanosleep with TIMER_ABSTIME, so errors do not
 * accumulate) and records |release - schedule| of the last 4096 frames;
 * in lockstep lcac_fed_release_tick returns at once and the federate's
 * progress is paced by its inputs alone.
 *
 * Threads: one lcac_fed is used by one thread; several lcac_fed in one
 * process (federates hosted as threads) share nothing but the stop flag
 * set by SIGINT/SIGTERM, which is the one global here.  lcac_fed_parse_args
 * uses getopt_long and therefore getopt's global state: it is not
 * thread-safe and must be called before the federate threads start (it
 * resets getopt itself, so several federates may parse one after another).
 */
#include "fed.h"

#include <errno.h>
#include <getopt.h>
#include <inttypes.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fed_admit.h"
#include "fom_checks.h"
#include "fed_rt.h"
#include "fed_rejoin.h"
#include "fed_run.h"
#include "fom.h"

#define FED_MAX_PEERS 64           /* admitted peers tracked (a role's claims bound them) */
#define FED_MAX_REFUSED 64         /* refused participants remembered, each logged once */
#define FED_WRITERS_REFRESH_NS INT64_C(5000000) /* the matched writers learnt this often */
#define FED_TAKE_BATCH 32          /* samples per dds_take */
#define FED_TAKE_ROUNDS 64         /* dds_take calls per poll, at most */
#define FED_CONTROL_QUEUE 32       /* control commands held, not yet returned */
#define FED_ADMIT_GRACE_NS INT64_C(2000000000) /* a sample waits this long for its writer's
                                                  status (fed_hold.h) */
#define FED_STATS_FRAMES 4096      /* release errors kept for the statistics */
#define FED_HEARTBEAT_NS INT64_C(1000000000) /* status republished at least this often */
#define FED_STATUS_TICK_NS INT64_C(20000000) /* a new tick alone goes out at most this often... */
#define FED_STATUS_WAIT_S 0.005              /* ...or once a wait for an input lasts this long */
#define FED_WAIT_SLEEP_NS 10000000L          /* lcac_fed_wait_for_roles' poll period */
#define FED_ROLE_TICK_SLEEP_NS 200000L       /* lcac_fed_wait_role_tick's poll period */
#define FED_NS_PER_S INT64_C(1000000000)

/* The process-wide stop flag: set by the SIGINT/SIGTERM handler, read by
 * every federate of the process.  The only global of the runtime. */
static volatile sig_atomic_t fed_stop_signalled = 0;

/* A control sample whose writer's status has not come yet. */
typedef struct fed_held_control {
    lcac_fom_FederationControl c;
    dds_guid_t who;
    int64_t since_ns; /* CLOCK_MONOTONIC when it was taken */
} fed_held_control;

typedef struct fed_peer {
    char name[sizeof(((lcac_fom_FederateStatus *)0)->federate)];
    char role[sizeof(((lcac_fom_FederateStatus *)0)->role)];
    lcac_fom_FederateState state;
    long long tick;
    dds_instance_handle_t instance;  /* the status instance on our reader */
    dds_instance_handle_t writer;    /* publication handle of its last sample */
    int alive;                       /* its writer is alive */
    int lost;                        /* gone without resigning */
    int returned;                    /* back after a loss, not yet RUNNING again (fed_rejoin.h) */
    dds_guid_t participant;          /* the participant its status came from */
} fed_peer;

struct lcac_fed {
    lcac_fed_options opts;
    lcac_qos_library *qos;
    uint64_t fom_hash;

    dds_entity_t participant, publisher, subscriber;
    dds_entity_t status_topic, status_writer, status_reader;
    dds_entity_t control_topic, control_reader;
    dds_entity_t control_writer;     /* made by the first lcac_fed_publish_control */

    lcac_fom_FederateStatus status;  /* what this federate publishes */
    int64_t last_status_ns;          /* CLOCK_MONOTONIC of the last status write */
    int64_t heartbeat_ns;            /* republish period */
    int status_pending;              /* a new tick set, not yet written (lcac_fed_set_state) */
    int manual_liveliness;           /* status writer's liveliness is MANUAL_*: assert it */

    fed_peer peers[FED_MAX_PEERS];
    size_t npeers;
    int table_full_logged;
    dds_guid_t self_guid;            /* this federate's participant */
    dds_guid_t refused[FED_MAX_REFUSED]; /* participants refused admission (a ring) */
    size_t nrefused;
    long long peers_refused;         /* participants refused admission so far */
    lcac_fed_writer_cache writers;   /* writers' participants (fed_admit.h) */
    int64_t writers_refreshed_ns;    /* the status and control writers last learnt */

    lcac_fom_FederationControl control[FED_CONTROL_QUEUE]; /* sorted by serial */
    size_t ncontrol;
    int have_serial;
    int32_t last_serial;             /* the last serial returned */
    int stop;                        /* a STOP command was seen */
    char held_role[sizeof(((lcac_fom_FederateStatus *)0)->role)]; /* held beside our own; "" none */
    char held_name[sizeof(((lcac_fom_FederateStatus *)0)->federate)]; /* NAME.ROLE */
    int have_command_tick;           /* a command other than STOP was queued */
    long long last_command_tick;     /* its tick: a later command may not go back */
    int cpu_latency_fd;              /* holds --cpu-latency-us (fed_rt.h); -1 none */
    long long control_rejected;      /* control samples refused (control_ok, not the owner's) */
    fed_held_control held[FED_CONTROL_QUEUE]; /* waiting for their writer's status */
    size_t nheld;
    long long status_rejected;       /* peers' status samples refused (lcac_fed_status_check) */
    unsigned status_reasons_logged;  /* a bit per reason: each logged once */
    lcac_fom_FederationControl request[FED_CONTROL_QUEUE]; /* requests (serial < 0), in arrival order */
    size_t nrequest;
    int32_t seen_request[FED_CONTROL_QUEUE]; /* serials of requests already queued (a ring) */
    size_t nseen_request;
    int64_t stats_ns;                /* CLOCK_MONOTONIC of the last period statistics */
    void (*idle)(void *);            /* called while the federate waits (lcac_fed_set_idle) */
    void *idle_ctx;

    /* dds_take buffers, here so that a poll neither allocates nor uses much stack */
    lcac_fom_FederateStatus status_buf[FED_TAKE_BATCH];
    lcac_fom_FederationControl control_buf[FED_TAKE_BATCH];
    /* each reader its own: taking the statuses while the control samples
     * are checked (a writer not yet known) must not overwrite them */
    void *status_ptrs[FED_TAKE_BATCH], *control_ptrs[FED_TAKE_BATCH];
    dds_sample_info_t status_infos[FED_TAKE_BATCH], control_infos[FED_TAKE_BATCH];

    /* time */
    int epoch_set;
    int64_t epoch_ns;
    long long frames;
    int64_t first_release_ns, last_release_ns;
    int64_t epoch_shift_ns;          /* the epoch's moves after the first release (freezes) */
    int64_t error_ns[FED_STATS_FRAMES];
};

/* ---- small helpers -------------------------------------------------------- */

static int64_t mono_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * FED_NS_PER_S + ts.tv_nsec;
}

/* tick / 150 s in ns, exact to the nanosecond and without overflow for any
 * tick a run can reach (the product tick * 1e9 would overflow at 2 years). */
static int64_t tick_ns(long long tick)
{
    return (int64_t)(tick / LCAC_FED_TICKS_PER_S) * FED_NS_PER_S +
           (int64_t)(tick % LCAC_FED_TICKS_PER_S) * FED_NS_PER_S / LCAC_FED_TICKS_PER_S;
}

static void fail_msg(char *err, size_t err_size, const char *fmt, ...)
{
    if (!err || err_size == 0)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, err_size, fmt, ap);
    va_end(ap);
}

/* Copy src into dst[size] if it fits; -1 (dst untouched) if it does not. */
static int copy_bounded(char *dst, size_t size, const char *src)
{
    size_t n = strlen(src);
    if (n >= size)
        return -1;
    memcpy(dst, src, n + 1);
    return 0;
}

static const char *state_name(int s)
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
static int state_is_leaving(lcac_fom_FederateState s)
{
    return s == lcac_fom_RESIGNED || s == lcac_fom_REFUSED;
}

/* ---- log ------------------------------------------------------------------ */

/* One line "[role name] message" on stderr, written with one stdio call so
 * that federates running as threads do not interleave within a line. */
void lcac_fed_log(const lcac_fed *f, const char *fmt, ...)
{
    if (f && f->opts.quiet)
        return;
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    fprintf(stderr, "[%s %s] %s\n", f ? f->opts.role : "fed", f ? f->opts.name : "-", msg);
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

/* ---- options -------------------------------------------------------------- */

static void print_usage(FILE *out, const char *prog, const char *role, const char *extra_usage)
{
    fprintf(out,
            "Usage: %s [options]\n"
            "The %s federate of the LCAC overland federation.\n"
            "\n"
            "Common options:\n"
            "  -n, --name NAME         instance name, unique in the exercise (default: %s)\n"
            "  -d, --domain ID         DDS domain id, 0..232 (default: 0)\n"
            "  -e, --exercise NAME     the federation execution: the DDS partition (default: lcac)\n"
            "  -c, --craft ID          craft id, >= 0 (default: 1)\n"
            "  -N, --craft-count N     run the craft ID .. ID + N - 1, 1..%d (default: 1)\n"
            "  -m, --mode MODE         lockstep or realtime (default: lockstep)\n"
            "  -Q, --qos FILE          QoS profile file (default: %s)\n"
            "  -s, --scenario NAME     built-in scenario or scenario file (default: beach)\n"
            "  -t, --timeout SECONDS   lockstep: give up waiting for an input after this (default: 30)\n"
            "  -S, --save-dir DIR      where the instructor's SAVE writes and RESTORE reads\n"
            "                          (default: lcac-saves)\n"
            "      --rt-priority N     SCHED_FIFO at priority N (1..%d) and memory locked\n"
            "                          (needs root or CAP_SYS_NICE; default: ordinary)\n"
            "      --spin-us US        real time: spin the last US microseconds (0..%d) before\n"
            "                          each release instead of sleeping them (default: 0)\n"
            "      --cpus LIST         run on these CPUs only, as taskset lists them: 1, 0-3,\n"
            "                          0,2-3 (default: any)\n"
            "      --cpu-latency-us US hold the CPUs' wake-up latency at US microseconds\n"
            "                          (0..%d; 0: idle CPUs poll, not halt) while running\n"
            "                          (Linux PM QoS, %s; needs root; default: none)\n"
            "  -R, --rejoin            restarted in the middle of a lockstep run: skip START's\n"
            "                          handshake and catch up from the peers (media, visual)\n"
            "  -q, --quiet             no log on stderr\n"
            "  -h, --help              this help\n",
            prog, role, role, LCAC_FED_MAX_CRAFT, lcac_qos_default_path(),
            LCAC_FED_RT_PRIORITY_MAX, LCAC_FED_SPIN_US_MAX, LCAC_FED_CPU_LATENCY_US_MAX,
            LCAC_FED_CPU_LATENCY_PATH);
    if (extra_usage && extra_usage[0]) {
        fprintf(out, "\n%s", extra_usage);
        if (extra_usage[strlen(extra_usage) - 1] != '\n')
            fputc('\n', out);
    }
}

static void usage_error(const char *prog, const char *fmt, ...)
{
    char msg[400];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    fprintf(stderr, "%s: %s (try --help)\n", prog, msg);
}

/* getopt values of the long options that have no short one */
#define OPT_RT_PRIORITY 1000
#define OPT_SPIN_US 1001
#define OPT_CPUS 1002
#define OPT_CPU_LATENCY_US 1003

static int parse_long(const char *s, long lo, long hi, long *out)
{
    char *end;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (errno || end == s || *end != '\0' || v < lo || v > hi)
        return -1;
    *out = v;
    return 0;
}

/* A DDS partition name with '*' or '?' is a pattern that would match other
 * exercises; the exercise name must be a plain name. */
static int exercise_ok(const char *s)
{
    return s[0] != '\0' && strpbrk(s, "*?[]\\") == NULL;
}

static void options_default(lcac_fed_options *o, const char *role)
{
    memset(o, 0, sizeof *o);
    copy_bounded(o->role, sizeof o->role, role);
    copy_bounded(o->name, sizeof o->name, role);
    o->domain_id = 0;
    copy_bounded(o->exercise, sizeof o->exercise, "lcac");
    o->craft_id = 1;
    o->craft_count = 1;
    o->mode = LCAC_FED_LOCKSTEP;
    const char *qp = lcac_qos_default_path();
    if (!qp || copy_bounded(o->qos_path, sizeof o->qos_path, qp) != 0)
        o->qos_path[0] = '\0';
    copy_bounded(o->scenario, sizeof o->scenario, "beach");
    o->timeout_s = 30.0;
    copy_bounded(o->save_dir, sizeof o->save_dir, "lcac-saves");
    o->terrain_hash = 0;
    o->quiet = 0;
}

/* The message for what getopt_long refused: a missing value (':') or an
 * option it does not know ('?'), named as the user typed it.  typed is
 * the argument being parsed, optopt getopt's: the short option letter, or
 * for a long option the val of a known one given a value it does not take. */
static void option_error(const char *prog, const struct option *longopts, int c, const char *typed,
                         int opt)
{
    if (!typed || typed[0] != '-' || typed[1] == '\0') {
        usage_error(prog, "bad option '%s'", typed ? typed : "");
        return;
    }
    if (typed[1] != '-') { /* short options, maybe grouped: "-qx" */
        if (c == ':')
            usage_error(prog, "option '-%c' needs a value", opt);
        else
            usage_error(prog, "unknown option '-%c'", opt);
        return;
    }
    if (c == ':') {
        usage_error(prog, "option '%s' needs a value", typed);
        return;
    }
    /* "--name[=value]": which long options start with name? */
    const char *name = typed + 2;
    size_t len = strcspn(name, "=");
    int matches = 0;
    const struct option *match = NULL;
    for (const struct option *lo = longopts; lo->name; lo++) {
        if (strncmp(lo->name, name, len) == 0) {
            if (strlen(lo->name) == len) { /* exact */
                matches = 1;
                match = lo;
                break;
            }
            matches++;
            match = lo;
        }
    }
    if (matches == 1 && match->has_arg == no_argument && name[len] == '=')
        usage_error(prog, "option '--%s' takes no value, got '%s'", match->name, typed);
    else if (matches > 1)
        usage_error(prog, "ambiguous option '%s'", typed);
    else
        usage_error(prog, "unknown option '%s'", typed);
}

/*
 * getopt_long over the common options.  Not thread-safe (getopt's state is
 * global): call it from main before any federate thread starts.  optind is
 * reset to 0 on glibc (a full re-initialisation, also of the position inside
 * a group of short options left by an earlier parse that stopped with an
 * error) and to 1 elsewhere, so that several federates may parse one after
 * another in one process.  "+" stops at the first non-option (no permuting
 * of the caller's argv); ":" lets us word the messages ourselves.
 */
int lcac_fed_parse_args(int argc, char **argv, const char *role, const char *extra_usage,
                        lcac_fed_options *o)
{
    static const struct option longopts[] = {
        {"name", required_argument, NULL, 'n'},   {"domain", required_argument, NULL, 'd'},
        {"exercise", required_argument, NULL, 'e'}, {"craft", required_argument, NULL, 'c'},
        {"craft-count", required_argument, NULL, 'N'},
        {"mode", required_argument, NULL, 'm'},   {"qos", required_argument, NULL, 'Q'},
        {"scenario", required_argument, NULL, 's'}, {"timeout", required_argument, NULL, 't'},
        {"quiet", no_argument, NULL, 'q'},        {"help", no_argument, NULL, 'h'},
        {"save-dir", required_argument, NULL, 'S'}, {"rejoin", no_argument, NULL, 'R'},
        {"rt-priority", required_argument, NULL, OPT_RT_PRIORITY},
        {"spin-us", required_argument, NULL, OPT_SPIN_US},
        {"cpus", required_argument, NULL, OPT_CPUS},
        {"cpu-latency-us", required_argument, NULL, OPT_CPU_LATENCY_US},
        {NULL, 0, NULL, 0}};
    const char *prog = (argc > 0 && argv && argv[0]) ? argv[0] : "lcac-federate";
    if (!o)
        return -1;
    if (!role || !role[0] || strlen(role) >= LCAC_FED_NAME_LEN) {
        usage_error(prog, "the federate's role must be 1 to %d characters", LCAC_FED_NAME_LEN - 1);
        return -1;
    }
    options_default(o, role);
    if (argc <= 1 || !argv)
        return 0;

#ifdef __GLIBC__
    optind = 0;
#else
    optind = 1;
#endif
    opterr = 0;
    int c, longindex;
    for (;;) {
        longindex = -1;
        int at = optind ? optind : 1; /* where the option about to be parsed starts */
        c = getopt_long(argc, argv, "+:n:d:e:c:N:m:Q:s:t:S:Rqh", longopts, &longindex);
        if (c == -1)
            break;
        const char *optname = longindex >= 0 ? longopts[longindex].name : NULL;
        char shortname[3] = {'-', (char)c, '\0'};
        /* "--name" or "-n", as typed */
        char label[64];
        if (optname)
            snprintf(label, sizeof label, "--%s", optname);
        else
            snprintf(label, sizeof label, "%s", shortname);
        long v;
        switch (c) {
        case 'n':
            if (!optarg[0] || copy_bounded(o->name, sizeof o->name, optarg) != 0) {
                usage_error(prog, "%s: the instance name must be 1 to %d characters, got '%s'", label,
                            LCAC_FED_NAME_LEN - 1, optarg);
                return -1;
            }
            break;
        case 'd':
            /* RTPS maps the domain id to UDP ports 7400 + 250 * id + ...: 232 is the last that fits */
            if (parse_long(optarg, 0, 232, &v) != 0) {
                usage_error(prog, "%s: the domain id must be an integer 0..232, got '%s'", label, optarg);
                return -1;
            }
            o->domain_id = (int)v;
            break;
        case 'e':
            if (!exercise_ok(optarg) || copy_bounded(o->exercise, sizeof o->exercise, optarg) != 0) {
                usage_error(prog,
                            "%s: the exercise name must be 1 to %d characters without '*', '?', "
                            "'[', ']' or '\\' (it is a DDS partition), got '%s'",
                            label, LCAC_FED_NAME_LEN - 1, optarg);
                return -1;
            }
            break;
        case 'c':
            if (parse_long(optarg, 0, INT32_MAX, &v) != 0) {
                usage_error(prog, "%s: the craft id must be an integer >= 0, got '%s'", label, optarg);
                return -1;
            }
            o->craft_id = (int)v;
            break;
        case 'N':
            if (parse_long(optarg, 1, LCAC_FED_MAX_CRAFT, &v) != 0) {
                usage_error(prog, "%s: the craft count must be an integer 1..%d, got '%s'", label,
                            LCAC_FED_MAX_CRAFT, optarg);
                return -1;
            }
            o->craft_count = (int)v;
            break;
        case 'm':
            if (strcmp(optarg, "lockstep") == 0)
                o->mode = LCAC_FED_LOCKSTEP;
            else if (strcmp(optarg, "realtime") == 0)
                o->mode = LCAC_FED_REALTIME;
            else {
                usage_error(prog, "%s: the mode must be 'lockstep' or 'realtime', got '%s'", label, optarg);
                return -1;
            }
            break;
        case 'S':
            if (!optarg[0] || copy_bounded(o->save_dir, sizeof o->save_dir, optarg) != 0) {
                usage_error(prog, "%s: the save folder must be 1 to %zu characters", label,
                            sizeof o->save_dir - 1);
                return -1;
            }
            break;
        case 'Q':
            if (!optarg[0] || copy_bounded(o->qos_path, sizeof o->qos_path, optarg) != 0) {
                usage_error(prog, "%s: the QoS file name must be 1 to %zu characters", label,
                            sizeof o->qos_path - 1);
                return -1;
            }
            break;
        case 's':
            if (!optarg[0] || copy_bounded(o->scenario, sizeof o->scenario, optarg) != 0) {
                usage_error(prog, "%s: the scenario must be 1 to %zu characters", label,
                            sizeof o->scenario - 1);
                return -1;
            }
            break;
        case 't': {
            char *end;
            errno = 0;
            double t = strtod(optarg, &end);
            if (errno || end == optarg || *end != '\0' || !(t > 0.0) || !isfinite(t)) {
                usage_error(prog, "%s: the timeout must be a number of seconds > 0, got '%s'", label,
                            optarg);
                return -1;
            }
            o->timeout_s = t;
            break;
        }
        case OPT_RT_PRIORITY:
            if (parse_long(optarg, 1, LCAC_FED_RT_PRIORITY_MAX, &v) != 0) {
                usage_error(prog, "%s: the priority must be an integer 1..%d, got '%s'", label,
                            LCAC_FED_RT_PRIORITY_MAX, optarg);
                return -1;
            }
            o->rt_priority = (int)v;
            break;
        case OPT_SPIN_US:
            if (parse_long(optarg, 0, LCAC_FED_SPIN_US_MAX, &v) != 0) {
                usage_error(prog, "%s: the spin must be an integer 0..%d microseconds, got '%s'",
                            label, LCAC_FED_SPIN_US_MAX, optarg);
                return -1;
            }
            o->spin_us = (int)v;
            break;
        case OPT_CPUS: {
            char why[160];
            if (lcac_fed_cpus_check(optarg, why, sizeof why) != 0) {
                usage_error(prog, "%s: %s", label, why);
                return -1;
            }
            if (copy_bounded(o->cpus, sizeof o->cpus, optarg) != 0) {
                usage_error(prog, "%s: the CPU list must be under %zu characters", label,
                            sizeof o->cpus);
                return -1;
            }
            break;
        }
        case OPT_CPU_LATENCY_US:
            if (parse_long(optarg, 0, LCAC_FED_CPU_LATENCY_US_MAX, &v) != 0) {
                usage_error(prog, "%s: the CPU latency must be an integer 0..%d microseconds, "
                            "got '%s'", label, LCAC_FED_CPU_LATENCY_US_MAX, optarg);
                return -1;
            }
            o->cpu_latency_us = (int)v;
            o->hold_cpu_latency = 1;
            break;
        case 'R':
            o->rejoin = 1;
            break;
        case 'q':
            o->quiet = 1;
            break;
        case 'h':
            print_usage(stdout, prog, role, extra_usage);
            return 1;
        case ':':
        case '?':
        default:
            option_error(prog, longopts, c, at < argc ? argv[at] : NULL, optopt);
            return -1;
        }
    }
    if (optind < argc) {
        usage_error(prog, "unexpected argument '%s'", argv[optind]);
        return -1;
    }
    if ((long long)o->craft_id + o->craft_count - 1 > INT32_MAX) {
        usage_error(prog, "--craft %d with --craft-count %d: the last craft id is beyond %ld",
                    o->craft_id, o->craft_count, (long)INT32_MAX);
        return -1;
    }
    if (o->rejoin && o->craft_count > 1) {
        usage_error(prog, "--rejoin runs one craft: not with --craft-count %d", o->craft_count);
        return -1;
    }
    char why[300];
    if (o->rejoin && lcac_fed_rejoin_refused(o, why, sizeof why)) {
        usage_error(prog, "--rejoin: %s", why);
        return -1;
    }
    return 0;
}

/* ---- join and resign ------------------------------------------------------ */

/* Write this federate's status; logs a failure (the next heartbeat retries). */
static void fill_period_stats(lcac_fed *f);

static void write_status(lcac_fed *f)
{
    if (f->frames > 0 && (mono_ns() - f->stats_ns >= FED_HEARTBEAT_NS ||
                          f->status.state != lcac_fom_RUNNING))
        fill_period_stats(f);
    dds_return_t rc = dds_write(f->status_writer, &f->status);
    if (rc == DDS_RETCODE_OK && f->held_role[0]) {
        lcac_fom_FederateStatus held = f->status;
        memcpy(held.federate, f->held_name, sizeof held.federate);
        memcpy(held.role, f->held_role, sizeof held.role);
        rc = dds_write(f->status_writer, &held);
    }
    f->last_status_ns = mono_ns();
    f->status_pending = 0;
    if (rc != DDS_RETCODE_OK)
        lcac_fed_log(f, "status not published: dds_write: %s", dds_strretcode(rc));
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
        fail_msg(err, err_size, "out of memory");
        return -1;
    }
    dds_return_t rc = dds_get_qos(f->status_writer, q);
    if (rc != DDS_RETCODE_OK) {
        dds_delete_qos(q);
        fail_msg(err, err_size, "dds_get_qos (status writer): %s", dds_strretcode(rc));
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
        fail_msg(err, err_size, "out of memory");
        return DDS_RETCODE_OUT_OF_RESOURCES;
    }
    dds_qset_partition1(q, f->opts.exercise);
    dds_entity_t e = publisher ? dds_create_publisher(f->participant, q, NULL)
                               : dds_create_subscriber(f->participant, q, NULL);
    dds_delete_qos(q);
    if (e < 0)
        fail_msg(err, err_size, "%s in partition '%s': %s",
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
        fail_msg(err, err_size, "dds_create_topic '%s': %s", name, dds_strretcode(t));
    return t;
}

static dds_entity_t create_endpoint(lcac_fed *f, dds_entity_t topic, const char *profile,
                                    enum lcac_qos_entity kind, char *err, size_t err_size)
{
    dds_qos_t *q = lcac_qos_create(f->qos, profile, kind, err, err_size);
    if (!q)
        return DDS_RETCODE_BAD_PARAMETER;
    dds_entity_t e = kind == LCAC_QOS_WRITER ? dds_create_writer(f->publisher, topic, q, NULL)
                                             : dds_create_reader(f->subscriber, topic, q, NULL);
    dds_delete_qos(q);
    if (e < 0)
        fail_msg(err, err_size, "%s with profile '%s': %s",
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
            lcac_fed_log(f, "dds_delete (participant): %s", dds_strretcode(rc));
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
        fail_msg(err, err_size, "out of memory");
        return -1;
    }
    dds_qset_entity_name(pq, o->name); /* what DDS tools show for this participant */
    f->participant = dds_create_participant((dds_domainid_t)o->domain_id, pq, NULL);
    dds_delete_qos(pq);
    if (f->participant < 0) {
        fail_msg(err, err_size, "dds_create_participant in domain %d: %s", o->domain_id,
                 dds_strretcode(f->participant));
        return -1;
    }
    if (dds_get_guid(f->participant, &f->self_guid) != DDS_RETCODE_OK) {
        fail_msg(err, err_size, "dds_get_guid of the participant failed");
        return -1;
    }
    if ((f->publisher = create_partitioned(f, 1, err, err_size)) < 0 ||
        (f->subscriber = create_partitioned(f, 0, err, err_size)) < 0)
        return -1;
    f->status_topic = create_topic_profile(f, &lcac_fom_FederateStatus_desc, LCAC_TOPIC_FEDERATE_STATUS,
                                           "lcac::status", err, err_size);
    if (f->status_topic < 0)
        return -1;
    f->status_writer = create_endpoint(f, f->status_topic, "lcac::status", LCAC_QOS_WRITER, err, err_size);
    if (f->status_writer < 0)
        return -1;
    f->status_reader = create_endpoint(f, f->status_topic, "lcac::status", LCAC_QOS_READER, err, err_size);
    if (f->status_reader < 0)
        return -1;
    f->control_topic = create_topic_profile(f, &lcac_fom_FederationControl_desc,
                                            LCAC_TOPIC_FEDERATION_CONTROL, "lcac::control", err, err_size);
    if (f->control_topic < 0)
        return -1;
    f->control_reader = create_endpoint(f, f->control_topic, "lcac::control", LCAC_QOS_READER, err,
                                        err_size);
    if (f->control_reader < 0)
        return -1;
    return configure_heartbeat(f, err, err_size);
}

lcac_fed *lcac_fed_join(const lcac_fed_options *o, char *err, size_t err_size)
{
    if (!o || !o->name[0] || !o->role[0]) {
        fail_msg(err, err_size, "lcac_fed_join: the federate needs a name and a role");
        return NULL;
    }
    if (memchr(o->name, '\0', sizeof o->name) == NULL || memchr(o->role, '\0', sizeof o->role) == NULL ||
        memchr(o->exercise, '\0', sizeof o->exercise) == NULL) {
        fail_msg(err, err_size, "lcac_fed_join: name, role or exercise not terminated");
        return NULL;
    }
    if (!exercise_ok(o->exercise)) {
        fail_msg(err, err_size,
                 "exercise '%s': must be a non-empty DDS partition name without '*', '?', '[', ']' or '\\'",
                 o->exercise);
        return NULL;
    }
    lcac_fed *f = calloc(1, sizeof *f);
    if (!f) {
        fail_msg(err, err_size, "out of memory");
        return NULL;
    }
    f->opts = *o;
    f->fom_hash = lcac_fom_hash();
    f->cpu_latency_fd = -1;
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
    copy_bounded(f->status.federate, sizeof f->status.federate, o->name);
    copy_bounded(f->status.role, sizeof f->status.role, o->role);
    f->status.state = lcac_fom_JOINING;
    f->status.tick = -1;
    f->status.fom_hash = f->fom_hash;
    f->status.terrain_hash = o->terrain_hash;
    f->status.first_late_tick = -1;
    dds_return_t rc = dds_write(f->status_writer, &f->status);
    if (rc != DDS_RETCODE_OK) {
        fail_msg(err, err_size, "publishing status JOINING: dds_write: %s", dds_strretcode(rc));
        fed_free(f);
        return NULL;
    }
    f->last_status_ns = mono_ns();
    lcac_fed_log(f, "joined exercise '%s' in domain %d (object model 0x%016" PRIx64 ", terrain 0x%016" PRIx64
                 ", %s)",
                 o->exercise, o->domain_id, f->fom_hash, o->terrain_hash,
                 o->mode == LCAC_FED_REALTIME ? "real time" : "lockstep");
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

static void control_refuse(lcac_fed *f, const lcac_fom_FederationControl *c, const char *why);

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
        write_status(f);
    }
    for (size_t i = 0; i < f->nheld; i++)
        control_refuse(f, &f->held[i].c, "from a participant not admitted to the exercise "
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
    write_status(f);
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
        lcac_fed_log(f, "dds_create_topic '%s': %s", name, dds_strretcode(t));
    return t;
}

static dds_entity_t fed_endpoint(lcac_fed *f, dds_entity_t topic, const char *profile,
                                 enum lcac_qos_entity kind)
{
    if (!f || !profile)
        return DDS_RETCODE_BAD_PARAMETER;
    char err[256];
    err[0] = '\0';
    dds_entity_t e = create_endpoint(f, topic, profile, kind, err, sizeof err);
    if (e < 0)
        lcac_fed_log(f, "%s", err);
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

/* ---- status --------------------------------------------------------------- */

void lcac_fed_set_state(lcac_fed *f, lcac_fom_FederateState state, long long tick)
{
    if (!f)
        return;
    const int changed = state != f->status.state;
    if (changed)
        lcac_fed_log(f, "%s at tick %lld", state_name(state), tick);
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
    if (changed || mono_ns() - f->last_status_ns >= FED_STATUS_TICK_NS)
        write_status(f);
    else
        f->status_pending = 1;
}

void lcac_fed_waited(lcac_fed *f, double waited_s)
{
    if (f && f->status_pending && waited_s >= FED_STATUS_WAIT_S)
        write_status(f);
}

void lcac_fed_flush_status(lcac_fed *f)
{
    if (f && f->status_pending)
        write_status(f);
}

void lcac_fed_set_counters(lcac_fed *f, long long late_inputs, long long missed_deadlines,
                           long long rejected_samples)
{
    if (!f)
        return;
    f->status.late_inputs = late_inputs;
    f->status.missed_deadlines = missed_deadlines;
    f->status.rejected_samples =
        rejected_samples + f->control_rejected + f->status_rejected + f->peers_refused;
}

long long lcac_fed_peers_refused(const lcac_fed *f)
{
    return f ? f->peers_refused : 0;
}

long long lcac_fed_status_rejected(const lcac_fed *f)
{
    return f ? f->status_rejected : 0;
}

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
    return p->alive && !state_is_leaving(p->state);
}

/* The writer of p is gone (no writers, disposed, or its lease expired). */
static void peer_gone(lcac_fed *f, fed_peer *p, const char *how)
{
    if (!p->alive)
        return;
    p->alive = 0;
    if (state_is_leaving(p->state))
        return; /* its resign (or refusal) was logged when it was read */
    p->lost = 1;
    lcac_fed_log(f, "'%s' (%s) %s", p->name, p->role, how);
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
                lcac_fed_log(f, "peer table full (%d federates): ignoring '%s' and any others",
                             FED_MAX_PEERS, s->federate);
            f->table_full_logged = 1;
            return;
        }
        p = &f->peers[f->npeers++];
        memset(p, 0, sizeof *p);
        copy_bounded(p->name, sizeof p->name, s->federate);
        is_new = 1;
    }
    int was_alive = p->alive, was_lost = p->lost;
    lcac_fom_FederateState old_state = p->state;
    if (!is_new && was_alive && p->writer != 0 && si->publication_handle != p->writer &&
        !state_is_leaving(old_state)) {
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
        lcac_fed_log(f, "'%s' (%s) joined, %s", p->name, p->role, state_name(p->state));
    else if (!was_alive && was_lost && !state_is_leaving(p->state))
        lcac_fed_log(f, "'%s' (%s) returned, %s", p->name, p->role, state_name(p->state));
    else if (!was_alive && !state_is_leaving(p->state))
        lcac_fed_log(f, "'%s' (%s) rejoined, %s", p->name, p->role, state_name(p->state));
    else if (old_state != p->state) {
        if (p->state == lcac_fom_RESIGNED)
            lcac_fed_log(f, "'%s' (%s) resigned", p->name, p->role);
        else if (p->state == lcac_fom_REFUSED)
            lcac_fed_log(f, "'%s' (%s) refused itself and leaves", p->name, p->role);
        else
            lcac_fed_log(f, "'%s' (%s) is %s", p->name, p->role, state_name(p->state));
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
    lcac_fed_log(f, "'%s' (%s) refused, ignored from now on: %s", s->federate, s->role, why);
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
        lcac_fed_log(f, "%s: sample refused: %s (federate '%s', state %d, tick %lld)",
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

static void take_status(lcac_fed *f)
{
    for (size_t i = 0; i < FED_TAKE_BATCH; i++)
        f->status_ptrs[i] = &f->status_buf[i];
    for (int round = 0; round < FED_TAKE_ROUNDS; round++) {
        dds_return_t n = dds_take(f->status_reader, f->status_ptrs, f->status_infos, FED_TAKE_BATCH,
                                  FED_TAKE_BATCH);
        if (n < 0) {
            lcac_fed_log(f, "dds_take (status): %s", dds_strretcode(n));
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
        lcac_fed_log(f, "dds_get_liveliness_changed_status: %s", dds_strretcode(rc));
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
    const int64_t age_ns = mono_ns() - f->last_status_ns;
    if (age_ns < f->heartbeat_ns && !(f->status_pending && age_ns >= FED_STATUS_TICK_NS))
        return;
    if (f->manual_liveliness) {
        dds_return_t rc = dds_assert_liveliness(f->status_writer);
        if (rc != DDS_RETCODE_OK)
            lcac_fed_log(f, "dds_assert_liveliness (status): %s", dds_strretcode(rc));
    }
    write_status(f);
}

int lcac_fed_poll_peers(lcac_fed *f, char *err, size_t err_size)
{
    if (!f) {
        fail_msg(err, err_size, "lcac_fed_poll_peers: no federate");
        return -1;
    }
    heartbeat(f);
    /* liveliness first: a writer that lost its lease and came back has its
     * new sample taken after, and is seen to return rather than stay lost */
    check_liveliness(f);
    const int64_t now = mono_ns();
    if (now - f->writers_refreshed_ns >= FED_WRITERS_REFRESH_NS) {
        f->writers_refreshed_ns = now;
        lcac_fed_writer_cache_refresh(&f->writers, f->status_reader);
        lcac_fed_writer_cache_refresh(&f->writers, f->control_reader);
    }
    take_status(f);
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
static int writer_publishes(const lcac_fed *f, const dds_guid_t *who, int self, const char *topic,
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
        lcac_fed_log(f, "a participant that writes %s sent no status within %.0f s: refused, "
                     "ignored from now on", topic, (double)FED_ADMIT_GRACE_NS / 1e9);
        return LCAC_FED_REFUSED;
    }
    if (writer_publishes(f, who, self, topic, NULL))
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
        take_status(f); /* its status may be just behind its first sample */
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
    b.deadline_ns = mono_ns() + (int64_t)(b.timeout_s * 1e9);
    const double max_polls = b.timeout_s * 1e9 / (double)period_ns + 2.0;
    b.max_polls = max_polls < (double)LONG_MAX ? (long)max_polls : LONG_MAX;
    b.period_ns = period_ns;
    return b;
}

/* 1 when poll k (from 0) was the last the bound allows; else sleeps a period. */
static int poll_bound_over(const poll_bound *b, long k)
{
    if (mono_ns() >= b->deadline_ns || k + 1 >= b->max_polls)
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
        fail_msg(err, err_size, "lcac_fed_wait_role_tick: no federate or no role");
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
            fail_msg(err, err_size, "stopped while waiting for the %s", role);
            return -1;
        }
        if (poll_bound_over(&b, k)) {
            if (behind)
                *behind = low;
            return 1;
        }
    }
}

int lcac_fed_wait_for_roles(lcac_fed *f, const char *const *roles, size_t n, double timeout_s,
                            char *err, size_t err_size)
{
    if (!f || (n > 0 && !roles)) {
        fail_msg(err, err_size, "lcac_fed_wait_for_roles: no federate or no roles");
        return -1;
    }
    const poll_bound b = poll_bound_of(timeout_s, FED_WAIT_SLEEP_NS);
    char missing[256];
    for (long k = 0;; k++) {
        if (lcac_fed_poll_peers(f, err, err_size) != 0)
            return -1;
        if (missing_roles(f, roles, n, missing, sizeof missing) == 0)
            return 0;
        if (lcac_fed_should_stop(f)) {
            fail_msg(err, err_size, "stopped while waiting for roles: %s", missing);
            return -1;
        }
        if (poll_bound_over(&b, k)) {
            fail_msg(err, err_size, "roles not READY after %.1f s: %s", b.timeout_s, missing);
            return -1;
        }
    }
}

/* ---- control -------------------------------------------------------------- */

/* Insert c into the pending queue, sorted by serial, unless it was returned
 * already or is pending (a repeat, e.g. from durability). */
static void request_queue(lcac_fed *f, const lcac_fom_FederationControl *c)
{
    for (size_t i = 0; i < f->nseen_request && i < FED_CONTROL_QUEUE; i++)
        if (f->seen_request[i] == c->serial)
            return; /* a repeat (durability, a second take) */
    f->seen_request[f->nseen_request++ % FED_CONTROL_QUEUE] = c->serial;
    if (f->nrequest == FED_CONTROL_QUEUE) {
        lcac_fed_log(f, "request queue full (%d): request serial %d dropped", FED_CONTROL_QUEUE,
                     (int)c->serial);
        return;
    }
    f->request[f->nrequest] = *c;
    f->request[f->nrequest].argument[sizeof c->argument - 1] = '\0';
    f->nrequest++;
}

/* A control sample is data like any other: it passes the same check the
 * recorder applies (lcac_fed_validate_control: the field ranges, a command
 * on the command grid, a request without a tick), or it is refused and
 * counted. */
static int control_ok(lcac_fed *f, const lcac_fom_FederationControl *c)
{
    char why[200];
    if (lcac_fed_validate_control(c, why, sizeof why) == 0)
        return 1;
    control_refuse(f, c, why);
    return 0;
}

static void control_queue(lcac_fed *f, const lcac_fom_FederationControl *c)
{
    if (!control_ok(f, c))
        return;
    if (c->serial < 0 || c->tick < 0) {
        request_queue(f, c);
        return;
    }
    if (f->have_serial && c->serial <= f->last_serial)
        return;
    size_t at = 0;
    while (at < f->ncontrol && f->control[at].serial < c->serial)
        at++;
    if (at < f->ncontrol && f->control[at].serial == c->serial)
        return;
    if (c->command != lcac_fom_STOP && f->have_command_tick && c->tick < f->last_command_tick) {
        if (f->control_rejected++ < 10)
            lcac_fed_log(f, "%s: sample refused: a command's tick %lld before the previous "
                         "command's %lld (serial %d)", LCAC_TOPIC_FEDERATION_CONTROL,
                         (long long)c->tick, f->last_command_tick, (int)c->serial);
        return;
    }
    if (f->ncontrol == FED_CONTROL_QUEUE) {
        lcac_fed_log(f, "control queue full (%d): command serial %d dropped", FED_CONTROL_QUEUE,
                     (int)f->control[FED_CONTROL_QUEUE - 1].serial);
        f->ncontrol--;
        if (at > f->ncontrol)
            return;
    }
    memmove(&f->control[at + 1], &f->control[at], (f->ncontrol - at) * sizeof f->control[0]);
    f->control[at] = *c;
    f->control[at].argument[sizeof f->control[at].argument - 1] = '\0';
    f->ncontrol++;
    if (c->command != lcac_fom_STOP && (!f->have_command_tick || c->tick > f->last_command_tick)) {
        f->have_command_tick = 1;
        f->last_command_tick = c->tick;
    }
    if (c->command == lcac_fom_STOP)
        f->stop = 1;
}

/* Commands come from the instructor (the scenario federate), requests
 * (serial < 0) from the instructor's console: anyone else's are refused
 * and counted, so every federate applies the same commands.  A sample
 * from a participant whose status has not come yet (a console writes its
 * request just after it joins) is held, as lcac_fed_participant_verdict
 * says, up to its grace. */
static enum lcac_fed_verdict control_verdict(lcac_fed *f, const lcac_fom_FederationControl *c,
                                             const dds_guid_t *who, int64_t since_ns,
                                             const char **why)
{
    const enum lcac_fed_verdict v = lcac_fed_participant_verdict(
        f, who, LCAC_TOPIC_FEDERATION_CONTROL, (double)(mono_ns() - since_ns) / 1e9, why);
    if (v != LCAC_FED_ADMITTED)
        return v;
    if (writer_publishes(f, who, lcac_fed_guid_equal(who, &f->self_guid),
                         LCAC_TOPIC_FEDERATION_CONTROL,
                         c->serial < 0 ? "instructor-console" : "scenario"))
        return LCAC_FED_ADMITTED;
    *why = c->serial < 0 ? "a request not from the instructor's console"
                         : "a command not from the instructor (scenario)";
    return LCAC_FED_REFUSED;
}

static void control_refuse(lcac_fed *f, const lcac_fom_FederationControl *c, const char *why)
{
    if (f->control_rejected++ < 10)
        lcac_fed_log(f, "%s: sample refused: %s (serial %d, command %d, tick %lld)",
                     LCAC_TOPIC_FEDERATION_CONTROL, why, (int)c->serial, (int)c->command,
                     (long long)c->tick);
}

/* Decide a sample from participant who: queued, refused, or held. */
static void control_take_one(lcac_fed *f, const lcac_fom_FederationControl *c,
                             const dds_guid_t *who, int64_t since_ns)
{
    const char *why = NULL;
    const enum lcac_fed_verdict v = control_verdict(f, c, who, since_ns, &why);
    if (v == LCAC_FED_ADMITTED)
        control_queue(f, c);
    else if (v == LCAC_FED_REFUSED)
        control_refuse(f, c, why);
    else if (f->nheld == FED_CONTROL_QUEUE)
        control_refuse(f, c, "from a participant not admitted to the exercise (too many held)");
    else
        f->held[f->nheld++] = (fed_held_control){*c, *who, since_ns};
}

/* The held samples again, now that more statuses may have come. */
static void control_take_held(lcac_fed *f)
{
    const size_t n = f->nheld;
    fed_held_control held[FED_CONTROL_QUEUE];
    memcpy(held, f->held, n * sizeof held[0]);
    f->nheld = 0;
    for (size_t i = 0; i < n; i++)
        control_take_one(f, &held[i].c, &held[i].who, held[i].since_ns);
}

static void take_control(lcac_fed *f)
{
    if (f->nheld > 0) {
        take_status(f);
        control_take_held(f);
    }
    for (size_t i = 0; i < FED_TAKE_BATCH; i++)
        f->control_ptrs[i] = &f->control_buf[i];
    for (int round = 0; round < FED_TAKE_ROUNDS; round++) {
        dds_return_t n = dds_take(f->control_reader, f->control_ptrs, f->control_infos,
                                  FED_TAKE_BATCH, FED_TAKE_BATCH);
        if (n < 0) {
            lcac_fed_log(f, "dds_take (control): %s", dds_strretcode(n));
            return;
        }
        if (n > 0)
            take_status(f); /* the writers' statuses, before their samples */
        for (dds_return_t i = 0; i < n; i++) {
            dds_guid_t who;
            if (!f->control_infos[i].valid_data)
                continue;
            if (lcac_fed_writer_participant(&f->writers, f->control_reader,
                                            f->control_infos[i].publication_handle, &who) != 0)
                control_refuse(f, &f->control_buf[i], "its writer is not known to DDS");
            else
                control_take_one(f, &f->control_buf[i], &who, mono_ns());
        }
        if (n < FED_TAKE_BATCH)
            return;
    }
}

int lcac_fed_next_control(lcac_fed *f, lcac_fom_FederationControl *cmd)
{
    if (!f)
        return 0;
    take_control(f);
    if (f->ncontrol == 0)
        return 0;
    if (cmd)
        *cmd = f->control[0];
    f->have_serial = 1;
    f->last_serial = f->control[0].serial;
    f->ncontrol--;
    memmove(&f->control[0], &f->control[1], f->ncontrol * sizeof f->control[0]);
    return 1;
}

int lcac_fed_next_request(lcac_fed *f, lcac_fom_FederationControl *req)
{
    if (!f)
        return 0;
    take_control(f);
    if (f->nrequest == 0)
        return 0;
    if (req)
        *req = f->request[0];
    f->nrequest--;
    memmove(&f->request[0], &f->request[1], f->nrequest * sizeof f->request[0]);
    return 1;
}

int lcac_fed_publish_control(lcac_fed *f, const lcac_fom_FederationControl *c, double ack_timeout_s,
                             char *err, size_t err_size)
{
    if (!f || !c) {
        fail_msg(err, err_size, "lcac_fed_publish_control: no federate or command");
        return -1;
    }
    if (lcac_fed_open_control_writer(f, err, err_size) < 0)
        return -1;
    dds_return_t rc = dds_write(f->control_writer, c);
    if (rc != DDS_RETCODE_OK) {
        fail_msg(err, err_size, "writing %s (command %d, serial %d): %s",
                 LCAC_TOPIC_FEDERATION_CONTROL, (int)c->command, (int)c->serial, dds_strretcode(rc));
        return -1;
    }
    if (ack_timeout_s > 0.0) {
        rc = dds_wait_for_acks(f->control_writer, (dds_duration_t)(ack_timeout_s * 1e9));
        if (rc != DDS_RETCODE_OK) {
            fail_msg(err, err_size, "%s (command %d, serial %d): not every reader acknowledged "
                     "within %.1f s: %s", LCAC_TOPIC_FEDERATION_CONTROL, (int)c->command,
                     (int)c->serial, ack_timeout_s, dds_strretcode(rc));
            return -1;
        }
    }
    return 0;
}

dds_entity_t lcac_fed_open_control_writer(lcac_fed *f, char *err, size_t err_size)
{
    if (f->control_writer <= 0) {
        f->control_writer = create_endpoint(f, f->control_topic, "lcac::control", LCAC_QOS_WRITER,
                                            err, err_size);
        if (f->control_writer < 0)
            f->control_writer = 0;
    }
    return f->control_writer > 0 ? f->control_writer : -1;
}

dds_entity_t lcac_fed_control_writer(const lcac_fed *f)
{
    return f ? f->control_writer : 0;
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

void lcac_fed_note_commands(lcac_fed *f, long long freezes, long long resets)
{
    if (!f)
        return;
    f->status.freezes = freezes;
    f->status.resets = resets;
}

/* ---- time ----------------------------------------------------------------- */

void lcac_fed_set_epoch_ns(lcac_fed *f, int64_t epoch_ns)
{
    if (!f)
        return;
    if (f->epoch_set && f->frames > 0)
        f->epoch_shift_ns += epoch_ns - f->epoch_ns;
    f->epoch_ns = epoch_ns;
    f->epoch_set = 1;
}

void lcac_fed_release_tick(lcac_fed *f, long long tick)
{
    if (!f || f->opts.mode != LCAC_FED_REALTIME)
        return;
    if (!f->epoch_set) /* no epoch agreed: this tick is released now */
        lcac_fed_set_epoch_ns(f, mono_ns() - tick_ns(tick));
    const int64_t scheduled = f->epoch_ns + tick_ns(tick);
    struct timespec ts = {(time_t)(scheduled / FED_NS_PER_S), (long)(scheduled % FED_NS_PER_S)};
    if (scheduled < 0)
        ts.tv_sec = 0, ts.tv_nsec = 0;
    /* with a spin, sleep to US before the release and spin the rest: the
     * timer's wake-up latency (tens of us, ms on a loaded host without
     * SCHED_FIFO) falls inside the spin instead of after the release */
    const int64_t wake = scheduled - (int64_t)f->opts.spin_us * 1000;
    if (wake > 0) {
        ts.tv_sec = (time_t)(wake / FED_NS_PER_S);
        ts.tv_nsec = (long)(wake % FED_NS_PER_S);
    }
    int rc;
    while ((rc = clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL)) == EINTR)
        if (lcac_fed_should_stop(f))
            return;
    if (rc != 0)
        lcac_fed_log(f, "clock_nanosleep: %s", strerror(rc));
    int64_t now = mono_ns();
    /* bounded: the spin ends at the release, at most spin_us after the wake */
    for (long k = 0; f->opts.spin_us > 0 && now < scheduled && k < 100000000L; k++)
        now = mono_ns();
    const int64_t e = now > scheduled ? now - scheduled : scheduled - now;
    f->error_ns[f->frames % FED_STATS_FRAMES] = e;
    if (f->frames == 0)
        f->first_release_ns = now;
    f->last_release_ns = now;
    f->frames++;
}

static int cmp_i64(const void *a, const void *b)
{
    int64_t x = *(const int64_t *)a, y = *(const int64_t *)b;
    return (x > y) - (x < y);
}

/* Nearest rank: the smallest value with at least p of the values <= it. */
static double rank_s(const int64_t *sorted, size_t n, double p)
{
    size_t k = (size_t)ceil(p * (double)n);
    k = k == 0 ? 0 : k - 1;
    if (k >= n)
        k = n - 1;
    return (double)sorted[k] / 1e9;
}

/* The status's period fields, from the statistics (at most once a second). */
static void fill_period_stats(lcac_fed *f)
{
    lcac_fed_period_stats ps;
    lcac_fed_period_stats_get(f, &ps);
    f->status.mean_period_s = ps.mean_period_s;
    f->status.period_p50_error_s = ps.p50_error_s;
    f->status.period_p99_error_s = ps.p99_error_s;
    f->status.period_max_error_s = ps.max_error_s;
    f->stats_ns = mono_ns();
}

void lcac_fed_period_stats_get(const lcac_fed *f, lcac_fed_period_stats *out)
{
    if (!out)
        return;
    memset(out, 0, sizeof *out);
    if (!f || f->frames == 0)
        return;
    out->frames = f->frames;
    if (f->frames > 1)
        out->mean_period_s = (double)(f->last_release_ns - f->first_release_ns - f->epoch_shift_ns) /
                             1e9 / (double)(f->frames - 1);
    size_t n = f->frames < FED_STATS_FRAMES ? (size_t)f->frames : FED_STATS_FRAMES;
    int64_t *v = malloc(n * sizeof *v);
    if (!v) { /* no percentiles without memory; the maximum needs none */
        for (size_t i = 0; i < n; i++)
            if ((double)f->error_ns[i] / 1e9 > out->max_error_s)
                out->max_error_s = (double)f->error_ns[i] / 1e9;
        return;
    }
    memcpy(v, f->error_ns, n * sizeof *v);
    qsort(v, n, sizeof *v, cmp_i64);
    out->p50_error_s = rank_s(v, n, 0.50);
    out->p99_error_s = rank_s(v, n, 0.99);
    out->max_error_s = (double)v[n - 1] / 1e9;
    free(v);
}

const char *const lcac_fed_roles[LCAC_FED_N_ROLES] = {"scenario",   "weight",   "visual", "media",
                                                      "propulsion", "overland", "motion", "recorder"};

int lcac_fed_wait_all_joined(lcac_fed *f, double timeout_s, char *err, size_t err_size)
{
    return lcac_fed_wait_for_roles(f, lcac_fed_roles, LCAC_FED_N_ROLES, timeout_s, err, err_size);
}

void lcac_fed_drain_controls(lcac_fed *f)
{
    lcac_fom_FederationControl cmd;
    while (lcac_fed_next_control(f, &cmd))
        if (cmd.command != lcac_fom_STOP)
            lcac_fed_log(f, "control %d at tick %lld (serial %d) not handled yet", (int)cmd.command,
                         (long long)cmd.tick, (int)cmd.serial);
}
