/*
 * lcac-deploy - starts one host's share of a federation manifest
 * (deploy_manifest.h; deploy/manifests/).
 *
 *   lcac-deploy --manifest FILE [--host NAME] [--check] [--timeout S]
 *               [--logs DIR] [--bin DIR] [--systemd-env DIR]
 *
 * On every machine of the exercise the same manifest is given with that
 * machine's --host (default: this machine's host name up to the first
 * '.'); each lcac-deploy starts its host's federates as child processes
 * with the manifest's common options (--domain --exercise --mode
 * --scenario --name, and --craft --timeout --qos when given) and the
 * host's environment (its CYCLONEDDS_URI, the manifest's peers appended,
 * and its NAME=value entries, e.g. LCAC_IFACE for deploy/cyclonedds/).
 * The federates wait for each other at "all joined", so the hosts may be
 * started in any order.
 *
 * It then waits for them, bounded by --timeout (SIGTERM, then SIGKILL
 * after KILL_GRACE_S); forwards SIGINT and SIGTERM to them; stops the
 * others when one fails (the federation cannot go on without it); reports
 * each child's exit as it happens; and exits 0 when all exited 0, 1 when
 * any did not, 2 on a usage or manifest error.
 *
 * --check reads and checks the manifest only (errors with file and line)
 * and prints the plan: each host's federates, environment and command
 * lines.  --systemd-env DIR writes DIR/ROLE.env for each federate of the
 * host, the EnvironmentFile of deploy/systemd/lcac-federate@.service.
 *
 * The federate programs are found in --bin DIR, else $LCAC_FEDERATES_DIR,
 * else beside this program (build/federates/, where the build puts both).
 */
#include <errno.h>
#include <getopt.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "child.h"
#include "deploy_manifest.h"
#include "lcac/config.h"
#include "lcac/exit_codes.h"
#include "lcac/log.h"
#include "lcac/version.h"
#include "run_files.h"

#define PROG "lcac-deploy"

/* snprintf that says whether it fitted: 0, or -1 when cut. */
/* One of this program's lines, "[launcher lcac-deploy]" (lcac/log.h). */
static void deploy_log(enum lcac_log_level level, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
static void deploy_log(enum lcac_log_level level, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    lcac_log_vwrite(stderr, level, "launcher", PROG, fmt, ap);
    va_end(ap);
}

static int fit(char *buf, size_t size, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static int fit(char *buf, size_t size, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    const int n = vsnprintf(buf, size, fmt, ap);
    va_end(ap);
    if (n >= 0 && (size_t)n < size)
        return 0;
    errno = ENAMETOOLONG; /* the callers name files */
    return -1;
}

#define KILL_GRACE_S 5.0

typedef struct options {
    const char *manifest, *logs, *bin, *systemd_env;
    char host[LCAC_DEPLOY_NAME_LEN];
    int host_given, check;
    double timeout_s;
} options;

typedef struct child {
    const lcac_deploy_federate *f;
    lcac_child proc;
    int reported; /* its exit told on stderr */
} child;

/* The signal to forward, set by the handler; the only global. */
static volatile sig_atomic_t deploy_signal = 0;

static void on_signal(int sig)
{
    deploy_signal = sig;
}

static void usage(FILE *f)
{
    fprintf(f,
            "usage: lcac-deploy --manifest FILE [--host NAME] [--check] [--timeout S]\n"
            "                   [--logs DIR] [--bin DIR] [--systemd-env DIR]\n"
            "\n"
            "Starts this host's share of a federation manifest (deploy/manifests/): its\n"
            "federates as child processes with the manifest's domain, exercise, mode and\n"
            "scenario and the host's CYCLONEDDS_URI and environment; forwards SIGINT and\n"
            "SIGTERM to them, waits, and reports each one's exit.  Run it on every host of\n"
            "the exercise, in any order: the federates wait for each other.\n"
            "\n"
            "  --manifest FILE    the manifest (YAML; format in deploy/manifests/README.md)\n"
            "  --host NAME        which host of the manifest this is (default: this machine's\n"
            "                     host name up to the first '.')\n"
            "  --check            only check the manifest (errors with file and line) and\n"
            "                     print the plan: each host's federates and command lines\n"
            "  --timeout S        bound on the whole run, seconds (default 600): then SIGTERM,\n"
            "                     and SIGKILL %.0f s later\n"
            "  --logs DIR         each federate's stdout and stderr to DIR/NAME.log (default:\n"
            "                     this program's)\n"
            "  --bin DIR          where the lcac-ROLE programs are (default $LCAC_FEDERATES_DIR,\n"
            "                     else beside this program)\n"
            "  --systemd-env DIR  write DIR/ROLE.env for each federate of the host (the\n"
            "                     EnvironmentFile of deploy/systemd/lcac-federate@.service)\n"
            "                     and start nothing\n"
            "  --help             this text\n"
            "  --version          the version and the git revision it was built from\n"
            "%s"
            "Here 1: a federate did not exit 0; 3: the manifest or its scenario does not load.\n",
            KILL_GRACE_S, LCAC_EXIT_CODES_HELP);
}

/* 0 to run, 1 for --help, 2 for --version, -1 for a usage error (message written). */
static int parse_args(int argc, char **argv, options *o)
{
    static const struct option longopts[] = {
        {"manifest", required_argument, NULL, 'f'}, {"host", required_argument, NULL, 'H'},
        {"check", no_argument, NULL, 'c'},          {"timeout", required_argument, NULL, 't'},
        {"logs", required_argument, NULL, 'l'},     {"bin", required_argument, NULL, 'b'},
        {"systemd-env", required_argument, NULL, 's'}, {"help", no_argument, NULL, 'h'},
        {"version", no_argument, NULL, 'V'},        {NULL, 0, NULL, 0}};
    memset(o, 0, sizeof *o);
    o->timeout_s = 600.0;
    opterr = 0;
    int ch;
    while ((ch = getopt_long(argc, argv, ":f:H:ct:l:b:s:h", longopts, NULL)) != -1) {
        char *end;
        switch (ch) {
        case 'f': o->manifest = optarg; break;
        case 'H':
            if (!optarg[0] || strlen(optarg) >= sizeof o->host) {
                lcac_usage_error(PROG, "--host: 1 to %zu characters", sizeof o->host - 1);
                return -1;
            }
            snprintf(o->host, sizeof o->host, "%s", optarg);
            o->host_given = 1;
            break;
        case 'c': o->check = 1; break;
        case 't':
            errno = 0;
            o->timeout_s = strtod(optarg, &end);
            if (errno || end == optarg || *end != '\0' || !(o->timeout_s > 0.0) ||
                !isfinite(o->timeout_s)) {
                lcac_usage_error(PROG, "--timeout: seconds > 0, got '%s'", optarg);
                return -1;
            }
            break;
        case 'l': o->logs = optarg; break;
        case 'b': o->bin = optarg; break;
        case 's': o->systemd_env = optarg; break;
        case 'h': return 1;
        case 'V': return 2;
        default: /* ':' or '?' */
            lcac_option_error(PROG, ch, argv[optind - 1], optopt);
            return -1;
        }
    }
    if (optind < argc) {
        lcac_usage_error(PROG, "unexpected argument '%s'", argv[optind]);
        return -1;
    }
    if (!o->manifest) {
        lcac_usage_error(PROG, "--manifest FILE is required");
        return -1;
    }
    if (!o->host_given) {
        char name[256];
        if (gethostname(name, sizeof name) != 0)
            name[0] = '\0';
        name[sizeof name - 1] = '\0';
        name[strcspn(name, ".")] = '\0';
        snprintf(o->host, sizeof o->host, "%s", name);
    }
    return 0;
}

/* Folder of the federate programs: --bin, $LCAC_FEDERATES_DIR, or ours. */
static int programs_dir(const options *o, char *dir, size_t size)
{
    const char *env = getenv("LCAC_FEDERATES_DIR");
    if (o->bin || (env && env[0])) {
        snprintf(dir, size, "%s", o->bin ? o->bin : env);
        return 0;
    }
    return lcac_child_exe_dir(dir, size);
}

/* The host's environment, set in this process so the children inherit it
 * (lcac-deploy itself does not talk DDS). */
static int apply_environment(const lcac_deploy_manifest *m, const lcac_deploy_host *h,
                             char *uri, size_t uri_size)
{
    for (int i = 0; i < h->nenv; i++) {
        char name[LCAC_DEPLOY_TEXT_LEN];
        snprintf(name, sizeof name, "%s", h->env[i]);
        char *eq = strchr(name, '=');
        *eq = '\0';
        if (setenv(name, eq + 1, 1) != 0) {
            deploy_log(LCAC_LOG_ERROR, "cannot set %s: %s", name, strerror(errno));
            return -1;
        }
    }
    if (lcac_deploy_host_uri(m, h, getenv("CYCLONEDDS_URI"), uri, uri_size) != 0) {
        deploy_log(LCAC_LOG_ERROR, "host %s: the CYCLONEDDS_URI is too long", h->name);
        return -1;
    }
    if (uri[0] && setenv("CYCLONEDDS_URI", uri, 1) != 0) {
        deploy_log(LCAC_LOG_ERROR, "cannot set CYCLONEDDS_URI: %s", strerror(errno));
        return -1;
    }
    return 0;
}

static void print_command(FILE *out, const char *dir, const lcac_deploy_manifest *m,
                          const lcac_deploy_federate *f)
{
    lcac_deploy_argv_scratch s;
    const char *argv[LCAC_DEPLOY_MAX_ARGV + 1];
    const int n = lcac_deploy_federate_argv(m, f, &s, argv);
    fprintf(out, "    %s/lcac-%s", dir, f->role);
    for (int i = 0; i < n; i++)
        fprintf(out, " %s", argv[i]);
    fputc('\n', out);
}

/* --check: the plan of one host, or of every host. */
static void print_plan(const options *o, const lcac_deploy_manifest *m, const char *dir)
{
    printf("%s: exercise %s, domain %d, %s, scenario %s; %d hosts, %d federates\n", o->manifest,
           m->exercise, m->domain, m->mode, m->scenario, m->nhosts, m->nfederates);
    for (int i = 0; i < m->nhosts; i++) {
        const lcac_deploy_host *h = &m->hosts[i];
        if (o->host_given && strcmp(h->name, o->host) != 0)
            continue;
        char uri[LCAC_DEPLOY_URI_LEN];
        printf("host %s:", h->name);
        for (int k = 0; k < h->count; k++)
            printf(" %s", m->federates[h->first + k].name);
        putchar('\n');
        if (lcac_deploy_host_uri(m, h, NULL, uri, sizeof uri) == 0)
            printf("  CYCLONEDDS_URI=%s\n", uri[0] ? uri : "(the environment's)");
        for (int k = 0; k < h->nenv; k++)
            printf("  %s\n", h->env[k]);
        for (int k = 0; k < h->count; k++)
            print_command(stdout, dir, m, &m->federates[h->first + k]);
    }
}

/* One EnvironmentFile value, single-quoted (systemd takes it literally). */
static int env_line(FILE *f, const char *name, const char *value)
{
    if (strchr(value, '\'') || strchr(value, '\n')) {
        deploy_log(LCAC_LOG_ERROR, "%s holds a quote or a newline: not written", name);
        return -1;
    }
    fprintf(f, "%s='%s'\n", name, value);
    return 0;
}

/* --systemd-env DIR: DIR/ROLE.env for each federate of h. */
static int write_systemd_env(const options *o, const lcac_deploy_manifest *m,
                             const lcac_deploy_host *h)
{
    char uri[LCAC_DEPLOY_URI_LEN];
    if (lcac_deploy_host_uri(m, h, NULL, uri, sizeof uri) != 0) {
        deploy_log(LCAC_LOG_ERROR, "host %s: the CYCLONEDDS_URI is too long", h->name);
        return -1;
    }
    if (mkdir(o->systemd_env, 0755) != 0 && errno != EEXIST) {
        deploy_log(LCAC_LOG_ERROR, "cannot make %s: %s", o->systemd_env, strerror(errno));
        return -1;
    }
    for (int k = 0; k < h->count; k++) {
        const lcac_deploy_federate *f = &m->federates[h->first + k];
        for (int j = 0; j < k; j++)
            if (strcmp(m->federates[h->first + j].role, f->role) == 0) {
                deploy_log(LCAC_LOG_ERROR,
                           "host %s runs two %s federates: the unit template's instance is the "
                           "role, so only one per host", h->name, f->role);
                return -1;
            }
        char path[PATH_MAX], args[LCAC_DEPLOY_URI_LEN] = "";
        if (fit(path, sizeof path, "%s/%s.env", o->systemd_env, f->role) != 0) {
            deploy_log(LCAC_LOG_ERROR, "--systemd-env: the folder's name is too long");
            return -1;
        }
        /* everything after the four named options, as one word-split variable */
        lcac_deploy_argv_scratch s;
        const char *argv[LCAC_DEPLOY_MAX_ARGV + 1];
        const int n = lcac_deploy_federate_argv(m, f, &s, argv);
        for (int i = 8; i < n; i++) {
            if (strpbrk(argv[i], " \t")) {
                deploy_log(LCAC_LOG_ERROR, "%s: the argument '%s' holds a space", f->name,
                           argv[i]);
                return -1;
            }
            size_t used = strlen(args);
            snprintf(args + used, sizeof args - used, "%s%s", used ? " " : "", argv[i]);
        }
        FILE *out = fopen(path, "w");
        if (!out) {
            deploy_log(LCAC_LOG_ERROR, "cannot write %s: %s", path, strerror(errno));
            return -1;
        }
        fprintf(out, "# lcac-federate@%s.service on host %s, from %s (lcac-deploy --systemd-env)\n",
                f->role, h->name, o->manifest);
        int rc = env_line(out, "LCAC_DOMAIN", s.domain) | env_line(out, "LCAC_EXERCISE", m->exercise) |
                 env_line(out, "LCAC_MODE", m->mode) | env_line(out, "LCAC_SCENARIO", m->scenario) |
                 env_line(out, "LCAC_ARGS", args);
        if (uri[0])
            rc |= env_line(out, "CYCLONEDDS_URI", uri);
        for (int i = 0; i < h->nenv; i++) {
            char name[LCAC_DEPLOY_TEXT_LEN];
            snprintf(name, sizeof name, "%s", h->env[i]);
            char *eq = strchr(name, '=');
            *eq = '\0';
            rc |= env_line(out, name, eq + 1);
        }
        if (fclose(out) != 0 || rc != 0) {
            deploy_log(LCAC_LOG_ERROR, "%s not written whole", path);
            return -1;
        }
        printf("%s\n", path);
    }
    return 0;
}

static int spawn_child(const options *o, const char *dir, const lcac_deploy_manifest *m, child *c)
{
    char program[PATH_MAX], log[PATH_MAX], err[PATH_MAX + 64];
    lcac_deploy_argv_scratch s;
    const char *args[LCAC_DEPLOY_MAX_ARGV + 1];
    char *argv[LCAC_DEPLOY_MAX_ARGV + 2];
    if (fit(program, sizeof program, "%s/lcac-%s", dir, c->f->role) != 0 ||
        (o->logs && fit(log, sizeof log, "%s/%s.log", o->logs, c->f->name) != 0)) {
        deploy_log(LCAC_LOG_ERROR, "the program's or the log's file name is too long");
        return -1;
    }
    const int n = lcac_deploy_federate_argv(m, c->f, &s, args);
    argv[0] = program;
    for (int i = 0; i <= n; i++)
        argv[i + 1] = (char *)args[i];
    /* the host's environment is already this process's (apply_environment) */
    if (lcac_child_spawn(&c->proc, program, argv, NULL, o->logs ? log : NULL, err,
                         sizeof err) != 0) {
        deploy_log(LCAC_LOG_ERROR, "%s", err);
        return -1;
    }
    return 0;
}

/* Each child's exit on stderr, once, as it is reaped; *failed set when
 * one did not exit 0. */
static void report_ended(const char *host, child *kids, int n, int *failed)
{
    for (int i = 0; i < n; i++) {
        child *c = &kids[i];
        if (!c->proc.done || c->reported)
            continue;
        char how[64];
        deploy_log(LCAC_LOG_ERROR, "host %s: %s (pid %ld) %s after %.2f s", host, c->f->name,
                   (long)c->proc.pid, lcac_child_exit_text(&c->proc, how, sizeof how),
                   c->proc.ended_s - c->proc.started_s);
        c->reported = 1;
        if (!lcac_child_succeeded(&c->proc))
            *failed = 1;
    }
}

/* SIGINT and SIGTERM set deploy_signal, to be passed on to the federates. */
static void catch_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
}

/* One poll's decisions: pass a signal on, stop the others when one
 * failed or at the bound, SIGKILL those still there after the grace.
 * *stopping: 0, the signal passed on, -1 after a failure, -2 at the bound. */
static void check_stops(const options *o, const lcac_deploy_host *h, lcac_child_set *set,
                   int *stopping, int *failed, double t0)
{
    const double now = lcac_fed_monotonic_s();
    const int sig = deploy_signal;
    if (sig && *stopping != sig) {
        deploy_log(LCAC_LOG_WARNING, "host %s: %s: passing it on to the federates", h->name,
                   sig == SIGINT ? "SIGINT" : "SIGTERM");
        /* a stop already under way keeps its SIGKILL's time */
        if (lcac_child_set_stopping(set))
            lcac_child_set_signal(set, sig);
        else
            lcac_child_set_stop(set, sig, now);
        *stopping = sig;
    }
    if (*failed && !*stopping) {
        deploy_log(LCAC_LOG_ERROR, "host %s: a federate failed: stopping the others",
                   h->name);
        lcac_child_set_stop(set, SIGTERM, now);
        *stopping = -1;
    }
    if (!*stopping && now - t0 > o->timeout_s) {
        deploy_log(LCAC_LOG_ERROR, "host %s: timeout after %.0f s: stopping the federates",
                   h->name, o->timeout_s);
        lcac_child_set_stop(set, SIGTERM, now);
        *stopping = -2;
        *failed = 1;
    }
    if (lcac_child_set_kill_due(set, now))
        deploy_log(LCAC_LOG_WARNING, "host %s: still running %.0f s later: SIGKILL", h->name,
                   KILL_GRACE_S);
}

/* Start the host's federates and wait for them; the exit status. */
static int run_host(const options *o, const char *dir, const lcac_deploy_manifest *m,
                    const lcac_deploy_host *h)
{
    child kids[LCAC_DEPLOY_MAX_FEDERATES];
    lcac_child *procs[LCAC_DEPLOY_MAX_FEDERATES];
    memset(kids, 0, sizeof kids);
    catch_signals();

    int failed = 0;
    const double t0 = lcac_fed_monotonic_s();
    for (int k = 0; k < h->count; k++) {
        kids[k].f = &m->federates[h->first + k];
        procs[k] = &kids[k].proc;
    }
    for (int k = 0; k < h->count; k++)
        if (spawn_child(o, dir, m, &kids[k]) != 0) {
            failed = 1;
            break;
        }
    deploy_log(LCAC_LOG_INFO, "host %s: %d federates of exercise %s (domain %d, %s) started",
               h->name, h->count, m->exercise, m->domain, m->mode);
    lcac_child_set set;
    lcac_child_set_init(&set, procs, h->count, KILL_GRACE_S);
    int stopping = 0;
    for (;;) {
        const int running = lcac_child_set_reap(&set);
        report_ended(h->name, kids, h->count, &failed);
        if (running == 0)
            break;
        check_stops(o, h, &set, &stopping, &failed, t0);
        lcac_child_poll_pause();
    }
    deploy_log(LCAC_LOG_ERROR, "host %s: %s after %.2f s", h->name,
               failed || deploy_signal ? "done, not all federates succeeded" : "all federates exited 0",
               lcac_fed_monotonic_s() - t0);
    if (deploy_signal)
        return LCAC_EXIT_INTERRUPTED;
    return failed ? LCAC_EXIT_FAILED : LCAC_EXIT_OK;
}

/* Everything the federates will read (the built-in craft and types, the
 * manifest's scenario, its terrain database and feature file) loads here
 * first, on every host: a bad file is one message with its name and line,
 * before any federate starts.  0, or -1 with the message printed. */
static int scenario_check(const char *manifest, const char *scenario)
{
    char err[LCAC_ERR_LEN];
    lcac_run_files files;
    if (lcac_run_files_load(scenario, NULL, NULL, &files, err, sizeof err) != 0) {
        deploy_log(LCAC_LOG_ERROR, "%s: scenario %s: %s", manifest, scenario, err);
        return -1;
    }
    lcac_run_files_destroy(&files);
    return 0;
}

int main(int argc, char **argv)
{
    options o;
    const int a = parse_args(argc, argv, &o);
    if (a != 0) {
        if (a == 2)
            lcac_print_version(stdout, "lcac-deploy");
        else if (a > 0)
            usage(stdout);
        return a > 0 ? LCAC_EXIT_OK : LCAC_EXIT_USAGE;
    }
    lcac_deploy_manifest *m = calloc(1, sizeof *m);
    char err[1024];
    if (!m) {
        deploy_log(LCAC_LOG_ERROR, "out of memory");
        return 2;
    }
    if (lcac_deploy_manifest_load(o.manifest, m, err, sizeof err) != 0) {
        deploy_log(LCAC_LOG_ERROR, "%s", err);
        free(m);
        return LCAC_EXIT_INPUT;
    }
    if (scenario_check(o.manifest, m->scenario) != 0) {
        free(m);
        return LCAC_EXIT_INPUT;
    }
    const lcac_deploy_host *h = lcac_deploy_manifest_host(m, o.host);
    if (!h && (o.host_given || !o.check)) {
        char hosts[512] = "";
        for (int i = 0; i < m->nhosts; i++)
            fit(hosts + strlen(hosts), sizeof hosts - strlen(hosts), " %s", m->hosts[i].name);
        deploy_log(LCAC_LOG_ERROR, "%s has no host '%s'; its hosts:%s%s", o.manifest, o.host,
                   hosts, o.host_given ? "" : " (give --host NAME)");
        free(m);
        return LCAC_EXIT_USAGE;
    }
    char dir[PATH_MAX];
    int rc = 0;
    if (programs_dir(&o, dir, sizeof dir) != 0) {
        deploy_log(LCAC_LOG_ERROR, "cannot tell where this program is: give --bin DIR");
        rc = 2;
    } else if (o.check) {
        print_plan(&o, m, dir);
    } else if (o.systemd_env) {
        rc = write_systemd_env(&o, m, h) != 0 ? 1 : 0;
    } else {
        char uri[LCAC_DEPLOY_URI_LEN];
        for (int k = 0; k < h->count && rc == 0; k++) {
            char program[PATH_MAX];
            if (fit(program, sizeof program, "%s/lcac-%s", dir, m->federates[h->first + k].role) != 0 ||
                access(program, X_OK) != 0) {
                deploy_log(LCAC_LOG_ERROR, "%s: %s (give --bin DIR)", program, strerror(errno));
                rc = 2;
            }
        }
        if (rc == 0 && o.logs && mkdir(o.logs, 0755) != 0 && errno != EEXIST) {
            deploy_log(LCAC_LOG_ERROR, "cannot make %s: %s", o.logs, strerror(errno));
            rc = 2;
        }
        if (rc == 0)
            rc = apply_environment(m, h, uri, sizeof uri) != 0 ? 2 : run_host(&o, dir, m, h);
    }
    free(m);
    return rc;
}
