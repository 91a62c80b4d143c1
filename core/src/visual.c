/*
 * visual.c - the visual system's 15 terrain points and the terrain
 * feedback model that turns them into the 25 grid heights (visual.h, where
 * the equations are; the paper, "Elevation Data").
 */
#include "lcac/visual.h"

#include <math.h>

#include "lcac/vec3.h"

/* Grid point k from the CG, body axes (the cushion's top plane). */
static void grid_point_body(const double gc_offset_body_ft[3], int k, double r[3])
{
    r[0] = gc_offset_body_ft[0] + lcac_grid_x_ft(k);
    r[1] = gc_offset_body_ft[1] + lcac_grid_y_ft(k);
    r[2] = gc_offset_body_ft[2];
}

/* NED position of grid point k for state s as it is. */
static void grid_point_ned(const lcac_craft_state *s, const double gc_offset_body_ft[3], int k,
                           double out[3])
{
    double r_body[3], r_ned[3];
    grid_point_body(gc_offset_body_ft, k, r_body);
    lcac_mat3_apply(r_ned, s->c_bn, r_body);
    lcac_vec3_add(out, s->pos_ned_ft, r_ned);
}

/* NED velocity of the body point r (from the CG): C (v + omega x r). */
static void point_velocity_ned(const lcac_craft_state *s, const double r[3], double out[3])
{
    double w_r[3], v_body[3];
    lcac_vec3_cross(w_r, s->rate_body_rps, r);
    lcac_vec3_add(v_body, s->vel_body_fps, w_r);
    lcac_mat3_apply(out, s->c_bn, v_body);
}

static double ticks_s(long long ticks)
{
    return (double)ticks / LCAC_VISUAL_TICKS_PER_S;
}

/* p_k of visual.h: grid point k at tick t, dead-reckoned from src. */
static void grid_point_ned_at(const lcac_visual_source *src, long long t,
                              const double gc_offset_body_ft[3], int k, double out[3])
{
    const lcac_craft_state *s = src->state;
    double r_body[3], r_ned[3], v_ned[3], a_ned[3] = {0.0, 0.0, 0.0};
    grid_point_body(gc_offset_body_ft, k, r_body);
    lcac_mat3_apply(r_ned, s->c_bn, r_body);
    point_velocity_ned(s, r_body, v_ned);
    if (src->prev && src->prev_tick < src->tick) {
        double v_prev[3];
        point_velocity_ned(src->prev, r_body, v_prev);
        const double dt_s = ticks_s(src->tick - src->prev_tick);
        for (int i = 0; i < 3; i++)
            a_ned[i] = (v_ned[i] - v_prev[i]) / dt_s;
    }
    const double tau_s = ticks_s(t - src->tick);
    for (int i = 0; i < 3; i++)
        out[i] = s->pos_ned_ft[i] + r_ned[i] + tau_s * v_ned[i] + 0.5 * tau_s * tau_s * a_ned[i];
}

void lcac_visual_points_init(lcac_visual_points *v)
{
    for (int i = 0; i < LCAC_VISUAL_POINTS; i++) {
        v->alt_ft[i] = 0.0;
        v->tick[i] = -1;
        v->prev_alt_ft[i] = 0.0;
        v->prev_tick[i] = -1;
    }
}

static void measure_row(lcac_visual_points *v, int m, long long t, const lcac_visual_source *src,
                        const double gc_offset_body_ft[3], lcac_terrain_alt_fn ground,
                        const void *ctx)
{
    const int row = lcac_visual_grid_row(m);
    for (int j = 0; j < LCAC_GRID_COLS; j++) {
        const int i = m * LCAC_GRID_COLS + j;
        double p[3];
        grid_point_ned_at(src, t + LCAC_VISUAL_LEAD_TICKS, gc_offset_body_ft,
                          row * LCAC_GRID_COLS + j, p);
        v->prev_alt_ft[i] = v->alt_ft[i];
        v->prev_tick[i] = v->tick[i];
        v->alt_ft[i] = ground(ctx, p[0], p[1]);
        v->tick[i] = t;
    }
}

void lcac_visual_frame_all(lcac_visual_points *v, long long t, const lcac_visual_source *src,
                           const double gc_offset_body_ft[3], lcac_terrain_alt_fn ground,
                           const void *ctx)
{
    lcac_visual_points_init(v);
    for (int m = 0; m < LCAC_VISUAL_ROWS; m++)
        measure_row(v, m, t, src, gc_offset_body_ft, ground, ctx);
}

/* Visual frames are 3 ticks apart: frame t / 3 measures row (t / 3) mod 3. */
void lcac_visual_frame(lcac_visual_points *v, long long t, const lcac_visual_source *src,
                       const double gc_offset_body_ft[3], lcac_terrain_alt_fn ground,
                       const void *ctx)
{
    if (t == 0) {
        lcac_visual_frame_all(v, t, src, gc_offset_body_ft, ground, ctx);
        return;
    }
    measure_row(v, (int)((t / 3) % LCAC_VISUAL_ROWS), t, src, gc_offset_body_ft, ground, ctx);
}

void lcac_visual_points_receive(lcac_visual_points *held, const lcac_visual_points *latest)
{
    for (int i = 0; i < LCAC_VISUAL_POINTS; i++)
        if (latest->tick[i] > held->tick[i]) {
            held->prev_alt_ft[i] = held->alt_ft[i];
            held->prev_tick[i] = held->tick[i];
            held->alt_ft[i] = latest->alt_ft[i];
            held->tick[i] = latest->tick[i];
        }
}

void lcac_visual_points_shift(lcac_visual_points *v, long long dt_ticks)
{
    for (int i = 0; i < LCAC_VISUAL_POINTS; i++) {
        if (v->tick[i] >= 0)
            v->tick[i] += dt_ticks;
        if (v->prev_tick[i] >= 0)
            v->prev_tick[i] += dt_ticks;
    }
}

void lcac_visual_frame_25(lcac_visual_grid *g, long long t, const lcac_visual_source *src,
                          const double gc_offset_body_ft[3], lcac_terrain_alt_fn ground,
                          const void *ctx)
{
    for (int k = 0; k < LCAC_GRID_POINTS; k++) {
        double p[3];
        grid_point_ned_at(src, t + LCAC_VISUAL_LEAD_TICKS_25, gc_offset_body_ft, k, p);
        g->prev_alt_ft[k] = g->alt_ft[k];
        g->alt_ft[k] = ground(ctx, p[0], p[1]);
    }
    g->prev_tick = t == 0 ? -1 : g->tick;
    g->tick = t;
}

/* ---- the weighting (visual.h) ---------------------------------------------- */

/* Measured rows as the weighting sees them: row m is grid row grid_row[m]
 * (bow first), its column j at index LCAC_GRID_COLS m + j of the arrays. */
typedef struct measured_rows {
    int n;                        /* 3 (the 15 points) or 5 (all 25) */
    const int *grid_row;
    int lead_ticks;               /* L: a point measured at t is the ground at t + L */
    const double *alt_ft, *prev_alt_ft;
    const long long *tick, *prev_tick;
} measured_rows;

/* (X, Y) of visual.h: where the measurement of grid point k for a tick
 * age_s before the frame lies in the frame's body plane. */
static void measured_position(const lcac_craft_state *s, const double gc_offset_body_ft[3], int k,
                              double age_s, double *x, double *y)
{
    double r[3], v_ned[3];
    grid_point_body(gc_offset_body_ft, k, r);
    point_velocity_ned(s, r, v_ned);
    const double(*c)[3] = s->c_bn;
    const double det = c[0][0] * c[1][1] - c[0][1] * c[1][0];
    double dx = 0.0, dy = 0.0;
    if (fabs(det) > 1e-6) { /* the body plane not edge-on to the ground */
        const double dn = -age_s * v_ned[0], de = -age_s * v_ned[1];
        dx = (c[1][1] * dn - c[0][1] * de) / det;
        dy = (c[0][0] * de - c[1][0] * dn) / det;
    }
    *x = lcac_grid_x_ft(k) + dx;
    *y = lcac_grid_y_ft(k) + dy;
}

/* Measured point i (grid point k) at the frame's time: its place (x, y)
 * in the frame's body plane and its height (the two cases of visual.h). */
static void point_at_frame(const measured_rows *mr, int i, int k, long long frame_tick,
                           const lcac_craft_state *s, const double gc_offset_body_ft[3],
                           double *x, double *y, double *h)
{
    const long long t = mr->tick[i], tp = mr->prev_tick[i];
    *x = lcac_grid_x_ft(k);
    *y = lcac_grid_y_ft(k);
    *h = mr->alt_ft[i];
    if (t < 0)
        return; /* never measured */
    const long long valid = t + mr->lead_ticks, prev_valid = tp + mr->lead_ticks;
    if (tp >= 0 && tp < t && frame_tick >= prev_valid && frame_tick <= valid) {
        const double w = (double)(frame_tick - prev_valid) / (double)(valid - prev_valid);
        *h = (1.0 - w) * mr->prev_alt_ft[i] + w * mr->alt_ft[i];
        return;
    }
    measured_position(s, gc_offset_body_ft, k, ticks_s(frame_tick - valid), x, y);
}

/* Step 1: along a measured row (x[], y[], h[], Y increasing) at Y = at_y,
 * linear between the bracketing pair (the end pair beyond the ends). */
static void along_row(const double x[LCAC_GRID_COLS], const double y[LCAC_GRID_COLS],
                      const double h[LCAC_GRID_COLS], double at_y, double *x_out, double *h_out)
{
    int c = 0;
    while (c < LCAC_GRID_COLS - 2 && y[c + 1] <= at_y)
        c++;
    const double w = (at_y - y[c]) / (y[c + 1] - y[c]);
    *x_out = (1.0 - w) * x[c] + w * x[c + 1];
    *h_out = (1.0 - w) * h[c] + w * h[c + 1];
}

/* Step 2: along X through n measured rows (x[] decreasing, bow first) at
 * X = at_x, linear between the bracketing pair (the end pair beyond). */
static double along_x(const double x[], const double h[], int n, double at_x)
{
    int m = 0;
    while (m < n - 2 && x[m + 1] >= at_x)
        m++;
    const double w = (at_x - x[m + 1]) / (x[m] - x[m + 1]);
    return w * h[m] + (1.0 - w) * h[m + 1];
}

static void weight_rows(const measured_rows *mr, long long frame_tick, const lcac_craft_state *s,
                        const double gc_offset_body_ft[3], double alt_ft[LCAC_GRID_POINTS])
{
    /* each measured row at each column's Y: X_m(y_j), H_m(y_j) */
    double row_x[LCAC_GRID_COLS][LCAC_GRID_ROWS], row_h[LCAC_GRID_COLS][LCAC_GRID_ROWS];
    for (int m = 0; m < mr->n; m++) {
        double x[LCAC_GRID_COLS], y[LCAC_GRID_COLS], h[LCAC_GRID_COLS];
        for (int c = 0; c < LCAC_GRID_COLS; c++)
            point_at_frame(mr, m * LCAC_GRID_COLS + c, mr->grid_row[m] * LCAC_GRID_COLS + c,
                           frame_tick, s, gc_offset_body_ft, &x[c], &y[c], &h[c]);
        for (int j = 0; j < LCAC_GRID_COLS; j++)
            along_row(x, y, h, lcac_grid_y_ft(j), &row_x[j][m], &row_h[j][m]);
    }
    for (int k = 0; k < LCAC_GRID_POINTS; k++) {
        const int j = k % LCAC_GRID_COLS;
        alt_ft[k] = along_x(row_x[j], row_h[j], mr->n, lcac_grid_x_ft(k));
    }
}

void lcac_terrain_feedback(const lcac_visual_points *v, long long frame_tick,
                           const lcac_craft_state *s, const double gc_offset_body_ft[3],
                           double alt_ft[LCAC_GRID_POINTS])
{
    static const int rows[LCAC_VISUAL_ROWS] = {0, 2, 4};
    const measured_rows mr = {LCAC_VISUAL_ROWS, rows,         LCAC_VISUAL_LEAD_TICKS,
                              v->alt_ft,        v->prev_alt_ft, v->tick,
                              v->prev_tick};
    weight_rows(&mr, frame_tick, s, gc_offset_body_ft, alt_ft);
}

void lcac_terrain_feedback_25(const lcac_visual_grid *g, long long frame_tick,
                              const lcac_craft_state *s, const double gc_offset_body_ft[3],
                              double alt_ft[LCAC_GRID_POINTS])
{
    static const int rows[LCAC_GRID_ROWS] = {0, 1, 2, 3, 4};
    long long ticks[LCAC_GRID_POINTS], prev_ticks[LCAC_GRID_POINTS];
    for (int k = 0; k < LCAC_GRID_POINTS; k++) {
        ticks[k] = g->tick;
        prev_ticks[k] = g->prev_tick;
    }
    const measured_rows mr = {LCAC_GRID_ROWS, rows,     LCAC_VISUAL_LEAD_TICKS_25,
                              g->alt_ft,      g->prev_alt_ft, ticks,
                              prev_ticks};
    weight_rows(&mr, frame_tick, s, gc_offset_body_ft, alt_ft);
}

void lcac_visual_all_points(const lcac_craft_state *s, const double gc_offset_body_ft[3],
                            lcac_terrain_alt_fn ground, const void *ctx,
                            double alt_ft[LCAC_GRID_POINTS])
{
    for (int k = 0; k < LCAC_GRID_POINTS; k++) {
        double p[3];
        grid_point_ned(s, gc_offset_body_ft, k, p);
        alt_ft[k] = ground(ctx, p[0], p[1]);
    }
}

lcac_feedback_error lcac_visual_feedback_error(const lcac_craft_state *start,
                                               const double gc_offset_body_ft[3],
                                               double speed_fps, int frames,
                                               lcac_terrain_alt_fn ground, const void *ctx)
{
    lcac_feedback_error e = {0.0, 0.0, 0};
    lcac_craft_state s = *start;
    const double dir[2] = {s.c_bn[0][0], s.c_bn[1][0]}; /* body X in NED */
    const double vel_ned[3] = {speed_fps * dir[0], speed_fps * dir[1], 0.0};
    lcac_mat3_apply_transpose(s.vel_body_fps, s.c_bn, vel_ned);
    lcac_vec3_set(s.rate_body_rps, 0.0, 0.0, 0.0);
    lcac_visual_points v;
    lcac_visual_points_init(&v);
    const lcac_visual_source at_start = {&s, 0, NULL, 0};
    lcac_visual_frame(&v, 0, &at_start, gc_offset_body_ft, ground, ctx);
    double sum_sq = 0.0;
    for (long long T = 0; T < 5LL * frames; T += 5) {
        const double dist = speed_fps * (double)T / LCAC_VISUAL_TICKS_PER_S;
        s.pos_ned_ft[0] = start->pos_ned_ft[0] + dir[0] * dist;
        s.pos_ned_ft[1] = start->pos_ned_ft[1] + dir[1] * dist;
        double fed[LCAC_GRID_POINTS], direct[LCAC_GRID_POINTS];
        lcac_terrain_feedback(&v, T, &s, gc_offset_body_ft, fed);
        lcac_visual_all_points(&s, gc_offset_body_ft, ground, ctx, direct);
        for (int k = 0; k < LCAC_GRID_POINTS; k++) {
            const double d = fabs(fed[k] - direct[k]);
            e.max_ft = d > e.max_ft ? d : e.max_ft;
            sum_sq += d * d;
            e.samples++;
        }
        const lcac_visual_source from = {&s, T, NULL, 0}; /* constant velocity */
        for (long long t = T; t < T + 5; t++)
            if (t % 3 == 0 && t > 0)
                lcac_visual_frame(&v, t, &from, gc_offset_body_ft, ground, ctx);
    }
    e.rms_ft = e.samples ? sqrt(sum_sq / (double)e.samples) : 0.0;
    return e;
}
