/*
 * test_media.c - the media model: the terrain type and friction under each
 * skirt segment as the craft crosses a type boundary ("The terrain type
 * changes discretely with the craft movement", the paper's "Surface
 * Data"), water, the features of the influence region against a
 * brute-force scan and their coverage a frame later, and the collision
 * volumes the hull reaches ("Objects on the Terrain").
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../core/fixtures.h"
#include "lcac/geometry.h"
#include "lcac/media.h"
#include "lcac/terrain.h"
#include "lcac/vec3.h"

#define PI 3.14159265358979323846
#define CONCRETE 0
#define SAND 1
#define WATER 2
#define BOUNDARY_EAST_FT 410.0  /* cells of column >= 10 are sand */
#define WATER_NORTH_FT 656.0    /* cells of row >= 16 are water */

static const double no_offset[3] = {0.0, 0.0, 0.0};

/* 21 x 21 vertices, 41 ft cells from (0, 0), flat: concrete west of
 * east = 410 ft, sand east of it, water north of 656 ft. */
static void make_terrain(lcac_terrain_db *t)
{
    assert_int_equal(lcac_terrain_alloc(t, 21, 21, 41.0, 0.0, 0.0), 0);
    lcac_terrain_build_planes(t);
    for (int r = 0; r < 20; r++)
        for (int c = 0; c < 20; c++)
            for (int h = 0; h < 2; h++)
                t->tri_type[lcac_terrain_tri_index(t, r, c, h)] =
                    (uint8_t)(r >= 16 ? WATER : c >= 10 ? SAND : CONCRETE);
    t->types.n_types = 3;
    t->types.types[CONCRETE] = (lcac_terrain_type){"concrete", 0.35, 0, 0.05};
    t->types.types[SAND] = (lcac_terrain_type){"sand", 0.55, 0, 0.08};
    t->types.types[WATER] = (lcac_terrain_type){"water", 0.0, 1, 0.0};
}

static lcac_craft_state craft_at(double north, double east, double heading)
{
    lcac_craft_state s;
    memset(&s, 0, sizeof s);
    lcac_state_set_euler(&s, 0.0, 0.0, heading);
    s.pos_ned_ft[0] = north;
    s.pos_ned_ft[1] = east;
    s.pos_ned_ft[2] = -8.0;
    return s;
}

/* Segment i's midpoint in body X, Y. */
static void segment_mid_body(int i, double *x, double *y)
{
    const lcac_segment *seg = &lcac_skirt_segments()[i];
    *x = 0.5 * (lcac_grid_x_ft(seg->a) + lcac_grid_x_ft(seg->b));
    *y = 0.5 * (lcac_grid_y_ft(seg->a) + lcac_grid_y_ft(seg->b));
}

static void step(const lcac_terrain_db *t, const lcac_feature_db *f, const lcac_craft_state *s,
                 const double offset[3], lcac_media_sample *out, int expect_rc)
{
    assert_int_equal(lcac_media_step(t, f, s, offset, 42, out), expect_rc);
    assert_int_equal(out->tick, 42);
}

static void check_friction(const lcac_terrain_db *t, const lcac_media_sample *m)
{
    int water = 0;
    for (int i = 0; i < LCAC_SKIRT_SEGMENTS; i++) {
        const int ty = m->type[i];
        const int wet = ty < 0 || t->types.types[ty].is_water;
        water += wet;
        assert_true(m->friction_coef[i] == (wet ? 0.0 : t->types.types[ty].friction_coef));
    }
    assert_int_equal(m->water_segments, water);
}

/* Heading north, the craft slides east in quarter-foot steps (exact in
 * binary, so a midpoint lands exactly on the boundary): each segment's
 * type turns from concrete to sand exactly when its midpoint's East
 * reaches 410 ft (an edge belongs to the cell east of it), once. */
static void types_switch_exactly_at_the_boundary(void **state)
{
    (void)state;
    lcac_terrain_db t;
    make_terrain(&t);
    int switches[LCAC_SKIRT_SEGMENTS] = {0}, prev[LCAC_SKIRT_SEGMENTS];
    int landed_on_edge = 0;
    const double offset[3] = {0.0, 0.0, -3.0};
    for (int k = 0; k <= 880; k++) {
        const double gc_e = 300.0 + 0.25 * k;
        const lcac_craft_state s = craft_at(300.0, gc_e, 0.0);
        lcac_media_sample m;
        step(&t, NULL, &s, offset, &m, 0);
        for (int i = 0; i < LCAC_SKIRT_SEGMENTS; i++) {
            double x, y;
            segment_mid_body(i, &x, &y);
            const double mid_e = gc_e + y;
            landed_on_edge += mid_e == BOUNDARY_EAST_FT;
            assert_int_equal(m.type[i], mid_e >= BOUNDARY_EAST_FT ? SAND : CONCRETE);
            if (k > 0 && m.type[i] != prev[i])
                switches[i]++;
            prev[i] = m.type[i];
        }
        check_friction(&t, &m);
        assert_int_equal(m.water_segments, 0);
        assert_int_equal(m.n_features, 0);
        assert_int_equal(m.n_collisions, 0);
    }
    for (int i = 0; i < LCAC_SKIRT_SEGMENTS; i++)
        assert_int_equal(switches[i], 1);
    assert_int_equal(landed_on_edge, LCAC_SKIRT_SEGMENTS);
    lcac_terrain_destroy(&t);
}

/* Moving north the bow reaches the water first; segments over water or
 * off the database have no friction and are counted. */
static void water_and_off_database_segments(void **state)
{
    (void)state;
    lcac_terrain_db t;
    make_terrain(&t);
    int seen_partial = 0;
    for (int k = 0; k <= 400; k++) {
        const double gc_n = 560.0 + 0.25 * k;
        const lcac_craft_state s = craft_at(gc_n, 200.0, 0.0);
        lcac_media_sample m;
        step(&t, NULL, &s, no_offset, &m, 0);
        int expected = 0;
        for (int i = 0; i < LCAC_SKIRT_SEGMENTS; i++) {
            double x, y;
            segment_mid_body(i, &x, &y);
            const double mid_n = gc_n + x;
            const int ty = mid_n > 820.0 ? -1 : mid_n >= WATER_NORTH_FT ? WATER : CONCRETE;
            assert_int_equal(m.type[i], ty);
            expected += ty != CONCRETE;
        }
        assert_int_equal(m.water_segments, expected);
        seen_partial += expected > 0 && expected < LCAC_SKIRT_SEGMENTS;
        check_friction(&t, &m);
    }
    assert_true(seen_partial > 0);

    /* off the west edge: the port segments, type -1 */
    const lcac_craft_state s = craft_at(300.0, 17.0, 0.0);
    lcac_media_sample m;
    step(&t, NULL, &s, no_offset, &m, 0);
    for (int i = 12; i < 16; i++) {
        assert_int_equal(m.type[i], -1);
        assert_true(m.friction_coef[i] == 0.0);
    }
    assert_int_equal(m.water_segments, 4);
    /* no terrain at all: everything is off the database */
    step(NULL, NULL, &s, no_offset, &m, 0);
    assert_int_equal(m.water_segments, LCAC_SKIRT_SEGMENTS);
    lcac_terrain_destroy(&t);
}

/* At the boundary, heading north the port half is on concrete and the
 * starboard half on sand; turned to heading 90 (bow east, port north) the
 * bow half is on sand and the stern half on concrete. */
static void heading_changes_which_segments_see_which_type(void **state)
{
    (void)state;
    lcac_terrain_db t;
    make_terrain(&t);
    /* bow (port to stbd), stbd (bow to stern), stern (stbd to port), port (stern to bow) */
    static const int north[16] = {0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0};
    static const int east[16] = {1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1};
    const double headings[2] = {0.0, 0.5 * PI};
    const int *expect[2] = {north, east};
    for (int h = 0; h < 2; h++) {
        const lcac_craft_state s = craft_at(200.0, BOUNDARY_EAST_FT, headings[h]);
        lcac_media_sample m;
        step(&t, NULL, &s, no_offset, &m, 0);
        for (int i = 0; i < LCAC_SKIRT_SEGMENTS; i++) {
            double x, y;
            segment_mid_body(i, &x, &y);
            /* geometry: East = x sin(heading) + y cos(heading) */
            const double mid_e = BOUNDARY_EAST_FT + x * sin(headings[h]) + y * cos(headings[h]);
            assert_int_equal(m.type[i], mid_e >= BOUNDARY_EAST_FT - 1e-9 ? SAND : CONCRETE);
            assert_int_equal(m.type[i], expect[h][i] ? SAND : CONCRETE);
        }
        check_friction(&t, &m);
    }
    lcac_terrain_destroy(&t);
}

/* ---- features --------------------------------------------------------- */

static unsigned long long rng_state = 2024;

static double uniform(double lo, double hi)
{
    unsigned long long z = (rng_state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return lo + (hi - lo) * ((double)(z >> 11) * (1.0 / 9007199254740992.0));
}

/* n random features (type = index) over [lo, hi]^2, indexed. */
static void random_db(lcac_feature_db *db, size_t n, double lo, double hi)
{
    memset(db, 0, sizeof *db);
    db->features = calloc(n, sizeof *db->features);
    assert_non_null(db->features);
    db->n_features = n;
    for (size_t i = 0; i < n; i++)
        db->features[i] = (lcac_feature){{uniform(lo, hi), uniform(lo, hi), -1.0},
                                         uniform(0.5, 19.5), uniform(-3, 3), (int)i};
    assert_int_equal(lcac_feature_db_index(db, 64.0), 0);
}

static void gc_of(const lcac_craft_state *s, const double offset[3], double gc[3])
{
    double rel[3];
    lcac_mat3_apply(rel, s->c_bn, offset);
    lcac_vec3_add(gc, s->pos_ned_ft, rel);
}

static int in_region(const lcac_feature *f, const double gc[3])
{
    const double dn = f->base_ned_ft[0] - gc[0], de = f->base_ned_ft[1] - gc[1];
    const double reach = LCAC_INFLUENCE_RADIUS_FT + f->radius_ft;
    return dn * dn + de * de <= reach * reach;
}

/* Distance from a feature's centre to a rectangle about the GC (body
 * half-length hl, half-beam hw), in the craft's axes. */
static double dist_to_footprint(const lcac_feature *f, const lcac_craft_state *s,
                                const double gc[3], double hl, double hw)
{
    const double d[3] = {f->base_ned_ft[0] - gc[0], f->base_ned_ft[1] - gc[1], 0.0};
    double b[3];
    lcac_mat3_apply_transpose(b, s->c_bn, d);
    return hypot(fmax(fabs(b[0]) - hl, 0.0), fmax(fabs(b[1]) - hw, 0.0));
}

static int listed(const lcac_media_sample *m, int id)
{
    for (size_t k = 0; k < m->n_features; k++)
        if (m->features[k].type == id)
            return 1;
    return 0;
}

/* The features returned are exactly those within the influence radius of
 * the GC (not the CG), each once, copied in NED. */
static void features_are_those_in_the_region(void **state)
{
    (void)state;
    lcac_feature_db db;
    random_db(&db, 400, 0.0, 600.0);
    const double offset[3] = {3.0, -1.5, -4.0};
    size_t total = 0;
    for (int q = 0; q < 500; q++) {
        const lcac_craft_state s = craft_at(uniform(0, 600), uniform(0, 600), uniform(-PI, PI));
        lcac_media_sample m;
        step(NULL, &db, &s, offset, &m, 0);
        double gc[3];
        gc_of(&s, offset, gc);
        size_t expected = 0;
        for (size_t i = 0; i < db.n_features; i++) {
            const int in = in_region(&db.features[i], gc);
            expected += in;
            assert_int_equal(listed(&m, (int)i), in);
        }
        assert_int_equal(m.n_features, expected);
        assert_int_equal(m.n_features_total, expected);
        for (size_t k = 0; k < m.n_features; k++)
            assert_true(m.features[k].base_ned_ft[2] == -1.0 &&
                        m.features[k].radius_ft == db.features[m.features[k].type].radius_ft);
        total += expected;
    }
    assert_true(total > 500); /* the regions were not empty */
    lcac_feature_db_destroy(&db);
}

/* A list one frame old (3 ft at 50 knots, and a turn) still holds every
 * feature touching the cushion, or the hull, where the craft now is. */
static void frame_old_list_covers_the_cushion(void **state)
{
    (void)state;
    lcac_feature_db db;
    random_db(&db, 600, 0.0, 600.0);
    const double offset[3] = {-2.0, 0.5, -4.0};
    size_t checked = 0;
    for (int q = 0; q < 300; q++) {
        const double heading = uniform(-PI, PI);
        const lcac_craft_state s0 = craft_at(uniform(100, 500), uniform(100, 500), heading);
        lcac_media_sample m;
        step(NULL, &db, &s0, offset, &m, 0);
        for (int d = 0; d < 16; d++) {
            const double dir = 2.0 * PI * d / 16.0;
            lcac_craft_state s1 = craft_at(s0.pos_ned_ft[0] + 3.0 * cos(dir),
                                           s0.pos_ned_ft[1] + 3.0 * sin(dir),
                                           heading + (d % 2 ? 0.02 : -0.02));
            double gc[3];
            gc_of(&s1, offset, gc);
            for (size_t i = 0; i < db.n_features; i++) {
                const lcac_feature *f = &db.features[i];
                if (dist_to_footprint(f, &s1, gc, 0.5 * LCAC_HULL_LENGTH_FT,
                                      0.5 * LCAC_HULL_BEAM_FT) > f->radius_ft)
                    continue;
                checked++;
                if (!listed(&m, (int)i))
                    fail_msg("feature %zu touches the hull after 3 ft but was not listed", i);
            }
        }
    }
    assert_true(checked > 1000);
    lcac_feature_db_destroy(&db);
}

/* More than LCAC_MAX_FEATURES_PER_STEP in the region: -1, the first 64
 * kept, the total reported. */
static void too_many_features_is_refused(void **state)
{
    (void)state;
    lcac_feature_db db;
    random_db(&db, 2000, 0.0, 300.0);
    const lcac_craft_state s = craft_at(150.0, 150.0, 0.3);
    lcac_media_sample m;
    step(NULL, &db, &s, no_offset, &m, -1);
    assert_int_equal(m.n_features, LCAC_MAX_FEATURES_PER_STEP);
    assert_true(m.n_features_total > LCAC_MAX_FEATURES_PER_STEP);
    size_t expected = 0;
    for (size_t i = 0; i < db.n_features; i++)
        expected += in_region(&db.features[i], s.pos_ned_ft);
    assert_int_equal(m.n_features_total, expected);
    for (size_t k = 0; k < m.n_features; k++)
        assert_true(in_region(&m.features[k], s.pos_ned_ft));
    lcac_feature_db_destroy(&db);
}

/* ---- collision volumes ------------------------------------------------ */

/* Body point (x, y) of the state, in NED (horizontal). */
static void body_to_ne(const lcac_craft_state *s, double x, double y, double ne[2])
{
    const double b[3] = {x, y, 0.0};
    double n[3];
    lcac_mat3_apply(n, s->c_bn, b);
    ne[0] = s->pos_ned_ft[0] + n[0];
    ne[1] = s->pos_ned_ft[1] + n[1];
}

static void add_volume(lcac_feature_db *db, const double ne[2], double r, const char *name)
{
    lcac_collision_volume *v = &db->collisions[db->n_collisions++];
    memset(v, 0, sizeof *v);
    v->north_ft = ne[0];
    v->east_ft = ne[1];
    v->radius_ft = r;
    v->height_ft = 40.0;
    snprintf(v->name, sizeof v->name, "%s", name);
}

/* At heading 30 degrees: a tree whose circle reaches 0.01 ft past the hull
 * corner (outside the cushion by more than 5 ft) is reported, one 0.01 ft
 * short of it is not; likewise at the middle of the starboard side; a
 * tree under the hull is reported. */
static void hull_corner_reaches_a_collision_volume(void **state)
{
    (void)state;
    const double hl = 0.5 * LCAC_HULL_LENGTH_FT, hw = 0.5 * LCAC_HULL_BEAM_FT, r = 10.0;
    const lcac_craft_state s = craft_at(300.0, 300.0, PI / 6.0);
    lcac_feature_db db;
    memset(&db, 0, sizeof db);
    db.collisions = calloc(8, sizeof *db.collisions);
    assert_non_null(db.collisions);
    const double diag = hypot(hl, hw);
    double ne[2];
    body_to_ne(&s, hl * (1.0 + (r - 0.01) / diag), hw * (1.0 + (r - 0.01) / diag), ne);
    add_volume(&db, ne, r, "corner_in");   /* 0 */
    body_to_ne(&s, hl * (1.0 + (r + 0.01) / diag), hw * (1.0 + (r + 0.01) / diag), ne);
    add_volume(&db, ne, r, "corner_out");  /* 1 */
    body_to_ne(&s, 0.0, hw + r - 0.01, ne);
    add_volume(&db, ne, r, "side_in");     /* 2 */
    body_to_ne(&s, 0.0, hw + r + 0.01, ne);
    add_volume(&db, ne, r, "side_out");    /* 3 */
    body_to_ne(&s, -30.0, -5.0, ne);
    add_volume(&db, ne, 1.0, "under");     /* 4 */
    body_to_ne(&s, 0.0, -(hw + 200.0), ne);
    add_volume(&db, ne, 150.0, "far");     /* 5 */

    lcac_media_sample m;
    step(NULL, &db, &s, no_offset, &m, 0);
    assert_int_equal(m.n_collisions, 3);
    assert_int_equal(m.collisions[0], 0);
    assert_int_equal(m.collisions[1], 2);
    assert_int_equal(m.collisions[2], 4);

    /* the footprint follows the GC: shifted 0.02 ft along the diagonal
     * the "out" corner tree is reached too */
    const double offset[3] = {0.02 * hl / diag, 0.02 * hw / diag, 0.0};
    step(NULL, &db, &s, offset, &m, 0);
    assert_int_equal(m.n_collisions, 4);
    assert_int_equal(m.collisions[1], 1);
    lcac_feature_db_destroy(&db);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(types_switch_exactly_at_the_boundary),
        cmocka_unit_test(water_and_off_database_segments),
        cmocka_unit_test(heading_changes_which_segments_see_which_type),
        cmocka_unit_test(features_are_those_in_the_region),
        cmocka_unit_test(frame_old_list_covers_the_cushion),
        cmocka_unit_test(too_many_features_is_refused),
        cmocka_unit_test(hull_corner_reaches_a_collision_volume),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
