/*
 * test_sweep.c - the paper's sweep (pressure_sweeps: N > 0) against the
 * simultaneous solution (N = 0, Newton): one frame's pressures converge to
 * Newton's as N grows, on a symmetric and on an asymmetric frame; the sweep
 * keeps the craft's mirror symmetry; and a disturbed hover through the
 * offline executive holds its pressure with one and with two sweeps.
 */
#include <math.h>
#include <string.h>

#include "fixtures.h"
#include "lcac/config.h"
#include "lcac/propulsion.h"
#include "load.h"
#include "sim.h"

static const double W = 300000.0;
static const double HOVER_PSF = 93.75; /* 300,000 lbf over the cushion area */

/* A level hover over flat ground, settled by the simultaneous solution. */
static void settled_hover(const lcac_craft_params *p, lcac_cushion_input *in,
                          lcac_cushion_memory *mem)
{
    lcac_cushion_output out;
    fixture_level_input(p, W, 0.2, 120.0, in);
    const double p0[3] = {94.0, 94.0, 94.0};
    lcac_cushion_memory_init(mem, p0, 120.0);
    fixture_settle(p, mem, in, &out, 2000);
    lcac_fans_flow(p, p->fan_design_speed_rpm, mem->p_bag_psf, &in->fan);
}

/* One frame from mem with N sweeps (0: Newton). */
static lcac_cushion_output frame_with(const lcac_craft_params *p, int sweeps,
                                      const lcac_cushion_memory *mem, const lcac_cushion_input *in)
{
    lcac_craft_params q = *p;
    q.pressure_sweeps = sweeps;
    lcac_cushion_memory m = *mem;
    lcac_cushion_output out;
    assert_int_equal(lcac_cushion_step(&q, &m, in, &out), LCAC_OK);
    return out;
}

/* Largest difference of the four pressures, lb/ft^2. */
static double largest_difference(const lcac_cushion_output *a, const lcac_cushion_output *b)
{
    double d = fabs(a->p_bag_psf - b->p_bag_psf);
    for (int c = 0; c < LCAC_COMPARTMENTS; c++)
        d = fmax(d, fabs(a->p_psf[c] - b->p_psf[c]));
    return d;
}

/* The frame's error against Newton falls with every step of N = 1, 2, 4,
 * 20 and is at Newton's own tolerance by 20; one sweep already takes the
 * pressures most of the way from the previous frame's. */
static void converges_to_newton(const lcac_craft_params *p, const lcac_cushion_memory *mem,
                                const lcac_cushion_input *in)
{
    const lcac_cushion_output ref = frame_with(p, 0, mem, in);
    double change = fabs(ref.p_bag_psf - mem->p_bag_psf);
    for (int c = 0; c < LCAC_COMPARTMENTS; c++)
        change = fmax(change, fabs(ref.p_psf[c] - mem->p_psf[c]));
    assert_true(change > 1.0); /* a frame worth solving */

    static const int n[4] = {1, 2, 4, 20};
    double err[4];
    for (int k = 0; k < 4; k++) {
        const lcac_cushion_output out = frame_with(p, n[k], mem, in);
        err[k] = largest_difference(&out, &ref);
        if (k > 0 && !(err[k] < err[k - 1]))
            fail_msg("%d sweeps: error %g lb/ft^2, not below %g with %d", n[k], err[k],
                     err[k - 1], n[k - 1]);
    }
    if (!(err[0] < 0.2 * change))
        fail_msg("one sweep: error %g lb/ft^2 of a change of %g", err[0], change);
    if (!(err[3] < 1e-6))
        fail_msg("20 sweeps: error %g lb/ft^2", err[3]);
}

/* From the settled hover, a frame of heave, pitch and roll rates: the
 * cushions move together and apart at once. */
static void frame_converges_with_sweeps(void **state)
{
    (void)state;
    const lcac_craft_params p = fixture_craft();
    lcac_cushion_input in;
    lcac_cushion_memory mem;
    settled_hover(&p, &in, &mem);
    in.state.vel_body_fps[2] = 0.5; /* sinking */
    in.state.rate_body_rps[0] = 0.02;
    in.state.rate_body_rps[1] = 0.01;
    converges_to_newton(&p, &mem, &in);
}

/* The ground rising across the craft to port: the two aft cushions see
 * different escape areas, as the two cushions of the linear analysis in
 * pressure.c's header, and end at different pressures. */
static void asymmetric_frame_converges(void **state)
{
    (void)state;
    const lcac_craft_params p = fixture_craft();
    lcac_cushion_input in;
    lcac_cushion_memory mem;
    settled_hover(&p, &in, &mem);
    /* the grid's rows run across the craft; column 0 is to port (mirror_state
     * in test_cushion.c swaps column j with 4 - j) */
    for (int k = 0; k < LCAC_GRID_POINTS; k++)
        in.terrain_alt_ft[k] = 0.04 * (2 - k % 5);
    const lcac_cushion_output ref = frame_with(&p, 0, &mem, &in);
    const double *esc = ref.geom.compartment_escape_ft2;
    if (!(fabs(esc[LCAC_AFT_PORT] - esc[LCAC_AFT_STBD]) >
          0.2 * fmax(esc[LCAC_AFT_PORT], esc[LCAC_AFT_STBD])))
        fail_msg("escape areas %g and %g ft^2: not asymmetric", esc[LCAC_AFT_PORT],
                 esc[LCAC_AFT_STBD]);
    assert_true(fabs(ref.p_psf[LCAC_AFT_PORT] - ref.p_psf[LCAC_AFT_STBD]) > 0.1);
    converges_to_newton(&p, &mem, &in);
}

/* A symmetric frame (pitch and heave only) gives equal aft pressures with
 * one sweep: the aft pair is solved in both orders. */
static void sweep_keeps_mirror_symmetry(void **state)
{
    (void)state;
    const lcac_craft_params p = fixture_craft();
    lcac_cushion_input in;
    lcac_cushion_memory mem;
    settled_hover(&p, &in, &mem);
    in.state.vel_body_fps[2] = 0.5;
    in.state.rate_body_rps[1] = 0.02;
    const lcac_cushion_output out = frame_with(&p, 1, &mem, &in);
    assert_close(out.p_psf[LCAC_AFT_PORT], out.p_psf[LCAC_AFT_STBD], 1e-9, "aft port and starboard");
}

/* The hover scenario through lcac-sim's executive, disturbed at the start
 * (sinking at 0.3 ft/s, rolling and pitching), 30 s: every cushion within
 * 20% of the hover pressure throughout and the craft back at its height. */
static void hover_with(int sweeps)
{
    static lcac_craft_params craft;
    static lcac_terrain_types types;
    static lcac_scenario sc;
    static lcac_sim sim;
    static lcac_frame_record rec;
    char err[LCAC_ERR_LEN];
    craft = fixture_craft();
    craft.pressure_sweeps = sweeps;
    assert_int_equal(lcac_load_types(NULL, &types, err, sizeof err), 0);
    if (lcac_load_scenario("hover", &types, &sc, err, sizeof err) != 0 ||
        lcac_sim_init(&sim, &craft, &sc, LCAC_VISUAL_FEEDBACK, err, sizeof err) != 0)
        fail_msg("%s", err);
    const double alt0_ft = -sim.state.pos_ned_ft[2];
    sim.state.vel_body_fps[2] = 0.3;
    sim.state.rate_body_rps[0] = 0.02;
    sim.state.rate_body_rps[1] = 0.01;
    for (int f = 0; f < 900; f++) {
        if (lcac_sim_frame(&sim, &rec, err, sizeof err) != 0)
            fail_msg("%d sweeps, frame %d: %s", sweeps, f, err);
        for (int c = 0; c < LCAC_COMPARTMENTS; c++)
            if (!(fabs(rec.overland.p_psf[c] - HOVER_PSF) < 0.2 * HOVER_PSF))
                fail_msg("%d sweeps, frame %d: cushion %d at %g lb/ft^2", sweeps, f, c,
                         rec.overland.p_psf[c]);
    }
    if (!(fabs(-rec.state.pos_ned_ft[2] - alt0_ft) < 0.02))
        fail_msg("%d sweeps: altitude %g ft, started at %g", sweeps, -rec.state.pos_ned_ft[2],
                 alt0_ft);
    lcac_sim_destroy(&sim);
    lcac_scenario_destroy(&sc);
}

static void hover_holds_with_one_and_two_sweeps(void **state)
{
    (void)state;
    hover_with(1);
    hover_with(2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(frame_converges_with_sweeps),
        cmocka_unit_test(asymmetric_frame_converges),
        cmocka_unit_test(sweep_keeps_mirror_symmetry),
        cmocka_unit_test(hover_holds_with_one_and_two_sweeps),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
