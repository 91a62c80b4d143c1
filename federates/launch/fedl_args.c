/*
 * fedl_args.c - lcac-federation's command line: parsed, checked, and its
 * --help (fedl_args.h).
 */
#include "fedl_args.h"

#include <errno.h>
#include <stdarg.h>
#include <getopt.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cpu_plan.h"
#include "fed_rt.h"
#include "lcac/exit_codes.h"
#include "lcac/version.h"

#define PROG "lcac-federation"

void lcac_fedl_log(const lcac_fedl_options *o, enum lcac_log_level level, const char *fmt, ...)
{
    if ((int)level > o->log_level_value)
        return;
    va_list ap;
    va_start(ap, fmt);
    lcac_log_vwrite(stderr, level, "launcher", PROG, fmt, ap);
    va_end(ap);
}

/* The synopsis and the options that shape the run. */
static void usage_run(FILE *f)
{
    fprintf(f,
            "usage: lcac-federation [--scenario NAME] [--mode lockstep|realtime] [--out DIR]\n"
            "                       [--domain N] [--exercise NAME] [--reverse] [--timeout S]\n"
            "                       [--stagger S] [--hosting processes|threads]\n"
            "                       [--pilot scenario|external] [--solver realtime|reference]\n"
            "                       [--standby overland|motion|overland,motion]\n"
            "                       [--craft-count N] [--dis HOST:PORT [--dis-every-frame]]\n"
            "                       [--entity-view]\n"
            "                       [--rt-priority N] [--spin-us US] [--pin]\n"
            "                       [--cpu-latency-us US] [--duration S]\n"
            "                       [--log-level error|warning|info|debug]\n"
            "\n"
            "Runs the whole LCAC federation (scenario, weight, visual, media, propulsion,\n"
            "overland, motion, recorder) as processes on loopback and leaves in DIR the\n"
            "trajectory CSV, the SQLite recording, summary.txt and PNG plots.\n"
            "\n"
            "  --scenario NAME   built-in scenario or file (default beach)\n"
            "  --duration S      the run's length, seconds (0 < S <= %d), over the scenario's:\n"
            "                    every federate is given it\n"
            "  --mode MODE       lockstep (default) or realtime\n"
            "  --out DIR         output folder (default lcac-federation-out)\n"
            "  --domain N        DDS domain 0..232 (default 120 + pid %% 111)\n"
            "  --exercise NAME   the partition (default lcac-PID)\n"
            "  --reverse         start the federates in reverse order\n"
            "  --timeout S       the whole run's bound, seconds, frozen time not counted\n"
            "                    (default 600; in real time at least the run's length +\n"
            "                    120 s, so an exercise of hours runs to its end)\n"
            "  --input-timeout S each federate gives up waiting for an input after S seconds\n"
            "                    (its --timeout; default the run's bound, at most 60): below\n"
            "                    the run's bound, a stalled federate is named by the others\n"
            "  --stagger S       wait S seconds between starting two federates (late joiners)\n"
            "  --hosting H       processes (default: one per federate) or threads (all in one\n"
            "                    lcac-host process, one thread each)\n"
            "  --pilot WHO       scenario (default) flies the scenario's timeline; external:\n"
            "                    another program publishes PilotControls(T) every frame\n"
            "  --snapshot-every S  every federate's state saved every S seconds of run time\n"
            "                    in OUT/saves/snapshot-TICK/ for lcac-instructor rewind\n"
            "                    (0 none, up to 3600; default 10; the newest 30 kept)\n"
            "  --solver S        the overland federate's pressure solution: realtime (default)\n"
            "                    or reference (CVODE over each frame; processes hosting only)\n"
            "  --standby ROLES   also start a hot standby of overland and/or motion\n"
            "                    (overland-standby, motion-standby) that takes over the\n"
            "                    outputs if the primary is lost (processes hosting only)\n"
            "  --craft-count N   N craft (ids 1..N, 1..%d; default 1) in the one federation,\n"
            "                    each federate running all of them (keyed instances); every\n"
            "                    craft flies the scenario; N > 1: trajectory-craft-ID.csv\n"
            "  --dis HOST:PORT   also run the DIS gateway (lcac-dis): every craft's Entity\n"
            "                    State PDUs to HOST:PORT over UDP (processes hosting only);\n"
            "                    --dis-every-frame: one every frame, not by the thresholds\n"
            "  --entity-view     also run the entity view (lcac-entity): every craft's\n"
            "                    lcac_EntityState (WGS84, SI) every frame, with QoS any DDS\n"
            "                    reader matches (processes hosting only)\n",
            LCAC_FED_MAX_DURATION_S, LCAC_FED_MAX_CRAFT);
}

/* The real-time tuning options, then where the federates and their
 * security identities are found, and the exit statuses. */
static void usage_tuning(FILE *f)
{
    fprintf(f,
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
            "  --log-level L     error, warning, info (default) or debug: this program's lines\n"
            "                    and every federate's (logs/ROLE.log)\n"
            "  --help            this text\n"
            "  --version         the version and the git revision it was built from\n"
            "The scenario's instructor timeline (FREEZE with a hold, RESET) is applied by\n"
            "every federate at the same tick; lcac-instructor sends the same commands to a\n"
            "running federation.\n"
            "The federates are found beside this program (or in ../federates, or in\n"
            "$LCAC_FEDERATES_DIR).  With LCAC_URI_DIR set (deploy/security/make-pki.sh's\n"
            "folder) each federate ROLE runs with CYCLONEDDS_URI=file://$LCAC_URI_DIR/ROLE.xml\n"
            "and this program with launcher.xml (DDS Security, one identity each).\n"
            "%s",
            LCAC_FED_CPU_LATENCY_US_MAX, LCAC_FED_CPU_LATENCY_PATH, LCAC_EXIT_CODES_HELP);
}

void lcac_fedl_usage(FILE *f)
{
    usage_run(f);
    usage_tuning(f);
}

int lcac_fedl_any_standby(const lcac_fedl_options *o)
{
    for (int r = 0; r < LCAC_FEDL_NROLES; r++)
        if (o->standby[r])
            return 1;
    return 0;
}

/* --NAME's argument, an integer lo..hi, into *v (may be NULL: the text is
 * passed on as it is); 0, or -1 with a message on stderr. */
static int integer_option(const char *name, const char *arg, long lo, long hi, long *v)
{
    char *end;
    errno = 0;
    const long x = strtol(arg, &end, 10);
    if (end == arg || *end != '\0' || errno == ERANGE || x < lo || x > hi) {
        lcac_usage_error(PROG, "--%s: an integer %ld..%ld, got '%s'", name, lo, hi, arg);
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
        lcac_usage_error(PROG, "--%s: seconds > 0, got '%s'", name, arg);
        return -1;
    }
    *v = x;
    return 0;
}

/* --NAME's argument, one of the words a or b: 1 for b, 0 for a, or -1
 * with a message on stderr. */
static int choice_option(const char *name, const char *arg, const char *a, const char *b)
{
    if (strcmp(arg, a) == 0)
        return 0;
    if (strcmp(arg, b) == 0)
        return 1;
    lcac_usage_error(PROG, "--%s: %s or %s, got '%s'", name, a, b, arg);
    return -1;
}

/* --standby ROLES into o->standby; 0, or -1 with a message on stderr. */
static int standby_option(const char *arg, lcac_fedl_options *o)
{
    const int both = strcmp(arg, "overland,motion") == 0 || strcmp(arg, "motion,overland") == 0;
    o->standby[LCAC_FEDL_OVERLAND] = both || strcmp(arg, "overland") == 0;
    o->standby[LCAC_FEDL_MOTION] = both || strcmp(arg, "motion") == 0;
    if (!lcac_fedl_any_standby(o)) {
        lcac_usage_error(PROG, "--standby: overland, motion or overland,motion, got '%s'", arg);
        return -1;
    }
    return 0;
}

/* The options that choose among words (and --stagger): 0, or -1 with a
 * message on stderr. */
static int choice_options(int ch, char *arg, lcac_fedl_options *o)
{
    int c = 0;
    char *end;
    switch (ch) {
    case 'g':
        o->stagger_s = strtod(arg, &end);
        if (end == arg || *end != '\0' || !(o->stagger_s >= 0.0 && o->stagger_s <= 60.0)) {
            lcac_usage_error(PROG, "--stagger: seconds in [0, 60], got '%s'", arg);
            return -1;
        }
        break;
    case 'H':
        if ((c = choice_option("hosting", arg, "processes", "threads")) >= 0)
            o->threads = c;
        break;
    case 'p':
        if ((c = choice_option("pilot", arg, "scenario", "external")) >= 0)
            o->external_pilot = c;
        break;
    case 'S':
        if ((c = choice_option("solver", arg, "realtime", "reference")) >= 0)
            o->solver = arg;
        break;
    case 'm':
        if ((c = choice_option("mode", arg, "lockstep", "realtime")) >= 0)
            o->mode = arg;
        break;
    case 'B': c = standby_option(arg, o); break;
    default: c = -1;
    }
    return c < 0 ? -1 : 0;
}

/* --duration S and --log-level LEVEL, checked as a federate checks them
 * and passed on to every federate as they are: 0, or -1 with a message. */
static int run_options(int ch, const char *arg, lcac_fedl_options *o)
{
    if (ch == 'G') {
        enum lcac_log_level level;
        if (lcac_log_level_parse(arg, &level) != 0) {
            lcac_usage_error(PROG, "--log-level: %s, got '%s'", LCAC_LOG_LEVELS, arg);
            return -1;
        }
        o->log_level = arg;
        o->log_level_value = (int)level;
        return 0;
    }
    char *end;
    errno = 0;
    const double d = strtod(arg, &end);
    if (errno || end == arg || *end != '\0' || !(d > 0.0) || d > LCAC_FED_MAX_DURATION_S) {
        lcac_usage_error(PROG, "--duration: seconds in (0, %d], got '%s'",
                         LCAC_FED_MAX_DURATION_S, arg);
        return -1;
    }
    o->duration = arg;
    o->duration_s = d;
    return 0;
}

/* --snapshot-every S, checked as the scenario federate checks it and
 * passed on to it: 0, or -1 with a message. */
static int snapshot_option(const char *arg, lcac_fedl_options *o)
{
    char *end;
    errno = 0;
    const double s = strtod(arg, &end);
    if (errno || end == arg || *end != '\0' || !(s >= 0.0 && s <= 3600.0)) {
        lcac_usage_error(PROG, "--snapshot-every: seconds in [0, 3600], got '%s'", arg);
        return -1;
    }
    o->snapshot_every = arg;
    return 0;
}

/* The options that take a name, a count or a number of seconds, and
 * those passed on to the federates as they are once checked (NULL for
 * integer_option's value): 0, or -1 with a message on stderr. */
static int value_options(int ch, char *arg, lcac_fedl_options *o)
{
    long v = 0;
    switch (ch) {
    case 'e':
        if (!arg[0] || strlen(arg) >= sizeof o->exercise) {
            lcac_usage_error(PROG, "--exercise: 1 to %zu characters", sizeof o->exercise - 1);
            return -1;
        }
        snprintf(o->exercise, sizeof o->exercise, "%s", arg);
        return 0;
    case 'N':
        if (integer_option("craft-count", arg, 1, LCAC_FED_MAX_CRAFT, &v) != 0)
            return -1;
        o->craft_count = (int)v;
        return 0;
    case 'd':
        if (integer_option("domain", arg, 0, 232, &v) != 0)
            return -1;
        o->domain = (int)v;
        return 0;
    case 'P':
        if (integer_option("rt-priority", arg, 1, LCAC_FED_RT_PRIORITY_MAX, NULL) != 0)
            return -1;
        o->rt_priority = arg;
        return 0;
    case 'W':
        if (integer_option("spin-us", arg, 0, LCAC_FED_SPIN_US_MAX, NULL) != 0)
            return -1;
        o->spin_us = arg;
        return 0;
    case 'L':
        if (integer_option("cpu-latency-us", arg, 0, LCAC_FED_CPU_LATENCY_US_MAX, NULL) != 0)
            return -1;
        o->cpu_latency_us = arg;
        return 0;
    case 't':
        o->timeout_given = 1;
        return seconds_option("timeout", arg, &o->timeout_s);
    case 'J': return seconds_option("input-timeout", arg, &o->input_timeout_s);
    case 'K': return snapshot_option(arg, o);
    case 'T': return run_options(ch, arg, o);
    case 'G': return run_options(ch, arg, o);
    default: return -1;
    }
}

/* One option of getopt_long's: 0, 1 for --help, 2 for --version, or -1
 * (a message on stderr). */
static int take_option(int ch, char *arg, lcac_fedl_options *o)
{
    switch (ch) {
    case 'V': return 2;
    case 'I': o->pin = 1; return 0;
    case 'D': o->dis = arg; return 0;
    case 'E': o->dis_every_frame = 1; return 0;
    case 'Y': o->entity_view = 1; return 0;
    case 's': o->scenario = arg; return 0;
    case 'o': o->out = arg; return 0;
    case 'r': o->reverse = 1; return 0;
    case 'h': return 1;
    case 'g': case 'H': case 'p': case 'S': case 'm': case 'B': return choice_options(ch, arg, o);
    default: return value_options(ch, arg, o);
    }
}

/* The combinations the run cannot honour, and --pin's CPU lists: 0, or -1
 * with a message on stderr. */
static int check_options(lcac_fedl_options *o)
{
    if (lcac_fedl_any_standby(o) && o->threads) {
        lcac_usage_error(PROG, "--standby needs --hosting processes");
        return -1;
    }
    if (lcac_fedl_any_standby(o) && o->craft_count > 1) {
        lcac_usage_error(PROG, "--standby runs one craft: not with --craft-count %d",
                         o->craft_count);
        return -1;
    }
    if (o->solver && o->threads) {
        lcac_usage_error(PROG, "--solver needs --hosting processes");
        return -1;
    }
    if (o->dis_every_frame && !o->dis) {
        lcac_usage_error(PROG, "--dis-every-frame needs --dis HOST:PORT");
        return -1;
    }
    if (o->dis && (!strrchr(o->dis, ':') || strrchr(o->dis, ':') == o->dis)) {
        lcac_usage_error(PROG, "--dis: HOST:PORT, got '%s'", o->dis);
        return -1;
    }
    if (o->dis && o->threads) {
        lcac_usage_error(PROG, "--dis needs --hosting processes");
        return -1;
    }
    if (o->entity_view && o->threads) {
        lcac_usage_error(PROG, "--entity-view needs --hosting processes");
        return -1;
    }
    char pin_err[160];
    if (o->pin && lcac_cpu_plan(o->pin_path, sizeof o->pin_path, o->pin_rest, sizeof o->pin_rest,
                                pin_err, sizeof pin_err) != 0) {
        lcac_usage_error(PROG, "--pin: %s", pin_err);
        return -1;
    }
    return 0;
}

int lcac_fedl_parse_args(int argc, char **argv, lcac_fedl_options *o)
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
        {"input-timeout", required_argument, NULL, 'J'}, {"dis", required_argument, NULL, 'D'},
        {"dis-every-frame", no_argument, NULL, 'E'}, {"version", no_argument, NULL, 'V'},
        {"duration", required_argument, NULL, 'T'}, {"log-level", required_argument, NULL, 'G'},
        {"snapshot-every", required_argument, NULL, 'K'},
        {"entity-view", no_argument, NULL, 'Y'},
        {NULL, 0, NULL, 0}};
    const long pid = (long)getpid();
    *o = (lcac_fedl_options){.scenario = "beach", .out = "lcac-federation-out",
                             .mode = "lockstep", .domain = (int)(120 + pid % 111),
                             .timeout_s = 600.0, .craft_count = 1,
                             .log_level_value = LCAC_LOG_LEVEL_DEFAULT};
    snprintf(o->exercise, sizeof o->exercise, "lcac-%ld", pid);
    int ch;
    opterr = 0; /* the messages in lcac_usage_error's wording */
    while ((ch = getopt_long(argc, argv, ":s:m:o:d:e:rt:h", longopts, NULL)) != -1) {
        if (ch == '?' || ch == ':') {
            lcac_option_error(PROG, ch, argv[optind - 1], optopt);
            return -1;
        }
        const int taken = take_option(ch, optarg, o);
        if (taken != 0)
            return taken;
    }
    if (optind < argc) {
        lcac_usage_error(PROG, "unexpected argument '%s'", argv[optind]);
        return -1;
    }
    return check_options(o);
}
