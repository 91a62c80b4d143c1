/*
 * fedl_federate.c - lcac-federation's federates: their programs, command
 * lines, environment and statuses (fedl_federate.h).
 */
#include "fedl_federate.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cpu_plan.h"
#include "fedl_args.h"
#include "lcac/log.h"

/* lcac_fedl_role follows lcac_fed_roles' order (fed_roles.h). */
_Static_assert(LCAC_FEDL_NROLES == LCAC_FED_N_ROLES, "one enum value per federation role");

static const char *const standby_names[LCAC_FEDL_NROLES] = {
    [LCAC_FEDL_OVERLAND] = "overland-standby", [LCAC_FEDL_MOTION] = "motion-standby"};

const char *lcac_fedl_role_name(lcac_fedl_role r)
{
    return lcac_fed_roles[r];
}

const char *lcac_fedl_standby_name(lcac_fedl_role r)
{
    return standby_names[r];
}

const char *lcac_fedl_federate_name(const lcac_fedl_federate *f)
{
    return f->name ? f->name : f->role;
}

int lcac_fedl_find_program(const char *role, char *path, size_t size)
{
    char dir[PATH_MAX];
    const char *env = getenv("LCAC_FEDERATES_DIR");
    if (env && env[0]) {
        snprintf(path, size, "%s/lcac-%s", env, role);
        return access(path, X_OK) == 0 ? 0 : -1;
    }
    if (lcac_child_exe_dir(dir, sizeof dir) != 0)
        return -1;
    if (snprintf(path, size, "%s/lcac-%s", dir, role) < (int)size && access(path, X_OK) == 0)
        return 0;
    if (snprintf(path, size, "%s/../federates/lcac-%s", dir, role) >= (int)size)
        return -1;
    return access(path, X_OK) == 0 ? 0 : -1;
}

int lcac_fedl_role_uri(const char *role, char *uri, size_t size)
{
    const char *dir = getenv("LCAC_URI_DIR");
    if (!dir || !dir[0])
        return -1;
    if (snprintf(uri, size, "file://%s/%s.xml", dir, role) >= (int)size ||
        access(uri + strlen("file://"), R_OK) != 0) {
        lcac_log_write(stderr, LCAC_LOG_ERROR, "launcher", "lcac-federation",
                       "LCAC_URI_DIR: cannot read %s/%s.xml", dir, role);
        return -2;
    }
    return 0;
}

/* A federate's argument vector and the text of the numbers and paths in
 * it: one per start, on the stack. */
typedef struct federate_argv {
    char *v[64];
    int n;
    char domain[16], timeout[32], craft_count[16], rt_priority[16];
    char saves[PATH_MAX], db[PATH_MAX], csv[PATH_MAX];
} federate_argv;

/* One more argument; the vector's room is more than every option at once
 * takes, and its last slot is always left for the closing NULL. */
static void push(federate_argv *a, const char *arg)
{
    if (a->n < (int)(sizeof a->v / sizeof a->v[0]) - 1)
        a->v[a->n++] = (char *)arg;
}

static void push_option(federate_argv *a, const char *option, const char *value)
{
    push(a, option);
    push(a, value);
}

/* Each federate's input timeout: --input-timeout, else the run's bound
 * up to 60 s, so that a stalled input is named before the run gives up. */
static double input_timeout_s(const lcac_fedl_options *o)
{
    if (o->input_timeout_s > 0.0)
        return o->input_timeout_s;
    return o->timeout_s < 60.0 ? o->timeout_s : 60.0;
}

/* The options every federate takes, then those of f's role alone. */
static void run_args(federate_argv *a, const lcac_fedl_options *o, const lcac_fedl_federate *f,
                     const char *host_roles)
{
    snprintf(a->domain, sizeof a->domain, "%d", o->domain);
    snprintf(a->timeout, sizeof a->timeout, "%g", input_timeout_s(o));
    snprintf(a->saves, sizeof a->saves, "%s/saves", o->out);
    push_option(a, "--domain", a->domain);
    push_option(a, "--exercise", o->exercise);
    push_option(a, "--mode", o->mode);
    push_option(a, "--scenario", o->scenario);
    if (o->duration) /* every federate counts the same frames */
        push_option(a, "--duration", o->duration);
    if (o->log_level)
        push_option(a, "--log-level", o->log_level);
    push_option(a, "--timeout", a->timeout);
    push_option(a, "--save-dir", a->saves);
    if (o->craft_count > 1) { /* one craft: the argv of before, unchanged */
        snprintf(a->craft_count, sizeof a->craft_count, "%d", o->craft_count);
        push_option(a, "--craft-count", a->craft_count);
    }
    if (host_roles)
        push_option(a, "--roles", host_roles);
    if (o->external_pilot && (host_roles || strcmp(f->role, "scenario") == 0))
        push_option(a, "--pilot", "external");
    if (o->snapshot_every && (host_roles || strcmp(f->role, "scenario") == 0))
        push_option(a, "--snapshot-every", o->snapshot_every);
    if (f->standby) {
        push(a, "--standby");
        push_option(a, "--name", f->name);
    }
    if (o->solver && !host_roles && strcmp(f->role, "overland") == 0)
        push_option(a, "--solver", o->solver);
    if (o->dis && !host_roles && strcmp(f->role, "dis") == 0) {
        push_option(a, "--dis", o->dis);
        if (o->dis_every_frame)
            push(a, "--every-frame");
    }
}

/* The real-time tuning options, as the role takes them. */
static void tuning_args(federate_argv *a, const lcac_fedl_options *o, const lcac_fedl_federate *f,
                        const char *host_roles)
{
    /* the recorder is off the critical path: its SQLite work stays below
     * the federates' (in one lcac-host its thread shares their setting);
     * the steps whose output no one waits for before the next frame
     * (scenario: the controls feed only propulsion's thrust; media; weight)
     * one priority below those of state -> forces and of the 50 Hz visual,
     * so that at a release the critical path runs first; recorder_alone:
     * the recorder in a process of its own */
    const int recorder_alone = !host_roles && strcmp(f->role, "recorder") == 0;
    if (o->rt_priority && !recorder_alone) {
        const int p = atoi(o->rt_priority);
        const char *priority = o->rt_priority;
        if (!host_roles && p > 1 && lcac_cpu_plan_below_path(f->role)) {
            snprintf(a->rt_priority, sizeof a->rt_priority, "%d", p - 1);
            priority = a->rt_priority;
        }
        push_option(a, "--rt-priority", priority);
    }
    if (o->spin_us && !recorder_alone)
        push_option(a, "--spin-us", o->spin_us);
    if (o->cpu_latency_us)
        push_option(a, "--cpu-latency-us", o->cpu_latency_us);
    if (o->pin && host_roles)
        push(a, "--pin"); /* lcac-host: each thread its CPUs */
    else if (o->pin)
        push_option(a, "--cpus",
                    lcac_cpu_plan_on_path(f->role, f->standby) ? o->pin_path : o->pin_rest);
}

/* The recorder's files (lcac-host hosts a recorder too). */
static void recorder_args(federate_argv *a, const lcac_fedl_options *o,
                          const lcac_fedl_federate *f, const char *host_roles)
{
    if (!host_roles && strcmp(f->role, "recorder") != 0)
        return;
    snprintf(a->db, sizeof a->db, "%s/recording.sqlite", o->out);
    snprintf(a->csv, sizeof a->csv, "%s/trajectory.csv", o->out);
    push_option(a, "--db", a->db);
    push_option(a, "--csv", a->csv);
}

int lcac_fedl_spawn(const lcac_fedl_options *o, lcac_fedl_federate *f, const char *program,
                    const char *logs_dir, const char *host_roles)
{
    char log[PATH_MAX], err[PATH_MAX + 64];
    if (snprintf(log, sizeof log, "%s/%s.log", logs_dir, lcac_fedl_federate_name(f)) >=
        (int)sizeof log) {
        lcac_fedl_log(o, LCAC_LOG_ERROR, "the log folder's name is too long");
        return -1;
    }
    federate_argv a = {.n = 0};
    push(&a, program);
    run_args(&a, o, f, host_roles);
    tuning_args(&a, o, f, host_roles);
    recorder_args(&a, o, f, host_roles);
    a.v[a.n] = NULL;
    char uri[PATH_MAX + 32] = "CYCLONEDDS_URI=";
    char **env = NULL; /* NULL: ours */
    const int has_uri = lcac_fedl_role_uri(f->role, uri + strlen(uri), sizeof uri - strlen(uri));
    if (has_uri == -2 || (has_uri == 0 && !(env = lcac_child_environ_with(uri))))
        return -1;
    const int rc = lcac_child_spawn(&f->proc, program, a.v, env, log, err, sizeof err);
    free(env);
    if (rc != 0)
        lcac_fedl_log(o, LCAC_LOG_ERROR, "%s", err);
    return rc;
}

void lcac_fedl_read_status(lcac_fed *fed, dds_entity_t reader, lcac_fedl_federate *kids, int n)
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
                if (strcmp(s->federate, lcac_fedl_federate_name(&kids[i])) == 0) {
                    kids[i].last = *s;
                    kids[i].have_status = 1;
                }
        }
        dds_return_loan(reader, ptrs, got);
    }
}
