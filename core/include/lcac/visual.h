/*
 * visual.h - the visual system's terrain feedback (the paper, "Elevation
 * Data"): "the visual system computes 5 new elevation points under the
 * craft 50 times per second ... at 15 craft points and sends the data to a
 * terrain feedback model which uses the points to determine the other
 * craft points' height of terrain through a weighting function".
 *
 * The 15 measured points are grid rows 0 (bow), 2 (middle) and 4 (stern),
 * five columns each.  Each 50 Hz visual frame t measures one row, row
 * (t / 3) mod 3 in the order bow, middle, stern, so each point is refreshed
 * every third frame; at tick 0 all three rows are measured.  Each point is
 * stamped with the tick it was measured at.
 *
 * The terrain feedback model (lcac_terrain_feedback, run in the overland
 * federate's input stage) fills the 25 grid heights: measured rows as
 * measured, rows 1 and 3 each the mean of the measured rows either side
 * (weights 1/2, 1/2: linear interpolation along the body X axis, exact on
 * any terrain that is planar along each column).
 */
#ifndef LCAC_VISUAL_H
#define LCAC_VISUAL_H

#include "lcac/geometry.h"
#include "lcac/state.h"
#include "lcac/trim.h"

enum { LCAC_VISUAL_POINTS = 15, LCAC_VISUAL_ROWS = 3, LCAC_VISUAL_PER_FRAME = 5 };

typedef struct lcac_visual_points {
    double alt_ft[LCAC_VISUAL_POINTS];   /* row-major: measured row m, column j at 5 m + j */
    long long tick[LCAC_VISUAL_POINTS];  /* when each was measured; -1 never */
} lcac_visual_points;

/* Grid row (0, 2 or 4) of measured row m (0, 1, 2). */
static inline int lcac_visual_grid_row(int m)
{
    return 2 * m;
}

/* Mark every point unmeasured. */
void lcac_visual_points_init(lcac_visual_points *v);

/*
 * One visual frame at tick t from state s (the latest with tick <= t):
 * measures the row due at t (all rows at t = 0) with ground(ctx, n, e).
 * Points not due keep their value and tick.
 */
void lcac_visual_frame(lcac_visual_points *v, long long t, const lcac_craft_state *s,
                       const double gc_offset_body_ft[3], lcac_terrain_alt_fn ground,
                       const void *ctx);

/* The first frame of a run (t = 0, or a reset's tick): every row measured
 * at t from s, so no point holds an older value. */
void lcac_visual_frame_all(lcac_visual_points *v, long long t, const lcac_craft_state *s,
                           const double gc_offset_body_ft[3], lcac_terrain_alt_fn ground,
                           const void *ctx);

/* The 25 grid heights from the 15 points (the weighting above). */
void lcac_terrain_feedback(const lcac_visual_points *v, double alt_ft[LCAC_GRID_POINTS]);

/* All 25 directly from state s: the reference the approximation is measured against. */
void lcac_visual_all_points(const lcac_craft_state *s, const double gc_offset_body_ft[3],
                            lcac_terrain_alt_fn ground, const void *ctx,
                            double alt_ft[LCAC_GRID_POINTS]);

/* The feedback model's error against all 25 measured, for a craft running
 * straight and level from *start at speed_fps along its heading for
 * frames 30 Hz frames on the federation's schedule (the overland frame T
 * reads the points measured at ticks < T from the states of earlier
 * frames).  Largest and RMS |fed - direct| over every point and frame. */
typedef struct lcac_feedback_error {
    double max_ft, rms_ft;
    long samples;
} lcac_feedback_error;

lcac_feedback_error lcac_visual_feedback_error(const lcac_craft_state *start,
                                               const double gc_offset_body_ft[3],
                                               double speed_fps, int frames,
                                               lcac_terrain_alt_fn ground, const void *ctx);

#endif
