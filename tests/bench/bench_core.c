/*
 * bench_core - how fast the core runs, as median figures:
 *   one overland step (25 points, 3 features under the cushion),
 *   one whole lcac-sim frame (media, propulsion, overland, motion, visual),
 *   the real-time factor of lcac-sim on the `run` scenario.
 * Each figure is the median of repeated batches, so a busy moment on the
 * machine moves it little.  Prints; never fails.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "lcac/cushion.h"
#include "lcac/propulsion.h"
#include "lcac/weight.h"
#include "bench_stats.h"
#include "load.h"
#include "sim.h"

static void bench_overland_step(const lcac_craft_params *p)
{
    lcac_cushion_input in;
    memset(&in, 0, sizeof in);
    const double no_shift[3] = {0, 0, 0};
    lcac_mass_props_from_weight(p, 300000.0, no_shift, &in.mass);
    lcac_state_set_euler(&in.state, 0.002, 0.004, 0.3);
    in.state.pos_ned_ft[2] = -(p->skirt_height_ft + 0.2) - in.mass.gc_offset_body_ft[2];
    in.state.vel_body_fps[0] = 30.0;
    for (int k = 0; k < LCAC_GRID_POINTS; k++)
        in.terrain_alt_ft[k] = 0.02 * (k % 5) - 0.01 * (k / 5);
    for (int i = 0; i < LCAC_SKIRT_SEGMENTS; i++)
        in.friction_coef[i] = 0.4;
    /* three features under the cushion: one under the bow skirt, one inside, a ditch aft */
    const lcac_feature f[3] = {{{40.0, -5.0, 0.0}, 2.0, 1.0, 1},
                               {{10.0, 8.0, 0.0}, 3.0, 0.8, 1},
                               {{-30.0, 0.0, 0.0}, 4.0, -1.5, 2}};
    in.features = f;
    in.n_features = 3;
    lcac_fans_flow(p, p->fan_design_speed_rpm, 121.0, &in.fan);
    in.dt_s = 1.0 / 30.0;
    const double p0[3] = {94.0, 94.0, 94.0};
    lcac_cushion_memory mem;
    lcac_cushion_memory_init(&mem, p0, 121.0);
    lcac_cushion_output out;
    enum { BATCHES = 101, STEPS = 2000 };
    double per_step[BATCHES];
    for (int b = 0; b < BATCHES; b++) {
        const double t0 = bench_now_s();
        for (int s = 0; s < STEPS; s++) {
            in.state.pos_ned_ft[0] += 1.0; /* the craft moves: new geometry each step */
            lcac_cushion_step(p, &mem, &in, &out);
        }
        per_step[b] = (bench_now_s() - t0) / STEPS;
    }
    printf("overland step (25 points, 3 features): median %.3f us over %d batches of %d\n",
           bench_median(per_step, BATCHES) * 1e6, BATCHES, STEPS);
}

static int bench_sim(const lcac_craft_params *p, const lcac_terrain_types *types)
{
    lcac_scenario sc;
    char err[512];
    if (lcac_load_scenario("run", types, &sc, err, sizeof err) != 0) {
        fprintf(stderr, "bench_core: %s\n", err);
        return 1;
    }
    enum { RUNS = 5 };
    double per_frame[RUNS], rtf[RUNS];
    static lcac_sim sim;
    lcac_frame_record rec;
    const long long frames = lcac_sim_frame_count(&sc);
    for (int r = 0; r < RUNS; r++) {
        if (lcac_sim_init(&sim, p, &sc, LCAC_VISUAL_FEEDBACK, err, sizeof err) != 0) {
            fprintf(stderr, "bench_core: %s\n", err);
            return 1;
        }
        FILE *sink = fopen("/dev/null", "w");
        const double t0 = bench_now_s();
        for (long long i = 0; i < frames; i++) {
            if (lcac_sim_frame(&sim, &rec, err, sizeof err) != 0) {
                fprintf(stderr, "bench_core: %s\n", err);
                return 1;
            }
            lcac_csv_row(sink, &rec);
        }
        const double elapsed = bench_now_s() - t0;
        fclose(sink);
        lcac_sim_destroy(&sim);
        per_frame[r] = elapsed / frames;
        rtf[r] = sc.duration_s / elapsed;
    }
    printf("lcac-sim frame on 'run' (with CSV row): median %.2f us; real-time factor median %.0f "
           "(%lld frames, %d runs)\n",
           bench_median(per_frame, RUNS) * 1e6, bench_median(rtf, RUNS), frames, RUNS);
    lcac_scenario_destroy(&sc);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc > 1) {
        printf("usage: bench_core\n\nPrints median times of the overland step and the lcac-sim "
               "frame, and lcac-sim's real-time factor on 'run'.\n");
        return strcmp(argv[1], "--help") == 0 ? 0 : 2;
    }
    lcac_craft_params p;
    lcac_terrain_types types;
    char err[512];
    if (lcac_load_craft(NULL, &p, err, sizeof err) != 0 ||
        lcac_load_types(NULL, &types, err, sizeof err) != 0) {
        fprintf(stderr, "bench_core: %s\n", err);
        return 1;
    }
    bench_overland_step(&p);
    return bench_sim(&p, &types);
}
