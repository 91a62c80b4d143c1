/*
 * test_entity_state.c - a craft state as an EntityState (entity_state.h)
 * against oracles made apart from it: at the origin the geodetic position
 * is the scenario's origin and the geocentric one PROJ's own image of it;
 * away from it the position converts back to the state's NED; the NED
 * velocity is the body velocity turned by C_bn, the geocentric one the
 * same vector (its speed, its vertical part against the origin's up, the
 * body X axis of the DIS Euler angles for a craft going straight ahead);
 * heading, pitch and roll are the state's; the identity is the DIS
 * gateway's; the acceleration the velocity's change over the ticks; on
 * cushion from overland's hull and cushion forces, in the flag and in
 * the appearance's project bit; every sample within the range table.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>
#include <proj.h>

#include "entity_state.h"
#include "fom_checks.h"
#include "lcac/vec3.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)
#define M_PER_FT 0.3048

/* A scenario's origin off Camp Pendleton, at some height. */
static const lcac_dis_origin ORIGIN = {33.3, -117.5, 12.0};

static void assert_near(double got, double want, double tol, const char *what)
{
    if (!(fabs(got - want) <= tol))
        fail_msg("%s: %.17g, want %.17g (tolerance %g)", what, got, want, tol);
}

static lcac_geodesy *geodesy(void)
{
    char err[256] = "";
    lcac_geodesy *g = lcac_geodesy_new(&ORIGIN, err, sizeof err);
    if (!g)
        fail_msg("origin refused: %s", err);
    return g;
}

/* PROJ's geocentric point of a geodetic one, apart from the module's. */
static void proj_geocentric(double lat_deg, double lon_deg, double h_m, double ecef_m[3])
{
    PJ_CONTEXT *ctx = proj_context_create();
    PJ *cart = proj_create(ctx, "+proj=cart +ellps=WGS84");
    assert_non_null(cart);
    PJ_COORD c = proj_coord(proj_torad(lon_deg), proj_torad(lat_deg), h_m, 0.0);
    c = proj_trans(cart, PJ_FWD, c);
    ecef_m[0] = c.xyz.x;
    ecef_m[1] = c.xyz.y;
    ecef_m[2] = c.xyz.z;
    proj_destroy(cart);
    proj_context_destroy(ctx);
}

static lcac_craft_state state_at(const double ned_ft[3], double roll, double pitch, double yaw,
                                 const double vel_body_fps[3])
{
    lcac_craft_state s;
    memset(&s, 0, sizeof s);
    memcpy(s.pos_ned_ft, ned_ft, sizeof s.pos_ned_ft);
    memcpy(s.vel_body_fps, vel_body_fps, sizeof s.vel_body_fps);
    s.rate_body_rps[0] = 0.01;
    s.rate_body_rps[1] = -0.02;
    s.rate_body_rps[2] = 0.03;
    lcac_state_set_euler(&s, roll, pitch, yaw);
    return s;
}

static lcac_fom_EntityState fill(lcac_geodesy *g, int craft_id, long long tick,
                                 const lcac_craft_state *s, int on_cushion,
                                 lcac_entity_memory *mem)
{
    lcac_dis_options d;
    lcac_dis_options_default(&d);
    lcac_fom_EntityState e;
    assert_int_equal(lcac_entity_fill(g, &d, craft_id, tick, s, on_cushion, mem, &e), 0);
    char why[256] = "";
    if (lcac_fed_validate_entity(&e, why, sizeof why) != 0)
        fail_msg("the sample is outside the range table: %s", why);
    return e;
}

static void at_the_origin_the_position_is_the_scenarios_origin(void **state)
{
    (void)state;
    lcac_geodesy *g = geodesy();
    const double zero[3] = {0, 0, 0}, still[3] = {0, 0, 0};
    const lcac_craft_state s = state_at(zero, 0, 0, 0, still);
    lcac_entity_memory mem = {0};
    const lcac_fom_EntityState e = fill(g, 1, 0, &s, 1, &mem);
    assert_near(e.latitude_deg, ORIGIN.lat_deg, 1e-10, "latitude");
    assert_near(e.longitude_deg, ORIGIN.lon_deg, 1e-10, "longitude");
    assert_near(e.height_m, ORIGIN.alt_m, 1e-6, "height");
    double want[3];
    proj_geocentric(ORIGIN.lat_deg, ORIGIN.lon_deg, ORIGIN.alt_m, want);
    for (int i = 0; i < 3; i++)
        assert_near(e.position_ecef_m[i], want[i], 1e-6, "geocentric position");
    lcac_geodesy_free(g);
}

static void away_from_the_origin_the_position_converts_back(void **state)
{
    (void)state;
    lcac_geodesy *g = geodesy();
    const double ned_ft[3] = {3280.0, -1640.0, -15.5}, still[3] = {0, 0, 0};
    const lcac_craft_state s = state_at(ned_ft, 0, 0, 0, still);
    lcac_entity_memory mem = {0};
    const lcac_fom_EntityState e = fill(g, 1, 10, &s, 1, &mem);
    double back_ft[3], from_geodetic[3];
    assert_int_equal(lcac_geodesy_ecef_to_ned(g, e.position_ecef_m, back_ft), 0);
    for (int i = 0; i < 3; i++)
        assert_near(back_ft[i], ned_ft[i], 1e-6, "NED from the geocentric position, ft");
    proj_geocentric(e.latitude_deg, e.longitude_deg, e.height_m, from_geodetic);
    for (int i = 0; i < 3; i++)
        assert_near(e.position_ecef_m[i], from_geodetic[i], 1e-6, "geocentric of the geodetic");
    assert_true(e.latitude_deg > ORIGIN.lat_deg && e.longitude_deg < ORIGIN.lon_deg);
    lcac_geodesy_free(g);
}

static void velocity_and_attitude_follow_the_body(void **state)
{
    (void)state;
    lcac_geodesy *g = geodesy();
    const double ned_ft[3] = {100, 50, -5}, v_body[3] = {40.0, -3.0, 0.7};
    const double roll = -1.0 * DEG, pitch = 2.0 * DEG, yaw = 30.0 * DEG;
    const lcac_craft_state s = state_at(ned_ft, roll, pitch, yaw, v_body);
    lcac_entity_memory mem = {0};
    const lcac_fom_EntityState e = fill(g, 1, 5, &s, 1, &mem);
    double speed2_ned = 0.0, speed2_ecef = 0.0;
    for (int i = 0; i < 3; i++) {
        const double v_i = (s.c_bn[i][0] * v_body[0] + s.c_bn[i][1] * v_body[1] +
                            s.c_bn[i][2] * v_body[2]) * M_PER_FT;
        assert_near(e.velocity_ned_mps[i], v_i, 1e-12, "NED velocity = C_bn v_body");
        speed2_ned += v_i * v_i;
        speed2_ecef += e.velocity_ecef_mps[i] * e.velocity_ecef_mps[i];
        assert_near(e.angular_velocity_body_rps[i], s.rate_body_rps[i], 0, "body rates");
    }
    assert_near(sqrt(speed2_ecef), sqrt(speed2_ned), 1e-9, "speed, geocentric and NED");
    /* the origin's up, geocentric: the ellipsoid normal at its latitude */
    const double lat = ORIGIN.lat_deg * DEG, lon = ORIGIN.lon_deg * DEG;
    const double up[3] = {cos(lat) * cos(lon), cos(lat) * sin(lon), sin(lat)};
    assert_near(lcac_vec3_dot(e.velocity_ecef_mps, up), -e.velocity_ned_mps[2], 1e-9,
                "vertical velocity against the origin's up");
    assert_near(e.orientation_ned_rad[0], yaw, 1e-12, "heading");
    assert_near(e.orientation_ned_rad[1], pitch, 1e-12, "pitch");
    assert_near(e.orientation_ned_rad[2], roll, 1e-12, "roll");
    lcac_geodesy_free(g);
}

/* Straight ahead, the velocity lies along the body X axis of the DIS
 * Euler angles. */
static void the_dis_euler_angles_point_the_body_along_the_velocity(void **state)
{
    (void)state;
    lcac_geodesy *g = geodesy();
    const double ned_ft[3] = {-200, 700, -4}, v_body[3] = {25.0, 0.0, 0.0};
    const lcac_craft_state s = state_at(ned_ft, 3.0 * DEG, -4.0 * DEG, 135.0 * DEG, v_body);
    lcac_entity_memory mem = {0};
    const lcac_fom_EntityState e = fill(g, 1, 5, &s, 1, &mem);
    double r[3][3];
    lcac_dis_matrix_from_euler(e.orientation_ecef_rad, r);
    const double speed_mps = 25.0 * M_PER_FT;
    for (int i = 0; i < 3; i++)
        assert_near(e.velocity_ecef_mps[i] / speed_mps, r[i][0], 1e-12, "body X, geocentric");
    lcac_geodesy_free(g);
}

static void the_identity_is_the_dis_gateways(void **state)
{
    (void)state;
    lcac_geodesy *g = geodesy();
    const double zero[3] = {0, 0, 0};
    const lcac_craft_state s = state_at(zero, 0, 0, 0, zero);
    lcac_entity_memory mem = {0};
    const lcac_fom_EntityState e = fill(g, 3, 450, &s, 1, &mem);
    assert_int_equal(e.craft_id, 3);
    assert_int_equal(e.tick, 450);
    assert_near(e.time_s, 3.0, 0, "time");
    assert_int_equal(e.site_id, 1);
    assert_int_equal(e.application_id, 1);
    assert_int_equal(e.entity_number, 3);
    assert_int_equal(e.force_id, 1);
    const long type[7] = {e.entity_kind,        e.entity_domain,   e.entity_country,
                          e.entity_category,    e.entity_subcategory, e.entity_specific,
                          e.entity_extra};
    const long lcac[7] = {1, 3, 225, 11, 1, 0, 0};
    for (int i = 0; i < 7; i++)
        assert_int_equal(type[i], lcac[i]);
    assert_string_equal(e.marking, "LCAC 3");
    assert_int_equal(e.dead_reckoning_algorithm, 4);
    lcac_geodesy_free(g);
}

static void the_acceleration_is_the_velocitys_change(void **state)
{
    (void)state;
    lcac_geodesy *g = geodesy();
    const double zero[3] = {0, 0, 0}, v0[3] = {10.0, 0, 0}, v1[3] = {11.0, 0, 0};
    const lcac_craft_state s0 = state_at(zero, 0, 0, 0, v0), s1 = state_at(zero, 0, 0, 0, v1);
    lcac_entity_memory mem = {0};
    const lcac_fom_EntityState e0 = fill(g, 1, 100, &s0, 1, &mem);
    for (int i = 0; i < 3; i++)
        assert_near(e0.acceleration_ecef_mps2[i], 0.0, 0, "no acceleration at the first frame");
    const lcac_fom_EntityState e1 = fill(g, 1, 105, &s1, 1, &mem);
    /* 1 ft/s north in a frame of 5 ticks */
    const double want_mps2 = M_PER_FT / (5.0 / 150.0);
    assert_near(sqrt(lcac_vec3_dot(e1.acceleration_ecef_mps2, e1.acceleration_ecef_mps2)), want_mps2, 1e-9, "|acceleration|");
    for (int i = 0; i < 3; i++)
        assert_near(e1.acceleration_ecef_mps2[i],
                    (e1.velocity_ecef_mps[i] - e0.velocity_ecef_mps[i]) * 30.0, 1e-9,
                    "acceleration along the velocity's change");
    lcac_geodesy_free(g);
}

static void on_cushion_from_the_hull_and_the_cushion(void **state)
{
    (void)state;
    assert_true(lcac_dis_on_cushion(0.0, -3.2e5));
    assert_false(lcac_dis_on_cushion(-1500.0, -3.0e5)); /* the hull touches */
    assert_false(lcac_dis_on_cushion(-3.4e5, 0.0));     /* resting on the hull */
    assert_false(lcac_dis_on_cushion(0.0, 0.0));        /* off the ground, no lift */
    lcac_geodesy *g = geodesy();
    const double zero[3] = {0, 0, 0};
    const lcac_craft_state s = state_at(zero, 0, 0, 0, zero);
    lcac_entity_memory mem = {0};
    lcac_fom_EntityState e = fill(g, 1, 0, &s, 1, &mem);
    assert_true(e.on_cushion);
    assert_int_equal(e.appearance, LCAC_DIS_APPEARANCE_ON_CUSHION);
    e = fill(g, 1, 5, &s, 0, &mem);
    assert_false(e.on_cushion);
    assert_int_equal(e.appearance, 0);
    lcac_geodesy_free(g);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(at_the_origin_the_position_is_the_scenarios_origin),
        cmocka_unit_test(away_from_the_origin_the_position_converts_back),
        cmocka_unit_test(velocity_and_attitude_follow_the_body),
        cmocka_unit_test(the_dis_euler_angles_point_the_body_along_the_velocity),
        cmocka_unit_test(the_identity_is_the_dis_gateways),
        cmocka_unit_test(the_acceleration_is_the_velocitys_change),
        cmocka_unit_test(on_cushion_from_the_hull_and_the_cushion),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
