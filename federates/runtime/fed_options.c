/*
 * fed_options.c - every federate's command line (lcac_fed_parse_args, fed.h).
 *
 * lcac_fed_parse_args uses getopt_long and therefore getopt's global state:
 * it is not thread-safe and must be called before the federate threads
 * start (it resets getopt itself, so several federates may parse one after
 * another).
 */
#include "fed_private.h"

#include <getopt.h>
#include <errno.h>
#include <inttypes.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "lcac/exit_codes.h"
#include "lcac/log.h"
#include "lcac/version.h"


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
            "  -Q, --qos FILE          QoS profile file (default: $LCAC_QOS_FILE, else the\n"
            "                          installed data's qos/lcac_qos.xml)\n"
            "  -s, --scenario NAME     built-in scenario or scenario file (default: beach)\n"
            "      --duration S        the run's length in seconds, 0 < S <= %d, over the\n"
            "                          scenario's (every federate of a run alike)\n"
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
            "      --log-level LEVEL   log %s and the levels before it\n"
            "                          (default: info)\n"
            "  -h, --help              this help\n"
            "      --version           the version and the git revision it was built from\n"
            "%s",
            prog, role, role, LCAC_FED_MAX_CRAFT, LCAC_FED_MAX_DURATION_S,
            LCAC_FED_RT_PRIORITY_MAX, LCAC_FED_SPIN_US_MAX, LCAC_FED_CPU_LATENCY_US_MAX,
            LCAC_FED_CPU_LATENCY_PATH, LCAC_LOG_LEVELS, LCAC_EXIT_CODES_HELP);
    if (extra_usage && extra_usage[0]) {
        fprintf(out, "\n%s", extra_usage);
        if (extra_usage[strlen(extra_usage) - 1] != '\n')
            fputc('\n', out);
    }
}

/* Every usage error in lcac_usage_error's one wording. */
static void usage_error(const char *prog, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

static void usage_error(const char *prog, const char *fmt, ...)
{
    char msg[400];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    lcac_usage_error(prog, "%s", msg);
}

/* getopt values of the long options that have no short one */
#define OPT_RT_PRIORITY 1000
#define OPT_SPIN_US 1001
#define OPT_CPUS 1002
#define OPT_CPU_LATENCY_US 1003
#define OPT_VERSION 1004
#define OPT_LOG_LEVEL 1005
#define OPT_DURATION 1006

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
int fed_exercise_ok(const char *s)
{
    return s[0] != '\0' && strpbrk(s, "*?[]\\") == NULL;
}

static void options_default(lcac_fed_options *o, const char *role)
{
    memset(o, 0, sizeof *o);
    fed_copy_bounded(o->role, sizeof o->role, role);
    fed_copy_bounded(o->name, sizeof o->name, role);
    o->domain_id = 0;
    fed_copy_bounded(o->exercise, sizeof o->exercise, "lcac");
    o->craft_id = 1;
    o->craft_count = 1;
    o->mode = LCAC_FED_LOCKSTEP;
    const char *qp = lcac_qos_default_path();
    if (!qp || fed_copy_bounded(o->qos_path, sizeof o->qos_path, qp) != 0)
        o->qos_path[0] = '\0';
    fed_copy_bounded(o->scenario, sizeof o->scenario, "beach");
    o->timeout_s = 30.0;
    fed_copy_bounded(o->save_dir, sizeof o->save_dir, "lcac-saves");
    o->terrain_hash = 0;
    o->quiet = 0;
    o->log_level = LCAC_LOG_LEVEL_DEFAULT;
    o->duration_s = 0.0;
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

/* One option's value, with what its messages need: the program and the
 * option as typed ("--name" or "-n"). */
typedef struct option_value {
    const char *prog, *label, *value;
    lcac_fed_options *o;
} option_value;

/* The options that name the federate and its place: -n -d -e -c -N -m. */
static int set_identity(int c, const option_value *a)
{
    lcac_fed_options *o = a->o;
    const char *prog = a->prog, *label = a->label, *optarg = a->value;
    long v;
    switch (c) {
    case 'n':
        if (!optarg[0] || fed_copy_bounded(o->name, sizeof o->name, optarg) != 0) {
            usage_error(prog, "%s: the instance name must be 1 to %d characters, got '%s'", label,
                        LCAC_FED_NAME_LEN - 1, optarg);
            return -1;
        }
        return 0;
    case 'd':
        /* RTPS maps the domain id to UDP ports 7400 + 250 * id + ...: 232 is the last that fits */
        if (parse_long(optarg, 0, 232, &v) != 0) {
            usage_error(prog, "%s: the domain id must be an integer 0..232, got '%s'", label, optarg);
            return -1;
        }
        o->domain_id = (int)v;
        return 0;
    case 'e':
        if (!fed_exercise_ok(optarg) || fed_copy_bounded(o->exercise, sizeof o->exercise, optarg) != 0) {
            usage_error(prog,
                        "%s: the exercise name must be 1 to %d characters without '*', '?', "
                        "'[', ']' or '\\' (it is a DDS partition), got '%s'",
                        label, LCAC_FED_NAME_LEN - 1, optarg);
            return -1;
        }
        return 0;
    case 'c':
        if (parse_long(optarg, 0, INT32_MAX, &v) != 0) {
            usage_error(prog, "%s: the craft id must be an integer >= 0, got '%s'", label, optarg);
            return -1;
        }
        o->craft_id = (int)v;
        return 0;
    case 'N':
        if (parse_long(optarg, 1, LCAC_FED_MAX_CRAFT, &v) != 0) {
            usage_error(prog, "%s: the craft count must be an integer 1..%d, got '%s'", label,
                        LCAC_FED_MAX_CRAFT, optarg);
            return -1;
        }
        o->craft_count = (int)v;
        return 0;
    default: /* 'm' */
        if (strcmp(optarg, "lockstep") == 0)
            o->mode = LCAC_FED_LOCKSTEP;
        else if (strcmp(optarg, "realtime") == 0)
            o->mode = LCAC_FED_REALTIME;
        else {
            usage_error(prog, "%s: the mode must be 'lockstep' or 'realtime', got '%s'", label, optarg);
            return -1;
        }
        return 0;
    }
}

/* The options that name files and the lockstep timeout: -S -Q -s -t. */
static int set_files(int c, const option_value *a)
{
    lcac_fed_options *o = a->o;
    const char *prog = a->prog, *label = a->label, *optarg = a->value;
    if (c == 'S' && (!optarg[0] || fed_copy_bounded(o->save_dir, sizeof o->save_dir, optarg) != 0)) {
        usage_error(prog, "%s: the save folder must be 1 to %zu characters", label,
                    sizeof o->save_dir - 1);
        return -1;
    }
    if (c == 'Q' && (!optarg[0] || fed_copy_bounded(o->qos_path, sizeof o->qos_path, optarg) != 0)) {
        usage_error(prog, "%s: the QoS file name must be 1 to %zu characters", label,
                    sizeof o->qos_path - 1);
        return -1;
    }
    if (c == 's' && (!optarg[0] || fed_copy_bounded(o->scenario, sizeof o->scenario, optarg) != 0)) {
        usage_error(prog, "%s: the scenario must be 1 to %zu characters", label,
                    sizeof o->scenario - 1);
        return -1;
    }
    if (c == 't') {
        char *end;
        errno = 0;
        double t = strtod(optarg, &end);
        if (errno || end == optarg || *end != '\0' || !(t > 0.0) || !isfinite(t)) {
            usage_error(prog, "%s: the timeout must be a number of seconds > 0, got '%s'", label,
                        optarg);
            return -1;
        }
        o->timeout_s = t;
    }
    return 0;
}

/* The real-time options: --rt-priority --spin-us --cpus --cpu-latency-us. */
static int set_realtime(int c, const option_value *a)
{
    lcac_fed_options *o = a->o;
    const char *prog = a->prog, *label = a->label, *optarg = a->value;
    long v;
    char why[160];
    switch (c) {
    case OPT_RT_PRIORITY:
        if (parse_long(optarg, 1, LCAC_FED_RT_PRIORITY_MAX, &v) != 0) {
            usage_error(prog, "%s: the priority must be an integer 1..%d, got '%s'", label,
                        LCAC_FED_RT_PRIORITY_MAX, optarg);
            return -1;
        }
        o->rt_priority = (int)v;
        return 0;
    case OPT_SPIN_US:
        if (parse_long(optarg, 0, LCAC_FED_SPIN_US_MAX, &v) != 0) {
            usage_error(prog, "%s: the spin must be an integer 0..%d microseconds, got '%s'",
                        label, LCAC_FED_SPIN_US_MAX, optarg);
            return -1;
        }
        o->spin_us = (int)v;
        return 0;
    case OPT_CPUS:
        if (lcac_fed_cpus_check(optarg, why, sizeof why) != 0) {
            usage_error(prog, "%s: %s", label, why);
            return -1;
        }
        if (fed_copy_bounded(o->cpus, sizeof o->cpus, optarg) != 0) {
            usage_error(prog, "%s: the CPU list must be under %zu characters", label,
                        sizeof o->cpus);
            return -1;
        }
        return 0;
    default: /* OPT_CPU_LATENCY_US */
        if (parse_long(optarg, 0, LCAC_FED_CPU_LATENCY_US_MAX, &v) != 0) {
            usage_error(prog, "%s: the CPU latency must be an integer 0..%d microseconds, "
                        "got '%s'", label, LCAC_FED_CPU_LATENCY_US_MAX, optarg);
            return -1;
        }
        o->cpu_latency_us = (int)v;
        o->hold_cpu_latency = 1;
        return 0;
    }
}

/* The run's length and the log's level: --duration --log-level. */
static int set_run(int c, const option_value *a)
{
    lcac_fed_options *o = a->o;
    if (c == OPT_LOG_LEVEL) {
        enum lcac_log_level level;
        if (lcac_log_level_parse(a->value, &level) != 0) {
            usage_error(a->prog, "%s: the level must be %s, got '%s'", a->label,
                        LCAC_LOG_LEVELS, a->value);
            return -1;
        }
        o->log_level = (int)level;
        return 0;
    }
    char *end;
    errno = 0;
    const double d = strtod(a->value, &end);
    if (errno || end == a->value || *end != '\0' || !(d > 0.0) || d > LCAC_FED_MAX_DURATION_S) {
        usage_error(a->prog, "%s: the duration must be seconds in (0, %d], got '%s'", a->label,
                    LCAC_FED_MAX_DURATION_S, a->value);
        return -1;
    }
    o->duration_s = d;
    return 0;
}

/* 1 with the reason in why when the options ask for a rejoin (fed_rejoin.h)
 * this federate cannot make lossless (its role, or real time); else 0. */
static int rejoin_refused(const lcac_fed_options *o, char *why, size_t why_size)
{
    if (o->mode == LCAC_FED_REALTIME) {
        snprintf(why, why_size, "lockstep only: in real time the others went on without this "
                                "federate's frames, which no restart gives back");
        return 1;
    }
    if (strcmp(o->role, "media") == 0 || strcmp(o->role, "visual") == 0)
        return 0;
    /* what each other role holds that its inputs do not give back: a
     * transient-local sample lives in its writer, so the killed process's
     * own outputs are gone with it (federates/README.md, "Rejoin") */
    static const struct {
        const char *role, *loss;
    } refused[] = {
        {"propulsion", "its fan speed (the lag toward the lift throttle since the run began) is "
                       "carried only by its own FanFlow samples, whose history died with it"},
        {"overland", "its pressures and terrain-pumping memory are in no sample anyone keeps; "
                     "run a hot standby (--standby) instead"},
        {"motion", "its state is carried only by its own CraftState samples, whose history died "
                   "with it; run a hot standby (--standby) instead"},
        {"scenario", "the instructor's timeline and the pilot's commands are not rebuilt"},
        {"weight", "its one sample is static data, which its readers hold already"},
        {"recorder", "the recording of the frames missed is not rebuilt"},
    };
    for (size_t i = 0; i < sizeof refused / sizeof refused[0]; i++)
        if (strcmp(o->role, refused[i].role) == 0) {
            snprintf(why, why_size, "the %s federate cannot rejoin without loss: %s", o->role,
                     refused[i].loss);
            return 1;
        }
    snprintf(why, why_size, "role '%s' cannot rejoin", o->role);
    return 1;
}

/* What the options say together: the craft range fits, --rejoin runs one
 * craft of a federate that can rejoin.  0, or -1 with the message. */
static int check_together(const char *prog, const lcac_fed_options *o)
{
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
    if (o->rejoin && rejoin_refused(o, why, sizeof why)) {
        usage_error(prog, "--rejoin: %s", why);
        return -1;
    }
    return 0;
}

static const struct option fed_longopts[] = {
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
    {"version", no_argument, NULL, OPT_VERSION},
    {"log-level", required_argument, NULL, OPT_LOG_LEVEL},
    {"duration", required_argument, NULL, OPT_DURATION},
    {NULL, 0, NULL, 0}};

/* One option getopt_long returned: 0 taken, 1 --help or --version (printed),
 * -1 an error (printed).  at is where the option started in argv, for the messages. */
static int take_option(int c, int longindex, int at, int argc, char **argv, const char *role,
                       const char *extra_usage, lcac_fed_options *o)
{
    const char *prog = argv[0] ? argv[0] : "lcac-federate";
    char label[64]; /* "--name" or "-n", as typed */
    if (longindex >= 0)
        snprintf(label, sizeof label, "--%s", fed_longopts[longindex].name);
    else
        snprintf(label, sizeof label, "-%c", (char)c);
    const option_value a = {prog, label, optarg, o};
    switch (c) {
    case 'n': case 'd': case 'e': case 'c': case 'N': case 'm':
        return set_identity(c, &a);
    case 'S': case 'Q': case 's': case 't':
        return set_files(c, &a);
    case OPT_RT_PRIORITY: case OPT_SPIN_US: case OPT_CPUS: case OPT_CPU_LATENCY_US:
        return set_realtime(c, &a);
    case OPT_LOG_LEVEL: case OPT_DURATION:
        return set_run(c, &a);
    case 'R':
        o->rejoin = 1;
        return 0;
    case 'q':
        o->quiet = 1;
        return 0;
    case 'h':
        print_usage(stdout, lcac_program_name(prog), role, extra_usage);
        return 1;
    case OPT_VERSION:
        lcac_print_version(stdout, prog);
        return 1;
    default: /* ':' or '?' */
        option_error(prog, fed_longopts, c, at < argc ? argv[at] : NULL, optopt);
        return -1;
    }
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
    for (;;) {
        int longindex = -1;
        const int at = optind ? optind : 1; /* where the option about to be parsed starts */
        const int c = getopt_long(argc, argv, "+:n:d:e:c:N:m:Q:s:t:S:Rqh", fed_longopts, &longindex);
        if (c == -1)
            break;
        const int rc = take_option(c, longindex, at, argc, argv, role, extra_usage, o);
        if (rc != 0)
            return rc;
    }
    if (optind < argc) {
        usage_error(prog, "unexpected argument '%s'", argv[optind]);
        return -1;
    }
    return check_together(prog, o);
}
