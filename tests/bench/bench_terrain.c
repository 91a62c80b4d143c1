/*
 * bench_terrain - how fast the terrain side runs, as medians, and how good
 * the visual's 15-point approximation is:
 *   an elevation query on a 10 km x 10 km database,
 *   one 5-point visual frame,
 *   the influence-region query among 100,000 features (and what it examines),
 *   loading a 10 km x 10 km database file,
 *   the 15-to-25 feedback error (max and RMS, ft) on each procedural
 *   terrain at 10, 30 and 50 knots.
 * Prints; never fails.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "lcac/feature_db.h"
#include "lcac/media.h"
#include "lcac/terrain.h"
#include "lcac/vec3.h"
#include "lcac/visual.h"
#include "bench_stats.h"
#include "load.h"
#include "terrain_gen.h"

#define KNOT_FPS 1.6878098571

/* A 10 km x 10 km rolling database (801 x 801 vertices at 41 ft). */
static int big_terrain(const lcac_terrain_types *types, lcac_terrain_db *db)
{
    const int n = 801;
    if (lcac_terrain_alloc(db, n, n, LCAC_TERRAIN_CELL_FT, 0.0, 0.0) != 0)
        return -1;
    db->types = *types;
    for (int r = 0; r < n; r++)
        for (int c = 0; c < n; c++)
            db->alt_ft[(long)r * n + c] = 20.0 * sin(r * 0.05) * cos(c * 0.03) + 0.01 * r;
    for (long t = 0; t < 2L * (n - 1) * (n - 1); t++)
        db->tri_type[t] = (uint8_t)((t / 7) % 4);
    lcac_terrain_build_planes(db);
    return 0;
}

static double ground_alt(const void *ctx, double n, double e)
{
    return lcac_terrain_alt_ft(ctx, n, e);
}

static void bench_queries(const lcac_terrain_db *db)
{
    enum { BATCHES = 51, N = 100000 };
    double t_query[BATCHES], t_visual[BATCHES], sink = 0.0;
    unsigned seed = 12345;
    for (int b = 0; b < BATCHES; b++) {
        double t0 = bench_now_s();
        for (int i = 0; i < N; i++) {
            seed = seed * 1664525u + 1013904223u;
            const double n = (seed >> 8) % 32000 + 0.37, e = (seed >> 4) % 32000 + 0.61;
            sink += lcac_terrain_alt_ft(db, n, e);
        }
        t_query[b] = (bench_now_s() - t0) / N;
        lcac_craft_state s;
        memset(&s, 0, sizeof s);
        lcac_state_set_euler(&s, 0.0, 0.01, 0.4);
        lcac_vec3_set(s.vel_body_fps, 30.0, 1.0, 0.0);
        lcac_craft_state s_prev = s;
        s_prev.vel_body_fps[0] = 29.9;
        lcac_visual_points v;
        lcac_visual_points_init(&v);
        const double gc[3] = {0.0, 0.0, 6.0};
        t0 = bench_now_s();
        for (int i = 0; i < N / 10; i++) {
            s.pos_ned_ft[0] = 5000.0 + 0.8 * i;
            s.pos_ned_ft[1] = 5000.0 + 0.3 * i;
            const lcac_visual_source src = {&s, 3 * (i + 1), &s_prev, 3 * i};
            lcac_visual_frame(&v, 3 * (i + 1), &src, gc, ground_alt, db);
        }
        t_visual[b] = (bench_now_s() - t0) / (N / 10);
        sink += v.alt_ft[0];
    }
    printf("elevation query (10 km x 10 km): median %.1f ns\n",
           bench_median(t_query, BATCHES) * 1e9);
    printf("visual frame (5 points): median %.1f ns\n", bench_median(t_visual, BATCHES) * 1e9);
    if (sink == 1.2345)
        printf("\n");
}

static void bench_features(void)
{
    enum { FEATURES = 100000, QUERIES = 2000, BATCHES = 31 };
    lcac_feature_db db;
    memset(&db, 0, sizeof db);
    db.features = calloc(FEATURES, sizeof *db.features);
    if (!db.features)
        return;
    unsigned seed = 777;
    /* a grid of cells 103 ft apart, one feature jittered in each: 316 x 316 over 10 km */
    for (int i = 0; i < FEATURES; i++) {
        seed = seed * 1664525u + 1013904223u;
        lcac_feature *f = &db.features[i];
        f->base_ned_ft[0] = (i / 316) * 103.0 + (seed >> 16) % 60;
        f->base_ned_ft[1] = (i % 316) * 103.0 + (seed >> 8) % 60;
        f->radius_ft = 1.0 + (seed % 10);
        f->height_ft = 2.0;
    }
    db.n_features = FEATURES;
    if (lcac_feature_db_index(&db, 64.0) != 0) {
        lcac_feature_db_destroy(&db);
        return;
    }
    double per_query[BATCHES];
    size_t examined_total = 0, found_total = 0;
    lcac_feature out[LCAC_MAX_FEATURES_PER_STEP];
    for (int b = 0; b < BATCHES; b++) {
        const double t0 = bench_now_s();
        for (int q = 0; q < QUERIES; q++) {
            size_t examined = 0;
            const double n = 500.0 + (q * 37 % 300) * 100.0, e = 500.0 + (q * 91 % 300) * 100.0;
            found_total += lcac_feature_db_query(&db, n, e, LCAC_INFLUENCE_RADIUS_FT, out,
                                                 LCAC_MAX_FEATURES_PER_STEP, &examined);
            examined_total += examined;
        }
        per_query[b] = (bench_now_s() - t0) / QUERIES;
    }
    printf("influence query (100,000 features, radius %.0f ft): median %.2f us, "
           "%.1f candidates examined and %.1f found per query\n",
           LCAC_INFLUENCE_RADIUS_FT, bench_median(per_query, BATCHES) * 1e6,
           (double)examined_total / (BATCHES * QUERIES), (double)found_total / (BATCHES * QUERIES));
    lcac_feature_db_destroy(&db);
}

static void bench_load(const lcac_terrain_db *db)
{
    char path[] = "/tmp/lcac-bench-XXXXXX";
    const int fd = mkstemp(path);
    if (fd < 0)
        return;
    FILE *f = fdopen(fd, "w");
    if (!f || lcac_terrain_write(db, f) != 0) {
        if (f)
            fclose(f);
        unlink(path);
        return;
    }
    fclose(f);
    enum { RUNS = 5 };
    double t[RUNS];
    char err[512];
    for (int r = 0; r < RUNS; r++) {
        lcac_terrain_db loaded;
        const double t0 = bench_now_s();
        const int rc = lcac_terrain_load(path, &loaded, err, sizeof err);
        t[r] = bench_now_s() - t0;
        if (rc != 0) {
            fprintf(stderr, "bench_terrain: %s\n", err);
            break;
        }
        lcac_terrain_destroy(&loaded);
    }
    printf("database load (10 km x 10 km, 801 x 801 vertices): median %.0f ms\n",
           bench_median(t, RUNS) * 1e3);
    unlink(path);
}

static void feedback_errors(const lcac_terrain_types *types)
{
    printf("visual feedback 15 -> 25 error against all 25 measured (ft), 20 s straight run:\n");
    printf("  %-12s %22s %22s %22s\n", "terrain", "10 kn max / rms", "30 kn max / rms",
           "50 kn max / rms");
    static const char *const names[] = {"flat", "slope", "undulation", "beach", NULL};
    for (int i = 0; names[i]; i++) {
        const char *name = names[i];
        lcac_procedural_params pp;
        lcac_procedural_params_init(&pp);
        pp.size_north_ft = 10000.0;
        pp.size_east_ft = 2000.0;
        pp.grade_north = 0.03;
        pp.grade_east = 0.01;
        lcac_terrain_db db;
        char err[512];
        if (lcac_procedural_build(name, &pp, types, &db, err, sizeof err) != 0) {
            fprintf(stderr, "bench_terrain: %s\n", err);
            continue;
        }
        /* the beach from the wet sand north; the others from the south end */
        const int beach = strcmp(name, "beach") == 0;
        lcac_craft_state s;
        memset(&s, 0, sizeof s);
        lcac_state_set_euler(&s, 0.0, 0.0, 0.0);
        s.pos_ned_ft[0] = beach ? 80.0 : -4900.0;
        const double gc[3] = {0.0, 0.0, 6.0};
        printf("  %-12s", name);
        for (int k = 0; k < 3; k++) {
            const double knots = 10.0 + 20.0 * k, v = knots * KNOT_FPS;
            /* the beach is 1,300 ft long: stop before its north edge */
            const int frames = beach ? (int)fmin(600.0, 1250.0 / v * 30.0) : 600;
            const lcac_feedback_error e =
                lcac_visual_feedback_error(&s, gc, v, frames, ground_alt, &db);
            printf("      %7.4f / %7.4f", e.max_ft, e.rms_ft);
        }
        printf("\n");
        lcac_terrain_destroy(&db);
    }
}

int main(int argc, char **argv)
{
    if (argc > 1) {
        printf("usage: bench_terrain\n\nPrints median times of terrain queries, the visual frame, "
               "the feature query and database loading, and the 15-to-25 feedback error.\n");
        return strcmp(argv[1], "--help") == 0 ? 0 : 2;
    }
    lcac_terrain_types types;
    char err[512];
    if (lcac_load_types(NULL, &types, err, sizeof err) != 0) {
        fprintf(stderr, "bench_terrain: %s\n", err);
        return 1;
    }
    lcac_terrain_db db;
    if (big_terrain(&types, &db) != 0) {
        fprintf(stderr, "bench_terrain: cannot build the 10 km terrain\n");
        return 1;
    }
    bench_queries(&db);
    bench_features();
    bench_load(&db);
    lcac_terrain_destroy(&db);
    feedback_errors(&types);
    return 0;
}
