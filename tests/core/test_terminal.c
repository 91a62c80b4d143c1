/*
 * test_terminal.c - the whole craft at full pitch on flat ground
 * (core/sim, the shipped craft and terrain types): its terminal speed lies
 * in the band the public figures give (40+ kn with full load, 70+ kn
 * light), is lower on sand than on concrete, and at it the propellers'
 * thrust equals the total resistance.
 *
 * Each run is short: the band is bracketed (from its lower edge the craft
 * speeds up, from its upper edge it slows down), and the terminal speed is
 * found from the approach rate (du/dt = (V_T - u) / tau, from two windows
 * of a run started near it) instead of running out the slow approach.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fixtures.h"
#include "lcac/config.h"
#include "load.h"
#include "sim.h"

#define KN_FPS 1.6878098571011957 /* 1 kn in ft/s */
#define MAX_FRAMES 1800

/* What a run of n frames leaves: u at every frame, and the means over its
 * last window of the thrust and of the total resistance along body X. */
typedef struct course {
    double u_fps[MAX_FRAMES + 1];
    double thrust_lbf, resistance_lbf;
    double momentum_lbf, profile_lbf, skirt_lbf, friction_lbf, jet_lbf, weight_x_lbf;
} course;

static void run_start(fixture_run *r, double weight_lbf, const char *type, double speed_fps)
{
    char text[1024];
    snprintf(text, sizeof text,
             "name: terminal\n"
             "duration_s: 120\n"
             "terrain: {kind: flat, type: %s, extent_ft: [-1000, 20000, -1000, 1000]}\n"
             "weight: {gross_weight_lbf: %.17g}\n"
             "start: {mode: trim, speed_fps: %.17g}\n"
             "controls:\n"
             "  - {t_s: 0, lift_throttle: 1, prop_pitch: [1, 1]}\n",
             type, weight_lbf, speed_fps);
    fixture_run_start(r, "terminal.yaml", text, LCAC_VISUAL_FEEDBACK);
}

/*
 * n frames (<= MAX_FRAMES) from speed_fps; the force means over the last
 * `window` frames.  The resistance along body X is what the thrust must
 * overcome there: minus the overland forces' X (drags, skirt friction and
 * the jets' push) minus the weight's component along the pitched body X.
 */
static void fly(double weight_lbf, const char *type, double speed_fps, int n, int window,
                course *c)
{
    static fixture_run r;
    static lcac_frame_record rec;
    char err[LCAC_ERR_LEN];
    memset(c, 0, sizeof *c);
    run_start(&r, weight_lbf, type, speed_fps);
    for (int f = 0; f <= n; f++) {
        if (lcac_sim_frame(&r.sim, &rec, err, sizeof err) != 0)
            fail_msg("%s", err);
        c->u_fps[f] = rec.state.vel_body_fps[0];
        if (f < n - window || f == n)
            continue;
        const lcac_cushion_output *o = &rec.overland;
        const double weight_x = weight_lbf * rec.state.c_bn[2][0];
        c->thrust_lbf += rec.thrust.force_body_lbf[0] / window;
        c->resistance_lbf += (-o->total.force_body_lbf[0] - weight_x) / window;
        c->momentum_lbf += -o->drag_momentum.force_body_lbf[0] / window;
        c->profile_lbf += -o->drag_profile.force_body_lbf[0] / window;
        c->skirt_lbf += -o->drag_skirt.force_body_lbf[0] / window;
        c->friction_lbf += -o->friction.force_body_lbf[0] / window;
        c->jet_lbf += o->jetting.force_body_lbf[0] / window;
        c->weight_x_lbf += weight_x / window;
    }
    fixture_run_end(&r);
}

/* Mean du/dt from 10 s to 20 s of a run from speed_fps, ft/s^2 (the
 * first 10 s let the heave and pitch settle from the hover trim). */
static double trend_fps2(double weight_lbf, const char *type, double speed_fps)
{
    static course c;
    fly(weight_lbf, type, speed_fps, 600, 1, &c);
    return (c.u_fps[600] - c.u_fps[300]) / 10.0;
}

/* From the band's lower edge the craft speeds up, from its upper edge it
 * slows down: its terminal speed lies inside. */
static void bracket(double weight_lbf, double lo_kn, double hi_kn)
{
    const double up = trend_fps2(weight_lbf, "concrete", lo_kn * KN_FPS);
    const double down = trend_fps2(weight_lbf, "concrete", hi_kn * KN_FPS);
    print_message("%.0f lb on concrete: du/dt %+.4f ft/s^2 at %.0f kn, %+.4f at %.0f kn\n",
                  weight_lbf, up, lo_kn, down, hi_kn);
    assert_true(up > 0.0);
    assert_true(down < 0.0);
}

static void terminal_speed_in_the_band(void **state)
{
    (void)state;
    bracket(407000.0, 38.0, 48.0);
    bracket(200000.0, 62.0, 80.0);
}

/* The terminal speed from the approach rate: a run from guess_fps, du/dt
 * and u over two windows, V_T = u + tau du/dt with tau from their change. */
static double terminal_fps(double weight_lbf, const char *type, double guess_fps)
{
    static course c;
    fly(weight_lbf, type, guess_fps, 1800, 1, &c);
    const double ua = 0.5 * (c.u_fps[600] + c.u_fps[900]), aa = (c.u_fps[900] - c.u_fps[600]) / 10.0;
    const double ub = 0.5 * (c.u_fps[1500] + c.u_fps[1800]),
                 ab = (c.u_fps[1800] - c.u_fps[1500]) / 10.0;
    if (fabs(aa - ab) < 1e-9)
        return ub;
    return ub + ab * (ub - ua) / (aa - ab);
}

/* At the terminal speed thrust = total resistance, within 1 %; the parts. */
static void balance_at(double weight_lbf, double guess_kn, double lo_kn, double hi_kn)
{
    static course c;
    const double vt = terminal_fps(weight_lbf, "concrete", guess_kn * KN_FPS);
    fly(weight_lbf, "concrete", vt, 900, 300, &c);
    print_message("%.0f lb: terminal %.2f kn (%.2f ft/s); thrust %.0f lbf, resistance %.0f lbf = "
                  "momentum %.0f + profile %.0f + skirt %.0f + friction %.0f - jets %.0f - "
                  "weight along X %.0f\n",
                  weight_lbf, vt / KN_FPS, vt, c.thrust_lbf, c.resistance_lbf, c.momentum_lbf,
                  c.profile_lbf, c.skirt_lbf, c.friction_lbf, c.jet_lbf, c.weight_x_lbf);
    assert_true(vt > lo_kn * KN_FPS && vt < hi_kn * KN_FPS);
    assert_true(fabs(c.thrust_lbf - c.resistance_lbf) < 0.01 * c.thrust_lbf);
    assert_true(fabs(c.u_fps[900] - c.u_fps[600]) < 0.01 * vt); /* it holds the speed */
    const double parts = c.momentum_lbf + c.profile_lbf + c.skirt_lbf + c.friction_lbf -
                         c.jet_lbf - c.weight_x_lbf;
    assert_close(parts, c.resistance_lbf, 1e-6, "the parts add up to the resistance");
}

static void thrust_equals_drag_at_terminal_speed(void **state)
{
    (void)state;
    balance_at(407000.0, 43.0, 38.0, 48.0);
    balance_at(200000.0, 70.0, 62.0, 80.0);
}

/* Sand holds the skirt back more than concrete (the terrain types'
 * skirt_drag_coef): at both weights the terminal speed on sand is the
 * lower, and from the hover the craft on sand is behind after 40 s. */
static void slower_on_sand(void **state)
{
    (void)state;
    const double weights[2] = {407000.0, 200000.0}, guess_kn[2] = {43.0, 70.0};
    for (int k = 0; k < 2; k++) {
        const double sand = terminal_fps(weights[k], "sand", guess_kn[k] * KN_FPS);
        const double concrete = terminal_fps(weights[k], "concrete", guess_kn[k] * KN_FPS);
        print_message("%.0f lb: terminal %.2f kn on sand, %.2f kn on concrete\n", weights[k],
                      sand / KN_FPS, concrete / KN_FPS);
        assert_true(sand < concrete);
        static course on_sand, on_concrete;
        fly(weights[k], "sand", 0.0, 1200, 1, &on_sand);
        fly(weights[k], "concrete", 0.0, 1200, 1, &on_concrete);
        assert_true(on_sand.u_fps[1200] < on_concrete.u_fps[1200]);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(terminal_speed_in_the_band),
        cmocka_unit_test(thrust_equals_drag_at_terminal_speed),
        cmocka_unit_test(slower_on_sand),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
