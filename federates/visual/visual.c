/*
 * visual.c - the visual federate (visual.h): the 15 terrain points at 50 Hz.
 *
 * The paper's visual system "computes 5 new elevation points under the
 * craft 50 times per second" (section "Elevation Data"); the terrain
 * feedback model that weights them into the overland model's 25 grid
 * heights runs in the overland federate's input stage, not here.
 *
 * Data flow, per visual frame t = 0, 3, 6, ... (t < 5 * frames):
 *   CraftState(T), T = floor(t / 5) * 5   the latest state with tick <= t,
 *   and CraftState(T - 5)                 and the one before (not before the
 *                                         run's origin)
 *   lcac_visual_frame(points, t, states)  the row due at t (all at t = 0),
 *                                         each point where it will be at t + 9
 *   TerrainPoints(t)                      the 15 altitudes and their ticks
 * which is lcac-sim's visual_step with the same inputs, so a lockstep run
 * publishes the points lcac-sim's overland step reads, bit for bit.
 */
#include "visual.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fed_batch.h"
#include "fed_frames.h"
#include "fed_fom.h"
#include "fed_input.h"
#include "fed_rejoin.h"
#include "fed_run.h"
#include "fed_world.h"
#include "fom.h"
#include "ground.h"
#include "lcac/visual.h"
#include "world.h"

/* One craft of the set: its 15 points, each with its tick (its GC offset
 * is the world's, fed_world.h), and after a RESTORE the state a frame
 * before the restore's, from the save (for the points' acceleration). */
typedef struct visual_craft {
    lcac_visual_points points;
    lcac_craft_state restored_before;
    long long restored_before_tick; /* LLONG_MIN: none */
    int restored_has_before;
} visual_craft;

typedef struct visual_fed {
    lcac_fed_options opt;      /* the caller's, with this database's terrain hash */
    lcac_fed_world w;          /* the craft, the scenario's ground, the state and weight inputs */
    lcac_fed *fed;
    dds_entity_t points_wr;
    visual_craft *crafts;      /* opt.craft_count, allocated once */
    lcac_fed_batch batch;      /* many craft: a frame's points in few packets (fed_batch.h) */
    int ncraft;
} visual_fed;

/* ---- set-up ---------------------------------------------------------------- */

static int open_io(void *ctx, char *err, size_t err_size)
{
    visual_fed *v = ctx;
    for (int k = 0; k < v->ncraft; k++) { /* no points, no RESTORE's state before yet */
        lcac_visual_points_init(&v->crafts[k].points);
        v->crafts[k].restored_before_tick = LLONG_MIN;
    }
    lcac_fed_batch_init(&v->batch, v->w.state_in.reader, v->ncraft);
    lcac_fed_batch_writers(&v->batch, 1);
    v->points_wr = lcac_fed_open_writer(v->fed, &lcac_fom_TerrainPoints_desc,
                                        LCAC_TOPIC_TERRAIN_POINTS, "lcac::points_50hz", err,
                                        err_size);
    lcac_fed_batch_writers(&v->batch, 0);
    return v->points_wr < 0 ? -1 : 0;
}

/* ---- the loop -------------------------------------------------------------- */

static int publish_points(visual_fed *v, int k, long long t, char *err, size_t err_size)
{
    const lcac_visual_points *p = &v->crafts[k].points;
    lcac_fom_TerrainPoints msg;
    memset(&msg, 0, sizeof msg);
    msg.craft_id = v->opt.craft_id + k;
    msg.tick = t;
    memcpy(msg.alt_ft, p->alt_ft, sizeof msg.alt_ft);
    for (int i = 0; i < LCAC_VISUAL_POINTS; i++)
        msg.point_tick[i] = p->tick[i];
    const dds_return_t rc = dds_write(v->points_wr, &msg);
    if (rc != DDS_RETCODE_OK) {
        snprintf(err, err_size, "tick %lld: writing %s: %s", t, LCAC_TOPIC_TERRAIN_POINTS,
                 dds_strretcode(rc));
        return -1;
    }
    return 0;
}

/* The state a frame before state(tick) of craft k, which the dead
 * reckoning takes the points' acceleration from (visual.h): none before
 * the run's origin, the saved one at a RESTORE's first frame, else the
 * one the ring holds (lockstep: always; real time: when it came).  1 when
 * *out holds it. */
static int state_before(const visual_fed *v, int k, long long tick, lcac_craft_state *out)
{
    const long long before = tick - LCAC_FRAME_TICKS;
    const visual_craft *c = &v->crafts[k];
    if (before == c->restored_before_tick) {
        *out = c->restored_before;
        return c->restored_has_before;
    }
    if (before < v->w.run.origin)
        return 0;
    const lcac_fom_CraftState *p = lcac_fed_input_get_k(&v->w.state_in, k, before);
    if (!p)
        return 0;
    lcac_fed_state_from_fom(p, out);
    return 1;
}

/* Visual frame t of craft k: state(floor(t/5)*5) and the one before, the
 * row due (every row at the run's first frame, the origin), TerrainPoints(t). */
static int visual_craft_frame(void *ctx, int k, long long t, double budget_end_s, char *err,
                              size_t err_size)
{
    visual_fed *v = ctx;
    const int first = t == v->w.run.origin;
    const long long T = (t / LCAC_FRAME_TICKS) * LCAC_FRAME_TICKS;
    visual_craft *c = &v->crafts[k];
    const lcac_fom_CraftState *m =
        lcac_fed_world_state(&v->w, &v->opt, k, T, t, budget_end_s, err, err_size);
    if (!m)
        return -1;
    lcac_craft_state s, before;
    lcac_fed_state_from_fom(m, &s);
    const int has_before = state_before(v, k, (long long)m->tick, &before);
    const lcac_visual_source src = {&s, (long long)m->tick, has_before ? &before : NULL,
                                    (long long)m->tick - LCAC_FRAME_TICKS};
    if (first)
        lcac_visual_frame_all(&c->points, t, &src, v->w.gc_offset_body_ft[k], lcac_ground_alt_ft,
                              &v->w.ground);
    else
        lcac_visual_frame(&c->points, t, &src, v->w.gc_offset_body_ft[k], lcac_ground_alt_ft,
                          &v->w.ground);
    return publish_points(v, k, t, err, err_size);
}

/* RESET: the points start afresh, as at the run's first frame. */
static void visual_reset(void *ctx, long long t)
{
    visual_fed *v = ctx;
    (void)t;
    for (int k = 0; k < v->ncraft; k++)
        lcac_visual_points_init(&v->crafts[k].points);
}

static void visual_report(void *ctx, int last)
{
    visual_fed *v = ctx;
    if (!last)
        lcac_fed_world_report(&v->w, v->fed);
}

/* SAVE before visual tick tick: every craft's 15 points and when each was
 * measured, and the state a frame before tick's (whether there is one,
 * then the state), in craft order. */
static int save_state(void *ctx, FILE *f, long long tick)
{
    visual_fed *v = ctx;
    for (int k = 0; k < v->ncraft; k++) {
        lcac_craft_state before;
        memset(&before, 0, sizeof before);
        const int32_t has_before =
            state_before(v, k, tick / LCAC_FRAME_TICKS * LCAC_FRAME_TICKS, &before);
        if (lcac_fed_save_put(f, &v->crafts[k].points, sizeof v->crafts[k].points) != 0 ||
            lcac_fed_save_put(f, &has_before, sizeof has_before) != 0 ||
            lcac_fed_save_put(f, &before, sizeof before) != 0)
            return -1;
    }
    return 0;
}

/* RESTORE: the points, their ticks moved by the restore's shift so that
 * each point's age is what it was at the save, and the state before the
 * save's for the restore's first frame. */
static int restore_state(void *ctx, FILE *f, long long from_tick, long long at_tick)
{
    visual_fed *v = ctx;
    for (int k = 0; k < v->ncraft; k++) {
        visual_craft *c = &v->crafts[k];
        int32_t has_before;
        if (lcac_fed_save_get(f, &c->points, sizeof c->points) != 0 ||
            lcac_fed_save_get(f, &has_before, sizeof has_before) != 0 ||
            lcac_fed_save_get(f, &c->restored_before, sizeof c->restored_before) != 0)
            return -1;
        lcac_visual_points_shift(&c->points, at_tick - from_tick);
        c->restored_has_before = has_before != 0;
        c->restored_before_tick = at_tick / LCAC_FRAME_TICKS * LCAC_FRAME_TICKS - LCAC_FRAME_TICKS;
    }
    return 0;
}

static const lcac_fed_run_hooks visual_hooks = {save_state, restore_state};

/* overland's frame T reads the points of tick ((T - 1) / 3) * 3 (T = 0:
 * tick 0): done K (its status says 0 before its frame 0 as after), it
 * needs the points of ((K + 4) / 3) * 3 next.  The recorder's rows are
 * not made of points: its status says nothing of them. */
static long long overland_needs(long long done)
{
    return done <= 0 ? 0 : (done + LCAC_FRAME_TICKS - 1) / LCAC_VISUAL_TICKS * LCAC_VISUAL_TICKS;
}

static const lcac_fed_rejoin_reader visual_readers[] = {{"overland", overland_needs}};

/* The points as the previous incarnation held them before visual tick S:
 * each point was last measured in one of the three frames before S (a row
 * a frame, every third frame), or at the run's fresh start when that is
 * nearer, so running those frames again from their states (motion's
 * history) gives them bit for bit; nothing is published. */
static int rebuild_points(visual_fed *v, const lcac_fed_rejoin_place *p, char *err,
                          size_t err_size)
{
    visual_craft *c = &v->crafts[0]; /* --rejoin runs one craft (fed.c) */
    lcac_visual_points_init(&c->points);
    long long t = p->tick - LCAC_VISUAL_ROWS * LCAC_VISUAL_TICKS;
    if (t < p->fresh + LCAC_FRAME_TICKS && p->fresh_is_restore) {
        /* a point measured before the RESTORE's first three frames came from its
         * save, and so did the state before its first frame */
        snprintf(err, err_size, "rejoin at tick %lld: the points measured before the RESTORE "
                 "at tick %lld, or the state before it, are in its save, not rebuilt", p->tick,
                 p->fresh);
        return -1;
    }
    if (t < p->fresh)
        t = p->fresh; /* every row measured afresh there (a RESET, or the start) */
    for (; t < p->tick; t += LCAC_VISUAL_TICKS) {
        const long long T = t / LCAC_FRAME_TICKS * LCAC_FRAME_TICKS;
        const lcac_fom_CraftState *m = lcac_fed_input_wait(&v->w.state_in, T, v->opt.timeout_s);
        if (!m) {
            snprintf(err, err_size, "rejoin at tick %lld: state(%lld) not in motion's history "
                     "within %.1f s", p->tick, T, v->opt.timeout_s);
            return -1;
        }
        lcac_craft_state s, before;
        lcac_fed_state_from_fom(m, &s);
        const lcac_fom_CraftState *b = NULL;
        if (T - LCAC_FRAME_TICKS >= p->fresh) { /* the state before, as the run had it */
            b = lcac_fed_input_wait(&v->w.state_in, T - LCAC_FRAME_TICKS, v->opt.timeout_s);
            if (!b) {
                snprintf(err, err_size, "rejoin at tick %lld: state(%lld) not in motion's "
                         "history within %.1f s", p->tick, T - LCAC_FRAME_TICKS,
                         v->opt.timeout_s);
                return -1;
            }
            lcac_fed_state_from_fom(b, &before);
        }
        const lcac_visual_source src = {&s, T, b ? &before : NULL, T - LCAC_FRAME_TICKS};
        if (t == p->fresh)
            lcac_visual_frame_all(&c->points, t, &src, v->w.gc_offset_body_ft[0],
                                  lcac_ground_alt_ft, &v->w.ground);
        else
            lcac_visual_frame(&c->points, t, &src, v->w.gc_offset_body_ft[0], lcac_ground_alt_ft,
                              &v->w.ground);
    }
    return 0;
}

/* --rejoin: the place in the run (fed_rejoin.h) and the points rebuilt. */
static int rejoin(void *ctx, lcac_fed_run *run, long long *first, char *err, size_t err_size)
{
    visual_fed *v = ctx;
    lcac_fed_rejoin_place place;
    if (lcac_fed_rejoin_start(run, v->fed, LCAC_FRAME_TICKS * v->w.world.frames,
                              visual_readers, sizeof visual_readers / sizeof visual_readers[0],
                              v->opt.timeout_s, &place, err, err_size) != 0)
        return -1;
    if (rebuild_points(v, &place, err, err_size) != 0)
        return -1;
    lcac_fed_set_state(v->fed, lcac_fom_RUNNING, place.tick - LCAC_VISUAL_TICKS);
    lcac_fed_log(v->fed, "rejoined at tick %lld: the 15 points rebuilt from the frames since tick "
                 "%lld", place.tick,
                 place.tick - LCAC_VISUAL_ROWS * LCAC_VISUAL_TICKS > place.fresh
                     ? place.tick - LCAC_VISUAL_ROWS * LCAC_VISUAL_TICKS
                     : place.fresh);
    *first = place.tick;
    return 0;
}

/* Visual's part of the frame loop (fed_frames.h): visual ticks t = 0, 3,
 * 6, ... below the run's end (fed_run.h); a reset's tick is one of them,
 * and starts the points afresh. */
static void visual_frames(void *ctx, lcac_fed_frames *fr)
{
    visual_fed *v = ctx;
    fr->period_ticks = LCAC_VISUAL_TICKS;
    fr->budget = LCAC_FED_BUDGET_VISUAL;
    fr->batch = &v->batch;
    fr->reset = visual_reset;
    fr->craft = visual_craft_frame;
    fr->report = visual_report;
    fr->ack[fr->nack++] = v->points_wr;
}

int lcac_visual_federate(const lcac_fed_options *o, char *err, size_t err_size)
{
    visual_fed *v = calloc(1, sizeof *v);
    if (!v) {
        snprintf(err, err_size, "out of memory");
        return -1;
    }
    const lcac_fed_world_life life = {
        .w = &v->w, .opt = &v->opt, .fed = &v->fed, .crafts = (void **)&v->crafts,
        .craft_size = sizeof *v->crafts, .ncraft = &v->ncraft, .open = open_io,
        .rejoin = rejoin, .hooks = &visual_hooks, .frames = visual_frames, .ctx = v};
    const int rc = lcac_fed_world_federate(&life, o, err, err_size);
    free(v);
    return rc;
}
