/*
 * lcac-instructor - the instructor's console: asks a running federation to
 * FREEZE, RUN, RESET, SAVE NAME, RESTORE NAME, REWIND to a run time, or STOP.
 *
 *   lcac-instructor COMMAND [NAME] [--to-s T] [--wait S] [--domain N] [--exercise NAME] ...
 *
 * COMMAND: freeze, run, reset, stop, save NAME / restore NAME, rewind
 * --to-s T (back to the run as it was at T seconds: the instructor's
 * latest snapshot at or before T, fed_snapshots.h), or seek TICK (in a
 * replay's exercise, whose instructor is lcac-replay).
 *
 * It joins the exercise as a federate of role "instructor-console" and
 * publishes a request (FederationControl with serial < 0, tick -1); the
 * instructor (the scenario federate) schedules it as a command at a tick
 * on the command grid (fed_run.h) that every federate applies.  With
 * --wait it then waits up to S seconds until the federates that run
 * frames report the command done (FREEZE: all FROZEN; RUN: none FROZEN;
 * STOP: none alive; RESET, REWIND: acknowledged is done) and
 * prints each one's state and tick.  Exit (lcac/exit_codes.h) 0 when the
 * request was acknowledged (and, with --wait, done), 4 when no federation
 * acknowledged it or it was not done within --wait, 1 when the console
 * could not join, 2 for a usage error.
 */
#include <errno.h>
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fed.h"
#include "fed_args.h"
#include "fed_fom.h"
#include "fed_roles.h"
#include "fed_run.h"
#include "fedl_uri.h"
#include "fom.h"
#include "lcac/exit_codes.h"
#include "lcac/version.h"

#define PROG "lcac-instructor"

static const char *const frame_roles[] = {"scenario", "visual",   "media",
                                          "propulsion", "overland", "motion"};
#define N_FRAME_ROLES (sizeof frame_roles / sizeof frame_roles[0])

static const char extra_usage[] =
    "COMMAND: freeze, run, reset, stop, save NAME, restore NAME, rewind --to-s T, or\n"
    "seek TICK.  The request goes to the instructor (the scenario federate, or\n"
    "lcac-replay in a replay's exercise), which schedules it for every federate at\n"
    "one tick.  A restore names an earlier save of the same run; a rewind goes back\n"
    "to the run as it was at T seconds of run time, from the latest of the snapshots\n"
    "the federation takes every --snapshot-every seconds; a seek (a replay's) goes on\n"
    "from that tick of the recording; a replay pauses on freeze and resumes on run.\n";

static int command_of(const char *word)
{
    static const struct { const char *name; lcac_fom_ControlCommand c; } known[] = {
        {"freeze", lcac_fom_FREEZE}, {"run", lcac_fom_RUN}, {"reset", lcac_fom_RESET},
        {"stop", lcac_fom_STOP}, {"save", lcac_fom_SAVE}, {"restore", lcac_fom_RESTORE},
        {"rewind", lcac_fom_REWIND}, {"seek", lcac_fom_SEEK}};
    for (size_t i = 0; i < sizeof known / sizeof known[0]; i++)
        if (strcmp(word, known[i].name) == 0)
            return (int)known[i].c;
    return -1;
}

/* Done when every frame role satisfies the command's condition. */
static int done(const lcac_fed *f, int command)
{    for (size_t i = 0; i < N_FRAME_ROLES; i++) {
        int alive = 0;
        const int st = lcac_fed_peer_state(f, frame_roles[i], &alive);
        if (command == lcac_fom_FREEZE && st != lcac_fom_FROZEN)
            return 0;
        if (command == lcac_fom_RUN && (st == lcac_fom_FROZEN || st < 0))
            return 0;
        if (command == lcac_fom_STOP && alive)
            return 0;
    }
    return 1;
}

static void report(const lcac_fed *f)
{
    static const char *const names[] = {"JOINING", "READY", "RUNNING", "FROZEN", "RESIGNED",
                                        "REFUSED"};
    for (size_t i = 0; i < N_FRAME_ROLES; i++) {
        const int st = lcac_fed_peer_state(f, frame_roles[i], NULL);
        printf("  %-10s %-8s tick %lld\n", frame_roles[i],
               st >= 0 && st < 6 ? names[st] : "unseen", lcac_fed_peer_tick(f, frame_roles[i]));
    }
}

/* A federate hears a request only from a writer it can name (fed_admit.h):
 * the console stays LINGER_S after publishing, so that every federate,
 * polling at its frame rate or faster, learns the console's writer while
 * it is still there, however late it takes the sample. */
#define LINGER_S 0.5

static void linger(lcac_fed *f)
{
    char err[256];
    for (int k = 0; k < (int)(LINGER_S / 0.01) && !lcac_fed_should_stop(f); k++) {
        (void)lcac_fed_poll_peers(f, err, sizeof err);
        nanosleep(&(struct timespec){0, 10000000}, NULL);
    }
}

/* The instructor (the scenario federate) seen alive, in any state (a
 * frozen federation too), within timeout_s: 0, or -1 with a message. */
static int wait_instructor(lcac_fed *f, double timeout_s, char *err, size_t err_size)
{
    const long long polls = (long long)(timeout_s / 0.01) + 1;
    for (long long k = 0; k < polls && !lcac_fed_should_stop(f); k++) {
        int alive = 0;
        if (lcac_fed_poll_peers(f, err, err_size) != 0)
            return -1;
        if (lcac_fed_peer_state(f, "scenario", &alive) >= 0 && alive)
            return 0;
        /* a replay's exercise: the replay is its instructor */
        if (lcac_fed_peer_state(f, LCAC_FED_ROLE_REPLAY, &alive) >= 0 && alive)
            return 0;
        const struct timespec pause = {0, 10000000};
        nanosleep(&pause, NULL);
    }
    snprintf(err, err_size, "no instructor (the scenario federate) in the exercise within %.1f s",
             timeout_s);
    return -1;
}

/* The console's own command line: the few common options it uses (the
 * federation to reach, how long to wait, its log) and --wait, not the
 * frame federates' (lcac_fed_parse_args checks and fills them from the
 * argv built here, so the values are refused as a federate refuses them).
 * The words left, in any place, are the command and a save's name. */
typedef struct console_args {
    int command;           /* an lcac_fom_ControlCommand, or -1 none given */
    const char *save_name; /* save NAME, restore NAME: the name; else NULL */
    double wait_s;         /* --wait S; 0 none */
    double to_s;           /* rewind --to-s T: the run time to go back to, s; < 0 none */
    char *common[16];      /* argv of the common options for lcac_fed_parse_args */
    int ncommon;
} console_args;

static void console_usage(void)
{
    printf("usage: lcac-instructor freeze|run|reset|stop|save NAME|restore NAME|rewind --to-s T|\n"
           "                       seek TICK [options]\n"
           "\n%s"
           "  -d, --domain ID       the federation's DDS domain id, 0..232 (default 0)\n"
           "  -e, --exercise NAME   its exercise, the DDS partition (default lcac)\n"
           "  -Q, --qos FILE        QoS profile file (default $LCAC_QOS_FILE, else the\n"
           "                        installed data's qos/lcac_qos.xml)\n"
           "  -t, --timeout S       wait for the instructor and its acknowledgement up to S\n"
           "                        seconds (default 30)\n"
           "      --to-s T          rewind: the run time to go back to, seconds (0..86400)\n"
           "      --wait S          then wait up to S seconds (0..3600) until the frame\n"
           "                        federates report it done, and show their states\n"
           "  -n, --name NAME       this console's name in the exercise (default\n"
           "                        instructor-console)\n"
           "  -q, --quiet           no log on stderr\n"
           "      --log-level L     %s (default info)\n"
           "  -h, --help            this text\n"
           "      --version         the version and the git revision it was built from\n"
           "%s",
           extra_usage, LCAC_LOG_LEVELS, LCAC_EXIT_CODES_HELP);
}

/* The command words left by getopt_long (which moves them to the end):
 * 0, or LCAC_EXIT_USAGE with the message. */
static int take_command(console_args *a, int argc, char **argv, int at)
{
    if (at >= argc)
        return lcac_usage_error(PROG, "give a command: freeze, run, reset, stop, save NAME, "
                                      "restore NAME, rewind --to-s T or seek TICK");
    a->command = command_of(argv[at]);
    if (a->command < 0)
        return lcac_usage_error(PROG, "unknown command '%s' (freeze, run, reset, stop, save, "
                                      "restore, rewind, seek)", argv[at]);
    if ((a->command == lcac_fom_REWIND) != (a->to_s >= 0.0))
        return lcac_usage_error(PROG, a->to_s >= 0.0 ? "--to-s is for rewind"
                                                     : "rewind needs --to-s T");
    const int named = a->command == lcac_fom_SAVE || a->command == lcac_fom_RESTORE ||
                      a->command == lcac_fom_SEEK; /* seek TICK: a replay's */
    if (named && (at + 1 >= argc ||
                  strlen(argv[at + 1]) >= sizeof(((lcac_fom_FederationControl *)0)->argument)))
        return lcac_usage_error(PROG, "%s needs %s (under %zu characters)", argv[at],
                                a->command == lcac_fom_SEEK ? "the tick" : "the save's name",
                                sizeof(((lcac_fom_FederationControl *)0)->argument));
    a->save_name = named ? argv[at + 1] : NULL;
    if (at + 1 + named < argc)
        return lcac_usage_error(PROG, "unexpected argument '%s'", argv[at + 1 + named]);
    return 0;
}

/* --wait S: 0, or LCAC_EXIT_USAGE with the message. */
static int take_wait(console_args *a, const char *arg)
{
    char *end;
    errno = 0;
    a->wait_s = strtod(arg, &end);
    if (errno || end == arg || *end != '\0' || !(a->wait_s >= 0.0 && a->wait_s <= 3600.0))
        return lcac_usage_error(PROG, "--wait: seconds in [0, 3600], got '%s'", arg);
    return 0;
}

/* --to-s T: 0, or LCAC_EXIT_USAGE with the message. */
static int take_to_s(console_args *a, const char *arg)
{
    char *end;
    errno = 0;
    a->to_s = strtod(arg, &end);
    if (errno || end == arg || *end != '\0' || !(a->to_s >= 0.0 && a->to_s <= 86400.0))
        return lcac_usage_error(PROG, "--to-s: seconds in [0, 86400], got '%s'", arg);
    return 0;
}

/* argv into a: 0 to run, 1 when --help or --version was printed, or
 * LCAC_EXIT_USAGE with the message. */
static int parse_console(int argc, char **argv, console_args *a)
{
    static const struct option longopts[] = {
        {"domain", required_argument, NULL, 'd'}, {"exercise", required_argument, NULL, 'e'},
        {"qos", required_argument, NULL, 'Q'},    {"timeout", required_argument, NULL, 't'},
        {"name", required_argument, NULL, 'n'},   {"quiet", no_argument, NULL, 'q'},
        {"log-level", required_argument, NULL, 'L'}, {"wait", required_argument, NULL, 'w'},
        {"to-s", required_argument, NULL, 'T'},
        {"help", no_argument, NULL, 'h'},         {"version", no_argument, NULL, 'V'},
        {NULL, 0, NULL, 0}};
    *a = (console_args){.command = -1, .to_s = -1.0, .common = {argv[0]}, .ncommon = 1};
    opterr = 0;
    int ch, longindex;
    while ((ch = getopt_long(argc, argv, ":d:e:Q:t:n:qh", longopts, &longindex)) != -1) {
        if (ch == '?' || ch == ':')
            return lcac_option_error(PROG, ch, argv[optind - 1], optopt);
        if (ch == 'h' || ch == 'V') {
            if (ch == 'h')
                console_usage();
            else
                lcac_print_version(stdout, PROG);
            return 1;
        }
        if ((ch == 'w' && take_wait(a, optarg) != 0) || (ch == 'T' && take_to_s(a, optarg) != 0))
            return LCAC_EXIT_USAGE;
        if (ch == 'w' || ch == 'T')
            continue;
        static const char *const names[] = {"--domain", "--exercise", "--qos", "--timeout",
                                            "--name", "--quiet", "--log-level"};
        static const char letters[] = "deQtnqL";
        a->common[a->ncommon++] = (char *)names[strchr(letters, ch) - letters];
        if (optarg)
            a->common[a->ncommon++] = optarg;
    }
    a->common[a->ncommon] = NULL;
    return take_command(a, argc, argv, optind);
}

/* The request for command (save_name: a save's or a restore's argument;
 * to_s: a rewind's run time, s). */
static lcac_fom_FederationControl request_of(int command, const char *save_name, double to_s)
{
    lcac_fom_FederationControl req;
    memset(&req, 0, sizeof req);
    /* a request's serial: negative and, with the time in it, not a repeat
     * of an earlier console's */
    req.serial = -(int32_t)(1 + (lcac_fed_wall_ns() / 1000000) % 2000000000);
    req.command = (lcac_fom_ControlCommand)command;
    req.tick = -1;
    if (save_name)
        snprintf(req.argument, sizeof req.argument, "%s", save_name);
    if (command == lcac_fom_REWIND)
        snprintf(req.argument, sizeof req.argument, "%.3f", to_s);
    return req;
}

/* Publish req once the instructor can hear it (its control reader, and
 * the others', matched): 0 when a federation acknowledged it; else, with
 * a message, LCAC_EXIT_FAILED when DDS failed, LCAC_EXIT_TIMEOUT when no
 * instructor or federation answered in time. */
static int send_request(lcac_fed *f, const lcac_fed_options *o,
                        const lcac_fom_FederationControl *req)
{
    char err[512];
    if (lcac_fed_open_control_writer(f, err, sizeof err) < 0) {
        lcac_fed_log_at(f, LCAC_LOG_ERROR, "%s", err);
        return LCAC_EXIT_FAILED;
    }
    if (wait_instructor(f, o->timeout_s, err, sizeof err) != 0 ||
        lcac_fed_wait_matched(f, lcac_fed_control_writer(f), LCAC_TOPIC_FEDERATION_CONTROL, 2,
                              o->timeout_s, err, sizeof err) != 0 ||
        lcac_fed_publish_control(f, req, o->timeout_s, err, sizeof err) != 0) {
        lcac_fed_log_at(f, LCAC_LOG_ERROR, "%s", err);
        return LCAC_EXIT_TIMEOUT;
    }
    dds_publication_matched_status_t m = {0};
    dds_get_publication_matched_status(lcac_fed_control_writer(f), &m);
    printf("lcac-instructor: %s requested (%u readers acknowledged)\n",
           lcac_fed_command_name((int)req->command), (unsigned)m.current_count);
    if (m.current_count > 1) /* our own reader is one of them */
        return 0;
    lcac_fed_log_at(f, LCAC_LOG_ERROR, "no federation in domain %d, exercise '%s'", o->domain_id,
                    o->exercise);
    return LCAC_EXIT_TIMEOUT;
}

/* --wait: up to wait_s seconds until the frame federates report command
 * done, then each one's state (t0: when the request began).  0 when done,
 * else LCAC_EXIT_TIMEOUT. */
static int wait_done(lcac_fed *f, int command, double wait_s, double t0)
{
    char err[256];
    int rc = LCAC_EXIT_TIMEOUT;
    const long long polls = (long long)(wait_s / 0.01) + 1;
    for (long long k = 0; k < polls && !lcac_fed_should_stop(f); k++) {
        (void)lcac_fed_poll_peers(f, err, sizeof err);
        if (k > 20 && done(f, command)) { /* 0.2 s: peers' states learnt */
            rc = 0;
            break;
        }
        const struct timespec pause = {0, 10000000};
        nanosleep(&pause, NULL);
    }
    printf("lcac-instructor: %s %s after %.2f s\n", lcac_fed_command_name(command),
           rc == 0 ? "done" : "not done", lcac_fed_monotonic_s() - t0);
    report(f);
    return rc;
}

int main(int argc, char **argv)
{
    console_args a;
    const int parsed = parse_console(argc, argv, &a);
    if (parsed != 0)
        return parsed == 1 ? LCAC_EXIT_OK : LCAC_EXIT_USAGE;
    lcac_fed_options o;
    if (lcac_fed_parse_args(a.ncommon, a.common, "instructor-console", NULL, &o) != 0)
        return LCAC_EXIT_USAGE;
    lcac_fed_install_signals();
    /* the launcher's default transport, so that the two meet as they are */
    if (!getenv("CYCLONEDDS_URI"))
        setenv("CYCLONEDDS_URI", LCAC_FEDL_LOOPBACK_URI, 1);
    char err[512];
    lcac_fed *f = lcac_fed_join(&o, err, sizeof err);
    if (!f) {
        lcac_fed_log_options(&o, LCAC_LOG_ERROR, "%s", err);
        return LCAC_EXIT_FAILED;
    }
    const lcac_fom_FederationControl req = request_of(a.command, a.save_name, a.to_s);
    lcac_fed_set_state(f, lcac_fom_RUNNING, -1);
    const double t0 = lcac_fed_monotonic_s();
    int rc = send_request(f, &o, &req);
    if (rc == 0 && a.wait_s > 0.0)
        rc = wait_done(f, a.command, a.wait_s, t0);
    linger(f);
    lcac_fed_resign(f);
    return rc;
}
