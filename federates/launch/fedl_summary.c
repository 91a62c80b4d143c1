/*
 * fedl_summary.c - lcac-federation's summary.txt of a run (fedl_summary.h;
 * the plots are fedl_plots.c).
 */
#include "fedl_summary.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "child.h"
#include "rec_refused.h"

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

/* The run's options and its frames, expected and in csv_name. */
static void summary_run(FILE *f, const lcac_fedl_options *o, long long frames, long long rows,
                        const char *csv_name, double wall_s, double frozen_s)
{
    fprintf(f, "scenario %s, mode %s, domain %d, exercise %s, order %s, rt-priority %s, "
            "spin-us %s, pin %s%s%s, cpu-latency-us %s\n", o->scenario, o->mode, o->domain,
            o->exercise, o->reverse ? "reversed" : "as listed",
            o->rt_priority ? o->rt_priority : "none", o->spin_us ? o->spin_us : "0",
            o->pin ? o->pin_path : "none", o->pin ? "/" : "", o->pin ? o->pin_rest : "",
            o->cpu_latency_us ? o->cpu_latency_us : "none");
    fprintf(f, "frames: %lld expected, %lld in %s; wall time %.2f s, of it frozen %.2f s\n",
            frames, rows < 0 ? 0 : rows, csv_name, wall_s, frozen_s);
}

/* Many craft: how many CSVs hold every frame, and the range of their rows. */
static void summary_craft(FILE *f, const lcac_fedl_options *o, long long frames)
{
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

/* The last row's state and the maximum pressures (the CSV's columns). */
static void summary_state(FILE *f, const double last[40], const double pmax[4])
{
    fprintf(f, "final state (tick %.0f, %.3f s): N %.3f E %.3f ft, alt %.4f ft, "
            "roll %.5f pitch %.5f yaw %.5f rad, u %.4f v %.4f w %.4f ft/s\n",
            last[0], last[1], last[2], last[3], last[4], last[5], last[6], last[7], last[8],
            last[9], last[10]);
    fprintf(f, "max pressures: bag %.3f, forward %.3f, aft port %.3f, aft starboard %.3f psf\n",
            pmax[0], pmax[1], pmax[2], pmax[3]);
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

/* The "federates:" block, a line each: its exit and last counters.
 * Returns the earliest first late tick any reported, or -1. */
static long long summary_federates(FILE *f, const lcac_fedl_federate *kids, int n)
{
    fprintf(f, "federates:\n");
    long long first_late = -1;
    for (int i = 0; i < n; i++) {
        char ex[64];
        const lcac_fom_FederateStatus *st = &kids[i].last;
        fprintf(f, "  %-10s %-22s", lcac_fedl_federate_name(&kids[i]),
                lcac_child_exit_text(&kids[i].proc, ex, sizeof ex));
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
    return first_late;
}

/* Real time: every federate's releases, the rate it kept and its period
 * error, and the run's first late input. */
static void summary_realtime(FILE *f, const lcac_fedl_federate *kids, int n, long long first_late)
{
    fprintf(f, "real time (period of each federate's releases; |release - schedule|):\n");
    for (int i = 0; i < n; i++) {
        const lcac_fom_FederateStatus *st = &kids[i].last;
        if (!kids[i].have_status || !(st->mean_period_s > 0.0))
            continue;
        fprintf(f, "  %-10s mean period %.4f ms (%.3f Hz), error p50 %.3f p99 %.3f max %.3f ms\n",
                lcac_fedl_federate_name(&kids[i]), 1e3 * st->mean_period_s,
                1.0 / st->mean_period_s, 1e3 * st->period_p50_error_s,
                1e3 * st->period_p99_error_s, 1e3 * st->period_max_error_s);
    }
    fprintf(f, "first late input: %s", first_late < 0 ? "none\n" : "");
    if (first_late >= 0)
        fprintf(f, "tick %lld\n", first_late);
}

void lcac_fedl_write_summary(const lcac_fedl_options *o, long long frames,
                             const lcac_fedl_federate *kids, int n, double wall_s,
                             double frozen_s)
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
    summary_run(f, o, frames, rows, csv_name, wall_s, frozen_s);
    if (o->craft_count > 1)
        summary_craft(f, o, frames);
    if (rows > 0)
        summary_state(f, last, pmax);
    summary_recorder_refused(f, o->out);
    const long long first_late = summary_federates(f, kids, n);
    if (strcmp(o->mode, "realtime") == 0)
        summary_realtime(f, kids, n, first_late);
    fclose(f);
}
