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
 * every third frame, every L = 9 ticks; at tick 0 all three rows are
 * measured.  Each point is stamped with the tick it was measured at, and
 * keeps its previous measurement.  Times are ticks of 1/150 s.
 *
 * Measuring (lcac_visual_frame).  At tick t the visual holds the latest
 * state s, of tick t_s <= t, and the one before, of tick t_p (a frame
 * earlier; none at a run's first frame), and measures grid point k where
 * the point will be at tick t + L, when it is next measured, dead-reckoned
 * with the point's velocity and acceleration:
 *
 *   r_k   = gc + (x_k, y_k, 0)                           body axes, from the CG
 *   V_k   = C (v + omega x r_k)                          NED, of a state
 *   A_k   = (V_k(s) - V_k(s_p)) / ((t_s - t_p)/150)      0 without s_p
 *   tau   = (t + L - t_s)/150
 *   p_k   = x_cg + C r_k + tau V_k(s) + tau^2 A_k / 2
 *   h_k   = ground(p_k north, east)
 *
 * (C body-to-NED, v and omega the state's body velocity and rates; the
 * acceleration because tau is 9 to 13 ticks: without it a craft drifting
 * down a slope at 1 ft/s^2 shook the cushion 2.5 times more than all 25.)
 *
 * The weighting (lcac_terrain_feedback, in the overland federate's input
 * stage, frame T, state(T)).  Each measured point is first brought to the
 * frame's time:
 *
 *   with its previous measurement (h', t'), when t' + L <= T <= t + L
 *   (always, on the federation's schedule, after the run's first frames):
 *     h_k(T) = h' + (h - h') (T - t' - L) / (t - t'), at the grid point
 *     itself: the two measurements are the ground under the point at
 *     t' + L and t + L, and the frame's time lies between them;
 *   otherwise (the first frames, or an input late in real time) the latest
 *   measurement where it lies in the frame's body plane (X, Y, the grid's
 *   plane z = gc_z):
 *     (X, Y) = (x_k, y_k) + M^-1 d,  d = -(T - t - L)/150 [C (v + omega x r_k)]_NE
 *     with M the north and east rows, X and Y columns of C.
 *
 * Then, for grid point (row i, column j) at (x_i, y_j):
 *   1. in each measured row, linearly between the two points whose Y
 *      bracket y_j (the end pair beyond the ends);
 *   2. along X, linearly between the two measured rows whose X bracket x_i
 *      (the end pair beyond the ends).
 * With every point at its grid point (the first case) that is the paper's
 * weighting: the measured rows as measured at the frame's time, rows 1 and
 * 3 the mean of the rows either side (weights 1/2, 1/2).
 *
 * Both cases are exact on any planar terrain (any tilt, heading, sideslip,
 * climb) while the grid point moves at constant velocity (the measuring
 * positions are exact at constant acceleration too); the second is exact
 * on a plane for any velocity and rates whenever the point was measured
 * where the dead reckoning from state(T) at constant velocity puts it.  In a steady turn
 * the error is the dead reckoning's (a parabola for an arc) and the time
 * interpolation's (a chord for an arc).  On curved ground rows 1 and 3 are
 * off by the linear interpolation's k dx^2 (dx = 20 ft) and each measured
 * point by the time interpolation's, at most h_tt (L/150)^2 / 8.
 *
 * The all-25 mode (lcac_visual_frame_25, lcac_terrain_feedback_25): every
 * grid point measured directly at each visual frame, for tick t + 3 (its
 * refresh), brought to frame time the same way (five measured rows).
 */
#ifndef LCAC_VISUAL_H
#define LCAC_VISUAL_H

#include "lcac/geometry.h"
#include "lcac/state.h"
#include "lcac/trim.h"

enum {
    LCAC_VISUAL_POINTS = 15,
    LCAC_VISUAL_ROWS = 3,
    LCAC_VISUAL_PER_FRAME = 5,
    LCAC_VISUAL_TICKS_PER_S = 150, /* logical time: ticks of 1/150 s */
    LCAC_VISUAL_LEAD_TICKS = 9,    /* L: a point is measured for its next refresh (3 frames) */
    LCAC_VISUAL_LEAD_TICKS_25 = 3  /* the all-25 mode's: every frame */
};

typedef struct lcac_visual_points {
    double alt_ft[LCAC_VISUAL_POINTS];       /* row-major: measured row m, column j at 5 m + j */
    long long tick[LCAC_VISUAL_POINTS];      /* when each was measured; -1 never */
    double prev_alt_ft[LCAC_VISUAL_POINTS];  /* each point's measurement before that */
    long long prev_tick[LCAC_VISUAL_POINTS]; /* its tick; -1 none */
} lcac_visual_points;

/* Grid row (0, 2 or 4) of measured row m (0, 1, 2). */
static inline int lcac_visual_grid_row(int m)
{
    return 2 * m;
}

/* Mark every point unmeasured, with no previous measurement. */
void lcac_visual_points_init(lcac_visual_points *v);

/* What the visual dead-reckons from: the latest state it holds (tick <=
 * the visual tick) and the one before it, for the points' acceleration
 * (prev NULL: none, at a run's first frame; then A_k = 0). */
typedef struct lcac_visual_source {
    const lcac_craft_state *state;
    long long tick;
    const lcac_craft_state *prev;
    long long prev_tick;              /* < tick */
} lcac_visual_source;

/*
 * One visual frame at tick t from src (its state the latest with tick <=
 * t): measures the row due at t (all rows at t = 0, as
 * lcac_visual_frame_all) with ground(ctx, n, e), each point where it will
 * be at t + L (the dead reckoning above); the measurement it replaces
 * becomes its previous one.  Points not due keep theirs.
 */
void lcac_visual_frame(lcac_visual_points *v, long long t, const lcac_visual_source *src,
                       const double gc_offset_body_ft[3], lcac_terrain_alt_fn ground,
                       const void *ctx);

/* The first frame of a run (t = 0, or a reset's tick): every row measured
 * at t from src, no point keeping an older or previous value. */
void lcac_visual_frame_all(lcac_visual_points *v, long long t, const lcac_visual_source *src,
                           const double gc_offset_body_ft[3], lcac_terrain_alt_fn ground,
                           const void *ctx);

/*
 * The points as a reader of the published ones holds them (the overland
 * federate: the FOM carries each point's latest value and tick): every
 * point of latest measured after the held one replaces it, the held one
 * becoming its previous measurement; latest's prev_* are not read.  Fed
 * every sample an overland frame reads, held equals the visual's own
 * points, previous measurements included (each measurement lasts 9 ticks
 * and the frames read a sample at most 6 ticks apart).
 */
void lcac_visual_points_receive(lcac_visual_points *held, const lcac_visual_points *latest);

/* Move every tick (measured and previous) by dt_ticks: a RESTORE replaying
 * a saved frame later, each point's age kept. */
void lcac_visual_points_shift(lcac_visual_points *v, long long dt_ticks);

/*
 * The 25 grid heights at frame frame_tick from the 15 points (the
 * weighting above), s the frame's state, gc_offset_body_ft the GC's
 * offset from the CG.  A point never measured (tick -1) counts as its
 * stored altitude at its grid point.  Pure: no allocation, no state kept.
 */
void lcac_terrain_feedback(const lcac_visual_points *v, long long frame_tick,
                           const lcac_craft_state *s, const double gc_offset_body_ft[3],
                           double alt_ft[LCAC_GRID_POINTS]);

/* The all-25 mode's measurements: the latest of all 25 grid points and
 * the one before. */
typedef struct lcac_visual_grid {
    double alt_ft[LCAC_GRID_POINTS];
    long long tick;                        /* -1 never */
    double prev_alt_ft[LCAC_GRID_POINTS];
    long long prev_tick;                   /* -1 none */
} lcac_visual_grid;

/* The all-25 mode's visual frame: all 25 grid points measured at tick t
 * from src, each for tick t + 3, dead-reckoned as lcac_visual_frame does;
 * at t = 0 no previous measurement is kept. */
void lcac_visual_frame_25(lcac_visual_grid *g, long long t, const lcac_visual_source *src,
                          const double gc_offset_body_ft[3], lcac_terrain_alt_fn ground,
                          const void *ctx);

/* The all-25 mode's weighting: the 25 brought to frame frame_tick (state s)
 * as lcac_terrain_feedback brings the 15.  Pure. */
void lcac_terrain_feedback_25(const lcac_visual_grid *g, long long frame_tick,
                              const lcac_craft_state *s, const double gc_offset_body_ft[3],
                              double alt_ft[LCAC_GRID_POINTS]);

/* All 25 directly under state s as it is (no dead reckoning): the
 * reference the approximation is measured against, and the trim's ground. */
void lcac_visual_all_points(const lcac_craft_state *s, const double gc_offset_body_ft[3],
                            lcac_terrain_alt_fn ground, const void *ctx,
                            double alt_ft[LCAC_GRID_POINTS]);

/* The feedback model's error against all 25 measured, for a craft running
 * straight at speed_fps along its heading from *start (its attitude kept,
 * its velocity that of the run, no rates) for frames 30 Hz frames on the
 * federation's schedule (the overland frame T reads the points measured at
 * ticks < T from the states of earlier frames, and state(T)).  Largest and
 * RMS |fed - direct| over every point and frame. */
typedef struct lcac_feedback_error {
    double max_ft, rms_ft;
    long samples;
} lcac_feedback_error;

lcac_feedback_error lcac_visual_feedback_error(const lcac_craft_state *start,
                                               const double gc_offset_body_ft[3],
                                               double speed_fps, int frames,
                                               lcac_terrain_alt_fn ground, const void *ctx);

#endif
