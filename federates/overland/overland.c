/*
 * overland.c - the overland federate (overland.h): the cushion core behind
 * a publish/subscribe adaptor (the design card: "the overland federate
 * wraps the cushion C core").
 *
 * Its place in a frame (federates/README.md, the schedule): from motion's
 * state(T), the visual's terrain points with tick < T, the media of the
 * previous frame and propulsion's fan flow(T) it computes the frame's
 * cushion pressures and the forces and moments about the CG, which motion
 * integrates to state(T + 5); its bag pressure(T) goes to propulsion for
 * the fan flow(T + 5).  The steps, all core calls, are those of lcac-sim's
 * frame (core/sim/sim.c):
 *   1. media(T - 5) reporting water stops the run (the overwater model is
 *      outside this project): OverlandForces(T) with status -10, and so does the
 *      footprint at the terrain database's edge, with status -11;
 *   2. the 15 points -> the 25 grid heights at state(T)'s time
 *      (lcac_terrain_feedback, the paper's terrain feedback model,
 *      "Elevation Data"), each point with the previous measurement this
 *      federate received of it (lcac_visual_points_receive);
 *   3. lcac_cushion_step with friction and features from the media, the
 *      fan flow and the mass properties; its memory (pressures, terrain
 *      and deflection history) starts from the initial conditions' trim.
 *
 *   reads      CraftState(T), TerrainPoints(((T - 1) / 3) * 3) (T = 0: 0),
 *              TerrainMedia(T - 5) (T = 0: 0), FanFlow(T), WeightBalance,
 *              InitialConditions
 *   publishes  OverlandForces(T), BagPressure(T) (forces_owned_primary)
 */
#include "overland.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fed_world.h"
#include "fed_batch.h"
#include "fed_frames.h"
#include "fed_fom.h"
#include "fed_input.h"
#include "fed_run.h"
#include "fed_standby.h"
#include "lcac/overland_input.h"
#include "lcac/solver.h"
#include "fom.h"
#include "fom_checks.h"
#include "lcac/visual.h"
#include "world.h"

const char lcac_overland_usage[] =
    "The overland federate reads each frame's craft state, terrain points, media\n"
    "and fan flow, the weight and balance and the initial conditions, and\n"
    "publishes the overland forces and the bag pressure of each frame.\n"
    "  --solver S      realtime (default: backward steps across the frame, the craft\n"
    "                  answering its cushion), single (one backward step at the\n"
    "                  frame's middle) or reference (CVODE BDF of that step over the\n"
    "                  frame, core/include/lcac/solver.h)\n"
    "  --substeps N    the frame-rate study: the single step's equations N times per\n"
    "                  frame with the frame held (default 1; 5 = 150 Hz)\n"
    LCAC_FED_STANDBY_USAGE;

/* The inputs of a frame that earlier frames produced (frame_terrain): the
 * visual's points and media(T - 5), as read.  What a SAVE keeps. */
typedef struct overland_terrain {
    lcac_visual_points points;
    lcac_media_sample media;
} overland_terrain;

/* One craft of the set: the cushion's memory, its mass properties and
 * trim, and what a RESTORE gave its frame. */
typedef struct overland_craft {
    lcac_mass_props mass;
    lcac_cushion_memory mem;
    overland_terrain restored;     /* a RESTORE's frame's earlier inputs */
    lcac_visual_points points_held; /* the visual's points as received, each with its previous */
    double ic_cushion_psf[LCAC_COMPARTMENTS], ic_bag_psf; /* the trim: memory at 0 and at a reset */
} overland_craft;

typedef struct overland_fed {
    const lcac_fed_options *o;
    lcac_fed *fed;
    lcac_world world;          /* the craft, the types, the scenario, its frames */
    overland_craft *crafts;        /* o->craft_count, allocated once at the start */
    int ncraft;
    lcac_fed_input state, points, media, fan, weight, ic;
    int inputs_made;
    dds_entity_t forces_writer, bag_writer;
    lcac_solver solver;            /* the pressure solution (solver.h) */
    lcac_fed_standby sb;           /* a standby's kept outputs (fed_standby.h) */
    lcac_fed_batch batch;          /* many craft: a frame's outputs in few packets (fed_batch.h) */
    const char *writer_profile;    /* forces_owned_primary or _standby */
    int solver_made;
    lcac_fed_run run;
    long long restored_tick;       /* a RESTORE's frame (every craft's); -1 none */
    double budget_end_s;                       /* the frame's inputs waited for until (monotonic s) */
    lcac_cushion_output out;
} overland_fed;

/* The inputs' checks are the object model's (fom_checks.h): fed_input
 * refuses and counts what fails them. */

/* The overland model's input stage: the 25 grid heights from the 15
 * points the visual measured (each with its tick), brought to the time of
 * the frame's state st (its tick: T in lockstep) as lcac-sim's
 * overland_heights does. */
static void grid_heights(const lcac_visual_points *v, const lcac_fom_CraftState *st,
                         const lcac_craft_state *s, const lcac_mass_props *mass,
                         double alt_ft[LCAC_GRID_POINTS])
{
    lcac_terrain_feedback(v, (long long)st->tick, s, mass->gc_offset_body_ft, alt_ft);
}

static void points_from_fom(const lcac_fom_TerrainPoints *p, lcac_visual_points *v)
{
    for (int i = 0; i < LCAC_VISUAL_POINTS; i++) {
        v->alt_ft[i] = p->alt_ft[i];
        v->tick[i] = p->point_tick[i];
    }
}

/* The media sample as the core has it (check_media bounded the features). */
static void media_from_fom(const lcac_fom_TerrainMedia *m, lcac_media_sample *out)
{
    memset(out, 0, sizeof *out);
    out->tick = m->tick;
    for (int i = 0; i < LCAC_SKIRT_SEGMENTS; i++) {
        out->type[i] = (int)m->terrain_type[i];
        out->friction_coef[i] = m->friction_coef[i];
    }
    out->water_segments = (int)m->water_segments;
    out->off_edges = (int)m->off_edges;
    for (uint32_t i = 0; i < m->features._length; i++) {
        const lcac_fom_Feature *f = &m->features._buffer[i];
        memcpy(out->features[i].base_ned_ft, f->base_ned_ft, sizeof f->base_ned_ft);
        out->features[i].radius_ft = f->radius_ft;
        out->features[i].height_ft = f->height_ft;
        out->features[i].type = (int)f->type;
    }
    out->n_features = m->features._length;
    out->n_features_total = (size_t)m->features_total;
}

static void forces_to_fom(const lcac_cushion_input *in, const lcac_cushion_output *out,
                          lcac_fom_OverlandForces *f)
{
    memcpy(f->force_body_lbf, out->total.force_body_lbf, sizeof f->force_body_lbf);
    memcpy(f->moment_body_ftlbf, out->total.moment_body_ftlbf, sizeof f->moment_body_ftlbf);
    memcpy(f->p_cushion_psf, out->p_psf, sizeof f->p_cushion_psf);
    f->p_bag_psf = out->p_bag_psf;
    memcpy(f->terrain_alt_ft, in->terrain_alt_ft, sizeof f->terrain_alt_ft);
    f->cushion_fz_lbf = out->cushion.force_body_lbf[2];
    f->jet_force_lbf[0] = out->jetting.force_body_lbf[0];
    f->jet_force_lbf[1] = out->jetting.force_body_lbf[1];
    f->friction_force_lbf[0] = out->friction.force_body_lbf[0];
    f->friction_force_lbf[1] = out->friction.force_body_lbf[1];
    f->hull_fz_lbf = out->hull.force_body_lbf[2];
    memcpy(f->drag_momentum_lbf, out->drag_momentum.force_body_lbf, sizeof f->drag_momentum_lbf);
    memcpy(f->drag_profile_lbf, out->drag_profile.force_body_lbf, sizeof f->drag_profile_lbf);
    memcpy(f->drag_skirt_lbf, out->drag_skirt.force_body_lbf, sizeof f->drag_skirt_lbf);
    f->q_fan_cfs = out->flows.fan_cfs;
    f->q_escape_cfs = 0.0;
    f->escape_area_ft2 = 0.0;
    f->volume_ft3 = 0.0;
    for (int c = 0; c < LCAC_COMPARTMENTS; c++) {
        f->q_escape_cfs += out->flows.escape_cfs[c];
        f->escape_area_ft2 += out->geom.compartment_escape_ft2[c];
        f->volume_ft3 += out->geom.volume_ft3[c];
    }
}

/* ---- inputs and time ------------------------------------------------------- */


/* A frame input of craft k (lcac_fed_input_frame_k) with this federate's budget. */
static const void *frame_input(overland_fed *ov, lcac_fed_input *in, int k, long long tick,
                               char *err, size_t err_size)
{
    return lcac_fed_input_frame_k(in, k, tick, ov->o->mode, ov->budget_end_s, ov->o->timeout_s,
                                  err, err_size);
}

static void report_counters(overland_fed *ov, int final)
{
    lcac_fed_input *const ins[] = {&ov->state, &ov->points, &ov->media,
                                   &ov->fan,   &ov->weight, &ov->ic};
    lcac_fed_inputs_report(ov->fed, ins, ov->inputs_made, final);
}

/* ---- setup ----------------------------------------------------------------- */

static int load_models(overland_fed *ov, char *err, size_t err_size)
{
    if (lcac_fed_world_load(&ov->world, ov->o, err, err_size) != 0)
        return -1;
    return 0;
}

/* Overland's inputs (fom_topics.h), in the order report_counters lists them. */
static int make_inputs(overland_fed *ov, char *err, size_t err_size)
{
    lcac_fed_input *const in[] = {&ov->state, &ov->points, &ov->media,
                                  &ov->fan,   &ov->weight, &ov->ic};
    const dds_topic_descriptor_t *const topics[] = {
        &lcac_fom_CraftState_desc, &lcac_fom_TerrainPoints_desc, &lcac_fom_TerrainMedia_desc,
        &lcac_fom_FanFlow_desc,    &lcac_fom_WeightBalance_desc, &lcac_fom_InitialConditions_desc};
    return lcac_fed_inputs_open(in, topics, 6, ov->fed, ov->o->craft_id, &ov->inputs_made, err,
                                err_size);
}

/* Every role overland reads from (motion, propulsion also read its output). */

/* ---- the frames ------------------------------------------------------------ */

static int publish(overland_fed *ov, const lcac_fom_OverlandForces *f, int with_bag, char *err,
                   size_t err_size)
{
    dds_return_t rc = lcac_fed_standby_write(&ov->sb, ov->forces_writer, f);
    const char *topic = LCAC_TOPIC_OVERLAND_FORCES;
    if (rc == DDS_RETCODE_OK && with_bag) {
        /* zeroed whole: an initializer leaves the padding after craft_id
         * undefined, and dds_write reads every byte */
        lcac_fom_BagPressure bag;
        memset(&bag, 0, sizeof bag);
        bag.craft_id = f->craft_id;
        bag.tick = f->tick;
        bag.p_bag_psf = f->p_bag_psf;
        rc = lcac_fed_standby_write(&ov->sb, ov->bag_writer, &bag);
        topic = LCAC_TOPIC_BAG_PRESSURE;
    }
    if (rc != DDS_RETCODE_OK) {
        snprintf(err, err_size, "writing %s at tick %lld: %s", topic, (long long)f->tick,
                 dds_strretcode(rc));
        return -1;
    }
    return 0;
}

/* The step refused (status < 0): forces zero, the status says why, so
 * motion stops with the reason rather than waiting for a frame. */
static void publish_refusal(overland_fed *ov, int k, long long T, int status, int water_segments)
{
    lcac_fom_OverlandForces f;
    memset(&f, 0, sizeof f);
    f.craft_id = ov->o->craft_id + k;
    f.tick = T;
    f.status = status;
    f.water_segments = water_segments;
    char ignored[128];
    if (publish(ov, &f, 0, ignored, sizeof ignored) != 0)
        lcac_fed_log_at(ov->fed, LCAC_LOG_ERROR, "%s", ignored);
}

/* The inputs of frame T that earlier frames produced: the visual's
 * points and the media of T - 5, both of tick T at the run's first frame.
 * What a SAVE keeps, so that a RESTORE can compute frame T again. */
static int frame_terrain(overland_fed *ov, int k, long long T, overland_terrain *t, char *err,
                         size_t err_size)
{
    const int first = T == ov->run.origin; /* frame 0, or the frame of a reset */
    const lcac_fom_TerrainMedia *md =
        frame_input(ov, &ov->media, k, first ? T : T - LCAC_FRAME_TICKS, err, err_size);
    if (!md)
        return -1;
    const long long points_tick = first ? T : ((T - 1) / LCAC_VISUAL_TICKS) * LCAC_VISUAL_TICKS;
    const lcac_fom_TerrainPoints *pt =
        frame_input(ov, &ov->points, k, points_tick, err, err_size);
    if (!pt)
        return -1;
    points_from_fom(pt, &t->points);
    lcac_visual_points_receive(&ov->crafts[k].points_held, &t->points);
    t->points = ov->crafts[k].points_held; /* with each point's previous measurement */
    media_from_fom(md, &t->media);
    return 0;
}

/* Overland(T) of craft k: inputs by the schedule, the core step, the outputs. */
static int step(overland_fed *ov, int k, long long T, char *err, size_t err_size)
{
    overland_craft *c = &ov->crafts[k];
    const lcac_fom_CraftState *st = frame_input(ov, &ov->state, k, T, err, err_size);
    if (!st)
        return -1;
    lcac_fed_standby_delivered(&ov->sb, T - LCAC_FRAME_TICKS); /* state(T) came of forces(T - 5) */
    overland_terrain read;
    const overland_terrain *t = &read; /* a RESTORE's frame: its earlier inputs from the save */
    if (T == ov->restored_tick)
        t = &c->restored;
    else if (frame_terrain(ov, k, T, &read, err, err_size) != 0)
        return -1;
    lcac_craft_state state;
    lcac_fed_state_from_fom(st, &state);
    const int water_segments = t->media.water_segments;
    char why[256];
    const int stop = lcac_media_stop_reason(&t->media, T, state.pos_ned_ft, why, sizeof why);
    if (stop != 0) {
        publish_refusal(ov, k, T, stop, water_segments);
        snprintf(err, err_size, "craft %d: %s", ov->o->craft_id + k, why);
        return -1;
    }
    const lcac_fom_FanFlow *fan = frame_input(ov, &ov->fan, k, T, err, err_size);
    if (!fan)
        return -1;
    const lcac_fan_flow fan_flow = {fan->q_cfs, fan->dq_dp_cfs_per_psf, fan->p_ref_psf};
    double alt_ft[LCAC_GRID_POINTS];
    grid_heights(&t->points, st, &state, &c->mass, alt_ft);
    lcac_cushion_input in;
    lcac_overland_input(&state, alt_ft, &t->media, &ov->world.scenario.types, &fan_flow, &c->mass,
                        (double)LCAC_FRAME_TICKS / LCAC_TICKS_PER_S, &in);
    const int rc = lcac_cushion_step_solver(&ov->world.craft, &ov->solver, &c->mem, &in, &ov->out);
    if (rc != LCAC_OK) {
        publish_refusal(ov, k, T, rc, water_segments);
        snprintf(err, err_size, "tick %lld: craft %d: overland refused its input (status %d)", T,
                 ov->o->craft_id + k, rc);
        return -1;
    }
    lcac_fom_OverlandForces f;
    memset(&f, 0, sizeof f);
    f.craft_id = ov->o->craft_id + k;
    f.tick = T;
    forces_to_fom(&in, &ov->out, &f);
    f.water_segments = water_segments;
    f.status = 0;
    return publish(ov, &f, 1, err, err_size);
}

/* SAVE: every craft's cushion memory and frame tick's earlier inputs, in
 * craft order. */
static int save_state(void *ctx, FILE *f, long long tick)
{
    overland_fed *ov = ctx;
    for (int k = 0; k < ov->ncraft; k++) {
        overland_terrain t;
        char err[256];
        if (frame_terrain(ov, k, tick, &t, err, sizeof err) != 0) {
            lcac_fed_log_at(ov->fed, LCAC_LOG_ERROR, "SAVE: %s", err);
            return -1;
        }
        if (lcac_fed_save_put(f, &ov->crafts[k].mem, sizeof ov->crafts[k].mem) != 0 ||
            lcac_fed_save_put(f, &t, sizeof t) != 0)
            return -1;
    }
    return 0;
}

static int restore_state(void *ctx, FILE *f, long long from_tick, long long at_tick)
{
    overland_fed *ov = ctx;
    for (int k = 0; k < ov->ncraft; k++) {
        overland_craft *c = &ov->crafts[k];
        overland_terrain t;
        lcac_cushion_memory mem;
        if (lcac_fed_save_get(f, &mem, sizeof mem) != 0 ||
            lcac_fed_save_get(f, &t, sizeof t) != 0 ||
            t.media.n_features > LCAC_MAX_FEATURES_PER_STEP)
            return -1;
        c->mem = mem;
        c->restored = t;
        lcac_visual_points_shift(&c->restored.points, at_tick - from_tick); /* ages kept */
        c->points_held = c->restored.points;
    }
    ov->restored_tick = at_tick;
    return 0;
}

static const lcac_fed_run_hooks overland_hooks = {save_state, restore_state};

/* Overland(T) of craft k within the frame's budget (fed_frames.h). */
static int craft_step(void *ctx, int k, long long T, double budget_end_s, char *err,
                      size_t err_size)
{
    overland_fed *ov = ctx;
    ov->budget_end_s = budget_end_s;
    return step(ov, k, T, err, err_size);
}

/* RESET: the cushion's memory (previous pressures, terrain pumping) starts
 * from the trim again, and the visual's points afresh. */
static void reset(void *ctx, long long T)
{
    overland_fed *ov = ctx;
    (void)T;
    for (int k = 0; k < ov->ncraft; k++) {
        overland_craft *c = &ov->crafts[k];
        lcac_cushion_memory_init(&c->mem, c->ic_cushion_psf, c->ic_bag_psf);
        lcac_visual_points_init(&c->points_held);
    }
}

/* A standby in real time: the primary's forces(T) by 0.7 of the frame, or take over. */
static void standby_check(void *ctx, long long T, double release_s)
{
    overland_fed *ov = ctx;
    lcac_fed_standby_check(&ov->sb, T, release_s + LCAC_FED_STANDBY_DEADLINE_OVERLAND *
                                           LCAC_FRAME_TICKS / (double)LCAC_TICKS_PER_S);
}

static void report(void *ctx, int last)
{
    report_counters(ctx, last);
}

static int run(overland_fed *ov, char *err, size_t err_size)
{
    if (load_models(ov, err, err_size) != 0 || make_inputs(ov, err, err_size) != 0)
        return -1;
    lcac_fed_batch_init(&ov->batch, ov->state.reader, ov->ncraft);
    lcac_fed_batch_writers(&ov->batch, 1);
    ov->forces_writer = lcac_fed_open_writer(ov->fed, &lcac_fom_OverlandForces_desc,
                                             LCAC_TOPIC_OVERLAND_FORCES, ov->writer_profile, err,
                                             err_size);
    ov->bag_writer = ov->forces_writer < 0
                         ? ov->forces_writer
                         : lcac_fed_open_writer(ov->fed, &lcac_fom_BagPressure_desc,
                                                LCAC_TOPIC_BAG_PRESSURE, ov->writer_profile, err,
                                                err_size);
    lcac_fed_batch_writers(&ov->batch, 0);
    if (ov->bag_writer < 0)
        return -1;
    if (lcac_fed_standby_add_writer(&ov->sb, ov->forces_writer, ov->writer_profile,
                                    sizeof(lcac_fom_OverlandForces),
                                    offsetof(lcac_fom_OverlandForces, tick), err, err_size) != 0 ||
        lcac_fed_standby_add_writer(&ov->sb, ov->bag_writer, ov->writer_profile,
                                    sizeof(lcac_fom_BagPressure),
                                    offsetof(lcac_fom_BagPressure, tick), err, err_size) != 0)
        return -1;
    lcac_fed_set_state(ov->fed, lcac_fom_READY, 0);
    if (lcac_fed_wait_all_joined(ov->fed, ov->o->timeout_s, err, err_size) != 0 ||
        /* each writer matched with its readers (motion's forces reader,
         * propulsion's bag pressure reader, the recorder's): the topics
         * are volatile */
        lcac_fed_wait_matched(ov->fed, ov->forces_writer, LCAC_TOPIC_OVERLAND_FORCES,
                              1 + LCAC_FED_RECORDER_READERS, ov->o->timeout_s, err,
                              err_size) != 0 ||
        lcac_fed_wait_matched(ov->fed, ov->bag_writer, LCAC_TOPIC_BAG_PRESSURE,
                              1 + LCAC_FED_RECORDER_READERS,
                              ov->o->timeout_s, err, err_size) != 0)
        return lcac_fed_should_stop(ov->fed) ? 0 : -1;
    for (int k = 0; k < ov->ncraft; k++) {
        overland_craft *c = &ov->crafts[k];
        const lcac_fom_WeightBalance *w =
            lcac_fed_input_static_k(&ov->weight, k, ov->o->timeout_s, err, err_size);
        if (!w)
            return lcac_fed_should_stop(ov->fed) ? 0 : -1;
        lcac_fed_mass_from_fom(w, &c->mass);
        const lcac_fom_InitialConditions *ic =
            lcac_fed_input_static_k(&ov->ic, k, ov->o->timeout_s, err, err_size);
        if (!ic)
            return lcac_fed_should_stop(ov->fed) ? 0 : -1;
        memcpy(c->ic_cushion_psf, ic->p_cushion_psf, sizeof c->ic_cushion_psf);
        c->ic_bag_psf = ic->p_bag_psf;
        lcac_cushion_memory_init(&c->mem, c->ic_cushion_psf, c->ic_bag_psf);
        lcac_visual_points_init(&c->points_held);
    }
    if (lcac_fed_run_start(&ov->run, ov->fed, ov->world.frames * LCAC_FRAME_TICKS, ov->o->timeout_s, err,
                           err_size) != 0)
        return lcac_fed_should_stop(ov->fed) ? 0 : -1;
    ov->restored_tick = -1;
    lcac_fed_run_set_hooks(&ov->run, &overland_hooks, ov);
    lcac_fed_set_state(ov->fed, lcac_fom_RUNNING, 0);
    const lcac_fed_frames frames = {
        .fed = ov->fed, .run = &ov->run, .first = 0, .period_ticks = LCAC_FRAME_TICKS,
        .budget = LCAC_FED_BUDGET_OVERLAND, .ncraft = ov->ncraft, .batch = &ov->batch, .ctx = ov,
        .reset = reset, .craft = craft_step, .after = standby_check, .report = report,
        .ack = {ov->forces_writer, ov->bag_writer}, .nack = 2};
    return lcac_fed_frames_run(&frames, err, err_size);
}

static void overland_fed_free(overland_fed *ov)
{
    lcac_fed_input *ins[] = {&ov->state, &ov->points, &ov->media, &ov->fan, &ov->weight, &ov->ic};
    for (int i = 0; i < ov->inputs_made; i++)
        lcac_fed_input_destroy(ins[i]);
    lcac_world_destroy(&ov->world);
    if (ov->solver_made)
        lcac_solver_destroy(&ov->solver);
    free(ov->crafts);
    lcac_fed_standby_destroy(&ov->sb);
    free(ov);
}

int lcac_overland_federate(const lcac_fed_options *o, char *err, size_t err_size)
{
    const lcac_overland_fed_options oo = {LCAC_SOLVER_REALTIME, 1, {0, "overland"}};
    return lcac_overland_federate_with(o, &oo, err, err_size);
}

int lcac_overland_federate_with(const lcac_fed_options *o, const lcac_overland_fed_options *oo,
                                char *err, size_t err_size)
{
    overland_fed *ov = calloc(1, sizeof *ov);
    if (!ov) {
        snprintf(err, err_size, "out of memory");
        return -1;
    }
    if (lcac_solver_init(&ov->solver, oo->solver, oo->substeps) != 0) {
        snprintf(err, err_size, "cannot set up the %s solver with %d substeps",
                 lcac_solver_kind_name(oo->solver), oo->substeps);
        free(ov);
        return -1;
    }
    ov->solver_made = 1;
    ov->ncraft = o->craft_count > 0 ? o->craft_count : 1;
    ov->crafts = calloc((size_t)ov->ncraft, sizeof *ov->crafts);
    if (!ov->crafts || (oo->sb.standby && ov->ncraft > 1)) {
        snprintf(err, err_size, ov->crafts ? "a hot standby runs one craft (--craft-count 1)"
                                           : "out of memory");
        overland_fed_free(ov);
        return -1;
    }
    ov->writer_profile = oo->sb.standby ? "lcac::forces_owned_standby" : "lcac::forces_owned_primary";
    ov->o = o;
    ov->fed = lcac_fed_join(o, err, err_size);
    if (!ov->fed) {
        overland_fed_free(ov);
        return -1;
    }
    lcac_fed_standby_init(&ov->sb, ov->fed, oo->sb.standby, oo->sb.primary);
    lcac_fed_set_idle(ov->fed, lcac_fed_standby_idle, &ov->sb);
    if (oo->sb.standby)
        lcac_fed_log(ov->fed, "hot standby of '%s'", oo->sb.primary);
    const int rc = run(ov, err, err_size);
    if (rc != 0)
        lcac_fed_log_at(ov->fed, LCAC_LOG_ERROR, "%s", err);
    lcac_fed_standby_report(&ov->sb);
    lcac_fed_resign(ov->fed);
    overland_fed_free(ov);
    return rc;
}
