/*
 * test_propulsion.c - lift fans, fan lag, propellers and bow thrusters
 * (core/src/propulsion.c) against closed-form oracles: a worked hover
 * example (300,000 lb on 3,200 ft^2, four fans), the fan laws, a
 * finite-difference slope, the exact exponential lag, momentum theory's power balance solved by bisection and
 * r x F by hand (the propellers' and rudders' own oracles are in
 * test_propeller.c).
 *
 * The craft is built here by hand with the values of deploy/craft/lcac.yaml
 * so these tests do not depend on the YAML reader.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>

#include <cmocka.h>

#include "lcac/propulsion.h"

static const double pi = 3.141592653589793238462643383280;

/* The propulsion part of deploy/craft/lcac.yaml (the rest is irrelevant here). */
static lcac_craft_params craft(void)
{
    lcac_craft_params p;
    memset(&p, 0, sizeof p);
    p.fan_count = 4;
    p.fan_shutoff_pressure_psf = 200.0;
    p.fan_flow_scale_cfs = 3000.0;
    p.fan_design_speed_rpm = 1900.0;
    p.fan_lag_s = 2.0;
    p.fan_min_slope_flow_cfs = 150.0;
    p.air_density_slugft3 = 0.002377;
    p.prop_shaft_power_hp = 6000.0;
    p.prop_disc_diameter_ft = 11.7;
    p.prop_efficiency = 0.55;
    p.prop_position_body_ft[0] = -38.0;
    p.prop_position_body_ft[1] = 12.0;
    p.prop_position_body_ft[2] = -14.0;
    p.bow_thruster_max_lbf = 6000.0;
    p.bow_thruster_position_body_ft[0] = 30.0;
    p.bow_thruster_position_body_ft[1] = 15.0;
    p.bow_thruster_position_body_ft[2] = -12.0;
    return p;
}

/* 300,000 lb, GC 6 ft below the CG (gc_height_below_cg_ft). */
static lcac_mass_props mass(void)
{
    lcac_mass_props m;
    memset(&m, 0, sizeof m);
    m.gross_weight_lbf = 300000.0;
    m.mass_slug = m.gross_weight_lbf / LCAC_GRAVITY_FPS2;
    m.gc_offset_body_ft[2] = 6.0;
    return m;
}

/* Level, at rest, except for forward speed u. */
static lcac_craft_state state_at(double u_fps)
{
    lcac_craft_state s;
    memset(&s, 0, sizeof s);
    s.quat_bn[0] = 1.0;
    for (int i = 0; i < 3; i++)
        s.c_bn[i][i] = 1.0;
    s.vel_body_fps[0] = u_fps;
    return s;
}

static lcac_controls no_controls(void)
{
    lcac_controls c;
    memset(&c, 0, sizeof c);
    return c;
}

static double fans_q(const lcac_craft_params *p, double n_rpm, double pb)
{
    lcac_fan_flow f;
    lcac_fans_flow(p, n_rpm, pb, &f);
    return f.q_cfs;
}

static void assert_rel(double got, double want, double rel)
{
    const double tol = rel * fmax(fabs(want), 1e-300);
    if (!(fabs(got - want) <= tol))
        fail_msg("got %.17g, want %.17g (rel %g)", got, want, rel);
}

/* Worked by hand from the fan law P = 200 ((N/N_design)^2 - (Q/3000)^2):
 * at design speed against a bag at 1.3 x 93.75 lb/ft^2 each fan gives
 * Q = 3000 sqrt(1 - 121.875/200) = 1,875 ft^3/s, the four 7,500 ft^3/s. */
static void test_worked_example(void **st)
{
    (void)st;
    const lcac_craft_params p = craft();
    lcac_fan_flow f;
    lcac_fans_flow(&p, 1900.0, 121.875, &f);
    assert_rel(f.q_cfs, 7500.0, 0.01);
    assert_rel(f.q_cfs, 7500.0, 1e-12); /* 3000 sqrt(1 - 0.609375) = 1875 each */
    assert_true(f.p_ref_psf == 121.875);
    assert_true(f.dq_dp_cfs_per_psf < 0.0);
}

/* The slope is the derivative of the flow: central difference, 1e-6 relative. */
static void test_slope_matches_finite_difference(void **st)
{
    (void)st;
    const lcac_craft_params p = craft();
    const double speeds[] = {1900.0, 1330.0, 700.0};
    const double pressures[] = {-20.0, 0.0, 50.0, 121.875, 180.0};
    const double h = 1e-3;
    int checked = 0;
    for (size_t i = 0; i < sizeof speeds / sizeof speeds[0]; i++) {
        for (size_t j = 0; j < sizeof pressures / sizeof pressures[0]; j++) {
            const double n = speeds[i], pb = pressures[j];
            lcac_fan_flow f;
            lcac_fans_flow(&p, n, pb, &f);
            if (f.q_cfs <= p.fan_min_slope_flow_cfs)
                continue; /* at or near shutoff for this speed: the slope is floored */
            const double fd = (fans_q(&p, n, pb + h) - fans_q(&p, n, pb - h)) / (2.0 * h);
            assert_rel(f.dq_dp_cfs_per_psf, fd, 1e-6);
            checked++;
        }
    }
    assert_true(checked >= 10);
}

/* Above shutoff no flow (never negative) and a finite, floored slope. */
static void test_no_reverse_flow_above_shutoff(void **st)
{
    (void)st;
    const lcac_craft_params p = craft();
    const double pressures[] = {200.0, 250.0, 1000.0};
    for (size_t j = 0; j < sizeof pressures / sizeof pressures[0]; j++) {
        lcac_fan_flow f;
        lcac_fans_flow(&p, 1900.0, pressures[j], &f);
        assert_true(f.q_cfs == 0.0);
        assert_true(isfinite(f.dq_dp_cfs_per_psf));
        /* the line through shutoff meeting the curve at the floor flow:
         * 4 * -Q0^2 / (P0 (150 / 4)) */
        assert_rel(f.dq_dp_cfs_per_psf, -4.0 * 9e6 / (200.0 * 37.5), 1e-12);
        assert_true(f.p_ref_psf == 200.0);
        /* so the line passes nothing at or above shutoff ... */
        assert_true(f.q_cfs + f.dq_dp_cfs_per_psf * (pressures[j] - f.p_ref_psf) <= 0.0);
        /* ... and meets the curve where each fan passes the floor flow */
        const double p_floor = 200.0 * (1.0 - (37.5 / 3000.0) * (37.5 / 3000.0));
        assert_rel(f.q_cfs + f.dq_dp_cfs_per_psf * (p_floor - f.p_ref_psf), 150.0, 1e-9);
    }
    assert_true(fans_q(&p, 950.0, 51.0) == 0.0); /* half speed: shutoff at 50 */
}

/* A stopped fan passes no air either way, whatever the bag pressure. */
static void test_stopped_fan(void **st)
{
    (void)st;
    const lcac_craft_params p = craft();
    const double pressures[] = {-50.0, 0.0, 100.0, 300.0};
    for (size_t j = 0; j < sizeof pressures / sizeof pressures[0]; j++) {
        lcac_fan_flow f;
        lcac_fans_flow(&p, 0.0, pressures[j], &f);
        assert_true(f.q_cfs == 0.0);
        assert_true(f.dq_dp_cfs_per_psf == 0.0);
        assert_true(f.p_ref_psf == pressures[j]);
    }
}

/* Bag below ambient: the curve holds, more flow than at zero gauge. */
static void test_negative_bag_pressure(void **st)
{
    (void)st;
    const lcac_craft_params p = craft();
    assert_rel(fans_q(&p, 1900.0, -200.0), 4.0 * 3000.0 * sqrt(2.0), 1e-12);
    assert_true(fans_q(&p, 1900.0, -10.0) > fans_q(&p, 1900.0, 0.0));
}

/* Fan laws: half the speed, a quarter of the pressure, half the flow. */
static void test_fan_law_scaling(void **st)
{
    (void)st;
    const lcac_craft_params p = craft();
    const double pressures[] = {0.0, 50.0, 121.875, 190.0};
    for (size_t j = 0; j < sizeof pressures / sizeof pressures[0]; j++) {
        const double pb = pressures[j];
        assert_rel(fans_q(&p, 950.0, pb / 4.0), 0.5 * fans_q(&p, 1900.0, pb), 1e-12);
    }
}

/* One step of dt from speed n0 with throttle; returns the new speed. */
static double step_speed(const lcac_craft_params *p, double n0, double throttle, double dt)
{
    const lcac_craft_state s = state_at(0.0);
    const lcac_mass_props m = mass();
    lcac_controls c = no_controls();
    lcac_propulsion_memory mem = {n0};
    lcac_fan_flow f;
    lcac_wrench w;
    c.lift_throttle = throttle;
    assert_int_equal(lcac_propulsion_step(p, &mem, &c, 0.0, &s, &m, dt, &f, &w), 0);
    return mem.fan_speed_rpm;
}

/* After one time constant from rest the speed is (1 - 1/e) of command. */
static void test_fan_lag_time_constant(void **st)
{
    (void)st;
    const lcac_craft_params p = craft();
    assert_rel(step_speed(&p, 0.0, 1.0, 2.0), 1900.0 * (1.0 - exp(-1.0)), 1e-12);
    assert_rel(step_speed(&p, 1900.0, 0.5, 2.0), 950.0 + 950.0 * exp(-1.0), 1e-12);
}

/* Exact exponential: 30 frames of 1/30 s are one step of 1 s. */
static void test_fan_lag_frame_independent(void **st)
{
    (void)st;
    const lcac_craft_params p = craft();
    double n = 100.0;
    for (int k = 0; k < 30; k++)
        n = step_speed(&p, n, 0.8, 1.0 / 30.0);
    const double one = step_speed(&p, 100.0, 0.8, 1.0);
    assert_rel(n, one, 1e-12);
    assert_rel(one, 1520.0 - 1420.0 * exp(-0.5), 1e-12);
}

/* The step reports the flow at the speed before it advances. */
static void test_step_flow_before_lag(void **st)
{
    (void)st;
    const lcac_craft_params p = craft();
    const lcac_craft_state s = state_at(0.0);
    const lcac_mass_props m = mass();
    lcac_controls c = no_controls();
    lcac_propulsion_memory mem = {1900.0};
    lcac_fan_flow f, want;
    lcac_wrench w;
    assert_int_equal(lcac_propulsion_step(&p, &mem, &c, 121.875, &s, &m, 1.0 / 30.0, &f, &w), 0);
    lcac_fans_flow(&p, 1900.0, 121.875, &want);
    assert_true(f.q_cfs == want.q_cfs && f.dq_dp_cfs_per_psf == want.dq_dp_cfs_per_psf);
    assert_true(mem.fan_speed_rpm < 1900.0);
}

/* The two halves (fan step, then finish step) are the whole step bit for
 * bit, and the fan step changes no memory: the federation publishes the
 * flow before the frame's controls and craft state are in
 * (federates/propulsion).  Each half refuses what is its own, untouched. */
static void test_halves_are_the_step(void **st)
{
    (void)st;
    const lcac_craft_params p = craft();
    const lcac_craft_state s = state_at(17.5);
    const lcac_mass_props m = mass();
    lcac_controls c = no_controls();
    c.lift_throttle = 0.7;
    c.prop_pitch[0] = 0.6;
    c.prop_pitch[1] = -0.3;
    c.bow_thrust[1] = 0.4;
    c.bow_azimuth_rad[1] = 1.2;
    lcac_propulsion_memory whole = {1234.5}, halves = {1234.5};
    lcac_fan_flow f1, f2;
    lcac_wrench w1, w2;
    assert_int_equal(lcac_propulsion_step(&p, &whole, &c, 118.25, &s, &m, 1.0 / 30.0, &f1, &w1), 0);
    assert_int_equal(lcac_propulsion_fan_step(&p, &halves, 118.25, 1.0 / 30.0, &f2), 0);
    assert_true(halves.fan_speed_rpm == 1234.5);
    assert_int_equal(lcac_propulsion_finish_step(&p, &halves, &c, &s, &m, 1.0 / 30.0, &w2), 0);
    assert_memory_equal(&f1, &f2, sizeof f1);
    assert_memory_equal(&w1, &w2, sizeof w1);
    assert_true(whole.fan_speed_rpm == halves.fan_speed_rpm);

    /* bad controls: the finish step's refusal, memory and thrust untouched */
    lcac_controls bad = c;
    bad.lift_throttle = 1.5;
    const lcac_propulsion_memory before = halves;
    const lcac_wrench w_before = w2;
    assert_int_equal(lcac_propulsion_finish_step(&p, &halves, &bad, &s, &m, 1.0 / 30.0, &w2), -1);
    assert_true(halves.fan_speed_rpm == before.fan_speed_rpm);
    assert_memory_equal(&w2, &w_before, sizeof w2);
    /* a bad bag pressure: the fan step's, the flow untouched */
    const lcac_fan_flow f_before = f2;
    assert_int_equal(lcac_propulsion_fan_step(&p, &halves, NAN, 1.0 / 30.0, &f2), -1);
    assert_memory_equal(&f2, &f_before, sizeof f2);
    /* the whole step refuses either, before it writes anything */
    lcac_propulsion_memory m2 = {1234.5};
    assert_int_equal(lcac_propulsion_step(&p, &m2, &bad, 118.25, &s, &m, 1.0 / 30.0, &f2, &w2), -1);
    assert_true(m2.fan_speed_rpm == 1234.5);
    assert_memory_equal(&f2, &f_before, sizeof f2);
}

static lcac_wrench wrench_for(const lcac_controls *c, double u_fps)
{
    const lcac_craft_params p = craft();
    const lcac_craft_state s = state_at(u_fps);
    const lcac_mass_props m = mass();
    lcac_wrench w;
    lcac_thrust_wrench(&p, c, &s, &m, &w);
    return w;
}

/* One propeller's full-pitch thrust at forward speed v (>= 0) by momentum
 * theory, solved here by bisection on the power balance
 * eta P = 0.5 rho A v_e (v_e^2 - v^2), independently of propeller.c. */
static double momentum_thrust(const lcac_craft_params *p, double v)
{
    const double rho_a = p->air_density_slugft3 * 0.25 * pi * p->prop_disc_diameter_ft *
                         p->prop_disc_diameter_ft;
    const double power = p->prop_efficiency * p->prop_shaft_power_hp * 550.0;
    double lo = v, hi = v + 1000.0;
    for (int i = 0; i < 200; i++) {
        const double ve = 0.5 * (lo + hi);
        if (0.5 * rho_a * ve * (ve * ve - v * v) > power)
            hi = ve;
        else
            lo = ve;
    }
    return rho_a * lo * (lo - v);
}

/* Equal pitch: straight ahead, no side force, no roll or yaw. */
static void test_symmetric_pitch(void **st)
{
    (void)st;
    lcac_controls c = no_controls();
    c.prop_pitch[0] = c.prop_pitch[1] = 0.8;
    const lcac_wrench w = wrench_for(&c, 22.0);
    const lcac_craft_params p = craft();
    const double t = 2.0 * 0.8 * momentum_thrust(&p, 22.0);
    assert_rel(w.force_body_lbf[0], t, 1e-12);
    assert_true(fabs(w.force_body_lbf[1]) < 1e-9 && fabs(w.force_body_lbf[2]) < 1e-9);
    assert_true(fabs(w.moment_body_ftlbf[0]) < 1e-6 && fabs(w.moment_body_ftlbf[2]) < 1e-6);
    /* props 8 ft above the CG (-14 + 6) pushing forward: nose down */
    assert_rel(w.moment_body_ftlbf[1], -8.0 * t, 1e-12);
}

/* Port pushing harder than starboard turns the nose to starboard (+N). */
static void test_differential_pitch(void **st)
{
    (void)st;
    lcac_controls c = no_controls();
    c.prop_pitch[0] = 1.0;
    c.prop_pitch[1] = 0.5;
    const lcac_wrench w = wrench_for(&c, 0.0);
    assert_true(w.moment_body_ftlbf[2] > 0.0);
    const lcac_craft_params p = craft();
    const double t0 = momentum_thrust(&p, 0.0);
    assert_rel(w.moment_body_ftlbf[2], 12.0 * (t0 - 0.5 * t0), 1e-12);
    c.prop_pitch[0] = -0.5; /* port astern, starboard ahead: nose to port */
    assert_true(wrench_for(&c, 0.0).moment_body_ftlbf[2] < 0.0);
}

/* Bow thrusters at +90 deg push to starboard, ahead of the CG: nose to starboard. */
static void test_bow_thruster_starboard(void **st)
{
    (void)st;
    lcac_controls c = no_controls();
    c.bow_thrust[1] = 0.5;
    c.bow_azimuth_rad[1] = pi / 2.0;
    lcac_wrench w = wrench_for(&c, 0.0);
    assert_rel(w.force_body_lbf[1], 3000.0, 1e-12);
    assert_true(fabs(w.force_body_lbf[0]) < 1e-9);
    assert_rel(w.moment_body_ftlbf[2], 30.0 * 3000.0, 1e-12);
    assert_rel(w.moment_body_ftlbf[0], 6.0 * 3000.0, 1e-12); /* 6 ft above the CG */
    c.bow_thrust[0] = 1.0;
    c.bow_azimuth_rad[0] = pi / 2.0;
    w = wrench_for(&c, 0.0);
    assert_rel(w.force_body_lbf[1], 9000.0, 1e-12);
    assert_rel(w.moment_body_ftlbf[2], 30.0 * 9000.0, 1e-12);
}

/* Thrust falls with speed but holds past 70 kn; moving against the
 * thrust gives the static thrust; astern mirrors ahead. */
static void test_thrust_speed_curve(void **st)
{
    (void)st;
    const lcac_craft_params p = craft();
    lcac_controls c = no_controls();
    c.prop_pitch[0] = c.prop_pitch[1] = 1.0;
    const double speeds[] = {0.0, 55.0, 110.0, 150.0};
    double before = INFINITY;
    for (size_t i = 0; i < sizeof speeds / sizeof speeds[0]; i++) {
        const double t = wrench_for(&c, speeds[i]).force_body_lbf[0];
        assert_rel(t, 2.0 * momentum_thrust(&p, speeds[i]), 1e-12);
        assert_true(t > 0.0 && t < before);
        before = t;
    }
    const double t0 = 2.0 * momentum_thrust(&p, 0.0);
    assert_rel(wrench_for(&c, -30.0).force_body_lbf[0], t0, 1e-12); /* static is the most */
    c.prop_pitch[0] = c.prop_pitch[1] = -1.0;
    assert_rel(wrench_for(&c, 0.0).force_body_lbf[0], -t0, 1e-12);
    assert_rel(wrench_for(&c, -55.0).force_body_lbf[0], -2.0 * momentum_thrust(&p, 55.0), 1e-12);
    assert_rel(wrench_for(&c, 30.0).force_body_lbf[0], -t0, 1e-12);
}

/* Run a step expected to be refused; check nothing was written. */
static void assert_refused(const lcac_controls *c, double p_bag, double dt)
{
    const lcac_craft_params p = craft();
    const lcac_craft_state s = state_at(0.0);
    const lcac_mass_props m = mass();
    lcac_propulsion_memory mem = {1234.5};
    lcac_fan_flow f = {-1.0, -2.0, -3.0};
    lcac_wrench w = {{-4.0, -5.0, -6.0}, {-7.0, -8.0, -9.0}};
    assert_int_equal(lcac_propulsion_step(&p, &mem, c, p_bag, &s, &m, dt, &f, &w), -1);
    assert_true(mem.fan_speed_rpm == 1234.5);
    assert_true(f.q_cfs == -1.0 && f.dq_dp_cfs_per_psf == -2.0 && f.p_ref_psf == -3.0);
    assert_true(w.force_body_lbf[0] == -4.0 && w.moment_body_ftlbf[2] == -9.0);
}

static void test_bad_controls_refused(void **st)
{
    (void)st;
    lcac_controls c;
    double *fields[] = {&c.lift_throttle, &c.prop_pitch[0], &c.prop_pitch[1],
                        &c.bow_thrust[0], &c.bow_thrust[1]};
    const double lo[] = {0.0, -1.0, -1.0, 0.0, 0.0};
    for (size_t i = 0; i < sizeof fields / sizeof fields[0]; i++) {
        const double bad[] = {NAN, INFINITY, lo[i] - 1e-9, 1.0 + 1e-9};
        for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
            c = no_controls();
            *fields[i] = bad[k];
            assert_refused(&c, 100.0, 1.0 / 30.0);
        }
    }
    const double bad_rudder[] = {NAN, -INFINITY, -LCAC_RUDDER_MAX_DEG - 1e-9,
                                 LCAC_RUDDER_MAX_DEG + 1e-9};
    for (size_t k = 0; k < sizeof bad_rudder / sizeof bad_rudder[0]; k++) {
        c = no_controls();
        c.rudder_deg = bad_rudder[k];
        assert_refused(&c, 100.0, 1.0 / 30.0);
    }
    c = no_controls();
    c.bow_azimuth_rad[1] = NAN;
    assert_refused(&c, 100.0, 1.0 / 30.0);
    c = no_controls();
    c.bow_azimuth_rad[0] = -INFINITY;
    assert_refused(&c, 100.0, 1.0 / 30.0);
}

static void test_bad_pressure_or_dt_refused(void **st)
{
    (void)st;
    const lcac_controls c = no_controls();
    assert_refused(&c, NAN, 1.0 / 30.0);
    assert_refused(&c, INFINITY, 1.0 / 30.0);
    assert_refused(&c, 100.0, 0.0);
    assert_refused(&c, 100.0, -1.0 / 30.0);
    assert_refused(&c, 100.0, NAN);
    assert_refused(&c, 100.0, INFINITY);
}

/* The range ends themselves are accepted. */
static void test_range_ends_accepted(void **st)
{
    (void)st;
    const lcac_craft_params p = craft();
    const lcac_craft_state s = state_at(0.0);
    const lcac_mass_props m = mass();
    lcac_controls c = {1.0, {-1.0, 1.0}, {0.0, 1.0}, {-pi, 7.0}, -LCAC_RUDDER_MAX_DEG};
    lcac_propulsion_memory mem = {0.0};
    lcac_fan_flow f;
    lcac_wrench w;
    assert_int_equal(lcac_propulsion_step(&p, &mem, &c, -5.0, &s, &m, 1e-6, &f, &w), 0);
    assert_true(mem.fan_speed_rpm > 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_worked_example),
        cmocka_unit_test(test_slope_matches_finite_difference),
        cmocka_unit_test(test_no_reverse_flow_above_shutoff),
        cmocka_unit_test(test_stopped_fan),
        cmocka_unit_test(test_negative_bag_pressure),
        cmocka_unit_test(test_fan_law_scaling),
        cmocka_unit_test(test_fan_lag_time_constant),
        cmocka_unit_test(test_fan_lag_frame_independent),
        cmocka_unit_test(test_step_flow_before_lag),
        cmocka_unit_test(test_halves_are_the_step),
        cmocka_unit_test(test_symmetric_pitch),
        cmocka_unit_test(test_differential_pitch),
        cmocka_unit_test(test_bow_thruster_starboard),
        cmocka_unit_test(test_thrust_speed_curve),
        cmocka_unit_test(test_bad_controls_refused),
        cmocka_unit_test(test_bad_pressure_or_dt_refused),
        cmocka_unit_test(test_range_ends_accepted),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
