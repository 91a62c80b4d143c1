/*
 * test_visual.c - the visual system's 15 points and the terrain feedback
 * model (visual.h): the measuring schedule and each point's previous
 * measurement, the dead-reckoned measuring positions against the analytic
 * motion, the weighting against exact answers (planes at any motion,
 * curvature at rest and in motion, a steady turn), the overland side's
 * received points against the visual's own, and the approximation's
 * error against all 25 points measured on the procedural terrains.
 */
#include <math.h>
#include <string.h>

#include "../core/fixtures.h"
#include "lcac/terrain_analytic.h"
#include "lcac/terrain.h"
#include "lcac/vec3.h"
#include "lcac/visual.h"
#include "load.h"
#include "terrain_gen.h"

static double analytic(const void *ctx, double n, double e)
{
    return lcac_analytic_terrain_alt_ft(ctx, n, e);
}

/* alt = k north^2: curved along the craft's X axis when heading north */
static double parabola(const void *ctx, double n, double e)
{
    (void)e;
    return *(const double *)ctx * n * n;
}

static lcac_craft_state level_state(double north, double heading)
{
    lcac_craft_state s;
    memset(&s, 0, sizeof s);
    lcac_state_set_euler(&s, 0.0, 0.0, heading);
    s.pos_ned_ft[0] = north;
    return s;
}

static const double gc[3] = {0.0, 0.0, 6.0};

/* The visual's source: a state of that tick, no earlier state (no acceleration). */
#define FROM(state, tick) (&(lcac_visual_source){(state), (tick), NULL, 0})

/* A tilted plane: grades 2% north, -5% east. */
static const lcac_analytic_terrain tilted = {.kind = LCAC_TERRAIN_SLOPE, .base_alt_ft = 3.0,
                                             .slope_north = 0.02, .slope_east = -0.05};

/* Tick 0 measures all 15; then each 50 Hz frame one row, bow, middle,
 * stern in turn, each point refreshed every third frame, the value it
 * replaces kept as its previous. */
static void measuring_schedule(void **state)
{
    (void)state;
    lcac_visual_points v;
    lcac_visual_points_init(&v);
    lcac_craft_state s = level_state(0.0, 0.3);
    s.vel_body_fps[0] = 40.0;
    lcac_visual_frame(&v, 0, FROM(&s, 0), gc, analytic, &tilted);
    for (int i = 0; i < LCAC_VISUAL_POINTS; i++) {
        assert_int_equal(v.tick[i], 0);
        assert_int_equal(v.prev_tick[i], -1);
    }
    for (long long t = 3; t <= 60; t += 3) {
        const lcac_visual_points before = v;
        lcac_visual_frame(&v, t, FROM(&s, (t / 5) * 5), gc, analytic, &tilted);
        const int m = (int)((t / 3) % 3);
        for (int i = 0; i < LCAC_VISUAL_POINTS; i++) {
            if (i / 5 == m) {
                assert_int_equal(v.tick[i], t);
                assert_int_equal(v.prev_tick[i], before.tick[i]);
                assert_true(v.prev_alt_ft[i] == before.alt_ft[i]);
                assert_true(t <= 9 ? v.prev_tick[i] == 0 : v.prev_tick[i] == t - 9);
            } else {
                assert_true(v.tick[i] < t && t - v.tick[i] <= 6);
                assert_memory_equal(&v.alt_ft[i], &before.alt_ft[i], sizeof v.alt_ft[i]);
                assert_int_equal(v.prev_tick[i], before.prev_tick[i]);
            }
        }
    }
    /* a run's first frame keeps nothing older */
    lcac_visual_frame_all(&v, 90, FROM(&s, 90), gc, analytic, &tilted);
    for (int i = 0; i < LCAC_VISUAL_POINTS; i++) {
        assert_int_equal(v.tick[i], 90);
        assert_int_equal(v.prev_tick[i], -1);
    }
}

/* A ground function that records where it was asked. */
typedef struct recorder {
    int n;
    double ne[LCAC_GRID_POINTS][2];
} recorder;

static double record(const void *ctx, double n, double e)
{
    recorder *r = (recorder *)ctx;
    if (r->n < LCAC_GRID_POINTS) { /* more asks than points: the count's assertion fails */
        r->ne[r->n][0] = n;
        r->ne[r->n][1] = e;
    }
    r->n++;
    return 0.0;
}

/* A tilted craft at constant velocity (sideslip, climb), no rotation: its
 * CG at tick t is x(t_s) + V (t - t_s)/150. */
static lcac_craft_state drifting_state(void)
{
    lcac_craft_state s;
    memset(&s, 0, sizeof s);
    lcac_state_set_euler(&s, -0.03, 0.02, 0.7);
    s.pos_ned_ft[0] = 120.0;
    s.pos_ned_ft[1] = -45.0;
    s.pos_ned_ft[2] = -8.0;
    lcac_vec3_set(s.vel_body_fps, 60.0, -7.0, 0.8);
    return s;
}

static void advance(const lcac_craft_state *s0, double dt_s, lcac_craft_state *s)
{
    double v_ned[3];
    lcac_mat3_apply(v_ned, s0->c_bn, s0->vel_body_fps);
    *s = *s0;
    for (int i = 0; i < 3; i++)
        s->pos_ned_ft[i] = s0->pos_ned_ft[i] + dt_s * v_ned[i];
}

/* The visual measures each point where the analytic motion puts its grid
 * point at t + 9 (15 points) or t + 3 (all 25). */
static void dead_reckoned_positions(void **state)
{
    (void)state;
    const lcac_craft_state s = drifting_state();
    const long long state_tick = 40, t = 42;
    lcac_craft_state at;
    recorder rec = {0};
    lcac_visual_points v;
    lcac_visual_points_init(&v);
    lcac_visual_frame(&v, t, FROM(&s, state_tick), gc, record, &rec);
    assert_int_equal(rec.n, 5);
    advance(&s, (double)(t + 9 - state_tick) / 150.0, &at);
    for (int j = 0; j < 5; j++) {
        const int k = 2 * (int)((t / 3) % 3) * 5 + j; /* row due at t */
        double r[3] = {gc[0] + lcac_grid_x_ft(k), gc[1] + lcac_grid_y_ft(k), gc[2]}, p[3];
        lcac_mat3_apply(p, at.c_bn, r);
        assert_close(rec.ne[j][0], at.pos_ned_ft[0] + p[0], 1e-12, "north at t + 9");
        assert_close(rec.ne[j][1], at.pos_ned_ft[1] + p[1], 1e-12, "east at t + 9");
    }
    rec.n = 0;
    lcac_visual_grid g;
    memset(&g, 0, sizeof g);
    lcac_visual_frame_25(&g, t, FROM(&s, state_tick), gc, record, &rec);
    assert_int_equal(rec.n, 25);
    advance(&s, (double)(t + 3 - state_tick) / 150.0, &at);
    for (int k = 0; k < 25; k++) {
        double r[3] = {gc[0] + lcac_grid_x_ft(k), gc[1] + lcac_grid_y_ft(k), gc[2]}, p[3];
        lcac_mat3_apply(p, at.c_bn, r);
        assert_close(rec.ne[k][0], at.pos_ned_ft[0] + p[0], 1e-12, "north at t + 3");
        assert_close(rec.ne[k][1], at.pos_ned_ft[1] + p[1], 1e-12, "east at t + 3");
    }
}

/* At constant acceleration a (no rotation), with the state a frame before,
 * the visual measures where x(t_s) + V tau + a tau^2 / 2 puts each point. */
static void dead_reckoned_positions_accelerating(void **state)
{
    (void)state;
    const lcac_craft_state s = drifting_state();
    const double a_body[3] = {2.5, -0.8, 0.3}; /* ft/s^2, body axes (no rotation: fixed) */
    lcac_craft_state before = s;
    for (int i = 0; i < 3; i++)
        before.vel_body_fps[i] = s.vel_body_fps[i] - a_body[i] * 5.0 / 150.0;
    const lcac_visual_source src = {&s, 40, &before, 35};
    double a_ned[3], v_ned[3];
    lcac_mat3_apply(a_ned, s.c_bn, a_body);
    lcac_mat3_apply(v_ned, s.c_bn, s.vel_body_fps);
    recorder rec = {0};
    lcac_visual_points v;
    lcac_visual_points_init(&v);
    lcac_visual_frame(&v, 42, &src, gc, record, &rec);
    const double tau = (42.0 + 9.0 - 40.0) / 150.0;
    for (int j = 0; j < 5; j++) {
        const int k = 2 * (int)((42 / 3) % 3) * 5 + j;
        double r[3] = {gc[0] + lcac_grid_x_ft(k), gc[1] + lcac_grid_y_ft(k), gc[2]}, p[3];
        lcac_mat3_apply(p, s.c_bn, r);
        for (int i = 0; i < 2; i++)
            assert_close(rec.ne[j][i],
                         s.pos_ned_ft[i] + p[i] + v_ned[i] * tau + 0.5 * a_ned[i] * tau * tau,
                         1e-12, "x + V tau + a tau^2 / 2");
    }
    /* no earlier state: no acceleration */
    rec.n = 0;
    lcac_visual_frame(&v, 45, FROM(&s, 45), gc, record, &rec);
    assert_int_equal(rec.n, 5);
}

/* At rest, under any heading and tilt of the ground, the weighting is exact. */
static void exact_on_a_plane(void **state)
{
    (void)state;
    for (double heading = 0.0; heading < 6.3; heading += 0.7) {
        const lcac_craft_state s = level_state(100.0, heading);
        lcac_visual_points v;
        lcac_visual_points_init(&v);
        lcac_visual_frame(&v, 0, FROM(&s, 0), gc, analytic, &tilted);
        double fed[25], direct[25];
        lcac_terrain_feedback(&v, 0, &s, gc, fed);
        lcac_visual_all_points(&s, gc, analytic, &tilted, direct);
        for (int k = 0; k < 25; k++)
            assert_close(fed[k], direct[k], 1e-12, "feedback on a plane");
    }
}

/*
 * Given measurements where the dead reckoning from state(T) puts them, the
 * weighting is exact on a plane for ANY motion - rates included - in both
 * cases: only the latest measurement (it is placed in the body plane), and
 * the latest with its previous (interpolated in time).
 */
static void exact_on_a_plane_for_any_motion(void **state)
{
    (void)state;
    lcac_craft_state s = drifting_state();
    lcac_vec3_set(s.rate_body_rps, 0.04, -0.03, 0.15);
    const long long T = 300;
    double direct[25], fed[25];
    lcac_visual_all_points(&s, gc, analytic, &tilted, direct);
    for (long long age = -9; age <= 9; age += 3) { /* the latest alone */
        lcac_visual_points v;
        lcac_visual_frame_all(&v, T - 9 - age, FROM(&s, T), gc, analytic, &tilted);
        lcac_terrain_feedback(&v, T, &s, gc, fed);
        for (int k = 0; k < 25; k++)
            assert_close(fed[k], direct[k], 1e-9, "latest measurements placed in the body plane");
    }
    lcac_visual_points v; /* every row measured twice, T between the two for each */
    lcac_visual_frame_all(&v, T - 18, FROM(&s, T), gc, analytic, &tilted);
    for (long long t = T - 15; t <= T - 9; t += 3)
        lcac_visual_frame(&v, t, FROM(&s, T), gc, analytic, &tilted);
    for (int i = 0; i < LCAC_VISUAL_POINTS; i++)
        assert_int_equal(v.prev_tick[i], T - 18);
    lcac_terrain_feedback(&v, T, &s, gc, fed);
    for (int k = 0; k < 25; k++)
        assert_close(fed[k], direct[k], 1e-9, "measurements interpolated in time");
    lcac_visual_grid g;
    memset(&g, 0, sizeof g);
    lcac_visual_frame_25(&g, T - 5, FROM(&s, T), gc, analytic, &tilted);
    lcac_visual_frame_25(&g, T - 2, FROM(&s, T), gc, analytic, &tilted);
    lcac_terrain_feedback_25(&g, T, &s, gc, fed);
    for (int k = 0; k < 25; k++)
        assert_close(fed[k], direct[k], 1e-9, "all 25 interpolated in time");
}

/*
 * The whole schedule on a tilted plane: a tilted craft drifting at
 * constant velocity (60 ft/s, sideslip, climb) at any heading; the visual
 * measures from the state of its frame, overland weights at the frame's
 * state.  Every frame, the first included, equals all 25 measured at the
 * frame's time.
 */
static double plane_run_error(double heading, int all25)
{
    lcac_craft_state s0 = drifting_state();
    double roll, pitch, yaw;
    lcac_state_euler(&s0, &roll, &pitch, &yaw);
    lcac_state_set_euler(&s0, roll, pitch, heading);
    lcac_visual_points v;
    lcac_visual_points_init(&v);
    lcac_visual_grid g;
    memset(&g, 0, sizeof g);
    double worst = 0.0;
    for (long long T = 0; T < 300; T += 5) {
        lcac_craft_state s;
        advance(&s0, (double)T / 150.0, &s);
        /* visual ticks t in [T, T + 5) from state(T), after overland(T); tick 0 before */
        if (T == 0 && all25)
            lcac_visual_frame_25(&g, 0, FROM(&s, 0), gc, analytic, &tilted);
        if (T == 0 && !all25)
            lcac_visual_frame(&v, 0, FROM(&s, 0), gc, analytic, &tilted);
        double fed[25], direct[25];
        if (all25)
            lcac_terrain_feedback_25(&g, T, &s, gc, fed);
        else
            lcac_terrain_feedback(&v, T, &s, gc, fed);
        lcac_visual_all_points(&s, gc, analytic, &tilted, direct);
        for (int k = 0; k < 25; k++)
            worst = fmax(worst, fabs(fed[k] - direct[k]));
        lcac_craft_state before; /* state(T - 5), as lcac-sim gives the visual */
        advance(&s0, (double)(T - 5) / 150.0, &before);
        const lcac_visual_source src = {&s, T, T > 0 ? &before : NULL, T - 5};
        for (long long t = T; t < T + 5; t++)
            if (t % 3 == 0 && t > 0) {
                if (all25)
                    lcac_visual_frame_25(&g, t, &src, gc, analytic, &tilted);
                else
                    lcac_visual_frame(&v, t, &src, gc, analytic, &tilted);
            }
    }
    return worst;
}

static void exact_on_a_plane_at_constant_velocity(void **state)
{
    (void)state;
    for (double heading = 0.0; heading < 6.3; heading += 0.9) {
        assert_true(plane_run_error(heading, 0) <= 1e-9);
        assert_true(plane_run_error(heading, 1) <= 1e-9);
    }
}

/*
 * A steady level turn (body velocity u, v and yaw rate r constant, the CG
 * on a circle) over the tilted plane, the visual given state(T) and
 * state(T - 5): the error is the dead reckoning's over the measurement's
 * horizon (at most 13 ticks; a parabola for each point's arc) and the time
 * interpolation's over 9 ticks (a chord), below |grad h| |A| (tau^2 / 2 +
 * dt^2 / 8) with A = r x V_k the point's acceleration: first order in the
 * rate, zero without it.
 */
static void turn_state(double u, double v, double r, double t_s, lcac_craft_state *s)
{
    memset(s, 0, sizeof *s);
    const double psi = r * t_s;
    lcac_state_set_euler(s, 0.0, 0.0, psi);
    s->pos_ned_ft[0] = r == 0.0 ? u * t_s : (u * sin(psi) + v * (cos(psi) - 1.0)) / r;
    s->pos_ned_ft[1] = r == 0.0 ? v * t_s : (u * (1.0 - cos(psi)) + v * sin(psi)) / r;
    lcac_vec3_set(s->vel_body_fps, u, v, 0.0);
    lcac_vec3_set(s->rate_body_rps, 0.0, 0.0, r);
}

static double turn_error(double r)
{
    const double u = 50.0, v = 5.0;
    lcac_visual_points pts;
    lcac_visual_points_init(&pts);
    double worst = 0.0;
    for (long long T = 0; T < 450; T += 5) {
        lcac_craft_state s;
        turn_state(u, v, r, (double)T / 150.0, &s);
        if (T == 0)
            lcac_visual_frame(&pts, 0, FROM(&s, 0), gc, analytic, &tilted);
        double fed[25], direct[25];
        lcac_terrain_feedback(&pts, T, &s, gc, fed);
        lcac_visual_all_points(&s, gc, analytic, &tilted, direct);
        for (int k = 0; T >= 10 && k < 25; k++) /* from frame 10 every point has its previous */
            worst = fmax(worst, fabs(fed[k] - direct[k]));
        lcac_craft_state before; /* state(T - 5), as lcac-sim gives the visual */
        turn_state(u, v, r, (double)(T - 5) / 150.0, &before);
        const lcac_visual_source src = {&s, T, T > 0 ? &before : NULL, T - 5};
        for (long long t = T; t < T + 5; t++)
            if (t > 0 && t % 3 == 0)
                lcac_visual_frame(&pts, t, &src, gc, analytic, &tilted);
    }
    return worst;
}

static void steady_turn_on_a_plane(void **state)
{
    (void)state;
    const double r = 0.1, grad = hypot(0.02, 0.05);
    const double v_max = hypot(50.0, 5.0) + r * hypot(40.0, 20.0);
    const double tau = 13.0 / 150.0, dt = 9.0 / 150.0;
    const double e = turn_error(r), e_half = turn_error(r / 2.0);
    print_message("steady turn %.2f rad/s: max error %.3g ft (at %.2f rad/s: %.3g)\n", r, e,
                  r / 2.0, e_half);
    assert_true(turn_error(0.0) <= 1e-9);
    assert_true(e > 0.0 && e <= grad * r * v_max * (tau * tau / 2.0 + dt * dt / 8.0));
    assert_true(e_half > 0.4 * e && e_half < 0.6 * e); /* first order in the rate */
}

/* Curved along X, at rest: rows 1 and 3 are off by exactly k (dx)^2, dx =
 * 20 ft (the mean of the rows either side), the measured rows exact. */
static void curvature_error_is_the_interpolation_error(void **state)
{
    (void)state;
    const double k = 1e-3;
    const lcac_craft_state s = level_state(0.0, 0.0);
    lcac_visual_points v;
    lcac_visual_points_init(&v);
    lcac_visual_frame(&v, 0, FROM(&s, 0), gc, parabola, &k);
    double fed[25], direct[25];
    lcac_terrain_feedback(&v, 0, &s, gc, fed);
    lcac_visual_all_points(&s, gc, parabola, &k, direct);
    for (int p = 0; p < 25; p++) {
        const int row = p / 5;
        const double expect = (row % 2) ? k * 20.0 * 20.0 : 0.0;
        assert_close(fed[p] - direct[p], expect, 1e-12, "linear interpolation error");
    }
}

/* Curved along X, moving along it at U: each measured point is off by at
 * most the time interpolation's h_tt dt^2 / 8 = k U^2 dt^2 / 4 (dt = 9
 * ticks), rows 1 and 3 by k dx^2 and that. */
static void curvature_in_motion(void **state)
{
    (void)state;
    const double k = 1e-3;
    for (double speed = 10.0; speed <= 90.0; speed += 40.0) {
        const lcac_craft_state start = level_state(-2000.0, 0.0);
        lcac_craft_state s = start;
        s.vel_body_fps[0] = speed;
        lcac_visual_points v;
        lcac_visual_points_init(&v);
        const double dt = 9.0 / 150.0, bound = k * speed * speed * dt * dt / 4.0;
        for (long long T = 0; T < 300; T += 5) {
            s.pos_ned_ft[0] = start.pos_ned_ft[0] + speed * (double)T / 150.0;
            if (T == 0)
                lcac_visual_frame(&v, 0, FROM(&s, 0), gc, parabola, &k);
            double fed[25], direct[25];
            lcac_terrain_feedback(&v, T, &s, gc, fed);
            lcac_visual_all_points(&s, gc, parabola, &k, direct);
            for (int p = 0; T >= 10 && p < 25; p++) {
                const double interp = (p / 5) % 2 ? k * 20.0 * 20.0 : 0.0;
                assert_true(fabs(fed[p] - direct[p] - interp) <= bound + 1e-9);
            }
            for (long long t = T; t < T + 5; t++)
                if (t > 0 && t % 3 == 0)
                    lcac_visual_frame(&v, t, FROM(&s, T), gc, parabola, &k);
        }
    }
}

/*
 * The overland federate holds the points it reads, one TerrainPoints
 * sample a frame (tick ((T - 1) / 3) * 3, tick 0 at T = 0), and takes
 * each point's previous measurement from what it held: that equals the
 * visual's own points, previous measurements included, every frame - so
 * the federation weights exactly what lcac-sim does.
 */
static void received_points_equal_the_visuals(void **state)
{
    (void)state;
    const lcac_craft_state s0 = drifting_state();
    lcac_visual_points vis, published[400], held;
    lcac_visual_points_init(&vis);
    lcac_visual_points_init(&held);
    for (long long t = 0; t < 400; t++) {
        if (t % 3 == 0) {
            lcac_craft_state from;
            advance(&s0, (double)((t / 5) * 5) / 150.0, &from);
            lcac_visual_frame(&vis, t, FROM(&from, (t / 5) * 5), gc, analytic, &tilted);
        }
        published[t] = vis;
    }
    for (long long T = 0; T < 400; T += 5) {
        const long long p = T == 0 ? 0 : ((T - 1) / 3) * 3;
        lcac_visual_points sample;
        memset(&sample, 0xa5, sizeof sample); /* the FOM carries no previous measurement */
        memcpy(sample.alt_ft, published[p].alt_ft, sizeof sample.alt_ft);
        memcpy(sample.tick, published[p].tick, sizeof sample.tick);
        lcac_visual_points_receive(&held, &sample);
        assert_memory_equal(&held, &published[p], sizeof held);
    }
}

/* A RESTORE replays a saved frame later: with every tick moved by the
 * same amount the weighting gives the same heights, bit for bit. */
static void shifted_points_weight_alike(void **state)
{
    (void)state;
    lcac_craft_state s = drifting_state();
    lcac_visual_points v;
    lcac_visual_frame_all(&v, 282, FROM(&s, 280), gc, analytic, &tilted);
    for (long long t = 285; t < 300; t += 3)
        lcac_visual_frame(&v, t, FROM(&s, (t / 5) * 5), gc, analytic, &tilted);
    double before[25], after[25];
    lcac_terrain_feedback(&v, 300, &s, gc, before);
    lcac_visual_points_shift(&v, 4500);
    lcac_terrain_feedback(&v, 4800, &s, gc, after);
    assert_memory_equal(before, after, sizeof before);
}

/* The approximation in motion on a slope is exact at any speed (constant
 * velocity); at rest and on flat ground too. */
static double motion_error_ft(const lcac_analytic_terrain *t, double speed_fps)
{
    const lcac_craft_state s = level_state(0.0, 0.0);
    return lcac_visual_feedback_error(&s, gc, speed_fps, 61, analytic, t).max_ft;
}

static void exact_on_a_slope_at_any_speed(void **state)
{
    (void)state;
    lcac_analytic_terrain flat = {.kind = LCAC_TERRAIN_FLAT};
    lcac_analytic_terrain slope = {.kind = LCAC_TERRAIN_SLOPE, .slope_north = 0.05};
    assert_close(motion_error_ft(&flat, 84.4), 0.0, 0, "flat");
    assert_close(motion_error_ft(&slope, 0.0), 0.0, 1e-12, "at rest");
    assert_true(motion_error_ft(&slope, 16.9) <= 1e-9);
    assert_true(motion_error_ft(&slope, 84.4) <= 1e-9);
}

static double db_alt(const void *ctx, double n, double e)
{
    return lcac_terrain_alt_ft(ctx, n, e);
}

/*
 * The error of the 15-to-25 approximation on each procedural terrain at
 * 10, 30 and 50 knots (20 s straight runs; the beach from the wet sand to
 * its north edge), printed, and bounded at the values measured when this
 * test was written plus 10%: a change to the visual schedule or the
 * weighting that makes the approximation worse fails here.  (The slope is
 * exact now; the rest is rows 1 and 3's interpolation across the 41 ft
 * triangles.)
 */
static void procedural_terrain_errors(void **state)
{
    (void)state;
    static const char *const names[] = {"flat", "slope", "undulation", "beach"};
    /* measured max error, ft, at 10, 30, 50 knots */
    static const double measured[4][3] = {{0.0, 0.0, 0.0},
                                          {0.0, 0.0, 0.0},
                                          {0.3494, 0.3494, 0.3494},
                                          {0.8135, 0.8162, 0.7957}};
    lcac_terrain_types types;
    char err[512];
    assert_int_equal(lcac_load_types(NULL, &types, err, sizeof err), 0);
    for (int i = 0; i < 4; i++) {
        lcac_procedural_params pp;
        lcac_procedural_params_init(&pp);
        pp.size_north_ft = 10000.0;
        pp.size_east_ft = 2000.0;
        pp.grade_north = 0.03;
        pp.grade_east = 0.01;
        lcac_terrain_db db;
        if (lcac_procedural_build(names[i], &pp, &types, &db, err, sizeof err) != 0)
            fail_msg("%s", err);
        const int beach = i == 3;
        const lcac_craft_state s = level_state(beach ? 80.0 : -4900.0, 0.0);
        for (int k = 0; k < 3; k++) {
            const double v = (10.0 + 20.0 * k) * 1.6878098571;
            const int frames = beach ? (int)fmin(600.0, 1250.0 / v * 30.0) : 600;
            const lcac_feedback_error e = lcac_visual_feedback_error(&s, gc, v, frames, db_alt, &db);
            print_message("%-10s %2.0f kn: max %.4f ft, rms %.4f ft\n", names[i], 10.0 + 20.0 * k,
                          e.max_ft, e.rms_ft);
            assert_true(e.max_ft <= 1.1 * measured[i][k] + 1e-9);
            assert_true(e.rms_ft <= e.max_ft);
        }
        lcac_terrain_destroy(&db);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(measuring_schedule),
        cmocka_unit_test(dead_reckoned_positions),
        cmocka_unit_test(dead_reckoned_positions_accelerating),
        cmocka_unit_test(exact_on_a_plane),
        cmocka_unit_test(exact_on_a_plane_for_any_motion),
        cmocka_unit_test(exact_on_a_plane_at_constant_velocity),
        cmocka_unit_test(steady_turn_on_a_plane),
        cmocka_unit_test(curvature_error_is_the_interpolation_error),
        cmocka_unit_test(curvature_in_motion),
        cmocka_unit_test(received_points_equal_the_visuals),
        cmocka_unit_test(shifted_points_weight_alike),
        cmocka_unit_test(exact_on_a_slope_at_any_speed),
        cmocka_unit_test(procedural_terrain_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
