/*
 * visual.c - the visual system's 15 terrain points and the terrain
 * feedback model that turns them into the 25 grid heights (visual.h; the
 * paper, "Elevation Data").
 */
#include "lcac/visual.h"

#include <math.h>

#include "lcac/vec3.h"

/* NED position of grid point k for state s (the cushion's top plane). */
static void grid_point_ned(const lcac_craft_state *s, const double gc_offset_body_ft[3], int k,
                           double out[3])
{
    const double r_body[3] = {gc_offset_body_ft[0] + lcac_grid_x_ft(k),
                              gc_offset_body_ft[1] + lcac_grid_y_ft(k), gc_offset_body_ft[2]};
    double r_ned[3];
    lcac_mat3_apply(r_ned, s->c_bn, r_body);
    lcac_vec3_add(out, s->pos_ned_ft, r_ned);
}

void lcac_visual_points_init(lcac_visual_points *v)
{
    for (int i = 0; i < LCAC_VISUAL_POINTS; i++) {
        v->alt_ft[i] = 0.0;
        v->tick[i] = -1;
    }
}

static void measure_row(lcac_visual_points *v, int m, long long t, const lcac_craft_state *s,
                        const double gc_offset_body_ft[3], lcac_terrain_alt_fn ground,
                        const void *ctx)
{
    const int row = lcac_visual_grid_row(m);
    for (int j = 0; j < LCAC_GRID_COLS; j++) {
        double p[3];
        grid_point_ned(s, gc_offset_body_ft, row * LCAC_GRID_COLS + j, p);
        v->alt_ft[m * LCAC_GRID_COLS + j] = ground(ctx, p[0], p[1]);
        v->tick[m * LCAC_GRID_COLS + j] = t;
    }
}

void lcac_visual_frame_all(lcac_visual_points *v, long long t, const lcac_craft_state *s,
                           const double gc_offset_body_ft[3], lcac_terrain_alt_fn ground,
                           const void *ctx)
{
    for (int m = 0; m < LCAC_VISUAL_ROWS; m++)
        measure_row(v, m, t, s, gc_offset_body_ft, ground, ctx);
}

/* Visual frames are 3 ticks apart: frame t / 3 measures row (t / 3) mod 3. */
void lcac_visual_frame(lcac_visual_points *v, long long t, const lcac_craft_state *s,
                       const double gc_offset_body_ft[3], lcac_terrain_alt_fn ground,
                       const void *ctx)
{
    if (t == 0) {
        lcac_visual_frame_all(v, t, s, gc_offset_body_ft, ground, ctx);
        return;
    }
    measure_row(v, (int)((t / 3) % LCAC_VISUAL_ROWS), t, s, gc_offset_body_ft, ground, ctx);
}

void lcac_terrain_feedback(const lcac_visual_points *v, double alt_ft[LCAC_GRID_POINTS])
{
    for (int m = 0; m < LCAC_VISUAL_ROWS; m++)
        for (int j = 0; j < LCAC_GRID_COLS; j++)
            alt_ft[lcac_visual_grid_row(m) * LCAC_GRID_COLS + j] = v->alt_ft[m * LCAC_GRID_COLS + j];
    /* rows 1 and 3: halfway between the measured rows either side */
    for (int row = 1; row < LCAC_GRID_ROWS; row += 2)
        for (int j = 0; j < LCAC_GRID_COLS; j++)
            alt_ft[row * LCAC_GRID_COLS + j] = 0.5 * (alt_ft[(row - 1) * LCAC_GRID_COLS + j] +
                                                      alt_ft[(row + 1) * LCAC_GRID_COLS + j]);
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
    lcac_visual_points v;
    lcac_visual_points_init(&v);
    lcac_visual_frame(&v, 0, &s, gc_offset_body_ft, ground, ctx);
    double sum_sq = 0.0;
    for (long long T = 0; T < 5LL * frames; T += 5) {
        const double dist = speed_fps * (double)T / 150.0;
        s.pos_ned_ft[0] = start->pos_ned_ft[0] + dir[0] * dist;
        s.pos_ned_ft[1] = start->pos_ned_ft[1] + dir[1] * dist;
        double fed[LCAC_GRID_POINTS], direct[LCAC_GRID_POINTS];
        lcac_terrain_feedback(&v, fed);
        lcac_visual_all_points(&s, gc_offset_body_ft, ground, ctx, direct);
        for (int k = 0; k < LCAC_GRID_POINTS; k++) {
            const double d = fabs(fed[k] - direct[k]);
            e.max_ft = d > e.max_ft ? d : e.max_ft;
            sum_sq += d * d;
            e.samples++;
        }
        for (long long t = T; t < T + 5; t++)
            if (t % 3 == 0 && t > 0)
                lcac_visual_frame(&v, t, &s, gc_offset_body_ft, ground, ctx);
    }
    e.rms_ft = e.samples ? sqrt(sum_sq / (double)e.samples) : 0.0;
    return e;
}
