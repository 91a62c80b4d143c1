/*
 * lcac-sim - the whole LCAC overland model in one process, no DDS.
 *
 * Runs a scenario through the federation's schedule (sim.h) and writes the
 * trajectory CSV, one row per 30 Hz frame.  The progress is a line
 * rewritten with '\r' on a terminal only.  Exit statuses:
 * lcac/exit_codes.h (3: a file it reads does not load).
 */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "lcac/config.h"
#include "lcac/exit_codes.h"
#include "lcac/version.h"
#include "load.h"
#include "run_files.h"
#include "sim.h"

#define DEFAULT_SCENARIO "beach"
#define PROG "lcac-sim"

typedef struct options {
    const char *scenario, *out, *craft, *types;
    double duration_s;    /* < 0: the scenario's */
    enum lcac_visual_mode visual;
    int quiet;
    enum lcac_solver_kind solver;
    int substeps;         /* < 0: not given */
    int coupled;          /* --solver coupled: the whole craft as one ODE system */
    int tty;              /* stderr is a terminal: the progress line is shown */
    int progress_open;    /* a '\r' progress line is on the terminal, not ended yet */
} options;

static void usage(FILE *f, const lcac_terrain_types *types)
{
    fprintf(f,
            "usage: lcac-sim [--scenario NAME|FILE.yaml] [--out FILE.csv] [options]\n"
            "\n"
            "Runs the LCAC overland model (cushion, motion, fans) in one process on\n"
            "the federation's schedule and writes one CSV row per 30 Hz frame.\n"
            "\n"
            "  --scenario NAME|FILE  built-in scenario or scenario file (default %s)\n"
            "  --out FILE            CSV output (default lcac-sim.csv; '-' for stdout)\n"
            "  --craft FILE          craft parameter file (default: built-in lcac.yaml)\n"
            "  --types FILE          terrain-type table (default: built-in types.yaml)\n"
            "  --duration S          override the scenario's duration, seconds\n"
            "  --visual feedback|all25\n"
            "                        terrain under the craft: the visual's 15 points weighted\n"
            "                        into 25 (default, as the federation) or all 25 measured\n"
            "  --solver realtime|single|reference|coupled\n"
            "                        overland's pressure solution: the real-time scheme,\n"
            "                        backward steps across the frame with the craft\n"
            "                        answering its cushion (default, as the federation);\n"
            "                        single: one backward step at the frame's middle;\n"
            "                        reference: the CVODE reference of that one step's\n"
            "                        equations over the frame; coupled: motion, pressures\n"
            "                        and fans as one ODE system (CVODE BDF), terrain from\n"
            "                        the database, the yardstick\n"
            "  --substeps N          the frame-rate study: the single step's equations\n"
            "                        stepped N times per 30 Hz frame with the frame's inputs\n"
            "                        held, 1 to %d (5 is that step at 150 Hz)\n"
            "  --quiet               no progress or summary on stderr\n"
            "  --help                this text\n"
            "  --version             the version and the git revision it was built from\n"
            "%s"
            "\nBuilt-in scenarios:\n",
            DEFAULT_SCENARIO, LCAC_SOLVER_MAX_SUBSTEPS, LCAC_EXIT_CODES_HELP);
    if (types)
        lcac_list_scenarios(f, types);
}

static const struct option longopts[] = {
    {"scenario", required_argument, NULL, 's'}, {"out", required_argument, NULL, 'o'},
    {"craft", required_argument, NULL, 'c'},    {"types", required_argument, NULL, 't'},
    {"duration", required_argument, NULL, 'd'}, {"quiet", no_argument, NULL, 'q'},
    {"visual", required_argument, NULL, 'v'},   {"solver", required_argument, NULL, 'S'},
    {"substeps", required_argument, NULL, 'n'},
    {"help", no_argument, NULL, 'h'},           {"version", no_argument, NULL, 'V'},
    {NULL, 0, NULL, 0}};

/* 0 to run, 1 for --help, 2 for --version, -1 for a usage error (message written). */
static int parse_args(int argc, char **argv, options *o)
{
    *o = (options){DEFAULT_SCENARIO, "lcac-sim.csv", NULL, NULL, -1.0, LCAC_VISUAL_FEEDBACK, 0,
                   LCAC_SOLVER_REALTIME, -1, 0, isatty(STDERR_FILENO), 0};
    int ch;
    opterr = 0; /* the messages in lcac_usage_error's wording */
    while ((ch = getopt_long(argc, argv, ":s:o:c:t:d:v:qh", longopts, NULL)) != -1) {
        char *end;
        switch (ch) {
        case 's':
            if (optarg[0] == '-' && optarg[1] != '\0') {
                lcac_usage_error(PROG, "--scenario needs a name or a file, got '%s'", optarg);
                return -1;
            }
            o->scenario = optarg;
            break;
        case 'o': o->out = optarg; break;
        case 'c': o->craft = optarg; break;
        case 't': o->types = optarg; break;
        case 'q': o->quiet = 1; break;
        case 'v':
            if (strcmp(optarg, "feedback") == 0) {
                o->visual = LCAC_VISUAL_FEEDBACK;
            } else if (strcmp(optarg, "all25") == 0) {
                o->visual = LCAC_VISUAL_ALL25;
            } else {
                lcac_usage_error(PROG, "--visual: expected feedback or all25, got '%s'", optarg);
                return -1;
            }
            break;
        case 'S':
            o->coupled = strcmp(optarg, "coupled") == 0;
            if (!o->coupled && lcac_solver_parse(optarg, &o->solver) != 0) {
                lcac_usage_error(PROG, "--solver: expected realtime, single, reference or coupled, "
                                       "got '%s'", optarg);
                return -1;
            }
            break;
        case 'n': {
            const long n = strtol(optarg, &end, 10);
            if (*end != '\0' || end == optarg || n < 1 || n > LCAC_SOLVER_MAX_SUBSTEPS) {
                lcac_usage_error(PROG, "--substeps: expected an integer 1 to %d, got '%s'",
                                 LCAC_SOLVER_MAX_SUBSTEPS, optarg);
                return -1;
            }
            o->substeps = (int)n;
            break;
        }
        case 'h': return 1;
        case 'V': return 2;
        case 'd':
            o->duration_s = strtod(optarg, &end);
            if (*end != '\0' || !isfinite(o->duration_s) || o->duration_s <= 0.0 ||
                o->duration_s > 86400.0) {
                lcac_usage_error(PROG, "--duration: expected seconds in (0, 86400], got '%s'",
                                 optarg);
                return -1;
            }
            break;
        default: /* ':' or '?' */
            lcac_option_error(PROG, ch, argv[optind - 1], optopt);
            return -1;
        }
    }
    if (optind < argc) {
        lcac_usage_error(PROG, "unexpected argument '%s'", argv[optind]);
        return -1;
    }
    if (o->substeps > 0 && (o->solver != LCAC_SOLVER_REALTIME || o->coupled)) {
        lcac_usage_error(PROG, "--substeps is for the real-time scheme, not --solver %s",
                         o->coupled ? "coupled" : lcac_solver_kind_name(o->solver));
        return -1;
    }
    return 0;
}

/* The progress, every tenth of the run, on a terminal only: a line
 * rewritten with '\r' has no place in a log file. */
static void progress(options *o, long long frame, long long frames)
{
    if (o->quiet || !o->tty || frames < 10 || frame % (frames / 10) != 0)
        return;
    fprintf(stderr, "\rlcac-sim: %3lld%%", 100 * frame / frames);
    fflush(stderr);
    o->progress_open = 1;
}

/* Before a line of its own: the progress line ended, if one is open. */
static void end_progress(options *o)
{
    if (o->progress_open)
        fputc('\n', stderr);
    o->progress_open = 0;
}

/* A collision is an event: say when the footprint first reaches volumes. */
static void report_collisions(options *o, const lcac_sim *sim, const lcac_frame_record *rec,
                              size_t *touching)
{
    if (!o->quiet && rec->n_collisions > *touching) {
        end_progress(o);
        for (size_t i = 0; i < rec->n_collisions && i < LCAC_MAX_COLLISIONS; i++)
            fprintf(stderr, "lcac-sim: tick %lld: collision: the craft reaches '%s'\n", rec->tick,
                    sim->ground.features.collisions[rec->collisions[i]].name);
    }
    *touching = rec->n_collisions;
}

static void summary(options *o, const lcac_scenario *sc, const lcac_frame_record *last,
                    long long frames)
{
    if (o->quiet)
        return;
    const lcac_craft_state *s = &last->state;
    if (o->progress_open) /* the summary overwrites the progress line */
        fputc('\r', stderr);
    o->progress_open = 0;
    fprintf(stderr,
            "lcac-sim: %s: %lld frames (%.2f s) -> %s\n"
            "  final: N %.2f E %.2f ft, alt %.3f ft, u %.3f ft/s, cushion %.2f/%.2f/%.2f psf, "
            "bag %.2f psf\n",
            sc->name, frames, frames / 30.0, o->out, s->pos_ned_ft[0], s->pos_ned_ft[1],
            -s->pos_ned_ft[2], s->vel_body_fps[0], last->overland.p_psf[0],
            last->overland.p_psf[1], last->overland.p_psf[2], last->overland.p_bag_psf);
}

static int run(options *o, const lcac_craft_params *craft, lcac_scenario *sc)
{
    char err[LCAC_ERR_LEN];
    if (o->duration_s > 0.0)
        sc->duration_s = o->duration_s;
    lcac_sim sim;
    if (lcac_sim_init(&sim, craft, sc, o->visual, err, sizeof err) != 0) {
        fprintf(stderr, "lcac-sim: %s\n", err);
        return 1;
    }
    if (lcac_sim_set_solver(&sim, o->solver, o->substeps > 0 ? o->substeps : 1, err,
                            sizeof err) != 0 ||
        (o->coupled && lcac_sim_set_coupled(&sim, err, sizeof err) != 0)) {
        fprintf(stderr, "lcac-sim: %s\n", err);
        lcac_sim_destroy(&sim);
        return 1;
    }
    FILE *out = strcmp(o->out, "-") == 0 ? stdout : fopen(o->out, "w");
    if (!out) {
        fprintf(stderr, "lcac-sim: cannot write the CSV '%s': %s\n", o->out, strerror(errno));
        lcac_sim_destroy(&sim);
        return 1;
    }
    lcac_csv_header(out);
    const long long frames = lcac_sim_frame_count(sc);
    lcac_frame_record rec;
    int rc = 0;
    size_t touching = 0;
    for (long long i = 0; i < frames; i++) {
        if (lcac_sim_frame(&sim, &rec, err, sizeof err) != 0) {
            end_progress(o);
            fprintf(stderr, "lcac-sim: %s\n", err);
            rc = 1;
            break;
        }
        lcac_csv_row(out, &rec);
        report_collisions(o, &sim, &rec, &touching);
        progress(o, i, frames);
    }
    if (rc == 0)
        summary(o, sc, &rec, frames);
    lcac_sim_destroy(&sim);
    if (out != stdout && fclose(out) != 0) {
        fprintf(stderr, "lcac-sim: writing the CSV '%s': %s\n", o->out, strerror(errno));
        rc = 1;
    }
    return rc;
}

int main(int argc, char **argv)
{
    options o;
    char err[LCAC_ERR_LEN];
    lcac_terrain_types types;
    const int args = parse_args(argc, argv, &o);
    if (args < 0)
        return LCAC_EXIT_USAGE;
    if (args == 2) {
        lcac_print_version(stdout, "lcac-sim");
        return 0;
    }
    if (args > 0) {
        const int types_ok = lcac_load_types(o.types, &types, err, sizeof err) == 0;
        usage(stdout, types_ok ? &types : NULL);
        return 0;
    }
    lcac_run_files files;
    if (lcac_run_files_load(o.scenario, o.craft, o.types, &files, err, sizeof err) != 0) {
        fprintf(stderr, "lcac-sim: %s\n", err);
        return LCAC_EXIT_INPUT;
    }
    const int rc = run(&o, &files.craft, &files.scenario);
    lcac_run_files_destroy(&files);
    return rc;
}
