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
 *   trajectory.png (the track over the terrain's map), heave_gap.png,
 *   speed_heading.png, forces.png, pressures.png, attitude.png, with
 *   plots.gp and plot-data/ that draw them again (gnuplot, when it is on
 *   PATH; else a message and no plots; fedl_plots.c)
 *
 * Where the federates are: beside this program (build/federates/lcac-ROLE,
 * where the build puts both), else DIR_OF_EXE/../federates/lcac-ROLE; the
 * environment variable LCAC_FEDERATES_DIR overrides both.  DIR_OF_EXE comes
 * from /proc/self/exe.  CYCLONEDDS_URI, when unset, is set to the loopback
 * configuration the tests use; LCAC_URI_DIR gives each process its own
 * (lcac_fedl_role_uri: the DDS Security identities of
 * deploy/security/make-pki.sh).  The domain defaults to 120 + pid % 111
 * (120..230) and the exercise to "lcac-PID", so concurrent runs do not meet.
 *
 * This file is the run: main, what is checked before the first federate
 * starts, the starts, and the watch over them (progress, failures, the
 * bound, signals).  The command line is fedl_args.c; each federate's
 * program, command line and status fedl_federate.c; the summary
 * fedl_summary.c, the plots fedl_plots.c; the processes themselves child.c, which
 * lcac-deploy shares.
 *
 * Its lines are the federates' format (lcac/log.h, "[launcher
 * lcac-federation]"); the progress is a line rewritten with '\r' on a
 * terminal only, else an info line each whole percent.  Exit statuses:
 * lcac/exit_codes.h (3 a file of the run does not load, 4 the run's bound
 * passed, 5 interrupted, 1 a federate failed).
 */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "child.h"
#include "fed.h"
#include "fed_run.h"
#include "fedl_args.h"
#include "fedl_federate.h"
#include "fedl_summary.h"
#include "fom.h"
#include "lcac/config.h"
#include "lcac/exit_codes.h"
#include "fedl_uri.h"
#include "lcac/version.h"
#include "run_files.h"
#include "world.h"

#define KILL_GRACE_S 3.0
#define REALTIME_MARGIN_S 120.0 /* a real-time run's start and end, beyond its frames */
/* Every role, at most a hot standby of each, the DIS gateway and the
 * entity view. */
#define MAX_FEDERATES (2 * LCAC_FEDL_NROLES + 2)

/* One run: its options, its federates, and how it is going. */
typedef struct federation_run {
    lcac_fedl_options o;
    long long frames; /* the run's length */
    char logs[PATH_MAX];
    char programs[LCAC_FEDL_NROLES][PATH_MAX];
    lcac_fed *fed;              /* our own federate "launcher", for the progress; may be NULL */
    dds_entity_t status_reader; /* its FederateStatus reader; <= 0: none */
    lcac_fedl_federate kids[MAX_FEDERATES]; /* kids[role], then the standbys */
    int nkids;
    lcac_fedl_federate host;    /* --hosting threads: the one lcac-host process */
    lcac_fedl_federate *waited; /* the processes: kids, or &host */
    int n_waited;
    lcac_child *procs[MAX_FEDERATES]; /* the waited ones' processes, for set */
    lcac_child_set set;
    int failed, timed_out, interrupted; /* why the federates were stopped */
    int last_pct; /* the progress shown: a percentage, -1 none yet, -2 "frozen" */
    int tty;      /* stderr is a terminal: the progress is one line rewritten with '\r' */
    int progress_open; /* a '\r' progress line is on the terminal, not ended yet */
    double t0;    /* lcac_fed_monotonic_s() at the first start */
    double frozen_s, last_poll_s; /* the time a federate was FROZEN, and the last poll */
} federation_run;

/* The run's length in frames, once everything the federates will read
 * (the built-in craft and types, the scenario, its terrain database and
 * feature file) has loaded: a bad file is reported here, with its name and
 * line, before any federate starts.  -1 when one does not load. */
static long long frames_of(const lcac_fedl_options *o)
{
    char err[LCAC_ERR_LEN];
    lcac_run_files files;
    if (lcac_run_files_load(o->scenario, NULL, NULL, &files, err, sizeof err) != 0) {
        lcac_fedl_log(o, LCAC_LOG_ERROR, "%s", err);
        return -1;
    }
    lcac_scenario *sc = &files.scenario;
    if (o->duration_s > 0.0) /* as every federate takes it (lcac_fed_world_load) */
        sc->duration_s = o->duration_s;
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
    lcac_run_files_destroy(&files);
    return frames;
}


/* OUT and OUT/logs, the folder of the federates' logs: 0, or -1 with a
 * message on stderr. */
static int make_folders(const lcac_fedl_options *o, char *logs, size_t size)
{
    snprintf(logs, size, "%s/logs", o->out);
    if ((mkdir(o->out, 0755) != 0 && errno != EEXIST) || (mkdir(logs, 0755) != 0 && errno != EEXIST)) {
        lcac_fedl_log(o, LCAC_LOG_ERROR, "cannot make %s: %s", logs, strerror(errno));
        return -1;
    }
    return 0;
}

/* CYCLONEDDS_URI for this process and, inherited, the federates: the
 * loopback configuration unless one is given; with LCAC_URI_DIR, this
 * program's own identity (the federates get theirs at their start).
 * 0, or the exit status with a message on stderr. */
static int choose_uri(const lcac_fedl_options *o)
{
    if (!getenv("CYCLONEDDS_URI"))
        setenv("CYCLONEDDS_URI", LCAC_FEDL_LOOPBACK_URI, 1);
    if (!getenv("LCAC_URI_DIR") || !getenv("LCAC_URI_DIR")[0])
        return 0;
    /* one identity per process: lcac-host's threads would share one */
    char uri[PATH_MAX + 16];
    if (o->threads) {
        return lcac_usage_error("lcac-federation", "LCAC_URI_DIR (an identity per federate) "
                                "needs --hosting processes");
    }
    if (lcac_fedl_role_uri("launcher", uri, sizeof uri) != 0)
        return LCAC_EXIT_INPUT;
    setenv("CYCLONEDDS_URI", uri, 1);
    return 0;
}

/* Every role's program into programs: 0, or -1 with a message on stderr. */
static int find_programs(const lcac_fedl_options *o, char programs[LCAC_FEDL_NROLES][PATH_MAX])
{
    for (int r = 0; r < LCAC_FEDL_NROLES; r++)
        if (lcac_fedl_find_program(lcac_fedl_role_name(r), programs[r], PATH_MAX) != 0) {
            lcac_fedl_log(o, LCAC_LOG_ERROR,
                          "the program lcac-%s is not beside this program nor in ../federates",
                          lcac_fedl_role_name(r));
            return -1;
        }
    return 0;
}

/* Our own federate, for the progress: it only reads statuses.  Without it
 * (a message on stderr) the run goes on, unseen. */
static void join_launcher(federation_run *r, char *argv0)
{
    lcac_fed_options fo;
    char *fargv[] = {argv0, NULL};
    char err[512];
    lcac_fed_parse_args(1, fargv, "launcher", NULL, &fo);
    fo.domain_id = r->o.domain;
    snprintf(fo.exercise, sizeof fo.exercise, "%s", r->o.exercise);
    fo.quiet = 1;
    fo.log_level = r->o.log_level_value; /* Cyclone's lines in this process */
    lcac_fed_install_signals();
    r->fed = lcac_fed_join(&fo, err, sizeof err);
    r->status_reader = -1;
    if (!r->fed)
        lcac_fedl_log(&r->o, LCAC_LOG_WARNING, "no progress (%s)", err);
    else
        r->status_reader = lcac_fed_reader(
            r->fed, lcac_fed_topic(r->fed, &lcac_fom_FederateStatus_desc, LCAC_TOPIC_FEDERATE_STATUS),
            "lcac::status");
}

/* The k-th role to start: the start order, or the other way. */
static lcac_fedl_role start_order(const lcac_fedl_options *o, int k)
{
    return (lcac_fedl_role)(o->reverse ? LCAC_FEDL_NROLES - 1 - k : k);
}

/* --hosting threads: one lcac-host process, the federates its threads, in
 * the launch order.  0, or -1. */
static int start_host(federation_run *r)
{
    char host_program[PATH_MAX], host_roles[256] = "";
    for (int k = 0; k < LCAC_FEDL_NROLES; k++) {
        const size_t used = strlen(host_roles);
        snprintf(host_roles + used, sizeof host_roles - used, "%s%s", k ? "," : "",
                 lcac_fedl_role_name(start_order(&r->o, k)));
    }
    r->host.role = "host";
    if (lcac_fedl_find_program("host", host_program, sizeof host_program) != 0 ||
        lcac_fedl_spawn(&r->o, &r->host, host_program, r->logs, host_roles) != 0)
        return -1;
    return 0;
}

/* A process per federate, in the launch order, --stagger apart; then the
 * hot standbys.  A standby that was not started for an earlier failure is
 * still counted, so the summary says so.  0, or -1. */
static int start_processes(federation_run *r)
{
    const lcac_fedl_options *o = &r->o;
    int failed = 0;
    for (int k = 0; k < LCAC_FEDL_NROLES && !failed; k++) {
        const lcac_fedl_role role = start_order(o, k);
        if (k > 0 && o->stagger_s > 0.0) {
            const struct timespec pause = {(time_t)o->stagger_s,
                                           (long)((o->stagger_s - (double)(time_t)o->stagger_s) * 1e9)};
            nanosleep(&pause, NULL);
        }
        failed = lcac_fedl_spawn(o, &r->kids[role], r->programs[role], r->logs, NULL) != 0;
    }
    for (int role = 0; role < LCAC_FEDL_NROLES; role++) {
        if (!o->standby[role])
            continue;
        lcac_fedl_federate *s = &r->kids[r->nkids++];
        *s = (lcac_fedl_federate){.role = lcac_fedl_role_name(role),
                                  .name = lcac_fedl_standby_name(role), .standby = 1};
        if (!failed && lcac_fedl_spawn(o, s, r->programs[role], r->logs, NULL) != 0)
            failed = 1;
    }
    return failed ? -1 : 0;
}

/* A reader off the frame's path (role "dis", the DIS gateway, or
 * "entity", the entity view), before the federates: it reads CraftState
 * from the first frame, and a lockstep scenario holds the run for it once
 * it is there (scenario.c).  0, or -1 with a message naming what. */
static int start_beside(federation_run *r, const char *role, const char *what)
{
    char program[PATH_MAX];
    lcac_fedl_federate *d = &r->kids[r->nkids++];
    *d = (lcac_fedl_federate){.role = role};
    if (lcac_fedl_find_program(role, program, sizeof program) == 0 &&
        lcac_fedl_spawn(&r->o, d, program, r->logs, NULL) == 0)
        return 0;
    lcac_fedl_log(&r->o, LCAC_LOG_ERROR, "cannot start %s lcac-%s", what, role);
    return -1;
}

/* Start the federates (as processes or as lcac-host's threads) and the
 * set of processes to wait for. */
static void start(federation_run *r)
{
    r->nkids = LCAC_FEDL_NROLES;
    for (int role = 0; role < LCAC_FEDL_NROLES; role++)
        r->kids[role].role = lcac_fedl_role_name(role);
    r->t0 = lcac_fed_monotonic_s();
    r->last_pct = -1;
    if (r->o.dis && start_beside(r, "dis", "the DIS gateway") != 0)
        r->failed = 1;
    else if (r->o.entity_view && start_beside(r, "entity", "the entity view") != 0)
        r->failed = 1;
    else if (r->o.threads)
        r->failed = start_host(r) != 0;
    else
        r->failed = start_processes(r) != 0;
    r->waited = r->o.threads ? &r->host : r->kids;
    r->n_waited = r->o.threads ? 1 : r->nkids;
    for (int i = 0; i < r->n_waited; i++)
        r->procs[i] = &r->waited[i].proc;
    lcac_child_set_init(&r->set, r->procs, r->n_waited, KILL_GRACE_S);
}

/* A line of this program's (lcac_fedl_log), after the '\r' progress line
 * is ended, so that it starts a line of its own on the terminal. */
static void run_log(federation_run *r, enum lcac_log_level level, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

static void run_log(federation_run *r, enum lcac_log_level level, const char *fmt, ...)
{
    char msg[LCAC_LOG_LINE_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (r->progress_open && (int)level <= r->o.log_level_value) {
        fputc('\n', stderr);
        r->progress_open = 0;
    }
    lcac_fedl_log(&r->o, level, "%s", msg);
}

/* One state of the progress: on a terminal the line rewritten with '\r';
 * elsewhere (a log file, journald) an info line of its own, so that no
 * '\r' ever reaches a file (at most one a percent of the run: a hundred
 * lines, which the tests that wait for a tick read too). */
static void progress_line(federation_run *r, const char *text)
{
    if (r->o.log_level_value < LCAC_LOG_INFO)
        return;
    if (!r->tty) {
        lcac_fedl_log(&r->o, LCAC_LOG_INFO, "%s", text);
        return;
    }
    fprintf(stderr, "\rlcac-federation: %s", text);
    fflush(stderr);
    r->progress_open = 1;
}

/* The progress: the recorder's tick as a percentage of the run, or the
 * tick a federate is frozen at; shown only when it changes. */
static void show_progress(federation_run *r)
{
    const lcac_fedl_federate *rec = &r->kids[LCAC_FEDL_RECORDER];
    int frozen = -1;
    char text[96];
    for (int i = 0; i < LCAC_FEDL_NROLES; i++)
        if (r->kids[i].have_status && r->kids[i].last.state == lcac_fom_FROZEN)
            frozen = i;
    if (frozen >= 0 && r->last_pct != -2) {
        snprintf(text, sizeof text, "frozen at tick %lld", (long long)r->kids[frozen].last.tick);
        progress_line(r, text);
        r->last_pct = -2;
    } else if (frozen < 0 && rec->have_status && rec->last.tick >= 0) {
        const int pct = (int)(100 * (rec->last.tick / LCAC_FRAME_TICKS + 1) / r->frames);
        if (pct != r->last_pct) {
            if (r->tty) /* the width kept, so the rewritten line does not jitter */
                snprintf(text, sizeof text, "%3d%% (tick %lld)", pct, (long long)rec->last.tick);
            else
                snprintf(text, sizeof text, "%d%% (tick %lld)", pct, (long long)rec->last.tick);
            progress_line(r, text);
            r->last_pct = pct;
        }
    }
}

/* 1 when a federate's last status is FROZEN. */
static int any_frozen(const federation_run *r)
{
    for (int i = 0; i < r->nkids; i++)
        if (r->kids[i].have_status && r->kids[i].last.state == lcac_fom_FROZEN)
            return 1;
    return 0;
}

/* 1 when kids[0..n) hold a hot standby of role, else 0. */
static int has_standby(const lcac_fedl_federate *kids, int n, const char *role)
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
static int failed_alone(const lcac_fedl_federate *kids, int n)
{
    for (int i = 0; i < n; i++)
        if (lcac_child_exited_nonzero(&kids[i].proc) && !has_standby(kids, n, kids[i].role))
            return i;
    return -1;
}

/* One poll's decisions: stop the federates when one failed alone, at the
 * run's bound, or on SIGINT/SIGTERM; SIGKILL those still there after the
 * grace. */
static void check_stops(federation_run *r, double now)
{
    const int gave_up = r->failed ? -1 : failed_alone(r->waited, r->n_waited);
    if (gave_up >= 0) {
        const lcac_fedl_federate *c = &r->waited[gave_up];
        run_log(r, LCAC_LOG_ERROR, "%s failed (exit %d): stopping the federates",
                lcac_fedl_federate_name(c), WEXITSTATUS(c->proc.status));
        r->failed = 1;
    }
    if (r->failed && !lcac_child_set_stopping(&r->set))
        lcac_child_set_stop(&r->set, SIGTERM, now);
    /* frozen time never counts against the run's bound: a trainer's
     * exercise is frozen as long as the instructor needs */
    if (!r->timed_out && now - r->t0 - r->frozen_s > r->o.timeout_s) {
        run_log(r, LCAC_LOG_ERROR,
                "timeout after %.0f s running (%.0f s more frozen): stopping the federates",
                r->o.timeout_s, r->frozen_s);
        r->timed_out = 1;
        lcac_child_set_stop(&r->set, SIGTERM, now);
    }
    if (!r->interrupted && lcac_fed_should_stop(r->fed)) {
        run_log(r, LCAC_LOG_WARNING, "interrupted: stopping the federates");
        r->interrupted = 1;
        lcac_child_set_stop(&r->set, SIGTERM, now);
    }
    lcac_child_set_kill_due(&r->set, now);
}

/* Until every process has ended: the progress, and the stops. */
static void supervise(federation_run *r)
{
    char err[512];
    while (lcac_child_set_reap(&r->set) > 0) {
        const double now = lcac_fed_monotonic_s();
        if (r->status_reader > 0) {
            lcac_fedl_read_status(r->fed, r->status_reader, r->kids, r->nkids);
            lcac_fed_poll_peers(r->fed, err, sizeof err);
            show_progress(r);
        }
        if (r->last_poll_s > 0.0 && any_frozen(r))
            r->frozen_s += now - r->last_poll_s;
        r->last_poll_s = now;
        check_stops(r, now);
        lcac_child_poll_pause();
    }
}

/* Each federate that did not exit 0, named on stderr with its log: 1 when
 * there is one, else 0.  --hosting threads: the host's exit is every
 * hosted federate's. */
static int report_exits(federation_run *r)
{
    int bad = 0;
    if (r->o.threads)
        for (int i = 0; i < LCAC_FEDL_NROLES; i++)
            r->kids[i].proc = r->host.proc;
    for (int i = 0; i < r->nkids; i++) {
        char ex[64];
        if (!lcac_child_succeeded(&r->kids[i].proc)) {
            const char *who = lcac_fedl_federate_name(&r->kids[i]);
            run_log(r, LCAC_LOG_ERROR, "%s: %s (see %s/%s.log)", who,
                    lcac_child_exit_text(&r->kids[i].proc, ex, sizeof ex), r->logs, who);
            bad = 1;
        }
    }
    return bad;
}

/* Everything before the first federate starts: the scenario's files, the
 * output folders, the DDS configuration, the programs.  0, or the exit
 * status with a message on stderr. */
static int prepare(federation_run *r)
{
    r->frames = frames_of(&r->o);
    if (r->frames <= 0)
        return LCAC_EXIT_INPUT;
    /* real time runs by the clock: the default bound holds the whole run
     * (its frames at 30 Hz, and the start and the end) */
    const double run_s = (double)r->frames / 30.0 + REALTIME_MARGIN_S;
    if (!r->o.timeout_given && strcmp(r->o.mode, "realtime") == 0 && r->o.timeout_s < run_s)
        r->o.timeout_s = run_s;
    if (make_folders(&r->o, r->logs, sizeof r->logs) != 0)
        return LCAC_EXIT_FAILED;
    const int uri = choose_uri(&r->o);
    if (uri != 0)
        return uri;
    r->tty = isatty(STDERR_FILENO);
    return find_programs(&r->o, r->programs) != 0 ? LCAC_EXIT_FAILED : LCAC_EXIT_OK;
}

int main(int argc, char **argv)
{
    static federation_run r; /* large: not on the stack */
    const int a = lcac_fedl_parse_args(argc, argv, &r.o);
    if (a != 0) {
        if (a == 2)
            lcac_print_version(stdout, "lcac-federation");
        else if (a > 0)
            lcac_fedl_usage(stdout);
        return a > 0 ? LCAC_EXIT_OK : LCAC_EXIT_USAGE;
    }
    const int prepared = prepare(&r);
    if (prepared != 0)
        return prepared;
    join_launcher(&r, argv[0]);
    run_log(&r, LCAC_LOG_INFO, "%s, %s, %lld frames, domain %d, exercise %s -> %s", r.o.scenario,
            r.o.mode, r.frames, r.o.domain, r.o.exercise, r.o.out);
    start(&r);
    supervise(&r);
    const double wall = lcac_fed_monotonic_s() - r.t0;
    if (r.status_reader > 0)
        lcac_fedl_read_status(r.fed, r.status_reader, r.kids, r.nkids);
    if (r.fed)
        lcac_fed_resign(r.fed);
    run_log(&r, LCAC_LOG_INFO, "done in %.2f s", wall);
    int rc = r.interrupted ? LCAC_EXIT_INTERRUPTED
             : r.timed_out ? LCAC_EXIT_TIMEOUT
             : r.failed    ? LCAC_EXIT_FAILED
                           : LCAC_EXIT_OK;
    if (report_exits(&r) && rc == LCAC_EXIT_OK)
        rc = LCAC_EXIT_FAILED;
    lcac_fedl_write_summary(&r.o, r.frames, r.kids, r.nkids, wall, r.frozen_s);
    lcac_fedl_plots(&r.o);
    run_log(&r, LCAC_LOG_INFO, "%s/summary.txt, %s/%s, %s/recording.sqlite", r.o.out, r.o.out,
            r.o.craft_count > 1 ? "trajectory-craft-ID.csv" : "trajectory.csv", r.o.out);
    return rc;
}
