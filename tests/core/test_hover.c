/*
 * test_hover.c - the whole loop (overland, fans, motion) in hover against
 * the conservation laws and the air spring.
 *
 *  - flat-ground hover: at steady state the cushion carries the weight to
 *    0.5%, the moments vanish with the CG over the centre, port and
 *    starboard pressures are equal, fan inflow equals escape outflow;
 *  - the hover trim is the steady state the real-time scheme settles to;
 *  - sealed cushion: heave rings at sqrt(gamma P_abs A^2 / (V m)) / 2 pi.
 */
#include <math.h>
#include <string.h>

#include "fixtures.h"
#include "lcac/motion.h"
#include "lcac/vec3.h"
#include "load.h"
#include "sim.h"

#define PI 3.14159265358979323846

static void run_hover(lcac_frame_record *last, double seconds)
{
    const lcac_craft_params craft = fixture_craft();
    lcac_terrain_types types;
    lcac_scenario sc;
    char err[512];
    assert_int_equal(lcac_load_types(NULL, &types, err, sizeof err), 0);
    if (lcac_load_scenario("hover", &types, &sc, err, sizeof err) != 0)
        fail_msg("%s", err);
    static lcac_sim sim;
    if (lcac_sim_init(&sim, &craft, &sc, LCAC_VISUAL_FEEDBACK, err, sizeof err) != 0)
        fail_msg("%s", err);
    const long long frames = (long long)(seconds * 30.0);
    for (long long i = 0; i < frames; i++)
        if (lcac_sim_frame(&sim, last, err, sizeof err) != 0)
            fail_msg("%s", err);
    lcac_sim_destroy(&sim);
    lcac_scenario_destroy(&sc);
}

static void flat_hover_balances(void **state)
{
    (void)state;
    static lcac_frame_record r;
    run_hover(&r, 20.0);
    const lcac_cushion_output *o = &r.overland;
    const double W = 300000.0;
    /* overland force in NED: the cushion's lift against the weight */
    double f_ned[3];
    lcac_mat3_apply(f_ned, r.state.c_bn, o->total.force_body_lbf);
    assert_true(fabs(-f_ned[2] - W) < 0.005 * W);
    assert_true(fabs(-o->cushion.force_body_lbf[2] - W) < 0.005 * W);
    for (int i = 0; i < 3; i++)
        assert_true(fabs(o->total.moment_body_ftlbf[i]) < 1e-6 * W * 40.0);
    assert_close(o->p_psf[LCAC_AFT_PORT], o->p_psf[LCAC_AFT_STBD], 1e-12, "port = starboard");
    /* mass balance: the fans' flow leaves under the skirt */
    const lcac_flow_terms *q = &o->flows;
    const double out = q->escape_cfs[0] + q->escape_cfs[1] + q->escape_cfs[2];
    assert_true(fabs(q->fan_cfs - out) < 1e-6 * q->fan_cfs);
    const double in = q->inflow_cfs[0] + q->inflow_cfs[1] + q->inflow_cfs[2];
    assert_true(fabs(q->fan_cfs - in) < 1e-6 * q->fan_cfs);
    /* a hover gap of a few inches, as a hovercraft's skirt runs */
    double gap = 0.0;
    for (int k = 0; k < LCAC_GRID_POINTS; k++)
        gap += o->geom.gap_ft[k] / LCAC_GRID_POINTS;
    assert_true(gap > 0.05 && gap < 0.5);
    /* the craft stays put */
    assert_true(fabs(r.state.pos_ned_ft[0]) < 1e-6 && fabs(r.state.pos_ned_ft[1]) < 1e-6);
}

/* Sealed cushion, no fan: the heave period against the air-spring oracle. */
static void sealed_cushion_air_spring(void **state)
{
    (void)state;
    lcac_craft_params p = fixture_craft();
    p.skirt_friction_weight_fraction = 0.0; /* the skirt touches but does not rub */
    p.feed_area_ft2 = 0.0;                  /* nothing in or out through the bag */
    p.skirt_leak_area_ft2 = 0.0;            /* nor under the skirt */
    const double W = 300000.0, A = 3200.0, gap = -0.5;
    lcac_cushion_input in;
    fixture_level_input(&p, W, gap, 0.0, &in);
    in.fan = (lcac_fan_flow){0.0, 0.0, 0.0};
    const double p_eq = W / A;
    const double pe[3] = {p_eq, p_eq, p_eq};
    lcac_cushion_memory mem;
    lcac_cushion_memory_init(&mem, pe, 0.0);
    const double V = A * (p.skirt_height_ft + gap);
    const double m = in.mass.mass_slug;
    const double f_oracle = sqrt(p.gamma * (p.p_atm_psf + p_eq) * A * A / (V * m)) / (2.0 * PI);

    /* from the equilibrium, a push: 0.1 ft/s down (displacing the craft with
     * the pressure unchanged would put a different mass of air in the cushion) */
    in.state.vel_body_fps[2] = 0.1;
    const double z0 = in.state.pos_ned_ft[2];
    lcac_motion *mo = lcac_motion_new();
    assert_non_null(mo);
    const double dt = 1.0 / 30.0;
    double prev = in.state.pos_ned_ft[2] - z0, t_first = -1.0, t_last = -1.0;
    static double heave_ft[30 * 12];
    int crossings = 0;
    for (int f = 0; f < 30 * 12; f++) {
        lcac_cushion_output out;
        assert_int_equal(lcac_cushion_step(&p, &mem, &in, &out), LCAC_OK);
        lcac_craft_state next;
        assert_int_equal(lcac_motion_step(mo, &in.mass, &out.total, dt, &in.state, &next), 0);
        in.state = next;
        const double x = in.state.pos_ned_ft[2] - z0;
        heave_ft[f] = x;
        if (prev < 0.0 && x >= 0.0) { /* upward-to-downward crossing, interpolated */
            const double t = (f + prev / (prev - x)) * dt;
            if (t_first < 0.0)
                t_first = t;
            t_last = t;
            crossings++;
        }
        prev = x;
    }
    lcac_motion_free(mo);
    assert_true(crossings >= 10);
    const double f_measured = (crossings - 1) / (t_last - t_first);
    print_message("air spring: measured %.4f Hz, oracle %.4f Hz\n", f_measured, f_oracle);
    assert_true(fabs(f_measured - f_oracle) < 0.02 * f_oracle);
    /* nothing dissipates in a sealed cushion: the frame's scheme (forces
     * of the frame's middle, held) must neither damp nor grow the swing,
     * first two seconds against the last two */
    double mean = 0.0, early = 0.0, late = 0.0;
    for (int f = 0; f < 30 * 12; f++)
        mean += heave_ft[f] / (30 * 12);
    for (int f = 0; f < 60; f++) {
        early = fmax(early, fabs(heave_ft[f] - mean));
        late = fmax(late, fabs(heave_ft[30 * 12 - 60 + f] - mean));
    }
    print_message("air spring: swing %.5f ft in the first 2 s, %.5f ft in the last\n", early, late);
    assert_true(late > 0.95 * early && late < 1.05 * early);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(flat_hover_balances),
        cmocka_unit_test(sealed_cushion_air_spring),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
