/*
 * test_coupled.c - the coupled reference (lcac/coupled.h) against oracles:
 *
 *  - a sealed cushion is an adiabatic air spring: heave at
 *    omega^2 = gamma (P_atm + P) A^2 / (V m), undamped;
 *  - hover balance: from the KINSOL trim the coupled system stays put,
 *    and there the fans' flow is the flow escaping under the skirt;
 *  - mirror symmetry: a bow-thruster pulse to starboard and its mirror to
 *    port give mirrored motions and swapped aft pressures;
 *  - the linearised heave: the eigenvalues of the system's right-hand side
 *    linearised at the hover trim in heave, heave rate, cushion pressure
 *    (the three together) and bag pressure give the frequency and damping
 *    ratio of the coupled system's free heave after a small push.
 */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fixtures.h"
#include "heave_fit.h"
#include "lcac/config.h"
#include "lcac/coupled.h"
#include "load.h"
#include "sim.h"

#define W 300000.0
#define PI 3.14159265358979323846

static double flat_ground(const void *ctx, double north_ft, double east_ft)
{
    (void)ctx;
    (void)north_ft;
    (void)east_ft;
    return 0.0;
}

/* The skirt 1 ft into flat ground all round (no escape, seals closed),
 * no feed holes, fans stopped: each cushion a closed volume. */
static void sealed_air_spring(void **state)
{
    (void)state;
    lcac_craft_params p = fixture_craft();
    p.skirt_leak_area_ft2 = 0.0;
    p.feed_area_ft2 = 0.0;
    lcac_cushion_input in;
    fixture_level_input(&p, W, -1.0, 0.0, &in);
    static lcac_media_sample media; /* no friction, no features */
    static lcac_terrain_types types;
    lcac_controls stopped;
    memset(&stopped, 0, sizeof stopped);
    lcac_coupled_frame f = {&p, in.mass, stopped, &media, &types, flat_ground, NULL};
    lcac_coupled_state s = {.craft = in.state, .p_bag_psf = W / LCAC_CUSHION_AREA_FT2};
    for (int c = 0; c < LCAC_COMPARTMENTS; c++)
        s.p_psf[c] = W / LCAC_CUSHION_AREA_FT2; /* the weight carried: equilibrium */
    const double w0_fps = 0.05;
    s.craft.vel_body_fps[2] = w0_fps;

    lcac_cushion_output out;
    lcac_wrench thrust;
    lcac_fan_flow fan;
    assert_int_equal(lcac_coupled_evaluate(&f, &s, &out, &thrust, &fan), LCAC_OK);
    double v_ft3 = 0.0;
    for (int c = 0; c < LCAC_COMPARTMENTS; c++) {
        v_ft3 += out.geom.volume_ft3[c];
        assert_true(out.geom.compartment_escape_ft2[c] == 0.0);
    }
    const double pabs = p.p_atm_psf + W / LCAC_CUSHION_AREA_FT2;
    const double omega = sqrt(p.gamma * pabs * LCAC_CUSHION_AREA_FT2 * LCAC_CUSHION_AREA_FT2 /
                              (v_ft3 * in.mass.mass_slug));

    lcac_coupled *c = lcac_coupled_new();
    assert_non_null(c);
    const double h_s = 1.0 / 600.0;
    double prev_w = s.craft.vel_body_fps[2], t_s = 0.0, first = -1.0, last = -1.0, w_max = 0.0;
    int crossings = 0;
    for (int k = 0; k < 1800; k++) { /* 3 s, about 8 periods */
        long steps;
        assert_int_equal(lcac_coupled_step(c, &f, h_s, &s, &steps), 0);
        t_s += h_s;
        const double w = s.craft.vel_body_fps[2];
        w_max = fmax(w_max, fabs(w));
        if ((prev_w > 0.0) != (w > 0.0)) {
            const double tc = t_s - h_s * w / (w - prev_w);
            first = first < 0.0 ? tc : first;
            last = tc;
            crossings++;
        }
        prev_w = w;
    }
    lcac_coupled_free(c);
    const double omega_measured = PI * (crossings - 1) / (last - first);
    printf("air spring: omega %.5f rad/s, oracle %.5f (%.3f Hz), %d crossings, |w| max %.5f\n",
           omega_measured, omega, omega / (2.0 * PI), crossings, w_max);
    assert_true(crossings >= 14);
    assert_close(omega_measured, omega, 1e-4, "air-spring frequency");
    /* adiabatic and closed: no energy leaves, the amplitude holds */
    assert_close(w_max, w0_fps, 1e-4, "undamped amplitude");
}

static void coupled_start(fixture_run *r, const char *name, const char *text)
{
    char err[LCAC_ERR_LEN];
    fixture_run_start(r, name, text, LCAC_VISUAL_ALL25);
    if (lcac_sim_set_coupled(&r->sim, err, sizeof err) != 0)
        fail_msg("%s", err);
}

/* From the trim the coupled system stays at the trim: the trim solves
 * the same equations' steady state. */
static void hover_balance(void **state)
{
    (void)state;
    static fixture_run r;
    static lcac_frame_record rec;
    coupled_start(&r, "hover", NULL);
    const lcac_craft_state s0 = r.sim.state;
    double p0[LCAC_COMPARTMENTS];
    memcpy(p0, r.sim.coupled_state.p_psf, sizeof p0);
    for (int k = 0; k < 300; k++)
        fixture_run_frame(&r, &rec);
    double escape_cfs = 0.0;
    for (int c = 0; c < LCAC_COMPARTMENTS; c++) {
        assert_close(rec.overland.p_psf[c], p0[c], 1e-7, "cushion pressure");
        escape_cfs += rec.overland.flows.escape_cfs[c];
    }
    assert_close(rec.overland.flows.fan_cfs, escape_cfs, 1e-7, "fan flow = escape flow");
    for (int i = 0; i < 3; i++)
        assert_true(fabs(rec.state.pos_ned_ft[i] - s0.pos_ned_ft[i]) < 1e-6);
    fixture_run_end(&r);
}

static const char *const pulse_fmt =
    "format: lcac-scenario 1\n"
    "name: pulse\n"
    "duration_s: 4\n"
    "terrain: {kind: flat, type: concrete}\n"
    "weight: {gross_weight_lbf: 300000}\n"
    "start: {mode: trim}\n"
    "controls:\n"
    "  - {t_s: 0, lift_throttle: 1, bow_thrust: [%s], bow_azimuth_deg: [%s]}\n"
    "  - {t_s: 1, lift_throttle: 1, bow_thrust: [%s], bow_azimuth_deg: [%s]}\n"
    "  - {t_s: 1.1, lift_throttle: 1}\n";

/* Mirror in the body XZ plane: lateral quantities change sign, the aft
 * cushions change places. */
static void mirror_symmetry(void **state)
{
    (void)state;
    static fixture_run a, b;
    static lcac_frame_record ra, rb;
    static char text_a[1024], text_b[1024];
    snprintf(text_a, sizeof text_a, pulse_fmt, "0, 1", "90, 90", "0, 1", "90, 90");
    snprintf(text_b, sizeof text_b, pulse_fmt, "1, 0", "-90, -90", "1, 0", "-90, -90");
    coupled_start(&a, "pulse_stbd.yaml", text_a);
    coupled_start(&b, "pulse_port.yaml", text_b);
    double roll_max = 0.0;
    for (int k = 0; k < 120; k++) {
        fixture_run_frame(&a, &ra);
        fixture_run_frame(&b, &rb);
        double roll_a, pitch_a, yaw_a, roll_b, pitch_b, yaw_b;
        lcac_state_euler(&ra.state, &roll_a, &pitch_a, &yaw_a);
        lcac_state_euler(&rb.state, &roll_b, &pitch_b, &yaw_b);
        roll_max = fmax(roll_max, fabs(roll_a));
        assert_true(fabs(roll_a + roll_b) <= 1e-6 * fabs(roll_a) + 1e-12);
        assert_true(fabs(yaw_a + yaw_b) <= 1e-6 * fabs(yaw_a) + 1e-12);
        assert_true(fabs(pitch_a - pitch_b) <= 1e-6 * fabs(pitch_a) + 1e-12);
        assert_true(fabs(ra.state.pos_ned_ft[1] + rb.state.pos_ned_ft[1]) <=
                    1e-6 * fabs(ra.state.pos_ned_ft[1]) + 1e-9);
        assert_true(fabs(ra.overland.p_psf[LCAC_AFT_PORT] - rb.overland.p_psf[LCAC_AFT_STBD]) <=
                    1e-7 * ra.overland.p_psf[LCAC_AFT_PORT]);
    }
    printf("mirror: largest roll %.3e rad, final east %.4f / %.4f ft\n", roll_max,
           ra.state.pos_ned_ft[1], rb.state.pos_ned_ft[1]);
    assert_true(roll_max > 1e-5);                /* the pulse did roll the craft */
    assert_true(ra.state.pos_ned_ft[1] > 1e-3);  /* and pushed it to starboard */
    fixture_run_end(&a);
    fixture_run_end(&b);
}

/* The roots of x^4 + c[1] x^3 + c[2] x^2 + c[3] x + c[4] (Durand-Kerner). */
static void quartic_roots(const double c[5], double complex z[4])
{
    for (int i = 0; i < 4; i++)
        z[i] = cpow(0.4 + 0.9 * I, i) * 10.0;
    for (int it = 0; it < 2000; it++)
        for (int i = 0; i < 4; i++) {
            double complex p = 1.0, q = 1.0;
            for (int k = 1; k <= 4; k++)
                p = p * z[i] + c[k];
            for (int j = 0; j < 4; j++)
                if (j != i)
                    q *= z[i] - z[j];
            z[i] -= p / q;
        }
}

/* Characteristic polynomial of the 4 x 4 matrix a (Faddeev-LeVerrier). */
static void characteristic(const double a[4][4], double c[5])
{
    double m[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}, am[4][4];
    c[0] = 1.0;
    for (int k = 1; k <= 4; k++) {
        double tr = 0.0;
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) {
                am[i][j] = 0.0;
                for (int l = 0; l < 4; l++)
                    am[i][j] += a[i][l] * m[l][j];
            }
        for (int i = 0; i < 4; i++)
            tr += am[i][i];
        c[k] = -tr / k;
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++)
                m[i][j] = am[i][j] + (i == j ? c[k] : 0.0);
    }
}

/* Heave state x = (altitude, w, cushion pressure, bag pressure) moved by
 * dx from s0, and its rates from the full right-hand side. */
static void heave_rates(const lcac_coupled_frame *f, const lcac_coupled_state *s0, int k,
                        double dx, double r[4])
{
    lcac_coupled_state s = *s0;
    if (k == 0)
        s.craft.pos_ned_ft[2] -= dx;
    else if (k == 1)
        s.craft.vel_body_fps[2] += dx;
    else if (k == 2)
        for (int c = 0; c < LCAC_COMPARTMENTS; c++)
            s.p_psf[c] += dx;
    else if (k == 3)
        s.p_bag_psf += dx;
    double ydot[LCAC_COUPLED_STATES];
    assert_int_equal(lcac_coupled_derivative(f, &s, ydot), 0);
    const lcac_compartment_geom *comp = lcac_compartments();
    r[0] = -ydot[2];
    r[1] = ydot[9];
    r[2] = 0.0;
    for (int c = 0; c < LCAC_COMPARTMENTS; c++)
        r[2] += ydot[13 + c] * comp[c].area_ft2 / LCAC_CUSHION_AREA_FT2;
    r[3] = ydot[16];
}

static void linearised_heave(void **state)
{
    (void)state;
    static fixture_run r;
    coupled_start(&r, "hover", NULL);
    lcac_controls controls;
    lcac_scenario_controls_at(&r.sc, 0.0, &controls);
    const lcac_coupled_frame f = {&r.craft, r.sim.mass, controls, &r.sim.media_prev, &r.sc.types,
                                  lcac_ground_alt_ft, &r.sim.ground};
    const lcac_coupled_state s0 = r.sim.coupled_state;
    static const double step[4] = {1e-4, 1e-4, 1e-3, 1e-3}; /* ft, ft/s, psf, psf */
    double a[4][4];
    for (int k = 0; k < 4; k++) {
        double up[4], down[4];
        heave_rates(&f, &s0, k, step[k], up);
        heave_rates(&f, &s0, k, -step[k], down);
        for (int i = 0; i < 4; i++)
            a[i][k] = (up[i] - down[i]) / (2.0 * step[k]);
    }
    double c[5];
    double complex z[4];
    characteristic((const double(*)[4])a, c);
    quartic_roots(c, z);
    double complex mode = 0.0;
    for (int i = 0; i < 4; i++)
        if (fabs(cimag(z[i])) > fabs(cimag(mode)))
            mode = z[i];
    const double omega_lin = fabs(cimag(mode)), zeta_lin = -creal(mode) / cabs(mode);

    /* the coupled system's free heave after a push of 0.05 ft/s */
    lcac_coupled_state s = s0;
    s.craft.vel_body_fps[2] = 0.05;
    lcac_coupled *cp = lcac_coupled_new();
    assert_non_null(cp);
    double t_s[150], alt_ft[150];
    for (int i = 0; i < 150; i++) {
        long steps;
        t_s[i] = i / 30.0;
        alt_ft[i] = -s.craft.pos_ned_ft[2];
        assert_int_equal(lcac_coupled_step(cp, &f, 1.0 / 30.0, &s, &steps), 0);
    }
    lcac_coupled_free(cp);
    heave_fit fit;
    assert_int_equal(heave_fit_samples(t_s, alt_ft, 150, 3.0, 31.0, 30.0, &fit), 0);
    printf("heave: linearised %.4f Hz zeta %.4f, coupled free heave %.4f Hz zeta %.4f\n",
           omega_lin / (2.0 * PI), zeta_lin, fit.freq_hz, fit.zeta);
    assert_true(fabs(fit.omega_rps / omega_lin - 1.0) <= 0.03);
    assert_true(fabs(fit.zeta / zeta_lin - 1.0) <= 0.10);
    fixture_run_end(&r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(sealed_air_spring),
        cmocka_unit_test(hover_balance),
        cmocka_unit_test(mirror_symmetry),
        cmocka_unit_test(linearised_heave),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
