/*
 * lcac-federation - the one-command run (README.md, "The federation").
 *
 *   lcac-federation [--scenario NAME] [--mode lockstep|realtime] [--out DIR]
 *                   [--domain N] [--exercise NAME] [--reverse] [--timeout S]
 *                   [--craft-count N]
 *
 * Starts the eight federate programs as child processes (posix_spawn), all
 * in one DDS domain and partition of their own, on loopback, in the order
 * scenario, weight, visual, media, propulsion, overland, motion, recorder
 * (or reversed), shows the recorder's progress (its FederateStatus tick,
 * read by a status reader of this program's own federate "launcher"),
 * waits for all of them within --timeout (SIGTERM, then SIGKILL, to every
 * child on timeout, on SIGINT/SIGTERM, or when a federate without a hot
 * standby fails by itself) and leaves in DIR:
 *   trajectory.csv     the recorder's CSV, lcac-sim's columns (--craft-count N
 *                      > 1: trajectory-craft-ID.csv for each craft ID 1..N)
 *   recording.sqlite   every sample of every topic (refused ones in its table refused)
 *   summary.txt        frames, final state, max pressures, each federate's
 *                      exit status and counters
 *   logs/ROLE.log      each federate's stderr and stdout
 *   saves/NAME/        the instructor's SAVEs, one file per federate
 *   plots.gp, trajectory.png, pressures.png, attitude.png (gnuplot, when
 *   it is on PATH; else a message and no plots)
 *
 * Where the federates are: beside this program (build/federates/lcac-ROLE,
 * where the build puts both), else DIR_OF_EXE/../federates/lcac-ROLE; the
 * environment variable LCAC_FEDERATES_DIR overrides both.  DIR_OF_EXE comes
 * from /proc/self/exe.  CYCLONEDDS_URI, when unset, is set to the loopback
 * configuration the tests use; LCAC_URI_DIR gives each process its own
 * (role_uri: the DDS Security identities of deploy/security/make-pki.sh).
 * The domain defaults to 120 + pid % 111
 * (120..230) and the exercise to "lcac-PID", so concurrent runs do not meet.
 */
#include <errno.h>
#include <getopt.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <fcntl.h>
#include <unistd.h>

#include "cpu_plan.h"
#include "fed.h"
#include "fed_run.h"
#include "fom.h"
#include "lcac/config.h"
#include "load.h"
#include "rec_refused.h"
#include "run_files.h"
#include "sim.h"
#include "fed_input.h"
#include "fed_rt.h"

extern char **environ;

#define NFED 8
/* Loopback only.  Without multicast Cyclone finds the other participants
 * by unicast to the ports of participant indices 0..MaxAutoParticipantIndex
 * (default 9): the federation's nine participants and a console or two
 * need more. */
#define LOOPBACK_URI                                                                               \
    "<General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces></General>"                 \
    "<Discovery><MaxAutoParticipantIndex>32</MaxAutoParticipantIndex></Discovery>"
#define KILL_GRACE_S 3.0

static const char *const roles[NFED] = {"scenario",   "weight",   "visual", "media",
                                        "propulsion", "overland", "motion", "recorder"};

typedef struct options {
    const char *scenario, *out;
    const char *mode;
    int domain;
    char exercise[LCAC_FED_NAME_LEN];
    int reverse;
    double timeout_s;
    double stagger_s;   /* pause between two starts */
    int threads;        /* all federates as threads of one lcac-host process */
    int external_pilot; /* --pilot external: the scenario federate publishes no PilotControls */
    const char *solver; /* --solver: the overland federate's pressure solution; NULL default */
    int standby[2];     /* --standby overland,motion: a hot standby beside the primary */
    const char *rt_priority; /* --rt-priority N: passed on (not to the recorder); NULL none */
    const char *spin_us;     /* --spin-us US: passed on likewise; NULL none */
    int craft_count;         /* --craft-count: craft 1..N, each federate runs them all */
    int pin;                 /* --pin: the critical path on a CPU of its own (cpu_plan.h) */
    char pin_path[LCAC_FED_CPUS_LEN], pin_rest[LCAC_FED_CPUS_LEN]; /* its --cpus lists */
    const char *cpu_latency_us; /* --cpu-latency-us US: passed on to every federate; NULL none */
    double input_timeout_s;     /* --input-timeout S, each federate's --timeout; 0: the default */
} options;

typedef struct child {
    const char *role;
    const char *name;      /* its instance name, NULL: the role's (the standby's differs) */
    int standby;           /* lcac-overland --standby --name NAME */
    pid_t pid;
    int done, status;
    int have_status;
    lcac_fom_FederateStatus last; /* its last FederateStatus */
} child;

static void usage(FILE *f)
{
    fprintf(f,
            "usage: lcac-federation [--scenario NAME] [--mode lockstep|realtime] [--out DIR]\n"
            "                       [--domain N] [--exercise NAME] [--reverse] [--timeout S]\n"
            "                       [--stagger S] [--hosting processes|threads]\n"
            "                       [--pilot scenario|external] [--solver realtime|reference]\n"
            "                       [--standby overland|motion|overland,motion]\n"
            "                       [--craft-count N]\n"
            "                       [--rt-priority N] [--spin-us US] [--pin]\n"
            "                       [--cpu-latency-us US]\n"
            "\n"
            "Runs the whole LCAC federation (scenario, weight, visual, media, propulsion,\n"
            "overland, motion, recorder) as processes on loopback and leaves in DIR the\n"
            "trajectory CSV, the SQLite recording, summary.txt and PNG plots.\n"
            "\n"
            "  --scenario NAME   built-in scenario or file (default beach)\n"
            "  --mode MODE       lockstep (default) or realtime\n"
            "  --out DIR         output folder (default lcac-federation-out)\n"
            "  --domain N        DDS domain 0..232 (default 120 + pid %% 111)\n"
            "  --exercise NAME   the partition (default lcac-PID)\n"
            "  --reverse         start the federates in reverse order\n"
            "  --timeout S       the whole run's bound, seconds (default 600)\n"
            "  --input-timeout S each federate gives up waiting for an input after S seconds\n"
            "                    (its --timeout; default the run's bound, at most 60): below\n"
            "                    the run's bound, a stalled federate is named by the others\n"
            "  --stagger S       wait S seconds between starting two federates (late joiners)\n"
            "  --hosting H       processes (default: one per federate) or threads (all in one\n"
            "                    lcac-host process, one thread each)\n"
            "  --pilot WHO       scenario (default) flies the scenario's timeline; external:\n"
            "                    another program publishes PilotControls(T) every frame\n"
            "  --solver S        the overland federate's pressure solution: realtime (default)\n"
            "                    or reference (CVODE over each frame; processes hosting only)\n"
            "  --standby ROLES   also start a hot standby of overland and/or motion\n"
            "                    (overland-standby, motion-standby) that takes over the\n"
            "                    outputs if the primary is lost (processes hosting only)\n"
            "  --craft-count N   N craft (ids 1..N, 1..%d; default 1) in the one federation,\n"
            "                    each federate running all of them (keyed instances); every\n"
            "                    craft flies the scenario; N > 1: trajectory-craft-ID.csv\n"
            "  --rt-priority N   every federate but the recorder at SCHED_FIFO priority N\n"
            "                    (1..98), memory locked (needs root or CAP_SYS_NICE); scenario,\n"
            "                    media and weight at N - 1, below the frame's critical path\n"
            "                    (threads hosting: every thread at N, the recorder's too)\n"
            "  --spin-us US      real time: each federate spins the last US microseconds\n"
            "                    (0..1000) before a release instead of sleeping them\n"
            "  --pin             motion, overland and propulsion (the frame's critical path)\n"
            "                    on the first CPU this program may use, every other federate\n"
            "                    on the others (--cpus; threads hosting: each thread; 2 CPUs\n"
            "                    or more)\n"
            "  --cpu-latency-us US  every federate holds the CPUs' wake-up latency at US\n"
            "                    microseconds (0..%d; 0: idle CPUs poll instead of halting)\n"
            "                    while it runs (Linux PM QoS, %s; needs root)\n"
            "  --help            this text\n"
            "The scenario's instructor timeline (FREEZE with a hold, RESET) is applied by\n"
            "every federate at the same tick; lcac-instructor sends the same commands to a\n"
            "running federation.\n"
            "The federates are found beside this program (or in ../federates, or in\n"
            "$LCAC_FEDERATES_DIR).  With LCAC_URI_DIR set (deploy/security/make-pki.sh's\n"
            "folder) each federate ROLE runs with CYCLONEDDS_URI=file://$LCAC_URI_DIR/ROLE.xml\n"
            "and this program with launcher.xml (DDS Security, one identity each).\n",
            LCAC_FED_MAX_CRAFT, LCAC_FED_CPU_LATENCY_US_MAX, LCAC_FED_CPU_LATENCY_PATH);
}

/* --NAME's argument, an integer lo..hi, into *v (may be NULL: the text is
 * passed on as it is); 0, or -1 with a message on stderr. */
static int integer_option(const char *name, const char *arg, long lo, long hi, long *v)
{
    char *end;
    errno = 0;
    const long x = strtol(arg, &end, 10);
    if (end == arg || *end != '\0' || errno == ERANGE || x < lo || x > hi) {
        fprintf(stderr, "lcac-federation: --%s: an integer %ld..%ld, got '%s'\n", name, lo, hi,
                arg);
        return -1;
    }
    if (v)
        *v = x;
    return 0;
}

/* --NAME's argument, a finite number of seconds > 0, into *v; 0, or -1 with
 * a message on stderr. */
static int seconds_option(const char *name, const char *arg, double *v)
{
    char *end;
    const double x = strtod(arg, &end);
    if (end == arg || *end != '\0' || !(x > 0.0) || !isfinite(x)) {
        fprintf(stderr, "lcac-federation: --%s: seconds > 0, got '%s'\n", name, arg);
        return -1;
    }
    *v = x;
    return 0;
}

static int parse_args(int argc, char **argv, options *o)
{
    static const struct option longopts[] = {
        {"scenario", required_argument, NULL, 's'}, {"mode", required_argument, NULL, 'm'},
        {"out", required_argument, NULL, 'o'},      {"domain", required_argument, NULL, 'd'},
        {"exercise", required_argument, NULL, 'e'}, {"reverse", no_argument, NULL, 'r'},
        {"timeout", required_argument, NULL, 't'},  {"help", no_argument, NULL, 'h'},
        {"stagger", required_argument, NULL, 'g'},  {"hosting", required_argument, NULL, 'H'},
        {"pilot", required_argument, NULL, 'p'},    {"solver", required_argument, NULL, 'S'},
        {"standby", required_argument, NULL, 'B'},  {"rt-priority", required_argument, NULL, 'P'},
        {"spin-us", required_argument, NULL, 'W'},  {"craft-count", required_argument, NULL, 'N'},
        {"pin", no_argument, NULL, 'I'},            {"cpu-latency-us", required_argument, NULL, 'L'},
        {"input-timeout", required_argument, NULL, 'J'}, {NULL, 0, NULL, 0}};
    const long pid = (long)getpid();
    *o = (options){"beach", "lcac-federation-out", "lockstep", (int)(120 + pid % 111), "", 0,
                   600.0, 0.0, 0, 0, NULL, {0, 0}, NULL, NULL, 1, 0, "", "", NULL, 0.0};
    snprintf(o->exercise, sizeof o->exercise, "lcac-%ld", pid);
    int ch;
    while ((ch = getopt_long(argc, argv, "s:m:o:d:e:rt:h", longopts, NULL)) != -1) {
        char *end;
        switch (ch) {
        case 'g':
            o->stagger_s = strtod(optarg, &end);
            if (end == optarg || *end != '\0' || !(o->stagger_s >= 0.0 && o->stagger_s <= 60.0)) {
                fprintf(stderr, "lcac-federation: --stagger: seconds in [0, 60], got '%s'\n",
                        optarg);
                return -1;
            }
            break;
        case 'H':
            if (strcmp(optarg, "processes") != 0 && strcmp(optarg, "threads") != 0) {
                fprintf(stderr, "lcac-federation: --hosting: processes or threads, got '%s'\n",
                        optarg);
                return -1;
            }
            o->threads = strcmp(optarg, "threads") == 0;
            break;
        case 'p':
            if (strcmp(optarg, "scenario") != 0 && strcmp(optarg, "external") != 0) {
                fprintf(stderr, "lcac-federation: --pilot: scenario or external, got '%s'\n",
                        optarg);
                return -1;
            }
            o->external_pilot = strcmp(optarg, "external") == 0;
            break;
        case 'S':
            if (strcmp(optarg, "realtime") != 0 && strcmp(optarg, "reference") != 0) {
                fprintf(stderr, "lcac-federation: --solver: realtime or reference, got '%s'\n",
                        optarg);
                return -1;
            }
            o->solver = optarg;
            break;
        case 'B':
            o->standby[0] = strcmp(optarg, "overland") == 0 || strcmp(optarg, "overland,motion") == 0 ||
                            strcmp(optarg, "motion,overland") == 0;
            o->standby[1] = strcmp(optarg, "motion") == 0 || strcmp(optarg, "overland,motion") == 0 ||
                            strcmp(optarg, "motion,overland") == 0;
            if (!o->standby[0] && !o->standby[1]) {
                fprintf(stderr, "lcac-federation: --standby: overland, motion or overland,motion, "
                        "got '%s'\n", optarg);
                return -1;
            }
            break;
        case 'N': {
            long v;
            if (integer_option("craft-count", optarg, 1, LCAC_FED_MAX_CRAFT, &v) != 0)
                return -1;
            o->craft_count = (int)v;
            break;
        }
        case 'P':
            if (integer_option("rt-priority", optarg, 1, LCAC_FED_RT_PRIORITY_MAX, NULL) != 0)
                return -1;
            o->rt_priority = optarg;
            break;
        case 'W':
            if (integer_option("spin-us", optarg, 0, LCAC_FED_SPIN_US_MAX, NULL) != 0)
                return -1;
            o->spin_us = optarg;
            break;
        case 'L':
            if (integer_option("cpu-latency-us", optarg, 0, LCAC_FED_CPU_LATENCY_US_MAX, NULL) != 0)
                return -1;
            o->cpu_latency_us = optarg;
            break;
        case 'I': o->pin = 1; break;
        case 's': o->scenario = optarg; break;
        case 'o': o->out = optarg; break;
        case 'r': o->reverse = 1; break;
        case 'm':
            if (strcmp(optarg, "lockstep") != 0 && strcmp(optarg, "realtime") != 0) {
                fprintf(stderr, "lcac-federation: --mode: lockstep or realtime, got '%s'\n", optarg);
                return -1;
            }
            o->mode = optarg;
            break;
        case 'd': {
            long v;
            if (integer_option("domain", optarg, 0, 232, &v) != 0)
                return -1;
            o->domain = (int)v;
            break;
        }
        case 'e':
            if (!optarg[0] || strlen(optarg) >= sizeof o->exercise) {
                fprintf(stderr, "lcac-federation: --exercise: 1 to %zu characters\n",
                        sizeof o->exercise - 1);
                return -1;
            }
            snprintf(o->exercise, sizeof o->exercise, "%s", optarg);
            break;
        case 't':
            if (seconds_option("timeout", optarg, &o->timeout_s) != 0)
                return -1;
            break;
        case 'J':
            if (seconds_option("input-timeout", optarg, &o->input_timeout_s) != 0)
                return -1;
            break;
        case 'h': return 1;
        default: return -1;
        }
    }
    if (optind < argc) {
        fprintf(stderr, "lcac-federation: unexpected argument '%s'\n", argv[optind]);
        return -1;
    }
    if ((o->standby[0] || o->standby[1]) && o->threads) {
        fprintf(stderr, "lcac-federation: --standby needs --hosting processes\n");
        return -1;
    }
    if ((o->standby[0] || o->standby[1]) && o->craft_count > 1) {
        fprintf(stderr, "lcac-federation: --standby runs one craft: not with --craft-count %d\n",
                o->craft_count);
        return -1;
    }
    if (o->solver && o->threads) {
        fprintf(stderr, "lcac-federation: --solver needs --hosting processes\n");
        return -1;
    }
    char pin_err[160];
    if (o->pin && lcac_cpu_plan(o->pin_path, sizeof o->pin_path, o->pin_rest, sizeof o->pin_rest,
                                pin_err, sizeof pin_err) != 0) {
        fprintf(stderr, "lcac-federation: %s\n", pin_err);
        return -1;
    }
    return 0;
}

/* The federate program of role: beside us, in ../federates, or in
 * $LCAC_FEDERATES_DIR.  0 with path filled, or -1. */
static int find_program(const char *role, char *path, size_t size)
{
    char exe[PATH_MAX];
    const char *env = getenv("LCAC_FEDERATES_DIR");
    if (env && env[0]) {
        snprintf(path, size, "%s/lcac-%s", env, role);
        return access(path, X_OK) == 0 ? 0 : -1;
    }
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n <= 0)
        return -1;
    exe[n] = '\0';
    char *slash = strrchr(exe, '/');
    if (!slash)
        return -1;
    *slash = '\0';
    if (snprintf(path, size, "%s/lcac-%s", exe, role) < (int)size && access(path, X_OK) == 0)
        return 0;
    if (snprintf(path, size, "%s/../federates/lcac-%s", exe, role) >= (int)size)
        return -1;
    return access(path, X_OK) == 0 ? 0 : -1;
}

/* LCAC_URI_DIR (deploy/security/make-pki.sh's output folder): every
 * process gets its own identity, CYCLONEDDS_URI=file://$LCAC_URI_DIR/ROLE.xml
 * (the launcher's own participant launcher.xml).  The file: the URI of role
 * in uri, 0; -1 when LCAC_URI_DIR is unset; -2 (message printed) when the
 * file is not readable. */
static int role_uri(const char *role, char *uri, size_t size)
{
    const char *dir = getenv("LCAC_URI_DIR");
    if (!dir || !dir[0])
        return -1;
    if (snprintf(uri, size, "file://%s/%s.xml", dir, role) >= (int)size ||
        access(uri + strlen("file://"), R_OK) != 0) {
        fprintf(stderr, "lcac-federation: LCAC_URI_DIR: cannot read %s/%s.xml\n", dir, role);
        return -2;
    }
    return 0;
}

/* Our environment with CYCLONEDDS_URI replaced by uri (malloc'd array of
 * pointers into environ and uri; the caller frees the array), or NULL. */
static char **environ_with_uri(char *uri_assignment)
{
    size_t n = 0;
    while (environ[n])
        n++;
    char **env = malloc((n + 2) * sizeof *env);
    if (!env)
        return NULL;
    size_t k = 0;
    for (size_t i = 0; i < n; i++)
        if (strncmp(environ[i], "CYCLONEDDS_URI=", 15) != 0)
            env[k++] = environ[i];
    env[k++] = uri_assignment;
    env[k] = NULL;
    return env;
}

static int spawn_child(const options *o, child *c, const char *program, const char *logs_dir,
                       const char *host_roles)
{
    char domain[16], timeout[32], db[PATH_MAX], csv[PATH_MAX], log[PATH_MAX], saves[PATH_MAX];
    char craft_count[16];
    snprintf(craft_count, sizeof craft_count, "%d", o->craft_count);
    snprintf(saves, sizeof saves, "%s/saves", o->out);
    snprintf(domain, sizeof domain, "%d", o->domain);
    const double input_timeout_s = o->input_timeout_s > 0.0 ? o->input_timeout_s
                                   : o->timeout_s < 60.0    ? o->timeout_s
                                                            : 60.0;
    snprintf(timeout, sizeof timeout, "%g", input_timeout_s);
    snprintf(db, sizeof db, "%s/recording.sqlite", o->out);
    snprintf(csv, sizeof csv, "%s/trajectory.csv", o->out);
    if (snprintf(log, sizeof log, "%s/%s.log", logs_dir, c->name ? c->name : c->role) >=
        (int)sizeof log) {
        fprintf(stderr, "lcac-federation: the log folder's name is too long\n");
        return -1;
    }
    char *argv[48];
    int n = 0;
    argv[n++] = (char *)program;
    argv[n++] = "--domain";
    argv[n++] = domain;
    argv[n++] = "--exercise";
    argv[n++] = (char *)o->exercise;
    argv[n++] = "--mode";
    argv[n++] = (char *)o->mode;
    argv[n++] = "--scenario";
    argv[n++] = (char *)o->scenario;
    argv[n++] = "--timeout";
    argv[n++] = timeout;
    argv[n++] = "--save-dir";
    argv[n++] = saves;
    if (o->craft_count > 1) { /* one craft: the argv of before, unchanged */
        argv[n++] = "--craft-count";
        argv[n++] = craft_count;
    }
    if (host_roles) {
        argv[n++] = "--roles";
        argv[n++] = (char *)host_roles;
    }
    if (o->external_pilot && (host_roles || strcmp(c->role, "scenario") == 0)) {
        argv[n++] = "--pilot";
        argv[n++] = "external";
    }
    if (c->standby) {
        argv[n++] = "--standby";
        argv[n++] = "--name";
        argv[n++] = (char *)c->name;
    }
    if (o->solver && !host_roles && strcmp(c->role, "overland") == 0) {
        argv[n++] = "--solver";
        argv[n++] = (char *)o->solver;
    }
    /* the recorder is off the critical path: its SQLite work stays below
     * the federates' (in one lcac-host its thread shares their setting);
     * the steps whose output no one waits for before the next frame
     * (scenario: the controls feed only propulsion's thrust; media; weight)
     * one priority below those of state -> forces and of the 50 Hz visual,
     * so that at a release the critical path runs first */
    char rt_lower[16];
    if (o->rt_priority && (host_roles || strcmp(c->role, "recorder") != 0)) {
        argv[n++] = "--rt-priority";
        argv[n++] = (char *)o->rt_priority;
        const int p = atoi(o->rt_priority);
        if (!host_roles && p > 1 && lcac_cpu_plan_below_path(c->role)) {
            snprintf(rt_lower, sizeof rt_lower, "%d", p - 1);
            argv[n - 1] = rt_lower;
        }
    }
    if (o->spin_us && (host_roles || strcmp(c->role, "recorder") != 0)) {
        argv[n++] = "--spin-us";
        argv[n++] = (char *)o->spin_us;
    }
    if (o->cpu_latency_us) {
        argv[n++] = "--cpu-latency-us";
        argv[n++] = (char *)o->cpu_latency_us;
    }
    if (o->pin && host_roles) {
        argv[n++] = "--pin"; /* lcac-host: each thread its CPUs */
    } else if (o->pin) {
        argv[n++] = "--cpus";
        argv[n++] = (char *)(lcac_cpu_plan_on_path(c->role, c->standby) ? o->pin_path : o->pin_rest);
    }
    if (host_roles || strcmp(c->role, "recorder") == 0) {
        argv[n++] = "--db";
        argv[n++] = db;
        argv[n++] = "--csv";
        argv[n++] = csv;
    }
    argv[n] = NULL;
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
    posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    char uri[PATH_MAX + 32] = "CYCLONEDDS_URI=";
    char **env = environ;
    const int has_uri = role_uri(c->role, uri + strlen(uri), sizeof uri - strlen(uri));
    if (has_uri == -2 || (has_uri == 0 && !(env = environ_with_uri(uri)))) {
        posix_spawn_file_actions_destroy(&fa);
        return -1;
    }
    const int rc = posix_spawn(&c->pid, program, &fa, NULL, argv, env);
    if (env != environ)
        free(env);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) {
        fprintf(stderr, "lcac-federation: cannot start %s: %s\n", program, strerror(rc));
        return -1;
    }
    return 0;
}

static int reap(child *kids, int n)
{
    int running = 0;
    for (int i = 0; i < n; i++) {
        if (kids[i].pid <= 0 || kids[i].done)
            continue;
        int st;
        pid_t p = waitpid(kids[i].pid, &st, WNOHANG);
        if (p == kids[i].pid) {
            kids[i].done = 1;
            kids[i].status = st;
        } else {
            running++;
        }
    }
    return running;
}

/* 1 when kids[0..n) hold a hot standby of role, else 0. */
static int has_standby(const child *kids, int n, const char *role)
{
    for (int j = 0; j < n; j++)
        if (kids[j].standby && role && strcmp(kids[j].role, role) == 0)
            return 1;
    return 0;
}

/* The first federate that ended by itself with a failure (a federate exits
 * non-zero when it gives up: an input that never came, a refused join) and
 * whose role has no hot standby to take over from it: its index, or -1.
 * The run cannot complete without it, so the others are stopped. */
static int failed_alone(const child *kids, int n)
{
    for (int i = 0; i < n; i++) {
        const child *c = &kids[i];
        if (c->done && WIFEXITED(c->status) && WEXITSTATUS(c->status) != 0 &&
            !has_standby(kids, n, c->role))
            return i;
    }
    return -1;
}

static void kill_all(child *kids, int n, int sig)
{
    for (int i = 0; i < n; i++)
        if (kids[i].pid > 0 && !kids[i].done)
            kill(kids[i].pid, sig);
}

/* Read the status samples, keep each role's last: from the participants
 * our own federate admitted only (a stale or forged status of the same
 * name is not the federate's). */
static void read_status(lcac_fed *fed, dds_entity_t reader, child *kids, int n)
{
    void *ptrs[16] = {NULL};
    dds_sample_info_t infos[16];
    dds_return_t got;
    while ((got = dds_take(reader, ptrs, infos, 16, 16)) > 0) {
        for (int k = 0; k < got; k++) {
            const lcac_fom_FederateStatus *s = ptrs[k];
            if (!infos[k].valid_data || lcac_fed_status_check(s, NULL) != 0 ||
                !lcac_fed_sample_admitted(fed, reader, LCAC_TOPIC_FEDERATE_STATUS,
                                          infos[k].publication_handle, NULL))
                continue; /* out of range or not admitted: the federates count it */
            for (int i = 0; i < n; i++)
                if (strcmp(s->federate, kids[i].name ? kids[i].name : kids[i].role) == 0) {
                    kids[i].last = *s;
                    kids[i].have_status = 1;
                }
        }
        dds_return_loan(reader, ptrs, got);
    }
}

static const char *exit_text(const child *c, char *buf, size_t size)
{
    if (c->pid <= 0)
        snprintf(buf, size, "not started");
    else if (!c->done)
        snprintf(buf, size, "still running (killed)");
    else if (WIFEXITED(c->status))
        snprintf(buf, size, "exit %d", WEXITSTATUS(c->status));
    else if (WIFSIGNALED(c->status))
        snprintf(buf, size, "killed by signal %d", WTERMSIG(c->status));
    else
        snprintf(buf, size, "status %d", c->status);
    return buf;
}

/* Final state and max pressures from the CSV; rows read, or -1. */
static long long csv_facts(const char *path, double last[40], double pmax[4])
{
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    char line[4096];
    long long rows = 0;
    for (int k = 0; k < 4; k++)
        pmax[k] = -INFINITY;
    if (!fgets(line, sizeof line, f)) {
        fclose(f);
        return 0;
    }
    while (fgets(line, sizeof line, f)) {
        char *p = line;
        for (int k = 0; k < 39 && *p; k++) {
            last[k] = strtod(p, &p);
            if (*p == ',')
                p++;
        }
        for (int k = 0; k < 4; k++)
            pmax[k] = fmax(pmax[k], last[14 + k]);
        rows++;
    }
    fclose(f);
    return rows;
}

/* What the recorder took but refused (its table refused), per topic; the
 * summary puts it before "federates:", whose lines are read as one block. */
static void summary_recorder_refused(FILE *f, const char *out_dir)
{
    char refused[1024], db[PATH_MAX];
    snprintf(db, sizeof db, "%s/recording.sqlite", out_dir);
    if (rec_refused_counts(db, refused, sizeof refused) >= 0)
        fprintf(f, "recorder refused: %s\n", refused);
}

static void write_summary(const options *o, long long frames, child *kids, int n, double wall_s)
{
    char path[PATH_MAX], csv[PATH_MAX], csv_name[64];
    snprintf(path, sizeof path, "%s/summary.txt", o->out);
    /* many craft: the facts of craft 1's CSV, and each craft's row count */
    snprintf(csv_name, sizeof csv_name, o->craft_count > 1 ? "trajectory-craft-1.csv"
                                                           : "trajectory.csv");
    snprintf(csv, sizeof csv, "%s/%s", o->out, csv_name);
    FILE *f = fopen(path, "w");
    if (!f) {
        fprintf(stderr, "lcac-federation: cannot write %s: %s\n", path, strerror(errno));
        return;
    }
    double last[40] = {0}, pmax[4];
    const long long rows = csv_facts(csv, last, pmax);
    fprintf(f, "scenario %s, mode %s, domain %d, exercise %s, order %s, rt-priority %s, "
            "spin-us %s, pin %s%s%s, cpu-latency-us %s\n", o->scenario, o->mode, o->domain,
            o->exercise, o->reverse ? "reversed" : "as listed",
            o->rt_priority ? o->rt_priority : "none", o->spin_us ? o->spin_us : "0",
            o->pin ? o->pin_path : "none", o->pin ? "/" : "", o->pin ? o->pin_rest : "",
            o->cpu_latency_us ? o->cpu_latency_us : "none");
    fprintf(f, "frames: %lld expected, %lld in %s; wall time %.2f s\n", frames,
            rows < 0 ? 0 : rows, csv_name, wall_s);
    if (o->craft_count > 1) {
        long long least = -1, most = -1;
        int complete = 0;
        for (int k = 1; k <= o->craft_count; k++) {
            char each[PATH_MAX];
            double l[40], p[4];
            snprintf(each, sizeof each, "%s/trajectory-craft-%d.csv", o->out, k);
            const long long r = csv_facts(each, l, p);
            least = least < 0 || r < least ? r : least;
            most = r > most ? r : most;
            complete += r == frames;
        }
        fprintf(f, "craft: %d (ids 1..%d), trajectory-craft-ID.csv each: %d with all %lld frames, "
                "rows %lld..%lld\n", o->craft_count, o->craft_count, complete, frames,
                least < 0 ? 0 : least, most < 0 ? 0 : most);
    }
    if (rows > 0) {
        fprintf(f, "final state (tick %.0f, %.3f s): N %.3f E %.3f ft, alt %.4f ft, "
                "roll %.5f pitch %.5f yaw %.5f rad, u %.4f v %.4f w %.4f ft/s\n",
                last[0], last[1], last[2], last[3], last[4], last[5], last[6], last[7], last[8],
                last[9], last[10]);
        fprintf(f, "max pressures: bag %.3f, forward %.3f, aft port %.3f, aft starboard %.3f psf\n",
                pmax[0], pmax[1], pmax[2], pmax[3]);
    }
    summary_recorder_refused(f, o->out);
    fprintf(f, "federates:\n");
    long long first_late = -1;
    for (int i = 0; i < n; i++) {
        char ex[64];
        const lcac_fom_FederateStatus *st = &kids[i].last;
        fprintf(f, "  %-10s %-22s", kids[i].name ? kids[i].name : kids[i].role,
                exit_text(&kids[i], ex, sizeof ex));
        if (kids[i].have_status) {
            fprintf(f, " last tick %lld, late inputs %lld, missed deadlines %lld, rejected %lld",
                    (long long)st->tick, (long long)st->late_inputs,
                    (long long)st->missed_deadlines, (long long)st->rejected_samples);
            fprintf(f, ", first late tick %lld, freezes %lld, resets %lld",
                    (long long)st->first_late_tick, (long long)st->freezes,
                    (long long)st->resets);
            if (st->first_late_tick >= 0 && (first_late < 0 || st->first_late_tick < first_late))
                first_late = st->first_late_tick;
        }
        fputc('\n', f);
    }
    if (strcmp(o->mode, "realtime") == 0) {
        /* every federate's releases: the rate it kept and its period error */
        fprintf(f, "real time (period of each federate's releases; |release - schedule|):\n");
        for (int i = 0; i < n; i++) {
            const lcac_fom_FederateStatus *st = &kids[i].last;
            if (!kids[i].have_status || !(st->mean_period_s > 0.0))
                continue;
            fprintf(f, "  %-10s mean period %.4f ms (%.3f Hz), error p50 %.3f p99 %.3f max %.3f ms\n",
                    kids[i].name ? kids[i].name : kids[i].role, 1e3 * st->mean_period_s, 1.0 / st->mean_period_s,
                    1e3 * st->period_p50_error_s, 1e3 * st->period_p99_error_s,
                    1e3 * st->period_max_error_s);
        }
        fprintf(f, "first late input: %s", first_late < 0 ? "none\n" : "");
        if (first_late >= 0)
            fprintf(f, "tick %lld\n", first_late);
    }
    fclose(f);
}

static int on_path(const char *prog)
{
    const char *path = getenv("PATH");
    if (!path)
        return 0;
    char dir[PATH_MAX];
    while (*path) {
        size_t len = strcspn(path, ":");
        snprintf(dir, sizeof dir, "%.*s/%s", (int)len, path, prog);
        if (len > 0 && access(dir, X_OK) == 0)
            return 1;
        path += len + (path[len] == ':');
    }
    return 0;
}

/* plots.gp beside the CSV, run by gnuplot in DIR. */
static void plots(const options *o)
{
    if (!on_path("gnuplot")) {
        fprintf(stderr, "lcac-federation: gnuplot is not on PATH: no plots\n");
        return;
    }
    char gp[PATH_MAX];
    snprintf(gp, sizeof gp, "%s/plots.gp", o->out);
    /* many craft: the plots of craft 1 (every craft flies the same) */
    const char *csv = o->craft_count > 1 ? "trajectory-craft-1.csv" : "trajectory.csv";
    FILE *f = fopen(gp, "w");
    if (!f) {
        fprintf(stderr, "lcac-federation: cannot write %s: %s\n", gp, strerror(errno));
        return;
    }
    fprintf(f,
            "# lcac-federation's plots of %s (run: cd DIR && gnuplot plots.gp)\n"
            "set datafile separator ','\n"
            "set key autotitle columnhead\n"
            "set grid\n"
            "set terminal pngcairo size 1000,700 noenhanced\n"
            "set output 'trajectory.png'\n"
            "set title 'Trajectory over the terrain (%s)'\n"
            "set xlabel 'east, ft'; set ylabel 'north, ft'; set size ratio -1\n"
            "plot '%s' using 4:3 with lines lw 2 title 'CG'\n"
            "set size noratio\n"
            "set output 'pressures.png'\n"
            "set title 'Pressures'; set xlabel 't, s'; set ylabel 'gauge pressure, lb/ft^2'\n"
            "plot for [c=15:18] '%s' using 2:c with lines\n"
            "set output 'attitude.png'\n"
            "set title 'Attitude'; set ylabel 'angle, deg'\n"
            "plot '%s' using 2:($6*180/pi) with lines title 'roll', "
            "'' using 2:($7*180/pi) with lines title 'pitch', "
            "'' using 2:($8*180/pi) with lines title 'yaw'\n",
            csv, o->scenario, csv, csv, csv);
    fclose(f);
    /* gnuplot reads its script from DIR: run it there through sh -c "cd". */
    char cmd[PATH_MAX + 64];
    snprintf(cmd, sizeof cmd, "cd '%s' && gnuplot plots.gp", o->out);
    char *argv[] = {"sh", "-c", cmd, NULL};
    pid_t pid;
    int st;
    if (posix_spawnp(&pid, "sh", NULL, NULL, argv, environ) != 0 || waitpid(pid, &st, 0) != pid ||
        !WIFEXITED(st) || WEXITSTATUS(st) != 0)
        fprintf(stderr, "lcac-federation: gnuplot failed on %s\n", gp);
    else
        fprintf(stderr, "lcac-federation: plots: %s/{trajectory,pressures,attitude}.png\n", o->out);
}

/* The run's length in frames, once everything the federates will read
 * (the built-in craft and types, the scenario, its terrain database and
 * feature file) has loaded: a bad file is reported here, with its name and
 * line, before any federate starts.  -1 when one does not load. */
static long long frames_of(const char *scenario)
{
    char err[LCAC_ERR_LEN];
    lcac_run_files files;
    if (lcac_run_files_load(scenario, NULL, NULL, &files, err, sizeof err) != 0) {
        fprintf(stderr, "lcac-federation: %s\n", err);
        return -1;
    }
    const lcac_scenario *sc = &files.scenario;
    const long long run_ticks = lcac_sim_frame_count(sc) * LCAC_FRAME_TICKS;
    /* the instructor's timeline moves the run's origin (fed_run.h): a
     * reset at R to R, a restore at R of the save at S (origin O) to
     * R - (S - O); the run ends run_ticks after the last origin */
    long long origin = 0, save_tick[16], save_origin[16];
    char save_name[16][LCAC_NAME_LEN];
    int nsaves = 0;
    for (size_t i = 0; i < sc->n_instructor; i++) {
        const lcac_instructor_event *e = &sc->instructor[i];
        const long long at =
            lcac_fed_command_tick((long long)llround(e->at_s * LCAC_FED_TICKS_PER_S));
        if (at >= origin + run_ticks)
            break; /* after the run's end: never issued */
        if (e->command == LCAC_INSTRUCT_RESET)
            origin = at;
        if (e->command == LCAC_INSTRUCT_SAVE && nsaves < 16) {
            snprintf(save_name[nsaves], sizeof save_name[nsaves], "%s", e->name);
            save_tick[nsaves] = at;
            save_origin[nsaves++] = origin;
        }
        for (int k = nsaves - 1; e->command == LCAC_INSTRUCT_RESTORE && k >= 0; k--)
            if (strcmp(save_name[k], e->name) == 0) {
                origin = at - (save_tick[k] - save_origin[k]);
                break;
            }
    }
    const long long frames = (origin + run_ticks) / LCAC_FRAME_TICKS;
    lcac_run_files_free(&files);
    return frames;
}

int main(int argc, char **argv)
{
    options o;
    const int a = parse_args(argc, argv, &o);
    if (a != 0) {
        if (a > 0)
            usage(stdout);
        else
            fprintf(stderr, "lcac-federation: try 'lcac-federation --help'\n");
        return a > 0 ? 0 : 2;
    }
    const long long frames = frames_of(o.scenario);
    if (frames <= 0)
        return 1;
    char logs[PATH_MAX];
    snprintf(logs, sizeof logs, "%s/logs", o.out);
    if ((mkdir(o.out, 0755) != 0 && errno != EEXIST) || (mkdir(logs, 0755) != 0 && errno != EEXIST)) {
        fprintf(stderr, "lcac-federation: cannot make %s: %s\n", logs, strerror(errno));
        return 1;
    }
    if (!getenv("CYCLONEDDS_URI"))
        setenv("CYCLONEDDS_URI", LOOPBACK_URI, 1);
    if (getenv("LCAC_URI_DIR") && getenv("LCAC_URI_DIR")[0]) {
        /* one identity per process: lcac-host's threads would share one */
        char uri[PATH_MAX + 16];
        if (o.threads) {
            fprintf(stderr, "lcac-federation: LCAC_URI_DIR (an identity per federate) needs "
                            "--hosting processes\n");
            return 2;
        }
        if (role_uri("launcher", uri, sizeof uri) != 0)
            return 1;
        setenv("CYCLONEDDS_URI", uri, 1);
    }
    char programs[NFED][PATH_MAX];
    for (int i = 0; i < NFED; i++)
        if (find_program(roles[i], programs[i], sizeof programs[i]) != 0) {
            fprintf(stderr, "lcac-federation: the program lcac-%s is not beside %s nor in ../federates\n",
                    roles[i], "this program");
            return 1;
        }

    /* Our own federate, for the progress: it only reads statuses. */
    lcac_fed_options fo;
    char *fargv[] = {argv[0], NULL};
    lcac_fed_parse_args(1, fargv, "launcher", NULL, &fo);
    fo.domain_id = o.domain;
    snprintf(fo.exercise, sizeof fo.exercise, "%s", o.exercise);
    fo.quiet = 1;
    char err[512];
    lcac_fed_install_signals();
    lcac_fed *fed = lcac_fed_join(&fo, err, sizeof err);
    dds_entity_t status_reader = -1;
    if (!fed)
        fprintf(stderr, "lcac-federation: no progress (%s)\n", err);
    else
        status_reader = lcac_fed_reader(
            fed, lcac_fed_topic(fed, &lcac_fom_FederateStatus_desc, LCAC_TOPIC_FEDERATE_STATUS),
            "lcac::status");

    fprintf(stderr, "lcac-federation: %s, %s, %lld frames, domain %d, exercise %s -> %s\n",
            o.scenario, o.mode, frames, o.domain, o.exercise, o.out);
    child kids[NFED + 2]; /* the eight, and standbys of overland and motion */
    memset(kids, 0, sizeof kids);
    const double t0 = lcac_fed_monotonic_s();
    int failed = 0;
    child host = {0};
    if (o.threads) {
        /* one lcac-host process, the federates its threads, in the launch order */
        char host_program[PATH_MAX], host_roles[256] = "";
        for (int k = 0; k < NFED; k++) {
            const size_t used = strlen(host_roles);
            snprintf(host_roles + used, sizeof host_roles - used, "%s%s", k ? "," : "",
                     roles[o.reverse ? NFED - 1 - k : k]);
        }
        host.role = "host";
        if (find_program("host", host_program, sizeof host_program) != 0 ||
            spawn_child(&o, &host, host_program, logs, host_roles) != 0)
            failed = 1;
    } else {
        for (int k = 0; k < NFED; k++) {
            const int i = o.reverse ? NFED - 1 - k : k;
            kids[i].role = roles[i];
            if (k > 0 && o.stagger_s > 0.0) {
                const struct timespec pause = {(time_t)o.stagger_s,
                                               (long)((o.stagger_s - (double)(time_t)o.stagger_s) * 1e9)};
                nanosleep(&pause, NULL);
            }
            if (spawn_child(&o, &kids[i], programs[i], logs, NULL) != 0) {
                failed = 1;
                break;
            }
        }
    }
    int nkids = NFED;
    static const struct { const char *role, *name; int program; } standbys[2] = {
        {"overland", "overland-standby", 5}, {"motion", "motion-standby", 6}};
    for (int k = 0; k < 2 && !o.threads; k++) {
        if (!o.standby[k])
            continue;
        kids[nkids] = (child){.role = standbys[k].role, .name = standbys[k].name, .standby = 1};
        if (!failed && spawn_child(&o, &kids[nkids], programs[standbys[k].program], logs, NULL) != 0)
            failed = 1;
        nkids++;
    }
    for (int i = 0; i < NFED; i++)
        kids[i].role = roles[i];
    child *waited = o.threads ? &host : kids;
    const int n_waited = o.threads ? 1 : nkids;
    int timed_out = 0, interrupted = 0, last_pct = -1;
    double kill_at = -1.0;
    while (reap(waited, n_waited) > 0) {
        const double now = lcac_fed_monotonic_s();
        if (status_reader > 0) {
            read_status(fed, status_reader, kids, nkids);
            lcac_fed_poll_peers(fed, err, sizeof err);
            const child *rec = &kids[NFED - 1];
            int frozen = -1;
            for (int i = 0; i < NFED; i++)
                if (kids[i].have_status && kids[i].last.state == lcac_fom_FROZEN)
                    frozen = i;
            if (frozen >= 0 && last_pct != -2) {
                fprintf(stderr, "\rlcac-federation: frozen at tick %lld",
                        (long long)kids[frozen].last.tick);
                last_pct = -2;
            } else if (frozen < 0 && rec->have_status && rec->last.tick >= 0) {
                const int pct = (int)(100 * (rec->last.tick / LCAC_FRAME_TICKS + 1) / frames);
                if (pct != last_pct) {
                    fprintf(stderr, "\rlcac-federation: %3d%% (tick %lld)", pct,
                            (long long)rec->last.tick);
                    last_pct = pct;
                }
            }
        }
        const int gave_up = failed ? -1 : failed_alone(waited, n_waited);
        if (gave_up >= 0) {
            const child *c = &waited[gave_up];
            fprintf(stderr, "\nlcac-federation: %s failed (exit %d): stopping the federates\n",
                    c->name ? c->name : c->role ? c->role : "lcac-host", WEXITSTATUS(c->status));
            failed = 1;
        }
        if (failed && kill_at < 0.0) {
            kill_all(waited, n_waited, SIGTERM);
            kill_at = now + KILL_GRACE_S;
        }
        if (!timed_out && now - t0 > o.timeout_s) {
            fprintf(stderr, "\nlcac-federation: timeout after %.0f s: stopping the federates\n",
                    o.timeout_s);
            timed_out = 1;
            kill_all(waited, n_waited, SIGTERM);
            kill_at = now + KILL_GRACE_S;
        }
        if (!interrupted && lcac_fed_should_stop(fed)) {
            fprintf(stderr, "\nlcac-federation: interrupted: stopping the federates\n");
            interrupted = 1;
            kill_all(waited, n_waited, SIGTERM);
            kill_at = now + KILL_GRACE_S;
        }
        if (kill_at > 0.0 && now > kill_at) {
            kill_all(waited, n_waited, SIGKILL);
            kill_at = now + 3600.0;
        }
        struct timespec ts = {0, 20000000};
        nanosleep(&ts, NULL);
    }
    const double wall = lcac_fed_monotonic_s() - t0;
    if (status_reader > 0)
        read_status(fed, status_reader, kids, nkids);
    if (fed)
        lcac_fed_resign(fed);
    fprintf(stderr, "\nlcac-federation: done in %.2f s\n", wall);
    int rc = failed || timed_out || interrupted;
    if (o.threads)
        for (int i = 0; i < NFED; i++) {
            /* the host's exit is every hosted federate's */
            kids[i].pid = host.pid;
            kids[i].done = host.done;
            kids[i].status = host.status;
        }
    for (int i = 0; i < nkids; i++) {
        char ex[64];
        const int ok = kids[i].done && WIFEXITED(kids[i].status) && WEXITSTATUS(kids[i].status) == 0;
        if (!ok) {
            const char *who = kids[i].name ? kids[i].name : kids[i].role;
            fprintf(stderr, "lcac-federation: %s: %s (see %s/%s.log)\n", who,
                    exit_text(&kids[i], ex, sizeof ex), logs, who);
            rc = 1;
        }
    }
    write_summary(&o, frames, kids, nkids, wall);
    plots(&o);
    fprintf(stderr, "lcac-federation: %s/summary.txt, %s/%s, %s/recording.sqlite\n", o.out,
            o.out, o.craft_count > 1 ? "trajectory-craft-ID.csv" : "trajectory.csv", o.out);
    return rc;
}
