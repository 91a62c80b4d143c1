/*
 * test_propeller.c - the ducted propellers' momentum theory
 * (core/src/propeller.c) and the rudders in their slipstream
 * (core/src/rudder.c), on the shipped craft, against oracles: the static
 * thrust T0 = (rho A)^(1/3) (2 eta P)^(2/3), thrust = mdot (v_e - V) with
 * the power balance eta P = 0.5 mdot (v_e^2 - V^2), the lift curve by hand,
 * mirror symmetry and r x F.
 */
#include <math.h>
#include <string.h>

#include "fixtures.h"
#include "lcac/propulsion.h"

static const double pi = 3.141592653589793238462643383280;

static double rho_a(const lcac_craft_params *p)
{
    const double d = p->prop_disc_diameter_ft;
    return p->air_density_slugft3 * 0.25 * pi * d * d;
}

static double ideal_power(const lcac_craft_params *p)
{
    return p->prop_efficiency * p->prop_shaft_power_hp * 550.0; /* ft lbf/s */
}

static lcac_craft_state state_at(double u_fps)
{
    lcac_craft_state s;
    memset(&s, 0, sizeof s);
    lcac_state_set_euler(&s, 0.0, 0.0, 0.0);
    s.vel_body_fps[0] = u_fps;
    return s;
}

/* At rest: T0 = rho A v^2 with 0.5 rho A v^3 = eta P, i.e.
 * (rho A)^(1/3) (2 eta P)^(2/3); about 14,000 lbf for the LCAC's. */
static void static_thrust(void **state)
{
    (void)state;
    const lcac_craft_params p = fixture_craft();
    lcac_prop_flow f;
    lcac_prop_momentum(&p, 1.0, 0.0, &f);
    const double t0 = cbrt(rho_a(&p)) * pow(2.0 * ideal_power(&p), 2.0 / 3.0);
    assert_close(f.thrust_lbf, t0, 1e-12, "static thrust");
    assert_close(f.slipstream_fps, cbrt(2.0 * ideal_power(&p) / rho_a(&p)), 1e-12, "v_e at rest");
    assert_true(t0 > 10000.0 && t0 < 25000.0);
}

/* At every speed from rest to past 70 kn: T = mdot (v_e - V) and the
 * slipstream carries the ideal power; thrust falls with speed, never to 0. */
static void thrust_is_momentum_flux(void **state)
{
    (void)state;
    const lcac_craft_params p = fixture_craft();
    const double speeds_fps[] = {0.0, 20.0, 72.6, 118.1, 150.0, 200.0};
    double before = INFINITY;
    for (size_t i = 0; i < sizeof speeds_fps / sizeof speeds_fps[0]; i++) {
        const double v = speeds_fps[i];
        lcac_prop_flow f;
        lcac_prop_momentum(&p, 1.0, v, &f);
        assert_close(f.mass_flow_slugps, rho_a(&p) * f.slipstream_fps, 1e-14, "mdot = rho A v_e");
        assert_close(f.thrust_lbf, f.mass_flow_slugps * (f.slipstream_fps - v), 1e-12,
                     "T = mdot (v_e - V)");
        const double power = 0.5 * f.mass_flow_slugps *
                             (f.slipstream_fps * f.slipstream_fps - v * v);
        assert_close(power, ideal_power(&p), 1e-12, "eta P = 0.5 mdot (v_e^2 - V^2)");
        assert_true(f.thrust_lbf > 0.0 && f.thrust_lbf < before);
        before = f.thrust_lbf;
    }
}

/* Pitch scales the thrust, and the slipstream is the one carrying it;
 * astern mirrors ahead; against the thrust the static thrust holds. */
static void pitch_and_astern(void **state)
{
    (void)state;
    const lcac_craft_params p = fixture_craft();
    lcac_prop_flow full, half, astern, against;
    lcac_prop_momentum(&p, 1.0, 50.0, &full);
    lcac_prop_momentum(&p, 0.5, 50.0, &half);
    assert_close(half.thrust_lbf, 0.5 * full.thrust_lbf, 1e-14, "half pitch, half thrust");
    assert_close(half.thrust_lbf, half.mass_flow_slugps * (half.slipstream_fps - 50.0), 1e-12,
                 "half pitch: T = mdot (v_e - V)");
    assert_true(half.slipstream_fps < full.slipstream_fps && half.slipstream_fps > 50.0);
    lcac_prop_momentum(&p, -1.0, -50.0, &astern);
    assert_true(astern.thrust_lbf == -full.thrust_lbf);
    assert_true(astern.slipstream_fps == full.slipstream_fps);
    lcac_prop_flow rest;
    lcac_prop_momentum(&p, 1.0, 0.0, &rest);
    lcac_prop_momentum(&p, 1.0, -20.0, &against);
    assert_true(against.thrust_lbf == rest.thrust_lbf);
    lcac_prop_flow zero;
    lcac_prop_momentum(&p, 0.0, 40.0, &zero);
    assert_true(zero.thrust_lbf == 0.0);
    assert_close(zero.slipstream_fps, 40.0, 1e-15, "no pitch: the duct passes the free stream");
}

/* The lift curve: the slope below the stall, the peak at it, a line down
 * to the post-stall fraction at full travel, held beyond, odd. */
static void rudder_lift_curve(void **state)
{
    (void)state;
    const lcac_craft_params p = fixture_craft();
    const double deg = pi / 180.0;
    const double peak = p.rudder_lift_slope_per_rad * p.rudder_stall_deg * deg;
    assert_true(lcac_rudder_lift_coef(&p, 0.0) == 0.0);
    assert_close(lcac_rudder_lift_coef(&p, 10.0), p.rudder_lift_slope_per_rad * 10.0 * deg, 1e-14,
                 "linear below the stall");
    assert_close(lcac_rudder_lift_coef(&p, p.rudder_stall_deg), peak, 1e-14, "peak at the stall");
    const double at_travel = lcac_rudder_lift_coef(&p, LCAC_RUDDER_MAX_DEG);
    assert_close(at_travel, p.rudder_post_stall_lift_fraction * peak, 1e-14, "full travel");
    const double past = lcac_rudder_lift_coef(&p, 0.5 * (p.rudder_stall_deg + LCAC_RUDDER_MAX_DEG));
    assert_true(past < peak && past > at_travel);
    assert_true(lcac_rudder_lift_coef(&p, 45.0) == at_travel);
    for (double d = 0.5; d <= LCAC_RUDDER_MAX_DEG; d += 0.5)
        assert_true(lcac_rudder_lift_coef(&p, -d) == -lcac_rudder_lift_coef(&p, d));
}

static lcac_wrench rudders(const lcac_craft_params *p, double rudder_deg, double pitch,
                           double u_fps)
{
    lcac_controls c;
    memset(&c, 0, sizeof c);
    c.rudder_deg = rudder_deg;
    c.prop_pitch[0] = c.prop_pitch[1] = pitch;
    const lcac_craft_state s = state_at(u_fps);
    const lcac_mass_props m = fixture_mass(p, 300000.0);
    lcac_wrench w;
    lcac_rudder_wrench(p, &c, &s, &m, &w);
    return w;
}

/* No rudder, no force; +d and -d give opposite side force and yaw
 * moment; positive rudder pushes the stern to port: bow to starboard. */
static void rudder_mirror_and_sign(void **state)
{
    (void)state;
    const lcac_craft_params p = fixture_craft();
    const lcac_wrench none = rudders(&p, 0.0, 1.0, 30.0);
    for (int i = 0; i < 3; i++)
        assert_true(none.force_body_lbf[i] == 0.0 && none.moment_body_ftlbf[i] == 0.0);
    const double deflections[] = {5.0, 20.0, 27.0, 30.0};
    for (size_t k = 0; k < sizeof deflections / sizeof deflections[0]; k++) {
        const lcac_wrench a = rudders(&p, deflections[k], 0.8, 40.0);
        const lcac_wrench b = rudders(&p, -deflections[k], 0.8, 40.0);
        assert_true(a.force_body_lbf[1] < 0.0 && a.moment_body_ftlbf[2] > 0.0);
        assert_true(a.force_body_lbf[1] == -b.force_body_lbf[1]);
        assert_true(a.moment_body_ftlbf[2] == -b.moment_body_ftlbf[2]);
        assert_true(a.force_body_lbf[0] == 0.0 && a.force_body_lbf[2] == 0.0);
    }
}

/* At zero forward speed with pitch the rudders sit in the static
 * slipstream: F = 2 x 0.5 rho v_e^2 A C_L, at the rudders' position (r x F);
 * with no pitch and no speed they do nothing. */
static void rudder_works_at_zero_speed(void **state)
{
    (void)state;
    const lcac_craft_params p = fixture_craft();
    const lcac_wrench w = rudders(&p, 15.0, 1.0, 0.0);
    const double ve = cbrt(2.0 * ideal_power(&p) / rho_a(&p));
    const double fy = -2.0 * 0.5 * p.air_density_slugft3 * ve * ve * p.rudder_area_ft2 *
                      lcac_rudder_lift_coef(&p, 15.0);
    assert_close(w.force_body_lbf[1], fy, 1e-12, "static slipstream side force");
    const lcac_mass_props m = fixture_mass(&p, 300000.0);
    const double x = p.rudder_position_body_ft[0] + m.gc_offset_body_ft[0];
    const double z = p.rudder_position_body_ft[2] + m.gc_offset_body_ft[2];
    assert_close(w.moment_body_ftlbf[2], x * fy, 1e-12, "yaw moment x F_y");
    assert_close(w.moment_body_ftlbf[0], -z * fy, 1e-12, "roll moment -z F_y");
    assert_true(fabs(fy) > 1000.0);
    const lcac_wrench idle = rudders(&p, 15.0, 0.0, 0.0);
    assert_true(idle.force_body_lbf[1] == 0.0);
    /* astern pitch: only the craft's forward speed over the rudders */
    const lcac_wrench astern = rudders(&p, 15.0, -1.0, 20.0);
    const double fy_free = -2.0 * 0.5 * p.air_density_slugft3 * 400.0 * p.rudder_area_ft2 *
                           lcac_rudder_lift_coef(&p, 15.0);
    assert_close(astern.force_body_lbf[1], fy_free, 1e-12, "astern: free stream");
}

/* The thrust wrench carries the rudders' wrench on top of the rest. */
static void thrust_wrench_includes_rudders(void **state)
{
    (void)state;
    const lcac_craft_params p = fixture_craft();
    const lcac_craft_state s = state_at(35.0);
    const lcac_mass_props m = fixture_mass(&p, 300000.0);
    lcac_controls c;
    memset(&c, 0, sizeof c);
    c.prop_pitch[0] = c.prop_pitch[1] = 0.9;
    lcac_wrench straight, turned, r;
    lcac_thrust_wrench(&p, &c, &s, &m, &straight);
    c.rudder_deg = -12.0;
    lcac_thrust_wrench(&p, &c, &s, &m, &turned);
    lcac_rudder_wrench(&p, &c, &s, &m, &r);
    for (int i = 0; i < 3; i++) {
        assert_close(turned.force_body_lbf[i], straight.force_body_lbf[i] + r.force_body_lbf[i],
                     1e-12, "force");
        assert_close(turned.moment_body_ftlbf[i],
                     straight.moment_body_ftlbf[i] + r.moment_body_ftlbf[i], 1e-12, "moment");
    }
    assert_true(turned.moment_body_ftlbf[2] < 0.0); /* left rudder: bow to port */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(static_thrust),
        cmocka_unit_test(thrust_is_momentum_flux),
        cmocka_unit_test(pitch_and_astern),
        cmocka_unit_test(rudder_lift_curve),
        cmocka_unit_test(rudder_mirror_and_sign),
        cmocka_unit_test(rudder_works_at_zero_speed),
        cmocka_unit_test(thrust_wrench_includes_rudders),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
