/*
 * test_feature_db.c - the special-feature index and file ("Objects on the
 * Terrain"): queries against a brute-force scan, the cost of a query
 * against a sound bound, collision volumes against an independent
 * rectangle test, every message of the file reader, overlaps, round trips.
 *
 * The candidate bound.  A query for radius R around q visits the buckets
 * its square [q - R, q + R] touches; those lie inside the square grown by
 * one bucket side b, so every entry it examines is a feature whose box
 * touches that square, i.e. whose centre is within Chebyshev distance
 * R + b + r_max of q.  With b >= 2 r_max a feature's box (2 r wide) spans
 * at most 2 buckets per axis, so it is listed, and examined, at most 4
 * times.  Hence, for any distribution of features,
 *     examined <= 4 * (near + ring),
 * near = the features within R (the answer) and ring = the other features
 * with centres in that square (the bucket-area density term, about
 * density * (2 (R + b + r_max))^2 for evenly spread features).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "../core/fixtures.h"
#include "lcac/feature_db.h"
#include "lcac/terrain.h"

#define R_MAX LCAC_FEATURE_MAX_RADIUS_FT

/* ---- helpers ---------------------------------------------------------- */

static unsigned long long rng_state;

static double rnd(void) /* uniform [0, 1), splitmix64 */
{
    unsigned long long z = (rng_state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return (double)(z >> 11) * (1.0 / 9007199254740992.0);
}

static double uniform(double lo, double hi)
{
    return lo + (hi - lo) * rnd();
}

/* A database of n features, type = index (an identity for the oracles). */
static void make_db(lcac_feature_db *db, size_t n)
{
    memset(db, 0, sizeof *db);
    db->features = calloc(n ? n : 1, sizeof *db->features);
    assert_non_null(db->features);
    db->n_features = n;
    for (size_t i = 0; i < n; i++)
        db->features[i].type = (int)i;
}

static void random_features(lcac_feature_db *db, double extent, double r_min, double r_max)
{
    for (size_t i = 0; i < db->n_features; i++) {
        lcac_feature *f = &db->features[i];
        f->base_ned_ft[0] = uniform(-extent, extent);
        f->base_ned_ft[1] = uniform(-extent, extent);
        f->radius_ft = uniform(r_min, r_max);
        f->height_ft = 2.0;
    }
}

static int near(const lcac_feature *f, double n, double e, double r)
{
    const double dn = f->base_ned_ft[0] - n, de = f->base_ned_ft[1] - e;
    const double reach = r + f->radius_ft;
    return dn * dn + de * de <= reach * reach;
}

/* Field by field (the struct has padding), doubles compared exactly. */
static int same_feature(const lcac_feature *a, const lcac_feature *b)
{
    return a->base_ned_ft[0] == b->base_ned_ft[0] && a->base_ned_ft[1] == b->base_ned_ft[1] &&
           a->base_ned_ft[2] == b->base_ned_ft[2] && a->radius_ft == b->radius_ft &&
           a->height_ft == b->height_ft && a->type == b->type;
}

/* Query and brute force agree: same count, same set, no duplicates. */
static void check_query(const lcac_feature_db *db, double n, double e, double r, size_t max)
{
    static lcac_feature out[20000];
    static unsigned char mark[200000];
    size_t expected = 0, examined = 0;
    for (size_t i = 0; i < db->n_features; i++)
        expected += near(&db->features[i], n, e, r);
    assert_true(max <= 20000 && db->n_features <= 200000);
    const size_t got = lcac_feature_db_query(db, n, e, r, out, max, &examined);
    if (got != expected)
        fail_msg("query (%.17g, %.17g) r %.17g: %zu found, brute force %zu", n, e, r, got, expected);
    const size_t kept = got < max ? got : max;
    for (size_t k = 0; k < kept; k++) {
        const int id = out[k].type;
        assert_true(id >= 0 && (size_t)id < db->n_features);
        assert_int_equal(mark[id], 0); /* never a duplicate */
        mark[id] = 1;
        assert_true(near(&db->features[id], n, e, r));
        assert_true(same_feature(&out[k], &db->features[id]));
    }
    for (size_t k = 0; k < kept; k++)
        mark[out[k].type] = 0;
    assert_true(examined >= got);
}

/* ---- the index -------------------------------------------------------- */

static void random_queries_match_brute_force(void **state)
{
    (void)state;
    static const double buckets[] = {3.0, 17.0, 40.0, 64.0, 250.0};
    rng_state = 12345;
    for (size_t bi = 0; bi < sizeof buckets / sizeof buckets[0]; bi++) {
        lcac_feature_db db;
        make_db(&db, 3000);
        random_features(&db, 2000.0, 0.1, 19.99);
        assert_int_equal(lcac_feature_db_index(&db, buckets[bi]), 0);
        for (int q = 0; q < 400; q++)
            check_query(&db, uniform(-2200, 2200), uniform(-2200, 2200), uniform(0, 150), 20000);
        /* queries whose square edges and centres sit exactly on bucket edges */
        const double b = db.bucket_ft;
        for (int q = 0; q < 300; q++) {
            const double n = db.min_north_ft + b * floor(uniform(0, 4000 / b));
            const double e = db.min_east_ft + b * floor(uniform(0, 4000 / b));
            const double r = b * floor(uniform(0, 4)) + (q % 2 ? 0.0 : 0.5 * b);
            check_query(&db, n, e, r, 20000);
        }
        /* a short output buffer: the count is still the total */
        for (int q = 0; q < 50; q++)
            check_query(&db, uniform(-2000, 2000), uniform(-2000, 2000), 120.0, 3);
        lcac_feature_db_destroy(&db);
    }
}

/* Features whose circles straddle bucket edges and corners (centres on
 * them), found once from every side. */
static void straddling_features_found_once(void **state)
{
    (void)state;
    lcac_feature_db db;
    make_db(&db, 400);
    rng_state = 777;
    for (size_t i = 0; i < db.n_features; i++) {
        lcac_feature *f = &db.features[i];
        f->base_ned_ft[0] = 50.0 * (double)(i % 20) + (i % 3 ? 0.0 : 0.25);
        f->base_ned_ft[1] = 50.0 * (double)(i / 20);
        f->radius_ft = 1.0 + (double)(i % 19);
    }
    /* this one sets the grid's origin at (-50, -50): bucket edges fall on
     * multiples of 50 ft, through the other features' centres */
    db.features[0].base_ned_ft[0] = db.features[0].base_ned_ft[1] = -30.0;
    db.features[0].radius_ft = 20.0;
    assert_int_equal(lcac_feature_db_index(&db, 50.0), 0);
    assert_true(db.min_north_ft == -50.0 && db.min_east_ft == -50.0 && db.bucket_ft == 50.0);
    for (int q = 0; q < 2000; q++) {
        const double n = 25.0 * floor(uniform(-2, 42)) + (q % 4 == 0 ? 0.0 : uniform(-1, 1));
        const double e = 25.0 * floor(uniform(-2, 42));
        check_query(&db, n, e, 25.0 * floor(uniform(0, 5)), 20000);
    }
    lcac_feature_db_destroy(&db);
}

static void index_edge_cases(void **state)
{
    (void)state;
    lcac_feature_db db;
    lcac_feature out[4];
    size_t examined = 99;
    /* no features: an empty index, every query finds nothing */
    make_db(&db, 0);
    assert_int_equal(lcac_feature_db_index(&db, 64.0), 0);
    assert_int_equal(lcac_feature_db_query(&db, 0, 0, 1e6, out, 4, &examined), 0);
    assert_int_equal(examined, 0);
    /* bad bucket sides */
    assert_int_equal(lcac_feature_db_index(&db, 0.0), -1);
    assert_int_equal(lcac_feature_db_index(&db, -5.0), -1);
    assert_int_equal(lcac_feature_db_index(&db, NAN), -1);
    assert_int_equal(lcac_feature_db_index(&db, INFINITY), -1);
    lcac_feature_db_destroy(&db);
    assert_null(db.features);
    lcac_feature_db_destroy(&db); /* twice is harmless */
    lcac_feature_db_destroy(NULL);

    /* a non-finite feature is refused */
    make_db(&db, 2);
    db.features[1].base_ned_ft[0] = NAN;
    assert_int_equal(lcac_feature_db_index(&db, 64.0), -1);
    assert_int_equal(lcac_feature_db_query(&db, 0, 0, 100, out, 4, NULL), 0);
    lcac_feature_db_destroy(&db);

    /* two features 2e7 ft apart: the grid grows its buckets, stays small
     * and still answers exactly; bad queries find nothing */
    make_db(&db, 2);
    db.features[0] = (lcac_feature){{-1e7, -1e7, 0}, 5.0, 1.0, 0};
    db.features[1] = (lcac_feature){{1e7, 1e7, 0}, 5.0, 1.0, 1};
    assert_int_equal(lcac_feature_db_index(&db, 64.0), 0);
    assert_true(db.bucket_ft >= 64.0);
    assert_true((double)db.bucket_rows * db.bucket_cols <= 16.0 * 2 + 4096);
    check_query(&db, -1e7 + 10, -1e7, 5.0, 4);
    check_query(&db, 1e7, 1e7 - 12, 5.0, 4);
    check_query(&db, 0, 0, 1e8, 4);
    assert_int_equal(lcac_feature_db_query(&db, NAN, 0, 10, out, 4, NULL), 0);
    assert_int_equal(lcac_feature_db_query(&db, 1e7, 1e7, -1.0, out, 4, NULL), 0);
    assert_int_equal(lcac_feature_db_query(&db, 1e7, 1e7, INFINITY, out, 4, NULL), 0);
    assert_int_equal(lcac_feature_db_query(NULL, 0, 0, 10, out, 4, NULL), 0);
    /* re-indexing replaces the index */
    assert_int_equal(lcac_feature_db_index(&db, 1e6), 0);
    check_query(&db, 1e7, 1e7, 1.0, 4);
    lcac_feature_db_destroy(&db);
}

/* 100,000 features over 10 km x 10 km on a jittered grid (so that they do
 * not overlap: the same set loads as a file below). */
#define BIG_ROWS 400
#define BIG_COLS 250
#define BIG_SIDE_FT (10000.0 / 0.3048)

static void big_features(lcac_feature *f)
{
    const double dn = BIG_SIDE_FT / BIG_ROWS, de = BIG_SIDE_FT / BIG_COLS; /* 82, 131 ft */
    rng_state = 4242;
    for (int i = 0; i < BIG_ROWS; i++)
        for (int j = 0; j < BIG_COLS; j++) {
            lcac_feature *x = &f[i * BIG_COLS + j];
            x->radius_ft = uniform(0.5, 19.0);
            x->base_ned_ft[0] = (i + 0.5) * dn + uniform(-20.0, 20.0);
            x->base_ned_ft[1] = (j + 0.5) * de + uniform(-40.0, 40.0);
            x->base_ned_ft[2] = 0.0;
            x->height_ft = uniform(0.5, 5.0) * (j % 7 == 0 ? -1.0 : 1.0);
            x->type = i * BIG_COLS + j;
        }
}

static void query_cost_is_bounded(void **state)
{
    (void)state;
    lcac_feature_db db;
    make_db(&db, (size_t)BIG_ROWS * BIG_COLS);
    big_features(db.features);
    assert_int_equal(lcac_feature_db_index(&db, 64.0), 0);
    const double b = db.bucket_ft, R = 60.0;
    assert_true(b >= 2 * R_MAX);
    const double half = R + b + R_MAX;
    size_t max_examined = 0, sum_examined = 0, max_bound = 0, sum_near = 0;
    const int n_queries = 300;
    rng_state = 99;
    for (int q = 0; q < n_queries; q++) {
        const double n = uniform(-100, BIG_SIDE_FT + 100), e = uniform(-100, BIG_SIDE_FT + 100);
        size_t examined = 0, n_near = 0, ring = 0;
        const size_t got = lcac_feature_db_query(&db, n, e, R, NULL, 0, &examined);
        for (size_t i = 0; i < db.n_features; i++) {
            const lcac_feature *f = &db.features[i];
            if (near(f, n, e, R))
                n_near++;
            else if (fabs(f->base_ned_ft[0] - n) <= half && fabs(f->base_ned_ft[1] - e) <= half)
                ring++;
        }
        assert_int_equal(got, n_near);
        if (examined > 4 * (n_near + ring))
            fail_msg("query %d examined %zu > 4 * (%zu near + %zu ring)", q, examined, n_near, ring);
        assert_true(examined < db.n_features / 100);
        max_examined = examined > max_examined ? examined : max_examined;
        max_bound = 4 * (n_near + ring) > max_bound ? 4 * (n_near + ring) : max_bound;
        sum_examined += examined;
        sum_near += n_near;
    }
    printf("# 100,000 features, bucket %.0f ft, R %.0f ft: examined mean %.1f max %zu "
           "(bound max %zu), near mean %.1f, %d queries\n",
           b, R, (double)sum_examined / n_queries, max_examined, max_bound,
           (double)sum_near / n_queries, n_queries);
    lcac_feature_db_destroy(&db);
}

/* ---- collision volumes ------------------------------------------------ */

/* Independent oracle for a rectangle: distance from the centre to it (0
 * inside) in its own axes, less than the radius. */
static int rect_meets(double cn, double ce, double heading, double half_l, double half_w,
                      const lcac_collision_volume *v)
{
    const double dn = v->north_ft - cn, de = v->east_ft - ce;
    const double x = dn * cos(heading) + de * sin(heading);
    const double y = -dn * sin(heading) + de * cos(heading);
    const double ox = fmax(fabs(x) - half_l, 0.0), oy = fmax(fabs(y) - half_w, 0.0);
    return hypot(ox, oy) < v->radius_ft;
}

static void rect_corners(double cn, double ce, double heading, double half_l, double half_w,
                         int clockwise, double c[4][2])
{
    static const double s[4][2] = {{1, -1}, {1, 1}, {-1, 1}, {-1, -1}};
    for (int k = 0; k < 4; k++) {
        const int m = clockwise ? k : 3 - k;
        const double x = s[m][0] * half_l, y = s[m][1] * half_w;
        c[k][0] = cn + x * cos(heading) - y * sin(heading);
        c[k][1] = ce + x * sin(heading) + y * cos(heading);
    }
}

static void collisions_match_brute_force(void **state)
{
    (void)state;
    lcac_feature_db db;
    memset(&db, 0, sizeof db);
    db.n_collisions = 500;
    db.collisions = calloc(db.n_collisions, sizeof *db.collisions);
    assert_non_null(db.collisions);
    rng_state = 31337;
    for (size_t i = 0; i < db.n_collisions; i++) {
        db.collisions[i].north_ft = uniform(-500, 500);
        db.collisions[i].east_ft = uniform(-500, 500);
        db.collisions[i].radius_ft = uniform(0.5, i % 10 ? 30.0 : 300.0);
        db.collisions[i].height_ft = 30.0;
    }
    size_t out[600];
    for (int q = 0; q < 500; q++) {
        const double cn = uniform(-500, 500), ce = uniform(-500, 500), h = uniform(-4, 4);
        const double hl = uniform(1, 80), hw = uniform(1, 40);
        double c[4][2];
        rect_corners(cn, ce, h, hl, hw, q % 2, c);
        const size_t got = lcac_feature_db_collisions(&db, (const double(*)[2])c, 4, out, 600);
        size_t expected = 0, k = 0;
        for (size_t i = 0; i < db.n_collisions; i++) {
            if (!rect_meets(cn, ce, h, hl, hw, &db.collisions[i]))
                continue;
            expected++;
            assert_true(k < got);
            assert_int_equal(out[k++], i); /* ascending, each once */
        }
        assert_int_equal(got, expected);
        size_t few[2];
        assert_int_equal(lcac_feature_db_collisions(&db, (const double(*)[2])c, 4, few, 2), got);
    }
    assert_int_equal(lcac_feature_db_collisions(&db, NULL, 4, out, 10), 0);
    lcac_feature_db_destroy(&db);
}

/* ---- the file --------------------------------------------------------- */

#define HDR "lcac-features 2\n"

/* A tiny terrain, 11 x 11 vertices of 41 ft from (0, 0), altitude 0.1 n +
 * 0.05 e + 3, land (type 0) but for a water strip (type 1) north of 328 ft. */
static void small_terrain(lcac_terrain_db *t)
{
    assert_int_equal(lcac_terrain_alloc(t, 11, 11, 41.0, 0.0, 0.0), 0);
    for (int r = 0; r < 11; r++)
        for (int c = 0; c < 11; c++)
            t->alt_ft[r * 11 + c] = 0.1 * 41.0 * r + 0.05 * 41.0 * c + 3.0;
    lcac_terrain_build_planes(t);
    for (int r = 8; r < 10; r++)
        for (int c = 0; c < 10; c++)
            for (int h = 0; h < 2; h++)
                t->tri_type[lcac_terrain_tri_index(t, r, c, h)] = 1;
    t->types.n_types = 2;
    t->types.types[0] = (lcac_terrain_type){"sand", 0.55, 0, 0.08};
    t->types.types[1] = (lcac_terrain_type){"water", 0.0, 1, 0.0};
}

static void expect_error(const char *text, size_t len, const lcac_terrain_db *terrain,
                         const char *prefix, const char *w1, const char *w2)
{
    lcac_feature_db db;
    char err[256];
    memset(&db, 0x5a, sizeof db);
    if (lcac_feature_db_parse("t.features", text, len, terrain, &db, err, sizeof err) == 0)
        fail_msg("accepted: %s", text);
    if (strncmp(err, prefix, strlen(prefix)) != 0 || !strstr(err, w1) || (w2 && !strstr(err, w2)))
        fail_msg("message '%s' lacks '%s' / '%s' / '%s'", err, prefix, w1, w2 ? w2 : "");
    assert_null(db.features);
    assert_null(db.collisions);
    assert_null(db.bucket_start);
    assert_int_equal(db.n_features, 0);
}

#define ERR(text, prefix, w1, w2) expect_error(text, strlen(text), NULL, prefix, w1, w2)

static void file_errors_name_file_and_line(void **state)
{
    (void)state;
    ERR("", "t.features:1: ", "empty file", "lcac-features 2");
    ERR("# nothing\n\n   \n", "t.features:3: ", "empty file", NULL);
    ERR("lcac-terrain 1\n", "t.features:1: ", "not a feature file", "lcac-terrain");
    ERR("\n# c\nfeature 1 2 3 4 0\n", "t.features:3: ", "not a feature file", "'feature'");
    ERR("lcac-features\n", "t.features:1: ", "header needs 2 fields", "found 1");
    ERR("lcac-features 1 2\n", "t.features:1: ", "header needs 2 fields", "found 3");
    ERR("lcac-features 3\n", "t.features:1: ", "unsupported format version '3'", "version 2");
    ERR("lcac-features 1\nfeature 1 2 3 4 0\n", "t.features:1: ",
        "format version 1 has no end record", "'lcac-features 2'");
    ERR("lcac-features one\n", "t.features:1: ", "unsupported format version 'one'", NULL);
    ERR(HDR "feature 1 2 3 4 0\nboulder 1 2 3 4 5\n", "t.features:3: ", "unknown record 'boulder'",
        "'feature', 'collision' or 'end'");
    ERR(HDR "feature 1 2 3 4\n", "t.features:2: ", "feature needs 5 fields", "found 4");
    ERR(HDR "feature 1 2 3 4 0 7\n", "t.features:2: ", "feature needs 5 fields", "found 6");
    ERR(HDR "feature\n", "t.features:2: ", "feature needs 5 fields", "found 0");
    ERR(HDR "collision 1 2 3 4\n", "t.features:2: ", "collision needs 5 fields", "NAME");
    ERR(HDR "feature 1 x12 3 4 0\n", "t.features:2: ", "EAST: 'x12' is not a number", NULL);
    ERR(HDR "feature 1 2 3abc 4 0\n", "t.features:2: ", "RADIUS: '3abc' is not a number", NULL);
    ERR(HDR "feature 1 2 3 , 0\n", "t.features:2: ", "HEIGHT: ',' is not a number", NULL);
    ERR(HDR "feature nan 2 3 4 0\n", "t.features:2: ", "NORTH: 'nan' is not a finite number", NULL);
    ERR(HDR "feature 1 -inf 3 4 0\n", "t.features:2: ", "EAST: '-inf' is not a finite", NULL);
    ERR(HDR "feature 1 2 3 1e999 0\n", "t.features:2: ", "HEIGHT: '1e999' is not a finite", NULL);
    ERR(HDR "collision 1 2 3 NaN tree\n", "t.features:2: ", "HEIGHT: 'NaN' is not a finite", NULL);
    ERR(HDR "feature 1 2 0 4 0\n", "t.features:2: ", "feature RADIUS 0 ft out of range", "< 20");
    ERR(HDR "feature 1 2 -1 4 0\n", "t.features:2: ", "RADIUS -1 ft out of range", NULL);
    ERR(HDR "feature 1 2 20 4 0\n", "t.features:2: ", "RADIUS 20 ft out of range", NULL);
    ERR(HDR "feature 1 2 25 4 0\n", "t.features:2: ", "RADIUS 25 ft out of range", NULL);
    ERR(HDR "collision 1 2 500.5 4 tree\n", "t.features:2: ", "collision RADIUS 500.5 ft",
        "<= 500");
    ERR(HDR "collision 1 2 0 4 tree\n", "t.features:2: ", "collision RADIUS 0 ft", NULL);
    ERR(HDR "feature 1 2 3 0 0\n", "t.features:2: ", "HEIGHT must not be zero", "ditch");
    ERR(HDR "feature 1 2 3 -0.0 0\n", "t.features:2: ", "HEIGHT must not be zero", NULL);
    ERR(HDR "collision 1 2 3 0 tree\n", "t.features:2: ", "collision HEIGHT 0 ft must be > 0", NULL);
    ERR(HDR "collision 1 2 3 -4 tree\n", "t.features:2: ", "collision HEIGHT -4 ft", NULL);
    ERR(HDR "feature 10000000.5 2 3 4 0\n", "t.features:2: ", "NORTH 1e+07 ft out of range",
        "|NORTH| <= 1e+07");
    ERR(HDR "collision 1 -2e7 3 4 tree\n", "t.features:2: ", "EAST -2e+07 ft out of range", NULL);
    ERR(HDR "feature 1 2 3 4 -1\n", "t.features:2: ", "TYPE: '-1' is not a non-negative integer",
        NULL);
    ERR(HDR "feature 1 2 3 4 1.5\n", "t.features:2: ", "TYPE: '1.5'", NULL);
    ERR(HDR "feature 1 2 3 4 99999999999\n", "t.features:2: ", "TYPE: '99999999999'", NULL);
    ERR(HDR "collision 1 2 3 4 a_name_that_is_much_too_long_for_it\n", "t.features:2: ",
        "collision NAME 'a_name_that_is_much_too_long_for_it' is too long", "31");
    ERR(HDR "collision 1 2 3 4 tr\x01" "ee\n", "t.features:2: ", "NAME 'tr?ee' must be printable",
        NULL);
    /* a number field longer than any number */
    char long_field[400];
    snprintf(long_field, sizeof long_field, HDR "feature 1 2 3 4%0300d 0\n", 0);
    ERR(long_field, "t.features:2: ", "HEIGHT: '4000", "...' is not a number");
    /* bytes: a NUL inside a field, CRLF lines, no final newline */
    static const char nul[] = HDR "feature 1\0 2 3 4 0\n";
    expect_error(nul, sizeof nul - 1, NULL, "t.features:2: ", "NORTH: '1?' is not a number", NULL);
    ERR("lcac-features 2\r\nfeature 1 2 3 4 0\r\nfeature 1 2 3 0 0", "t.features:3: ",
        "HEIGHT must not be zero", NULL);
}

static void file_terrain_errors(void **state)
{
    (void)state;
    lcac_terrain_db t;
    small_terrain(&t);
    const char *outside = HDR "feature 10 50 3 4 0\nfeature 500 50 3 4 0\nend 2 0\n";
    expect_error(outside, strlen(outside), &t, "t.features:3: ",
                 "feature centre (500, 50) is outside the terrain", NULL);
    const char *west = HDR "feature 10 -0.5 3 4 0\n";
    expect_error(west, strlen(west), &t, "t.features:2: ", "outside the terrain", NULL);
    const char *water = HDR "# a rock in the sea\n\nfeature 340 50 3 4 0\n";
    expect_error(water, strlen(water), &t, "t.features:4: ",
                 "feature centre (340, 50) is over water (terrain type 'water')", NULL);
    /* the same lines without a terrain are fine, base Down 0 */
    lcac_feature_db db;
    char err[256];
    assert_int_equal(lcac_feature_db_parse("t", outside, strlen(outside), NULL, &db, err, sizeof err), 0);
    assert_int_equal(db.n_features, 2);
    assert_true(db.features[1].base_ned_ft[2] == 0.0);
    lcac_feature_db_destroy(&db);
    /* over land the base sits on the terrain: Down = -altitude */
    const char *land = HDR "feature 100 200 3 4 7\ncollision 900 900 50 30 tower # off the terrain is fine\n"
                           "end 1 1\n";
    assert_int_equal(lcac_feature_db_parse("t", land, strlen(land), &t, &db, err, sizeof err), 0);
    assert_close(db.features[0].base_ned_ft[2], -(0.1 * 100 + 0.05 * 200 + 3.0), 1e-12, "base Down");
    assert_int_equal(db.features[0].type, 7);
    assert_int_equal(db.n_collisions, 1);
    assert_string_equal(db.collisions[0].name, "tower");
    lcac_feature_db_destroy(&db);
    lcac_terrain_destroy(&t);
}

static void file_accepts_comments_and_blank_lines(void **state)
{
    (void)state;
    const char text[] = "# a feature file\n\n  lcac-features 2   # header\n"
                        "feature\t1200 850 6 4 3   # a boulder\n"
                        "\n   \t\n#feature 1 1 1 1 1\n"
                        "feature 1600 700 19.999 -3 1\r\n"
                        "collision 2000 1500 500 40 water_tower\n"
                        "end 2 1  # the counts\n# a comment after it";
    lcac_feature_db db;
    char err[256] = "";
    if (lcac_feature_db_parse("ok", text, sizeof text - 1, NULL, &db, err, sizeof err) != 0)
        fail_msg("%s", err);
    assert_int_equal(db.n_features, 2);
    assert_int_equal(db.n_collisions, 1);
    assert_true(db.features[1].height_ft == -3.0 && db.features[1].radius_ft == 19.999);
    assert_string_equal(db.collisions[0].name, "water_tower");
    assert_true(db.collisions[0].radius_ft == 500.0);
    lcac_feature_db_destroy(&db);
}

static void overlap_names_both_lines(void **state)
{
    (void)state;
    ERR(HDR "feature 0 0 2 1 0\n# x\nfeature 100 0 2 1 0\nfeature 0 3 2 1 0\n", "t.features:5: ",
        "feature overlaps the feature at line 2", "centres 3 ft apart, radii 2 + 2 ft");
    /* of several overlaps, the first a reader meets: the smallest later line */
    ERR(HDR "feature 0 0 5 1 0\nfeature 500 0 5 1 0\nfeature 500 4 5 1 0\nfeature 0 1 5 1 0\n",
        "t.features:4: ", "the feature at line 3", NULL);
    /* one line overlapping two earlier ones in different squares of the
     * check: the earliest is named */
    ERR(HDR "feature 70 32 3 1 0\nfeature 58 32 3 1 0\nfeature 64 32 3.5 1 0\n", "t.features:4: ",
        "the feature at line 2", "centres 6 ft apart");
    /* cylinders that just touch are allowed; a hair closer is not */
    const char touch[] = HDR "feature 0 0 2 1 0\nfeature 0 4 2 1 0\nfeature 3 0 1 1 0\nend 3 0\n";
    lcac_feature_db db;
    char err[256];
    assert_int_equal(lcac_feature_db_parse("t", touch, sizeof touch - 1, NULL, &db, err, sizeof err), 0);
    lcac_feature_db_destroy(&db);
    ERR(HDR "feature 0 0 2 1 0\nfeature 0 3.9999 2 1 0\n", "t.features:3: ",
        "overlaps the feature at line 2", NULL);
    /* a pile of 50,000 identical cylinders stops at the first pair, fast */
    const size_t pile = 50000, line_len = strlen("feature 7 7 3 1 0\n");
    char *text = malloc(strlen(HDR) + pile * line_len + 32);
    assert_non_null(text);
    strcpy(text, HDR);
    for (size_t i = 0; i < pile; i++)
        memcpy(text + strlen(HDR) + i * line_len, "feature 7 7 3 1 0\n", line_len);
    snprintf(text + strlen(HDR) + pile * line_len, 32, "end %zu 0\n", pile);
    const clock_t t0 = clock();
    expect_error(text, strlen(text), NULL, "t.features:3: ", "the feature at line 2", NULL);
    assert_true((double)(clock() - t0) / CLOCKS_PER_SEC < 2.0);
    free(text);
    /* collision volumes may overlap anything */
    const char coll[] = HDR "feature 0 0 2 1 0\ncollision 0 0 50 30 a\ncollision 1 0 50 30 b\n"
                            "end 1 2\n";
    assert_int_equal(lcac_feature_db_parse("t", coll, sizeof coll - 1, NULL, &db, err, sizeof err), 0);
    lcac_feature_db_destroy(&db);
}

/* A file cut short, at every byte, is refused with its name and a line;
 * so are an end record that miscounts and a record after it. */
static void truncated_file_is_refused(void **state)
{
    (void)state;
    const char text[] = HDR "# a boulder, a log, a tree\nfeature 1200 850 6 4 3\n"
                        "feature 1400 900 2.5 1.5 2\ncollision 2000 1500 12 40 water_tower\n"
                        "end 2 1\n";
    const size_t whole = sizeof text - 1;
    lcac_feature_db db;
    char err[256];
    if (lcac_feature_db_parse("t", text, whole, NULL, &db, err, sizeof err) != 0)
        fail_msg("%s", err);
    lcac_feature_db_destroy(&db);
    /* the last newline is the only byte that can go; every cut is refused
     * with the file and a line */
    for (size_t cut = 0; cut < whole - 1; cut++) {
        expect_error(text, cut, NULL, "t.features:", "", NULL);
        char msg[256];
        int line = 0;
        assert_int_not_equal(lcac_feature_db_parse("t.features", text, cut, NULL, &db, msg,
                                                   sizeof msg), 0);
        assert_int_equal(sscanf(msg, "t.features:%d: ", &line), 1);
        assert_true(line >= 1);
    }
    ERR(HDR "feature 1 2 3 4 0\n", "t.features:2: ", "no end record: the file is truncated",
        "'end 1 0'");
    ERR(HDR "feature 1 2 3 4 0\n# trailing\n\n", "t.features:4: ", "no end record", NULL);
    ERR(HDR "feature 1 2 3 4 0\nend 2 0\n", "t.features:3: ",
        "end record counts 2 features and 0 collision volumes, the file has 1 and 0", NULL);
    ERR(HDR "feature 1 2 3 4 0\nend 1\n", "t.features:3: ", "end needs 2 fields", "found 1");
    ERR(HDR "feature 1 2 3 4 0\nend 1 x\n", "t.features:3: ", "COLLISIONS: 'x'", NULL);
    ERR(HDR "end 0 0\nfeature 1 2 3 4 0\n", "t.features:3: ",
        "record after the end record of line 2", NULL);
}

/* A 64 ft square listing more features than the media sends per step is
 * a place where the media would refuse the craft: an error at the one too
 * many.  64 are fine, and a craft centred there would indeed see 65. */
static void crowded_square_is_refused(void **state)
{
    (void)state;
    char text[8192];
    size_t len = (size_t)snprintf(text, sizeof text, HDR);
    for (int i = 0; i < 8; i++)
        for (int j = 0; j < 8; j++)
            len += (size_t)snprintf(text + len, sizeof text - len, "feature %d %d 1 1 0\n",
                                    2 + 8 * i, 2 + 8 * j);
    lcac_feature_db db;
    char err[256];
    /* the end record after the 64, then in its place one more and its own */
    const size_t end = (size_t)snprintf(text + len, sizeof text - len, "end 64 0\n");
    if (lcac_feature_db_parse("t", text, len + end, NULL, &db, err, sizeof err) != 0)
        fail_msg("%s", err);
    lcac_feature_db_destroy(&db);
    len += (size_t)snprintf(text + len, sizeof text - len,
                            "# one more\nfeature 60 60 1 1 0\nend 65 0\n");
    expect_error(text, len, NULL, "t.features:67: ", "too many features", "65 lie within 60 ft of (32, 32), more than the 64");
    /* the claim behind it */
    make_db(&db, 65);
    for (int k = 0; k < 65; k++)
        db.features[k] = (lcac_feature){{k < 64 ? 2 + 8 * (k / 8) : 60, k < 64 ? 2 + 8 * (k % 8) : 60, 0}, 1.0, 1.0, k};
    assert_int_equal(lcac_feature_db_index(&db, 64.0), 0);
    assert_int_equal(lcac_feature_db_query(&db, 32.0, 32.0, 60.0, NULL, 0, NULL), 65);
    lcac_feature_db_destroy(&db);
}

/* The big database as a file: it writes, loads fast, reads back exactly,
 * and one overlapping line added far down is found and named. */
static void big_file_round_trip_and_overlap(void **state)
{
    (void)state;
    lcac_feature_db db;
    make_db(&db, (size_t)BIG_ROWS * BIG_COLS);
    big_features(db.features);
    db.n_collisions = 3;
    db.collisions = calloc(3, sizeof *db.collisions);
    assert_non_null(db.collisions);
    db.collisions[0] = (lcac_collision_volume){1.0 / 3.0, -2.5e-7, 0.1, 40.0, "tree"};
    db.collisions[1] = (lcac_collision_volume){9e6, 1e-300, 500.0, 1e-3, "a_building_of_31_characters_xyz"};
    db.collisions[2] = (lcac_collision_volume){-9e6, 3.141592653589793, 499.99999999999994, 7.0, "x"};

    FILE *f = tmpfile();
    assert_non_null(f);
    assert_int_equal(lcac_feature_db_write(&db, f), 0);
    const long len = ftell(f);
    assert_true(len > 0);
    char *text = malloc((size_t)len + 200);
    assert_non_null(text);
    rewind(f);
    assert_int_equal(fread(text, 1, (size_t)len, f), (size_t)len);
    fclose(f);

    lcac_feature_db back;
    char err[256] = "";
    const clock_t t0 = clock();
    if (lcac_feature_db_parse("big", text, (size_t)len, NULL, &back, err, sizeof err) != 0)
        fail_msg("%s", err);
    const double secs = (double)(clock() - t0) / CLOCKS_PER_SEC;
    printf("# parsed and indexed %zu features in %.3f s\n", back.n_features, secs);
    assert_true(secs < 5.0);
    assert_int_equal(back.n_features, db.n_features);
    assert_int_equal(back.n_collisions, 3);
    for (size_t i = 0; i < db.n_features; i++)
        assert_true(same_feature(&back.features[i], &db.features[i]));
    for (int i = 0; i < 3; i++) {
        assert_true(back.collisions[i].north_ft == db.collisions[i].north_ft);
        assert_true(back.collisions[i].east_ft == db.collisions[i].east_ft);
        assert_true(back.collisions[i].radius_ft == db.collisions[i].radius_ft);
        assert_true(back.collisions[i].height_ft == db.collisions[i].height_ft);
        assert_string_equal(back.collisions[i].name, db.collisions[i].name);
    }
    lcac_feature_db_destroy(&back);

    /* an extra feature on top of feature 1234 (file line 1234 + 3), in
     * place of the end record, and the end record after it */
    const lcac_feature *victim = &db.features[1234];
    const long body = len - (long)snprintf(NULL, 0, "end %zu 3\n", db.n_features);
    assert_memory_equal(text + body, "end ", 4);
    const int extra = snprintf(text + body, 200, "feature %.17g %.17g 1 1 0\nend %zu 3\n",
                               victim->base_ned_ft[0] + 0.5, victim->base_ned_ft[1],
                               db.n_features + 1);
    char expect[64];
    snprintf(expect, sizeof expect, "the feature at line %d", 1234 + 3);
    char where[64];
    /* header, comment, the features, 3 collision volumes, then the extra */
    snprintf(where, sizeof where, "t.features:%zu: ", db.n_features + 2 + 3 + 1);
    expect_error(text, (size_t)body + (size_t)extra, NULL, where, "feature overlaps", expect);
    free(text);
    lcac_feature_db_destroy(&db);
}

static void load_from_path(void **state)
{
    (void)state;
    lcac_feature_db db;
    char err[256];
    assert_int_equal(lcac_feature_db_load("/nonexistent/dir/x.features", NULL, &db, err, sizeof err), -1);
    assert_non_null(strstr(err, "/nonexistent/dir/x.features: cannot open"));
    assert_null(db.features);

    char path[] = "/tmp/lcac_test_features_XXXXXX";
    const int fd = mkstemp(path);
    assert_true(fd >= 0);
    FILE *f = fdopen(fd, "wb");
    assert_non_null(f);
    fputs(HDR "feature 1 2 3 4 5\nfeature 1 2 3 4\n", f);
    fclose(f);
    assert_int_equal(lcac_feature_db_load(path, NULL, &db, err, sizeof err), -1);
    char prefix[128];
    snprintf(prefix, sizeof prefix, "%s:3: feature needs 5 fields", path);
    assert_non_null(strstr(err, prefix));
    f = fopen(path, "wb");
    assert_non_null(f);
    fputs(HDR "feature 1 2 3 4 5\nend 1 0\n", f);
    fclose(f);
    assert_int_equal(lcac_feature_db_load(path, NULL, &db, err, sizeof err), 0);
    assert_int_equal(db.n_features, 1);
    lcac_feature_db_destroy(&db);
    remove(path);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(random_queries_match_brute_force),
        cmocka_unit_test(straddling_features_found_once),
        cmocka_unit_test(index_edge_cases),
        cmocka_unit_test(query_cost_is_bounded),
        cmocka_unit_test(collisions_match_brute_force),
        cmocka_unit_test(file_errors_name_file_and_line),
        cmocka_unit_test(file_terrain_errors),
        cmocka_unit_test(file_accepts_comments_and_blank_lines),
        cmocka_unit_test(overlap_names_both_lines),
        cmocka_unit_test(truncated_file_is_refused),
        cmocka_unit_test(crowded_square_is_refused),
        cmocka_unit_test(big_file_round_trip_and_overlap),
        cmocka_unit_test(load_from_path),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
