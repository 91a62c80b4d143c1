/*
 * lcac-host - several federates in one process, one thread each, as ROS 2
 * composes nodes into one container.
 *
 *   lcac-host --roles scenario,weight,... [--db FILE --csv FILE] [common options]
 *
 * Exit statuses: lcac/exit_codes.h (a hosted federate that fails makes it 1).
 *
 * Each federate keeps its own participant, so the threads talk over the
 * same topics in the same DDS domain as federates in other processes,
 * which may join too.  The federates are the same libraries the lcac-ROLE
 * programs wrap; nothing in them is process-wide but the stop flag the
 * signal handler sets, which stops them all.
 */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fed_args.h"
#include "fed_world.h"
#include "lcac/exit_codes.h"
#include "media.h"
#include "cpu_plan.h"
#include "motion.h"
#include "overland.h"
#include "propulsion.h"
#include "recorder.h"
#include "scenario.h"
#include "visual.h"
#include "weight.h"

#define MAX_THREADS 16

typedef int (*federate_fn)(const lcac_fed_options *o, char *err, size_t err_size);

static const struct {
    const char *role;
    federate_fn run;
} federates[] = {
    {"scenario", lcac_scenario_federate}, {"weight", lcac_weight_federate},
    {"visual", lcac_visual_federate},     {"media", lcac_media_federate},
    {"propulsion", lcac_propulsion_federate}, {"overland", lcac_overland_federate},
    {"motion", lcac_motion_federate},     {"recorder", NULL}, /* runs with its files */
};
#define N_FEDERATES (sizeof federates / sizeof federates[0])

typedef struct hosted {
    lcac_fed_options o;
    federate_fn run;
    lcac_recorder_files files; /* the recorder's */
    lcac_scenario_fed_options scenario; /* the scenario's */
    int is_recorder, is_scenario;
    int rc;
    char err[512];
} hosted;

static void *thread_main(void *arg)
{
    hosted *h = arg;
    if (h->is_recorder)
        h->rc = lcac_recorder_run(&h->o, &h->files, h->err, sizeof h->err);
    else if (h->is_scenario)
        h->rc = lcac_scenario_federate_with(&h->o, &h->scenario, h->err, sizeof h->err);
    else
        h->rc = h->run(&h->o, h->err, sizeof h->err);
    return NULL;
}

static const char extra_usage[] =
    "Host options:\n"
    "  --roles LIST            the federates to run, comma separated, started in that order\n"
    "                          (scenario, weight, visual, media, propulsion, overland, motion,\n"
    "                          recorder)\n"
    "  --db FILE, --csv FILE   the recorder's recording and CSV\n"
    "  --pilot, --snapshot-every   the scenario federate's (lcac-scenario --help)\n"
    "  --pin                   motion, overland and propulsion on the first CPU this\n"
    "                          process may use, the other federates on the others\n"
    "                          (cpu_plan.h; each thread's --cpus)\n";

/* Fill h for role (the common options in base).  0, or -1 for an unknown role. */
static int setup(hosted *h, const lcac_fed_options *base, const char *role, size_t len,
                 const char *db, const char *csv, const lcac_scenario_fed_options *so,
                 const char *argv0)
{
    memset(h, 0, sizeof *h);
    for (size_t i = 0; i < N_FEDERATES; i++) {
        if (strlen(federates[i].role) != len || strncmp(federates[i].role, role, len) != 0)
            continue;
        h->o = *base;
        snprintf(h->o.role, sizeof h->o.role, "%s", federates[i].role);
        snprintf(h->o.name, sizeof h->o.name, "%s", federates[i].role);
        h->run = federates[i].run;
        h->is_recorder = federates[i].run == NULL;
        h->is_scenario = federates[i].run == lcac_scenario_federate;
        h->scenario = *so;
        h->files.db_path = db;
        h->files.csv_path = csv;
        return 0;
    }
    lcac_usage_error(argv0, "--roles: unknown federate '%.*s'", (int)len, role);
    return -1;
}

int main(int argc, char **argv)
{
    const char *roles = NULL, *db = "lcac-recording.sqlite", *csv = "lcac-recorder.csv";
    lcac_scenario_fed_options so = LCAC_SCENARIO_FED_OPTIONS_DEFAULT;
    if (lcac_fed_take_option(&argc, argv, "--roles", &roles) < 0 ||
        lcac_fed_take_option(&argc, argv, "--db", &db) < 0 ||
        lcac_fed_take_option(&argc, argv, "--csv", &csv) < 0) {
        return lcac_usage_error(argv[0], "--roles, --db and --csv need a value");
    }
    if (lcac_scenario_take_options(&argc, argv, &so) != 0)
        return LCAC_EXIT_USAGE;
    const int pin = lcac_fed_take_flag(&argc, argv, "--pin");
    lcac_fed_options base;
    const int args = lcac_fed_parse_args(argc, argv, "host", extra_usage, &base);
    if (args != 0)
        return args > 0 ? LCAC_EXIT_OK : LCAC_EXIT_USAGE;
    char pin_path[LCAC_FED_CPUS_LEN], pin_rest[LCAC_FED_CPUS_LEN], pin_err[160];
    if (pin && lcac_cpu_plan(pin_path, sizeof pin_path, pin_rest, sizeof pin_rest, pin_err,
                             sizeof pin_err) != 0) {
        return lcac_usage_error(argv[0], "--pin: %s", pin_err);
    }
    if (!roles) {
        return lcac_usage_error(argv[0], "--roles is required");
    }
    hosted hosts[MAX_THREADS];
    size_t n = 0;
    for (const char *p = roles; *p;) {
        const char *comma = strchr(p, ',');
        const size_t len = comma ? (size_t)(comma - p) : strlen(p);
        if (n == MAX_THREADS || setup(&hosts[n], &base, p, len, db, csv, &so, argv[0]) != 0)
            return LCAC_EXIT_USAGE;
        /* each thread its CPUs (fed_rt.h); Cyclone's threads follow the
         * federate whose participant comes first.  The priority stays
         * one for all: staggered as with processes, the threads hosting
         * ran 10-15% slower in lockstep (tests/bench/README.md) */
        if (pin)
            snprintf(hosts[n].o.cpus, sizeof hosts[n].o.cpus, "%s",
                     lcac_cpu_plan_on_path(hosts[n].o.role, 0) ? pin_path : pin_rest);
        n++;
        p += len + (comma ? 1 : 0);
    }
    const int world = lcac_fed_check_world(&base);
    if (world != LCAC_EXIT_OK)
        return world;
    /* Cyclone's write batching is global to a process: federates sharing
     * one would hold each other's writes until a flush (fed_batch.h) */
    setenv("LCAC_FED_WRITE_BATCH", "0", 1);
    lcac_fed_install_signals();
    pthread_t threads[MAX_THREADS];
    size_t started = 0;
    int rc = 0;
    for (; started < n; started++)
        if (pthread_create(&threads[started], NULL, thread_main, &hosts[started]) != 0) {
            lcac_fed_log_options(&hosts[started].o, LCAC_LOG_ERROR, "cannot start its thread");
            rc = LCAC_EXIT_FAILED;
            break;
        }
    for (size_t i = 0; i < started; i++) {
        pthread_join(threads[i], NULL);
        if (hosts[i].rc != 0) {
            lcac_fed_log_options(&hosts[i].o, LCAC_LOG_ERROR, "%s", hosts[i].err);
            rc = LCAC_EXIT_FAILED;
        }
    }
    return rc;
}
