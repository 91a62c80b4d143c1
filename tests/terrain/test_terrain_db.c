/*
 * test_terrain_db.c - the triangle terrain database (core/src/terrain.c)
 * and its file (core/src/terrain_file.c, deploy/terrain/FORMAT.md), against
 * oracles computed here independently of the planes: the vertex altitudes,
 * barycentric interpolation, finite differences, a plane terrain, the
 * boundary ownership rules, and a bit-exact round trip.  The paper's
 * "TERRAIN" section: triangles "41 feet on a side", each a plane "hinged
 * from one terrain plane to the next", the type changing "discretely".
 *
 * The malformed files are a valid base text with one line changed, so the
 * expected line number of each message is the line the test changed.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "lcac/terrain.h"

#define FAKE "bad.ter"
#define H    LCAC_TERRAIN_CELL_FT

/* cmocka 1.1 compares only integers: a double within tol of the expected. */
#define assert_near(a, b, tol) near_or_fail((a), (b), (tol), #a, __FILE__, __LINE__)

static void near_or_fail(double a, double b, double tol, const char *expr, const char *file,
                         int line)
{
    if (!(fabs(a - b) <= tol))
        fail_msg("%s:%d: %s = %.17g, expected %.17g (within %g)", file, line, expr, a, b, tol);
}

/* ---- fixtures ----------------------------------------------------------- */

/* A fixed-seed generator (64-bit LCG), uniform in [0, 1). */
static double uniform(uint64_t *s)
{
    *s = *s * 6364136223846793005ull + 1442695040888963407ull;
    return (double)(*s >> 11) * (1.0 / 9007199254740992.0);
}

static void set_types(lcac_terrain_db *db, int n)
{
    static const char *const names[] = {"concrete", "sand", "marsh", "grass", "water"};
    static const double mu[] = {0.35, 0.55, 0.7, 0.3, 0.0};
    db->types.n_types = n;
    for (int i = 0; i < n; i++) {
        snprintf(db->types.types[i].name, sizeof db->types.types[i].name, "%s", names[i % 5]);
        if (i >= 5)
            snprintf(db->types.types[i].name, sizeof db->types.types[i].name, "type%d", i);
        db->types.types[i].friction_coef = mu[i % 5];
        db->types.types[i].is_water = (i % 5) == 4;
    }
}

static size_t n_tri(const lcac_terrain_db *db)
{
    return (size_t)(db->rows - 1) * (size_t)(db->cols - 1) * 2u;
}

/* rows x cols vertices at (1000.5, -2000.25), altitudes uniform in +-100 ft,
 * types (2r + 3c + half) mod 5, which differ across every diagonal and edge. */
static void make_db(lcac_terrain_db *db, int rows, int cols, uint64_t seed)
{
    assert_int_equal(lcac_terrain_alloc(db, rows, cols, H, 1000.5, -2000.25), 0);
    for (size_t i = 0; i < (size_t)rows * (size_t)cols; i++)
        db->alt_ft[i] = 200.0 * (uniform(&seed) - 0.5);
    for (int r = 0; r < rows - 1; r++)
        for (int c = 0; c < cols - 1; c++)
            for (int h = 0; h < 2; h++)
                db->tri_type[lcac_terrain_tri_index(db, r, c, h)] = (uint8_t)((2 * r + 3 * c + h) % 5);
    set_types(db, 5);
    lcac_terrain_build_planes(db);
}

static double vert_alt(const lcac_terrain_db *db, int r, int c)
{
    return db->alt_ft[(size_t)r * (size_t)db->cols + (size_t)c];
}

static double vert_n(const lcac_terrain_db *db, int r)
{
    return db->origin_north_ft + r * db->cell_ft;
}

static double vert_e(const lcac_terrain_db *db, int c)
{
    return db->origin_east_ft + c * db->cell_ft;
}

/* The three vertices (row, col) of triangle (r, c, h): SW, SE, NE or SW, NW, NE. */
static void tri_vertices(int r, int c, int h, int vr[3], int vc[3])
{
    vr[0] = r;
    vc[0] = c;
    vr[1] = h ? r + 1 : r;
    vc[1] = h ? c : c + 1;
    vr[2] = r + 1;
    vc[2] = c + 1;
}

/* The oracle: barycentric interpolation of the triangle's vertex altitudes. */
static double barycentric(const lcac_terrain_db *db, int r, int c, int h, double n, double e)
{
    int vr[3], vc[3];
    tri_vertices(r, c, h, vr, vc);
    const double n0 = vert_n(db, vr[0]), e0 = vert_e(db, vc[0]);
    const double n1 = vert_n(db, vr[1]), e1 = vert_e(db, vc[1]);
    const double n2 = vert_n(db, vr[2]), e2 = vert_e(db, vc[2]);
    const double det = (n1 - n0) * (e2 - e0) - (n2 - n0) * (e1 - e0);
    const double w1 = ((n - n0) * (e2 - e0) - (n2 - n0) * (e - e0)) / det;
    const double w2 = ((n1 - n0) * (e - e0) - (n - n0) * (e1 - e0)) / det;
    const double w0 = 1.0 - w1 - w2;
    return w0 * vert_alt(db, vr[0], vc[0]) + w1 * vert_alt(db, vr[1], vc[1]) +
           w2 * vert_alt(db, vr[2], vc[2]);
}

/* Plane of triangle tri evaluated at (n, e) from the corner of cell (r, c). */
static double plane_at(const lcac_terrain_db *db, int r, int c, int h, double n, double e)
{
    const lcac_plane *p = &db->planes[lcac_terrain_tri_index(db, r, c, h)];
    return p->a + p->b * (n - vert_n(db, r)) + p->c * (e - vert_e(db, c));
}

/* ---- allocation --------------------------------------------------------- */

static void test_alloc_limits(void **state)
{
    (void)state;
    lcac_terrain_db db;
    const lcac_terrain_db zero = {0};

    assert_int_equal(lcac_terrain_alloc(&db, 1, 3, H, 0, 0), -1);
    assert_memory_equal(&db, &zero, sizeof db);
    assert_int_equal(lcac_terrain_alloc(&db, 3, 4097, H, 0, 0), -1);
    assert_int_equal(lcac_terrain_alloc(&db, 3, 3, 0.0, 0, 0), -1);
    assert_int_equal(lcac_terrain_alloc(&db, 3, 3, -41.0, 0, 0), -1);
    assert_int_equal(lcac_terrain_alloc(&db, 3, 3, 1000.5, 0, 0), -1);
    assert_int_equal(lcac_terrain_alloc(&db, 3, 3, (double)NAN, 0, 0), -1);
    assert_int_equal(lcac_terrain_alloc(&db, 3, 3, H, (double)NAN, 0), -1);
    assert_int_equal(lcac_terrain_alloc(&db, 3, 3, H, 0, (double)INFINITY), -1);
    assert_memory_equal(&db, &zero, sizeof db);

    assert_int_equal(lcac_terrain_alloc(&db, 2, 2, H, 0, 0), 0);
    assert_int_equal(db.rows, 2);
    assert_int_equal(db.cols, 2);
    assert_true(db.alt_ft[3] == 0.0 && db.tri_type[1] == 0);
    assert_true(lcac_terrain_alt_ft(&db, 20.0, 20.0) == 0.0);
    lcac_terrain_destroy(&db);
    assert_memory_equal(&db, &zero, sizeof db);
    lcac_terrain_destroy(&db); /* twice is harmless */
    lcac_terrain_destroy(NULL);
}

/* ---- geometry against oracles -------------------------------------------- */

static void test_vertices(void **state)
{
    (void)state;
    lcac_terrain_db db;
    make_db(&db, 7, 9, 1);
    for (int r = 0; r < db.rows; r++)
        for (int c = 0; c < db.cols; c++) {
            lcac_ground_point g;
            lcac_terrain_query(&db, vert_n(&db, r), vert_e(&db, c), &g);
            assert_true(g.triangle >= 0);
            assert_near(g.alt_ft, vert_alt(&db, r, c), 1e-12 * 100.0);
        }
    lcac_terrain_destroy(&db);
}

static void test_barycentric(void **state)
{
    (void)state;
    lcac_terrain_db db;
    uint64_t seed = 7;
    make_db(&db, 6, 8, 2);
    for (int r = 0; r < db.rows - 1; r++)
        for (int c = 0; c < db.cols - 1; c++)
            for (int h = 0; h < 2; h++)
                for (int k = 0; k < 50; k++) {
                    /* a point strictly inside: u, v > 0, u + v < 1 along the legs */
                    double u = uniform(&seed), v = uniform(&seed);
                    if (u + v >= 1.0) {
                        u = 1.0 - u;
                        v = 1.0 - v;
                    }
                    u = 1e-6 + u * (1.0 - 3e-6);
                    v = 1e-6 + v * (1.0 - 3e-6);
                    const double dn = h ? (u + v) * H : v * H; /* half 0: SE leg is east */
                    const double de = h ? v * H : (u + v) * H;
                    const double n = vert_n(&db, r) + dn, e = vert_e(&db, c) + de;
                    lcac_ground_point g;
                    lcac_terrain_query(&db, n, e, &g);
                    assert_int_equal(g.triangle, lcac_terrain_tri_index(&db, r, c, h));
                    assert_int_equal(g.type, (2 * r + 3 * c + h) % 5);
                    const double want = barycentric(&db, r, c, h, n, e);
                    assert_near(g.alt_ft, want, 1e-9 * fmax(1.0, fabs(want)));
                }
    lcac_terrain_destroy(&db);
}

/* Exactly on an edge, the planes on either side agree to rounding. */
static void test_hinged_edges_exact(void **state)
{
    (void)state;
    lcac_terrain_db db;
    make_db(&db, 5, 6, 3);
    const double tol = 1e-12 * 100.0;
    for (int r = 0; r < db.rows - 1; r++)
        for (int c = 0; c < db.cols - 1; c++)
            for (double f = 0.0; f <= 1.0; f += 0.125) {
                const double n0 = vert_n(&db, r), e0 = vert_e(&db, c);
                /* the diagonal */
                assert_near(plane_at(&db, r, c, 0, n0 + f * H, e0 + f * H),
                            plane_at(&db, r, c, 1, n0 + f * H, e0 + f * H), tol);
                /* the east edge, shared with cell (r, c + 1) half 1 */
                if (c + 1 < db.cols - 1)
                    assert_near(plane_at(&db, r, c, 0, n0 + f * H, e0 + H),
                                plane_at(&db, r, c + 1, 1, n0 + f * H, e0 + H), tol);
                /* the north edge, shared with cell (r + 1, c) half 0 */
                if (r + 1 < db.rows - 1)
                    assert_near(plane_at(&db, r, c, 1, n0 + H, e0 + f * H),
                                plane_at(&db, r + 1, c, 0, n0 + H, e0 + f * H), tol);
            }
    lcac_terrain_destroy(&db);
}

/* alt(p + eps d) - alt(p - eps d) across an edge at p, against the
 * first-order value from the two sides' slopes: it goes to 0 linearly. */
static void check_across(const lcac_terrain_db *db, double n, double e, double dn, double de)
{
    static const double eps[] = {1e-2, 1e-4, 1e-6, 1e-8};
    for (size_t i = 0; i < sizeof eps / sizeof eps[0]; i++) {
        lcac_ground_point a, b;
        lcac_terrain_query(db, n + eps[i] * dn, e + eps[i] * de, &a);
        lcac_terrain_query(db, n - eps[i] * dn, e - eps[i] * de, &b);
        assert_true(a.triangle != b.triangle);
        const double linear = eps[i] * (a.dalt_dnorth * dn + a.dalt_deast * de +
                                        b.dalt_dnorth * dn + b.dalt_deast * de);
        assert_near(a.alt_ft - b.alt_ft, linear, 1e-11);
    }
}

static void test_continuity(void **state)
{
    (void)state;
    lcac_terrain_db db;
    make_db(&db, 5, 6, 4);
    for (int r = 0; r < db.rows - 1; r++)
        for (int c = 0; c < db.cols - 1; c++)
            for (double f = 0.1; f < 1.0; f += 0.2) {
                const double n0 = vert_n(&db, r), e0 = vert_e(&db, c);
                check_across(&db, n0 + f * H, e0 + f * H, -1.0, 1.0); /* diagonal */
                if (c + 1 < db.cols - 1)
                    check_across(&db, n0 + f * H, e0 + H, 0.0, 1.0); /* east edge */
                if (r + 1 < db.rows - 1)
                    check_across(&db, n0 + H, e0 + f * H, 1.0, 0.0); /* north edge */
            }
    lcac_terrain_destroy(&db);
}

static void test_slopes(void **state)
{
    (void)state;
    lcac_terrain_db db;
    const double step = 1e-3;
    make_db(&db, 5, 6, 5);
    for (int r = 0; r < db.rows - 1; r++)
        for (int c = 0; c < db.cols - 1; c++)
            for (int h = 0; h < 2; h++) {
                const double n = vert_n(&db, r) + (h ? 2.0 : 1.0) * H / 3.0;
                const double e = vert_e(&db, c) + (h ? 1.0 : 2.0) * H / 3.0;
                lcac_ground_point g;
                lcac_terrain_query(&db, n, e, &g);
                assert_int_equal(g.triangle, lcac_terrain_tri_index(&db, r, c, h));
                const double fd_n = (lcac_terrain_alt_ft(&db, n + step, e) -
                                     lcac_terrain_alt_ft(&db, n - step, e)) / (2.0 * step);
                const double fd_e = (lcac_terrain_alt_ft(&db, n, e + step) -
                                     lcac_terrain_alt_ft(&db, n, e - step)) / (2.0 * step);
                assert_near(g.dalt_dnorth, fd_n, 1e-8);
                assert_near(g.dalt_deast, fd_e, 1e-8);
                /* and from the vertices: along a leg, the rise over the leg */
                int vr[3], vc[3];
                tri_vertices(r, c, h, vr, vc);
                const double z0 = vert_alt(&db, vr[0], vc[0]), z1 = vert_alt(&db, vr[1], vc[1]);
                const double z2 = vert_alt(&db, vr[2], vc[2]);
                assert_near(g.dalt_dnorth, h ? (z1 - z0) / H : (z2 - z1) / H, 1e-12);
                assert_near(g.dalt_deast, h ? (z2 - z1) / H : (z1 - z0) / H, 1e-12);
            }
    lcac_terrain_destroy(&db);
}

static void test_plane_terrain(void **state)
{
    (void)state;
    const double a = 123.25, b = 0.013, c = -0.0071;
    lcac_terrain_db db;
    uint64_t seed = 11;
    assert_int_equal(lcac_terrain_alloc(&db, 9, 12, H, -3000.0, 512.5), 0);
    for (int r = 0; r < db.rows; r++)
        for (int k = 0; k < db.cols; k++)
            db.alt_ft[r * db.cols + k] = a + b * vert_n(&db, r) + c * vert_e(&db, k);
    set_types(&db, 1);
    lcac_terrain_build_planes(&db);
    const double span_n = (db.rows - 1) * H, span_e = (db.cols - 1) * H;
    for (int i = 0; i < 20000; i++) {
        /* every fourth point snapped onto a grid line, edges and vertices included */
        double n = db.origin_north_ft + uniform(&seed) * span_n;
        double e = db.origin_east_ft + uniform(&seed) * span_e;
        if (i % 4 == 1 || i % 4 == 3)
            n = vert_n(&db, (int)(uniform(&seed) * db.rows));
        if (i % 4 == 2 || i % 4 == 3)
            e = vert_e(&db, (int)(uniform(&seed) * db.cols));
        lcac_ground_point g;
        lcac_terrain_query(&db, n, e, &g);
        const double want = a + b * n + c * e;
        assert_near(g.alt_ft, want, 1e-9 * fabs(want));
        assert_near(g.dalt_dnorth, b, 1e-12);
        assert_near(g.dalt_deast, c, 1e-12);
        assert_int_equal(g.type, 0);
    }
    lcac_terrain_destroy(&db);
}

static int type_of(int r, int c, int h)
{
    return (2 * r + 3 * c + h) % 5;
}

static void test_type_boundaries(void **state)
{
    (void)state;
    lcac_terrain_db db;
    const double hair = 1e-7;
    make_db(&db, 4, 5, 6);
    for (int r = 0; r < db.rows - 1; r++)
        for (int c = 0; c < db.cols - 1; c++) {
            const double n0 = vert_n(&db, r), e0 = vert_e(&db, c), t = 0.375 * H;
            /* the diagonal: a hair to the east is half 0, to the north half 1;
             * on it, half 0 */
            assert_int_equal(lcac_terrain_type_at(&db, n0 + t, e0 + t + hair), type_of(r, c, 0));
            assert_int_equal(lcac_terrain_type_at(&db, n0 + t + hair, e0 + t), type_of(r, c, 1));
            assert_int_equal(lcac_terrain_type_at(&db, n0 + t, e0 + t), type_of(r, c, 0));
            if (c + 1 < db.cols - 1) { /* the east edge: on it, the east cell */
                const double e1 = vert_e(&db, c + 1);
                assert_int_equal(lcac_terrain_type_at(&db, n0 + t, e1 - hair), type_of(r, c, 0));
                assert_int_equal(lcac_terrain_type_at(&db, n0 + t, e1 + hair), type_of(r, c + 1, 1));
                assert_int_equal(lcac_terrain_type_at(&db, n0 + t, e1), type_of(r, c + 1, 1));
            }
            if (r + 1 < db.rows - 1) { /* the north edge: on it, the north cell */
                const double n1 = vert_n(&db, r + 1);
                assert_int_equal(lcac_terrain_type_at(&db, n1 - hair, e0 + t), type_of(r, c, 1));
                assert_int_equal(lcac_terrain_type_at(&db, n1 + hair, e0 + t), type_of(r + 1, c, 0));
                assert_int_equal(lcac_terrain_type_at(&db, n1, e0 + t), type_of(r + 1, c, 0));
            }
        }
    /* the grid's north and east borders belong to the last cells */
    const int rl = db.rows - 2, cl = db.cols - 2;
    assert_int_equal(lcac_terrain_type_at(&db, vert_n(&db, db.rows - 1), vert_e(&db, cl) + 0.5 * H),
                     type_of(rl, cl, 1));
    assert_int_equal(lcac_terrain_type_at(&db, vert_n(&db, rl) + 0.5 * H, vert_e(&db, db.cols - 1)),
                     type_of(rl, cl, 0));
    lcac_terrain_destroy(&db);
}

static void assert_outside(const lcac_terrain_db *db, double n, double e)
{
    lcac_ground_point g;
    lcac_terrain_query(db, n, e, &g);
    assert_true(isnan(g.alt_ft) && isnan(g.dalt_dnorth) && isnan(g.dalt_deast));
    assert_int_equal(g.type, -1);
    assert_int_equal(g.triangle, -1);
    assert_true(isnan(lcac_terrain_alt_ft(db, n, e)));
    assert_int_equal(lcac_terrain_type_at(db, n, e), -1);
}

static void test_outside(void **state)
{
    (void)state;
    lcac_terrain_db db;
    const lcac_terrain_db zero = {0};
    make_db(&db, 4, 5, 8);
    const double n0 = db.origin_north_ft, e0 = db.origin_east_ft;
    const double n1 = vert_n(&db, db.rows - 1), e1 = vert_e(&db, db.cols - 1);
    assert_outside(&db, n0 - 1e-9, e0 + 10.0);
    assert_outside(&db, n0 + 10.0, e0 - 1e-9);
    assert_outside(&db, n1 + 1e-9, e0 + 10.0);
    assert_outside(&db, n0 + 10.0, e1 + 1e-9);
    assert_outside(&db, (double)NAN, e0 + 10.0);
    assert_outside(&db, n0 + 10.0, (double)NAN);
    assert_outside(&db, (double)INFINITY, e0 + 10.0);
    assert_outside(&db, n0 + 10.0, -(double)INFINITY);
    assert_outside(&db, 1e300, -1e300);
    assert_outside(&zero, 0.0, 0.0); /* nothing allocated */
    /* the four corners are inside */
    assert_near(lcac_terrain_alt_ft(&db, n0, e0), vert_alt(&db, 0, 0), 1e-12);
    assert_near(lcac_terrain_alt_ft(&db, n1, e1), vert_alt(&db, db.rows - 1, db.cols - 1), 1e-10);
    assert_near(lcac_terrain_alt_ft(&db, n1, e0), vert_alt(&db, db.rows - 1, 0), 1e-10);
    assert_near(lcac_terrain_alt_ft(&db, n0, e1), vert_alt(&db, 0, db.cols - 1), 1e-10);
    lcac_terrain_destroy(&db);
}

/* ---- the file: round trip and hash --------------------------------------- */

/* db written to memory; the caller frees. */
static char *write_text(const lcac_terrain_db *db, size_t *len)
{
    FILE *f = tmpfile();
    assert_non_null(f);
    assert_int_equal(lcac_terrain_write(db, f), 0);
    const long n = ftell(f);
    assert_true(n > 0);
    rewind(f);
    char *text = malloc((size_t)n + 1);
    assert_non_null(text);
    assert_int_equal(fread(text, 1, (size_t)n, f), (size_t)n);
    text[n] = '\0';
    fclose(f);
    *len = (size_t)n;
    return text;
}

static void test_round_trip(void **state)
{
    (void)state;
    lcac_terrain_db db, back;
    char err[256];
    size_t len, len2;

    make_db(&db, 17, 23, 9);
    db.origin_north_ft = 1.0 / 3.0;
    db.cell_ft = 41.000000000000007;
    db.alt_ft[0] = -0.0;
    db.alt_ft[1] = 4.9e-324;
    db.alt_ft[2] = nextafter(LCAC_TERRAIN_MAX_ABS_ALT_FT, 0.0);
    db.alt_ft[3] = -LCAC_TERRAIN_MAX_ABS_ALT_FT;
    db.alt_ft[4] = 0.1 + 0.2;
    db.types.types[1].friction_coef = 0.8 / 3.0;
    db.has_geodetic = 1;
    db.geodetic_lat_deg = 36.950766568749977;
    db.geodetic_lon_deg = -76.123153844911315;
    db.geodetic_alt_m = 1.0 / 3.0;
    lcac_terrain_build_planes(&db);

    char *text = write_text(&db, &len);
    assert_int_equal(lcac_terrain_parse("rt.ter", text, len, &back, err, sizeof err), 0);
    assert_string_equal(err, "");
    assert_int_equal(back.rows, db.rows);
    assert_int_equal(back.cols, db.cols);
    assert_memory_equal(&back.origin_north_ft, &db.origin_north_ft, sizeof(double));
    assert_memory_equal(&back.origin_east_ft, &db.origin_east_ft, sizeof(double));
    assert_memory_equal(&back.cell_ft, &db.cell_ft, sizeof(double));
    assert_memory_equal(back.alt_ft, db.alt_ft, sizeof(double) * (size_t)db.rows * (size_t)db.cols);
    assert_memory_equal(back.tri_type, db.tri_type, n_tri(&db));
    assert_memory_equal(back.planes, db.planes, sizeof(lcac_plane) * n_tri(&db));
    assert_memory_equal(&back.types, &db.types, sizeof db.types);
    assert_true(back.has_geodetic);
    assert_memory_equal(&back.geodetic_lat_deg, &db.geodetic_lat_deg, sizeof(double));
    assert_memory_equal(&back.geodetic_lon_deg, &db.geodetic_lon_deg, sizeof(double));
    assert_memory_equal(&back.geodetic_alt_m, &db.geodetic_alt_m, sizeof(double));
    assert_true(lcac_terrain_hash(&back) == lcac_terrain_hash(&db));
    /* and writing it again gives the same text */
    char *text2 = write_text(&back, &len2);
    assert_int_equal(len2, len);
    assert_memory_equal(text2, text, len);
    free(text);
    free(text2);
    lcac_terrain_destroy(&back);
    lcac_terrain_destroy(&db);
}

static void test_hash_changes(void **state)
{
    (void)state;
    lcac_terrain_db db, same;
    make_db(&db, 6, 7, 10);
    make_db(&same, 6, 7, 10);
    const uint64_t h0 = lcac_terrain_hash(&db);
    assert_true(lcac_terrain_hash(&same) == h0);
    lcac_terrain_build_planes(&db);
    assert_true(lcac_terrain_hash(&db) == h0);

    const double a = db.alt_ft[17];
    db.alt_ft[17] = nextafter(a, INFINITY);
    assert_true(lcac_terrain_hash(&db) != h0);
    db.alt_ft[17] = a;
    assert_true(lcac_terrain_hash(&db) == h0);

    db.tri_type[29] = (uint8_t)((db.tri_type[29] + 1) % 5);
    assert_true(lcac_terrain_hash(&db) != h0);
    same.tri_type[0] = (uint8_t)((same.tri_type[0] + 1) % 5);
    assert_true(lcac_terrain_hash(&same) != h0);
    lcac_terrain_destroy(&same);

    make_db(&same, 6, 7, 10);
    same.types.types[2].name[0] = 'M';
    assert_true(lcac_terrain_hash(&same) != h0);
    same.types.types[2].name[0] = 'm';
    same.types.types[2].friction_coef = nextafter(same.types.types[2].friction_coef, 1.0);
    assert_true(lcac_terrain_hash(&same) != h0);
    lcac_terrain_destroy(&same);

    make_db(&same, 6, 7, 10);
    same.types.types[0].is_water = 1;
    assert_true(lcac_terrain_hash(&same) != h0);
    same.types.types[0].is_water = 0;
    same.origin_east_ft += 41.0;
    assert_true(lcac_terrain_hash(&same) != h0);
    same.origin_east_ft -= 41.0;
    assert_true(lcac_terrain_hash(&same) == h0);
    same.cell_ft = 40.0;
    assert_true(lcac_terrain_hash(&same) != h0);
    lcac_terrain_destroy(&same);
    lcac_terrain_destroy(&db);
}

static void test_write_refuses(void **state)
{
    (void)state;
    lcac_terrain_db db;
    FILE *f = tmpfile();
    assert_non_null(f);
    make_db(&db, 3, 3, 12);
    assert_int_equal(lcac_terrain_write(&db, NULL), -1);
    db.types.n_types = 0;
    assert_int_equal(lcac_terrain_write(&db, f), -1);
    set_types(&db, 5);
    snprintf(db.types.types[1].name, LCAC_NAME_LEN, "two words");
    assert_int_equal(lcac_terrain_write(&db, f), -1);
    set_types(&db, 5);
    snprintf(db.types.types[1].name, LCAC_NAME_LEN, "concrete");
    assert_int_equal(lcac_terrain_write(&db, f), -1);
    set_types(&db, 5);
    db.types.types[1].friction_coef = 0.9;
    assert_int_equal(lcac_terrain_write(&db, f), -1);
    set_types(&db, 5);
    db.tri_type[2] = 5;
    assert_int_equal(lcac_terrain_write(&db, f), -1);
    db.tri_type[2] = 4;
    db.alt_ft[4] = 30000.5;
    assert_int_equal(lcac_terrain_write(&db, f), -1);
    db.alt_ft[4] = (double)NAN;
    assert_int_equal(lcac_terrain_write(&db, f), -1);
    assert_int_equal(ftell(f), 0); /* nothing written */
    db.alt_ft[4] = 30000.0;
    assert_int_equal(lcac_terrain_write(&db, f), 0);
    fclose(f);
    lcac_terrain_destroy(&db);
}

/* The example in FORMAT.md reads, and reads as documented. */
static void test_format_example(void **state)
{
    (void)state;
    const char *path = LCAC_DEPLOY_DIR "/terrain/FORMAT.md";
    FILE *f = fopen(path, "rb");
    static char doc[65536];
    char err[256];
    lcac_terrain_db db;

    assert_non_null(f);
    const size_t n = fread(doc, 1, sizeof doc - 1, f);
    fclose(f);
    doc[n] = '\0';
    const char *start = strstr(doc, "\nlcac-terrain 1\n");
    assert_non_null(start);
    const char *stop = strstr(start, "\nend\n");
    assert_non_null(stop);
    start++;
    assert_int_equal(lcac_terrain_parse("FORMAT.md", start, (size_t)(stop + 5 - start), &db, err,
                                        sizeof err), 0);
    assert_int_equal(db.rows, 3);
    assert_int_equal(db.cols, 4);
    assert_true(db.origin_north_ft == 1000.0 && db.origin_east_ft == -500.0 && db.cell_ft == 41.0);
    assert_int_equal(db.types.n_types, 2);
    assert_string_equal(db.types.types[1].name, "sand");
    assert_true(db.alt_ft[2 * 4 + 3] == 3.5);
    assert_int_equal(lcac_terrain_type_at(&db, 1000.0 + 10.0, -500.0 + 2 * 41.0 + 30.0), 0);
    assert_int_equal(lcac_terrain_type_at(&db, 1000.0 + 30.0, -500.0 + 2 * 41.0 + 10.0), 1);
    assert_int_equal(lcac_terrain_type_at(&db, 1000.0 + 50.0, -500.0 + 1 * 41.0 + 30.0), 0);
    assert_int_equal(lcac_terrain_type_at(&db, 1000.0 + 70.0, -500.0 + 1 * 41.0 + 10.0), 1);
    assert_near(lcac_terrain_alt_ft(&db, 1000.0 + 82.0, -500.0 + 123.0), 3.5, 1e-12);
    lcac_terrain_destroy(&db);
}

/* A temporary file holding text; the caller removes it. */
static void temp_file(char path[64], const char *text, size_t len)
{
    snprintf(path, 64, "/tmp/test_terrain_db_XXXXXX");
    const int fd = mkstemp(path);
    assert_true(fd >= 0);
    FILE *f = fdopen(fd, "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(text, 1, len, f), len);
    assert_int_equal(fclose(f), 0);
}

static void test_load(void **state)
{
    (void)state;
    lcac_terrain_db db, back;
    const lcac_terrain_db zero = {0};
    char path[64], err[512], want[128];
    size_t len;

    make_db(&db, 5, 4, 13);
    char *text = write_text(&db, &len);
    temp_file(path, text, len);
    assert_int_equal(lcac_terrain_load(path, &back, err, sizeof err), 0);
    assert_true(lcac_terrain_hash(&back) == lcac_terrain_hash(&db));
    lcac_terrain_destroy(&back);
    remove(path);

    /* an error in a file names its path and line */
    memcpy(strstr(text, "cell "), "cell x", 6);
    temp_file(path, text, len);
    assert_int_equal(lcac_terrain_load(path, &back, err, sizeof err), -1);
    snprintf(want, sizeof want, "%s:3: ", path);
    assert_true(strncmp(err, want, strlen(want)) == 0);
    assert_memory_equal(&back, &zero, sizeof back);
    remove(path);

    assert_int_equal(lcac_terrain_load("/nonexistent/dir/t.ter", &back, err, sizeof err), -1);
    assert_non_null(strstr(err, "/nonexistent/dir/t.ter: cannot open: "));
    assert_memory_equal(&back, &zero, sizeof back);
    free(text);
    lcac_terrain_destroy(&db);
}

/* ---- malformed files ------------------------------------------------------ */

static const char *const base[] = {
    "lcac-terrain 1",       /* 1 */
    "origin 0 0",           /* 2 */
    "cell 41",              /* 3 */
    "size 3 3",             /* 4 */
    "types 2",              /* 5 */
    "type concrete 0.35 0", /* 6 */
    "type sand 0.55 0",     /* 7 */
    "altitudes",            /* 8 */
    "0 1 2",                /* 9 */
    "3 4 5",                /* 10 */
    "6 7 8",                /* 11 */
    "triangles",            /* 12 */
    "0 1 0 1",              /* 13 */
    "1 0 1 0",              /* 14 */
    "end",                  /* 15 */
};
#define N_BASE ((int)(sizeof base / sizeof base[0]))

/* The base with line `line` replaced by repl (NULL deletes it; line 0: no
 * change), lines after `upto` dropped, then extra appended.  Malloc'd. */
static char *text_with(int line, const char *repl, int upto, const char *extra, size_t *len)
{
    size_t cap = 64 + (repl ? strlen(repl) : 0) + (extra ? strlen(extra) : 0);
    for (int i = 0; i < N_BASE; i++)
        cap += strlen(base[i]) + 1;
    char *out = malloc(cap);
    assert_non_null(out);
    size_t used = 0;
    for (int i = 1; i <= N_BASE && i <= upto; i++) {
        const char *l = i == line ? repl : base[i - 1];
        if (!l)
            continue;
        used += (size_t)snprintf(out + used, cap - used, "%s\n", l);
    }
    if (extra)
        used += (size_t)snprintf(out + used, cap - used, "%s", extra);
    *len = used;
    return out;
}

/* Parsing text fails with "bad.ter:LINE: ..." holding word, *db zeroed. */
static void expect_error_text(const char *text, size_t len, int line, const char *word)
{
    lcac_terrain_db db;
    const lcac_terrain_db zero = {0};
    char err[512], prefix[64];

    memset(&db, 0x5a, sizeof db);
    if (lcac_terrain_parse(FAKE, text, len, &db, err, sizeof err) == 0)
        fail_msg("accepted, expected an error at line %d about '%s'", line, word);
    assert_memory_equal(&db, &zero, sizeof db);
    snprintf(prefix, sizeof prefix, FAKE ":%d: ", line);
    if (strncmp(err, prefix, strlen(prefix)) != 0 || !strstr(err, word))
        fail_msg("message '%s', expected '%s...%s'", err, prefix, word);
}

/* The base with line `line` replaced by repl: an error at `at` about word. */
static void expect_error(int line, const char *repl, int at, const char *word)
{
    size_t len;
    char *t = text_with(line, repl, N_BASE, NULL, &len);
    expect_error_text(t, len, at, word);
    free(t);
}

static void expect_ok_text(const char *text, size_t len)
{
    lcac_terrain_db db;
    char err[512];
    if (lcac_terrain_parse(FAKE, text, len, &db, err, sizeof err) != 0)
        fail_msg("refused: %s", err);
    lcac_terrain_destroy(&db);
}

static void expect_ok(int line, const char *repl)
{
    size_t len;
    char *t = text_with(line, repl, N_BASE, NULL, &len);
    expect_ok_text(t, len);
    free(t);
}

static void test_base_is_valid(void **state)
{
    (void)state;
    lcac_terrain_db db;
    char err[256];
    size_t len;
    char *t = text_with(0, NULL, N_BASE, NULL, &len);
    assert_int_equal(lcac_terrain_parse(FAKE, t, len, &db, err, sizeof err), 0);
    assert_true(db.alt_ft[8] == 8.0 && db.tri_type[7] == 0 && db.tri_type[4] == 1);
    lcac_terrain_destroy(&db);
    free(t);
    /* the limits themselves are accepted */
    expect_ok(3, "cell 1000");
    expect_ok(3, "cell 1e-3");
    expect_ok(9, "-30000 30000 2");
    expect_ok(7, "type sand 0.8 1");
    expect_ok(7, "type sand 0 0");
    expect_ok(4, "size 3 3");
    /* no final newline, CRLF, blank lines and comments */
    t = text_with(0, NULL, N_BASE, NULL, &len);
    expect_ok_text(t, len - 1);
    free(t);
    const char crlf[] = "lcac-terrain 1\r\norigin 0 0\r\ncell 41\r\nsize 2 2\r\ntypes 1\r\n"
                        "type concrete 0.35 0\r\naltitudes\r\n0 1\r\n2 3\r\ntriangles\r\n0 0\r\n"
                        "end\r\n\r\n";
    expect_ok_text(crlf, sizeof crlf - 1);
    expect_ok(8, "# a comment\n\n  altitudes\t");
}

static void test_err_magic(void **state)
{
    (void)state;
    expect_error(1, "lcac-terain 1", 1, "lcac-terrain");
    expect_error(1, NULL, 1, "lcac-terrain");          /* missing: origin is first */
    expect_error(1, "", 1, "lcac-terrain");            /* first line blank */
    expect_error(1, "# comment", 1, "lcac-terrain");   /* the magic must be first */
    expect_error_text("", 0, 1, "end of file");
}

static void test_err_version(void **state)
{
    (void)state;
    expect_error(1, "lcac-terrain 2", 1, "version");
    expect_error(1, "lcac-terrain 0", 1, "version");
    expect_error(1, "lcac-terrain", 1, "version");
    expect_error(1, "lcac-terrain one", 1, "version");
    expect_error(1, "lcac-terrain 1 1", 1, "extra");
}

static void test_err_truncated(void **state)
{
    (void)state;
    size_t len;
    char *t = text_with(0, NULL, 10, NULL, &len); /* stops after altitude row 1 */
    expect_error_text(t, len, 11, "end of file");
    expect_error_text(t, len, 11, "altitude row 2 of 3");
    free(t);
    t = text_with(0, NULL, 5, NULL, &len);
    expect_error_text(t, len, 6, "expected 'type");
    free(t);
    t = text_with(0, NULL, 12, NULL, &len);
    expect_error_text(t, len, 13, "triangle type row 0");
    free(t);
    t = text_with(0, NULL, 14, NULL, &len); /* no 'end' */
    expect_error_text(t, len, 15, "'end'");
    expect_error_text(t, len, 15, "end of file");
    free(t);
    t = text_with(0, NULL, N_BASE, NULL, &len);
    expect_error_text(t, (size_t)(strstr(t, "3 4 5") + 3 - t), 10, "has 2 values"); /* "3 4" */
    free(t);
    /* a missing line in the middle names what was expected there */
    expect_error(3, NULL, 3, "expected 'cell");
    expect_error(8, NULL, 8, "expected 'altitudes'");
    expect_error(11, NULL, 11, "expected altitude row 2 of 3, got 'triangles'");
    expect_error(14, NULL, 14, "expected triangle type row 1 of 2, got 'end'");
    expect_error(6, NULL, 7, "expected 'type NAME"); /* 'types 2' with one type line */
}

static void test_err_counts(void **state)
{
    (void)state;
    expect_error(10, "3 4", 10, "altitude row 1 has 2 values, expected 3");
    expect_error(10, "3 4 5 6", 10, "altitude row 1 has 4 values, expected 3");
    expect_error(10, "", 12, "expected altitude row 2 of 3"); /* a blank line: one row short */
    expect_error(13, "0 1 0", 13, "triangle type row 0 has 3 values, expected 4");
    expect_error(13, "0 1 0 1 0", 13, "has 5 values, expected 4");
    expect_error(12, "9 9 9\ntriangles", 12, "expected 'triangles'"); /* a 4th row */
    expect_error(15, "0 0 0 0\nend", 15, "expected 'end'");            /* a 3rd triangle row */
}

static void test_err_extra_data(void **state)
{
    (void)state;
    expect_error(2, "origin 0 0 0", 2, "extra data");
    expect_error(3, "cell 41 42", 3, "extra data");
    expect_error(4, "size 3 3 3", 4, "extra data");
    expect_error(5, "types 2 x", 5, "extra data");
    expect_error(7, "type sand 0.55 0 1", 7, "extra data");
    expect_error(8, "altitudes 3", 8, "extra data");
    expect_error(12, "triangles 0", 12, "extra data");
    expect_error(15, "end end", 15, "extra data");
}

/* The optional geodetic line: in range, and only between origin and cell. */
static void test_err_geodetic(void **state)
{
    (void)state;
    expect_error(3, "geodetic 91 0 0", 3, "geodetic latitude (deg) 91 out of range [-90, 90]");
    expect_error(3, "geodetic 36 -181 0", 3, "geodetic longitude (deg) -181 out of range");
    expect_error(3, "geodetic 36 -76 1e5", 3, "geodetic altitude (m) 100000 out of range");
    expect_error(3, "geodetic 36 -76", 3, "expected geodetic altitude (m), the line ends");
    expect_error(3, "geodetic 36 -76 0 1", 3, "extra data after the geodetic point");
    /* the line in place of the cell's: the cell is then missing */
    expect_error(3, "geodetic 36 -76 0", 4, "expected 'cell CELL_FT', got 'size'");
}

static void test_err_not_numbers(void **state)
{
    (void)state;
    expect_error(2, "origin 0 abc", 2, "origin east (ft) (a number), got 'abc'");
    expect_error(2, "origin 0", 2, "expected origin east (ft), the line ends");
    expect_error(3, "cell 41ft", 3, "cell size (ft) (a number)");
    expect_error(3, "cell", 3, "cell size");
    expect_error(4, "size 3 3.5", 4, "vertex columns (an integer)");
    expect_error(5, "types two", 5, "number of types (an integer)");
    expect_error(6, "type concrete low 0", 6, "friction coefficient (a number)");
    expect_error(6, "type concrete 0.35 no", 6, "water flag");
    expect_error(9, "0 1 x", 9, "altitude (ft) (a number), got 'x'");
    expect_error(9, "0 1 2,", 9, "altitude (ft) (a number)");
    expect_error(13, "0 1 a 1", 13, "triangle type (an integer), got 'a'");
    expect_error(13, "0 1 0.5 1", 13, "triangle type (an integer)");
}

static void test_err_not_finite(void **state)
{
    (void)state;
    expect_error(3, "cell nan", 3, "finite");
    expect_error(2, "origin inf 0", 2, "finite");
    expect_error(2, "origin 1e999 0", 2, "finite");
    expect_error(9, "0 inf 2", 9, "finite");
    expect_error(9, "0 -INFINITY 2", 9, "finite");
    expect_error(11, "NaN 7 8", 11, "finite");
    expect_error(6, "type concrete nan 0", 6, "finite");
}

static void test_err_range(void **state)
{
    (void)state;
    expect_error(2, "origin 2e9 0", 2, "out of range");
    expect_error(3, "cell 0", 3, "out of range (0, 1000]");
    expect_error(3, "cell -41", 3, "out of range");
    expect_error(3, "cell 1000.0000001", 3, "out of range");
    expect_error(4, "size 1 3", 4, "vertex rows 1 out of range 2..4096");
    expect_error(4, "size 3 4097", 4, "vertex columns 4097 out of range");
    expect_error(4, "size -3 3", 4, "out of range");
    expect_error(4, "size 99999999999999999999 3", 4, "out of range");
    expect_error(5, "types 0", 5, "number of types 0 out of range 1..16");
    expect_error(5, "types 17", 5, "out of range");
    expect_error(6, "type concrete 0.81 0", 6, "friction coefficient 0.81 out of range [0, 0.8]");
    expect_error(6, "type concrete -0.01 0", 6, "friction coefficient");
    expect_error(6, "type concrete 0.35 2", 6, "water flag (0 land, 1 water) 2 out of range");
    expect_error(10, "3 30000.000001 5", 10, "altitude 30000.000001 ft (row 1, column 1) out of range");
    expect_error(11, "6 7 -30001", 11, "out of range");
    expect_error(13, "0 2 0 1", 13, "triangle type 2 out of range 0..1");
    expect_error(14, "1 0 1 -1", 14, "triangle type -1 out of range");
}

static void test_err_type_names(void **state)
{
    (void)state;
    expect_error(7, "type concrete 0.55 0", 7, "duplicate type name 'concrete' (first as type 0)");
    expect_error(7, "type", 7, "name of type 1");
    expect_error(7, "type sand\x01 0.55 0", 7, "printable");
    expect_error(7, "type sand\xc3\xa9 0.55 0", 7, "printable");
    expect_error(7, "type abcdefghijklmnopqrstuvwxyzabcdefghijklmnopqrstuvwxyz 0.5 0", 7,
                 "too long");
    expect_error(7, "sand 0.55 0", 7, "expected 'type NAME FRICTION WATER', got 'sand'");
}

static void test_err_after_end(void **state)
{
    (void)state;
    size_t len;
    char *t = text_with(0, NULL, N_BASE, "junk\n", &len);
    expect_error_text(t, len, 16, "unexpected data after 'end': 'junk'");
    free(t);
    t = text_with(0, NULL, N_BASE, "\n\n  \t\n# late comment\n", &len);
    expect_error_text(t, len, 19, "after 'end'");
    free(t);
    t = text_with(0, NULL, N_BASE, "\n\n \r\n", &len); /* blank lines are fine */
    expect_ok_text(t, len);
    free(t);
    t = text_with(0, NULL, N_BASE, "x", &len); /* no newline after the garbage */
    expect_error_text(t, len, 16, "after 'end'");
    free(t);
}

/* NUL bytes, long lines, bytes that are not text. */
static void test_err_hostile_bytes(void **state)
{
    (void)state;
    size_t len;
    char *t = text_with(0, NULL, N_BASE, NULL, &len);
    char *nul = strstr(t, "3 4 5");
    nul[3] = '\0'; /* "3 4\0005" */
    expect_error_text(t, len, 10, "altitude (ft) (a number), got '4?5'");
    nul[3] = ' ';
    nul[1] = '\0'; /* "3\0004 5": two tokens, "3?4" then 5 */
    expect_error_text(t, len, 10, "got '3?4'");
    free(t);
    t = text_with(0, NULL, N_BASE, NULL, &len);
    memcpy(strstr(t, "cell"), "ce\0l", 4);
    expect_error_text(t, len, 3, "expected 'cell CELL_FT', got 'ce?l'");
    free(t);

    /* a 1 MB number; a 1 MB line of blanks before the values; 100000 values */
    const size_t big = 1u << 20;
    char *line = malloc(big + 16);
    assert_non_null(line);
    memset(line, '1', big);
    line[big] = '\0';
    expect_error(10, line, 10, "too long");
    memset(line, ' ', big);
    memcpy(line + big, "3 4 5", 6);
    expect_ok(10, line);
    for (size_t i = 0; i < 100000; i++)
        memcpy(line + 2 * i, "7 ", 2);
    line[200000] = '\0';
    expect_error(10, line, 10, "has 100000 values, expected 3");
    free(line);

    /* every byte value in a header line */
    for (int b = 0; b < 256; b++) {
        char l[] = "origin 0 0";
        if (b == ' ' || b == '\t' || b == '\r' || b == '\v' || b == '\f' || b == '\n' ||
            (b >= '0' && b <= '9'))
            continue;
        l[7] = (char)b;
        t = text_with(0, NULL, N_BASE, NULL, &len);
        memcpy(t + strlen("lcac-terrain 1\n"), l, 10);
        expect_error_text(t, len, 2, "origin north");
        free(t);
    }
}

/* A grid of 2000 x 2000 vertices allocates, builds and answers. */
static void test_large_grid(void **state)
{
    (void)state;
    lcac_terrain_db db;
    uint64_t seed = 99;
    assert_int_equal(lcac_terrain_alloc(&db, 2000, 2000, H, -41000.0, -41000.0), 0);
    for (int r = 0; r < db.rows; r++)
        for (int c = 0; c < db.cols; c++)
            db.alt_ft[(size_t)r * 2000u + (size_t)c] = 10.0 + 0.001 * vert_n(&db, r) - 0.002 * vert_e(&db, c);
    db.tri_type[n_tri(&db) - 1] = 1;
    set_types(&db, 2);
    lcac_terrain_build_planes(&db);
    const double span = 1999.0 * H;
    for (int i = 0; i < 100000; i++) {
        const double n = -41000.0 + uniform(&seed) * span, e = -41000.0 + uniform(&seed) * span;
        const double want = 10.0 + 0.001 * n - 0.002 * e;
        assert_near(lcac_terrain_alt_ft(&db, n, e), want, 1e-9 * fmax(1.0, fabs(want)));
    }
    assert_int_equal(lcac_terrain_type_at(&db, -41000.0 + span - 1.0, -41000.0 + span - 20.0), 1);
    assert_int_equal(lcac_terrain_type_at(&db, -41000.0 + 1.0, -41000.0 + 1.0), 0);
    assert_outside(&db, -41000.0 + span + 1.0, 0.0);
    assert_true(lcac_terrain_hash(&db) != 0);
    lcac_terrain_destroy(&db);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_alloc_limits),
        cmocka_unit_test(test_vertices),
        cmocka_unit_test(test_barycentric),
        cmocka_unit_test(test_hinged_edges_exact),
        cmocka_unit_test(test_continuity),
        cmocka_unit_test(test_slopes),
        cmocka_unit_test(test_plane_terrain),
        cmocka_unit_test(test_type_boundaries),
        cmocka_unit_test(test_outside),
        cmocka_unit_test(test_round_trip),
        cmocka_unit_test(test_hash_changes),
        cmocka_unit_test(test_write_refuses),
        cmocka_unit_test(test_format_example),
        cmocka_unit_test(test_load),
        cmocka_unit_test(test_base_is_valid),
        cmocka_unit_test(test_err_magic),
        cmocka_unit_test(test_err_version),
        cmocka_unit_test(test_err_truncated),
        cmocka_unit_test(test_err_counts),
        cmocka_unit_test(test_err_extra_data),
        cmocka_unit_test(test_err_geodetic),
        cmocka_unit_test(test_err_not_numbers),
        cmocka_unit_test(test_err_not_finite),
        cmocka_unit_test(test_err_range),
        cmocka_unit_test(test_err_type_names),
        cmocka_unit_test(test_err_after_end),
        cmocka_unit_test(test_err_hostile_bytes),
        cmocka_unit_test(test_large_grid),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
