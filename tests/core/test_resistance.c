/*
 * test_resistance.c - momentum, profile and skirt drag on cushion
 * (core/src/resistance.c, through lcac_cushion_forces) on the shipped
 * craft, against oracles: -rho Q V, -0.5 rho CdA u|u| at the centre of
 * pressure, the skirt drag law summed by hand, and the symmetries (zero
 * at rest, odd in the velocity, quadratic in speed, ordered by terrain,
 * falling with the gap).
 */
#include <math.h>
#include <string.h>

#include "fixtures.h"
#include "load.h"

#define W_LBF 300000.0
#define Q_FAN_CFS 11725.0

/* A level craft gap_ft above flat ground moving at (u, v) body, every
 * skirt segment over ground of skirt drag coefficient coef. */
static void level_input(const lcac_craft_params *p, double gap_ft, double u_fps, double v_fps,
                        double coef, lcac_cushion_input *in)
{
    fixture_level_input(p, W_LBF, gap_ft, 130.0, in);
    in->state.vel_body_fps[0] = u_fps;
    in->state.vel_body_fps[1] = v_fps;
    for (int i = 0; i < LCAC_SKIRT_SEGMENTS; i++)
        in->skirt_drag_coef[i] = coef;
}

/* Every force part for in, with the fans passing Q_FAN_CFS. */
static void forces(const lcac_craft_params *p, const lcac_cushion_input *in,
                   lcac_cushion_output *out)
{
    memset(out, 0, sizeof *out);
    lcac_cushion_geometry_compute(p, in, &out->geom);
    out->flows.fan_cfs = Q_FAN_CFS;
    const double pressures[LCAC_COMPARTMENTS] = {95.0, 95.0, 95.0};
    const double no_history[LCAC_SKIRT_SEGMENTS] = {0};
    lcac_cushion_forces(p, in, &out->geom, pressures, no_history, 0, out);
}

static void assert_wrench_zero(const lcac_wrench *w, const char *what)
{
    for (int i = 0; i < 3; i++)
        if (!(w->force_body_lbf[i] == 0.0 && w->moment_body_ftlbf[i] == 0.0))
            fail_msg("%s: not zero at rest (component %d)", what, i);
}

/* At rest no part resists: nothing linear in a speed that is zero. */
static void zero_at_rest(void **state)
{
    (void)state;
    const lcac_craft_params p = fixture_craft();
    lcac_cushion_input in;
    lcac_cushion_output out;
    level_input(&p, 0.2, 0.0, 0.0, 0.08, &in);
    forces(&p, &in, &out);
    assert_wrench_zero(&out.drag_momentum, "momentum drag");
    assert_wrench_zero(&out.drag_profile, "profile drag");
    assert_wrench_zero(&out.drag_skirt, "skirt drag");
    assert_wrench_zero(&out.resistance, "resistance");
}

/* Reversing the velocity reverses every drag, forces and moments. */
static void odd_in_velocity(void **state)
{
    (void)state;
    const lcac_craft_params p = fixture_craft();
    lcac_cushion_input in;
    lcac_cushion_output a, b;
    level_input(&p, 0.2, 37.0, -6.0, 0.05, &in);
    forces(&p, &in, &a);
    level_input(&p, 0.2, -37.0, 6.0, 0.05, &in);
    forces(&p, &in, &b);
    const lcac_wrench *pa[3] = {&a.drag_momentum, &a.drag_profile, &a.drag_skirt};
    const lcac_wrench *pb[3] = {&b.drag_momentum, &b.drag_profile, &b.drag_skirt};
    for (int k = 0; k < 3; k++)
        for (int i = 0; i < 3; i++) {
            assert_close(pa[k]->force_body_lbf[i], -pb[k]->force_body_lbf[i], 1e-12, "force");
            assert_close(pa[k]->moment_body_ftlbf[i], -pb[k]->moment_body_ftlbf[i], 1e-12,
                         "moment");
        }
    assert_true(a.resistance.force_body_lbf[0] < 0.0 && a.resistance.force_body_lbf[1] > 0.0);
}

/* Momentum drag: the fans' air brought to the craft's speed, at the CG. */
static void momentum_drag_is_rho_q_v(void **state)
{
    (void)state;
    const lcac_craft_params p = fixture_craft();
    lcac_cushion_input in;
    lcac_cushion_output out;
    level_input(&p, 0.3, 60.0, 8.0, 0.0, &in);
    forces(&p, &in, &out);
    const double mdot = p.air_density_slugft3 * Q_FAN_CFS;
    assert_close(out.drag_momentum.force_body_lbf[0], -mdot * 60.0, 1e-14, "momentum drag X");
    assert_close(out.drag_momentum.force_body_lbf[1], -mdot * 8.0, 1e-14, "momentum drag Y");
    assert_true(out.drag_momentum.force_body_lbf[2] == 0.0);
    for (int i = 0; i < 3; i++)
        assert_true(out.drag_momentum.moment_body_ftlbf[i] == 0.0); /* at the CG */
}

/* Profile drag: quadratic in speed per axis (twice the speed, four times
 * the drag), -0.5 rho CdA u|u|, with its moment about the CG. */
static void profile_drag_is_quadratic(void **state)
{
    (void)state;
    const lcac_craft_params p = fixture_craft();
    lcac_cushion_input in;
    lcac_cushion_output slow, fast;
    level_input(&p, 0.3, 30.0, 0.0, 0.0, &in);
    forces(&p, &in, &slow);
    level_input(&p, 0.3, 60.0, 0.0, 0.0, &in);
    forces(&p, &in, &fast);
    assert_close(fast.drag_profile.force_body_lbf[0], 4.0 * slow.drag_profile.force_body_lbf[0],
                 1e-14, "twice the speed, four times the drag");
    const double fx = -0.5 * p.air_density_slugft3 * p.aero_cda_x_ft2 * 60.0 * 60.0;
    assert_close(fast.drag_profile.force_body_lbf[0], fx, 1e-14, "0.5 rho CdA_x u^2");
    const double z = p.aero_centre_body_ft[2] + in.mass.gc_offset_body_ft[2];
    assert_close(fast.drag_profile.moment_body_ftlbf[1], z * fx, 1e-12, "pitch moment z F_x");

    level_input(&p, 0.3, 0.0, -10.0, 0.0, &in);
    forces(&p, &in, &slow);
    level_input(&p, 0.3, 0.0, -20.0, 0.0, &in);
    forces(&p, &in, &fast);
    assert_close(fast.drag_profile.force_body_lbf[1], 4.0 * slow.drag_profile.force_body_lbf[1],
                 1e-14, "sideways: four times");
    assert_close(fast.drag_profile.force_body_lbf[1],
                 0.5 * p.air_density_slugft3 * p.aero_cda_y_ft2 * 400.0, 1e-14,
                 "0.5 rho CdA_y v^2, against v");
}

/* Skirt drag of a level craft in pure translation: every segment at the
 * same gap and velocity, shares adding to W: c W exp(-g/s) v^2/(v^2+b^2);
 * below zero gap the skirt is deflected by -g and gives way to its
 * friction, the drag scaled by 1 + g / skirt_full_deflection_ft. */
static double skirt_oracle(const lcac_craft_params *p, double coef, double gap_ft, double v_fps)
{
    const double f_gap = gap_ft > 0.0 ? exp(-gap_ft / p->skirt_drag_gap_scale_ft)
                                      : fmax(0.0, 1.0 + gap_ft / p->skirt_full_deflection_ft);
    const double b = p->skirt_drag_speed_band_fps;
    return coef * W_LBF * f_gap * v_fps * v_fps / (v_fps * v_fps + b * b);
}

static double skirt_fx(const lcac_craft_params *p, double gap_ft, double u_fps, double coef)
{
    lcac_cushion_input in;
    lcac_cushion_output out;
    level_input(p, gap_ft, u_fps, 0.0, coef, &in);
    forces(p, &in, &out);
    return out.drag_skirt.force_body_lbf[0];
}

static void skirt_drag_law(void **state)
{
    (void)state;
    const lcac_craft_params p = fixture_craft();
    const double gaps[] = {-0.2, 0.0, 0.16, 0.36, 1.0};
    const double speeds[] = {1.0, 15.0, 75.0};
    for (size_t i = 0; i < sizeof gaps / sizeof gaps[0]; i++)
        for (size_t k = 0; k < sizeof speeds / sizeof speeds[0]; k++)
            assert_close(skirt_fx(&p, gaps[i], speeds[k], 0.05),
                         -skirt_oracle(&p, 0.05, gaps[i], speeds[k]), 1e-12, "skirt drag");
    /* smooth through zero: it starts with the square of the speed */
    const double tiny = skirt_fx(&p, 0.16, 1e-3, 0.05), small = skirt_fx(&p, 0.16, 2e-3, 0.05);
    assert_close(small, 4.0 * tiny, 1e-6, "skirt drag ~ v^2 near zero speed");
}

/* Sand above grass above concrete, by the shipped terrain types; falling
 * as the gap opens, all of it at and below zero gap. */
static void skirt_drag_by_terrain_and_gap(void **state)
{
    (void)state;
    const lcac_craft_params p = fixture_craft();
    lcac_terrain_types t;
    char err[256];
    assert_int_equal(lcac_load_types(NULL, &t, err, sizeof err), 0);
    const char *names[] = {"concrete", "grass", "sand"};
    double before = 0.0;
    for (int k = 0; k < 3; k++) {
        const int i = lcac_terrain_types_find(&t, names[k]);
        assert_true(i >= 0);
        const double d = -skirt_fx(&p, 0.2, 70.0, t.types[i].skirt_drag_coef);
        if (!(d > before))
            fail_msg("%s: skirt drag %g not above the previous %g", names[k], d, before);
        before = d;
    }
    double last = INFINITY;
    const double gaps[] = {0.0, 0.1, 0.3, 0.6, 1.2};
    for (size_t i = 0; i < sizeof gaps / sizeof gaps[0]; i++) {
        const double d = -skirt_fx(&p, gaps[i], 70.0, 0.05);
        assert_true(d < last && d > 0.0);
        last = d;
    }
    /* pressed into the ground the skirt rubs (forces.c) and drags less,
     * nothing once fully deflected */
    assert_true(-skirt_fx(&p, -0.3, 70.0, 0.05) < -skirt_fx(&p, 0.0, 70.0, 0.05));
    assert_true(skirt_fx(&p, -p.skirt_full_deflection_ft, 70.0, 0.05) == 0.0);
}

/* The total is the five parts' sum; the resistance the three drags'. */
static void total_includes_resistance(void **state)
{
    (void)state;
    const lcac_craft_params p = fixture_craft();
    lcac_cushion_input in;
    lcac_cushion_output out;
    level_input(&p, -0.1, 45.0, 3.0, 0.06, &in);
    forces(&p, &in, &out);
    for (int i = 0; i < 3; i++) {
        const double drags = out.drag_momentum.force_body_lbf[i] +
                             out.drag_profile.force_body_lbf[i] + out.drag_skirt.force_body_lbf[i];
        assert_close(out.resistance.force_body_lbf[i], drags, 1e-12, "resistance");
        const double sum = out.cushion.force_body_lbf[i] + out.jetting.force_body_lbf[i] +
                           out.friction.force_body_lbf[i] + out.hull.force_body_lbf[i] +
                           out.resistance.force_body_lbf[i];
        assert_close(out.total.force_body_lbf[i], sum, 1e-12, "total force");
        const double msum = out.cushion.moment_body_ftlbf[i] + out.jetting.moment_body_ftlbf[i] +
                            out.friction.moment_body_ftlbf[i] + out.hull.moment_body_ftlbf[i] +
                            out.resistance.moment_body_ftlbf[i];
        assert_close(out.total.moment_body_ftlbf[i], msum, 1e-12, "total moment");
    }
    assert_true(out.friction.force_body_lbf[0] < 0.0); /* the deflected skirt's friction stays */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(zero_at_rest),
        cmocka_unit_test(odd_in_velocity),
        cmocka_unit_test(momentum_drag_is_rho_q_v),
        cmocka_unit_test(profile_drag_is_quadratic),
        cmocka_unit_test(skirt_drag_law),
        cmocka_unit_test(skirt_drag_by_terrain_and_gap),
        cmocka_unit_test(total_includes_resistance),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
