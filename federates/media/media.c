/*
 * media.c - the media federate (media.h): the ground under and near the craft.
 *
 * The paper's media simulation system "provides the terrain type under the
 * craft and location and size of objects on the terrain plane": friction
 * and type under each skirt segment, the special features within the
 * influence region (the federation's region-based filtering: each craft
 * gets what lies near it) and the collision volumes the footprint reaches.
 *
 * Data flow, per frame T = 0, 5, ..., 5 * (frames - 1):
 *   CraftState(T)                   motion's state at the frame
 *   lcac_media_step(state, T)       core/src/media.c
 *   TerrainMedia(T)                 for overland(T + 5) (and overland(0))
 *   CollisionEvent(T)               for each volume first reached or left
 * which is lcac-sim's media_step with the same inputs, so a lockstep run
 * publishes the media lcac-sim's overland step reads, bit for bit.
 */
#include "media.h"

#include <limits.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fed_batch.h"
#include "fed_fom.h"
#include "fed_frames.h"
#include "fed_input.h"
#include "fed_rejoin.h"
#include "fed_run.h"
#include "fed_world.h"
#include "fom.h"
#include "ground.h"
#include "lcac/media.h"
#include "world.h"

/* One craft of the set: the collision volumes it reached at the previous
 * frame (its GC offset is the world's, fed_world.h). */
typedef struct media_craft {
    size_t reached[LCAC_MAX_COLLISIONS];
    size_t n_reached;
} media_craft;

typedef struct media_fed {
    lcac_fed_options opt;      /* the caller's, with this database's terrain hash */
    lcac_fed_world w;          /* the craft, the scenario's ground, the state and weight inputs */
    lcac_fed *fed;
    dds_entity_t media_wr, event_wr;
    media_craft *crafts;                             /* opt.craft_count, allocated once */
    lcac_fed_batch batch;                            /* many craft: few packets a frame */
    int ncraft;
    lcac_media_sample sample;                        /* media(T) of the craft being stepped */
    lcac_fom_Feature features[LCAC_MAX_FEATURES_PER_STEP]; /* what the sample's sequence points at */
    long long events;
} media_fed;

/* ---- set-up ---------------------------------------------------------------- */

static int open_io(void *ctx, char *err, size_t err_size)
{
    media_fed *v = ctx;
    lcac_fed_batch_init(&v->batch, v->w.state_in.reader, v->ncraft);
    lcac_fed_batch_writers(&v->batch, 1);
    v->media_wr = lcac_fed_open_writer(v->fed, &lcac_fom_TerrainMedia_desc, LCAC_TOPIC_TERRAIN_MEDIA,
                              "lcac::state_30hz", err, err_size);
    v->event_wr = v->media_wr < 0 ? v->media_wr
                                  : lcac_fed_open_writer(v->fed, &lcac_fom_CollisionEvent_desc,
                                                         LCAC_TOPIC_COLLISION_EVENT,
                                                         "lcac::control", err, err_size);
    lcac_fed_batch_writers(&v->batch, 0);
    return v->event_wr < 0 ? -1 : 0;
}

/* ---- the loop -------------------------------------------------------------- */

/* TerrainMedia(T) from the sample: the feature sequence points into
 * v->features (no allocation per frame; _release false, Cyclone only reads it). */
static int publish_media(media_fed *v, int k, long long T, char *err, size_t err_size)
{
    const lcac_media_sample *m = &v->sample;
    lcac_fom_TerrainMedia msg;
    memset(&msg, 0, sizeof msg);
    msg.craft_id = v->opt.craft_id + k;
    msg.tick = T;
    for (int i = 0; i < LCAC_SKIRT_SEGMENTS; i++) {
        msg.friction_coef[i] = m->friction_coef[i];
        msg.terrain_type[i] = m->type[i];
    }
    msg.water_segments = m->water_segments;
    msg.off_edges = m->off_edges;
    for (size_t i = 0; i < m->n_features; i++) {
        lcac_fom_Feature *f = &v->features[i];
        memcpy(f->base_ned_ft, m->features[i].base_ned_ft, sizeof f->base_ned_ft);
        f->radius_ft = m->features[i].radius_ft;
        f->height_ft = m->features[i].height_ft;
        f->type = m->features[i].type;
    }
    msg.features._buffer = v->features;
    msg.features._length = (uint32_t)m->n_features;
    msg.features._maximum = LCAC_MAX_FEATURES_PER_STEP;
    msg.features._release = false;
    msg.features_total = (int32_t)m->n_features_total;
    msg.collision_count = (int32_t)m->n_collisions;
    const dds_return_t rc = dds_write(v->media_wr, &msg);
    if (rc != DDS_RETCODE_OK) {
        snprintf(err, err_size, "tick %lld: writing %s: %s", T, LCAC_TOPIC_TERRAIN_MEDIA,
                 dds_strretcode(rc));
        return -1;
    }
    return 0;
}

static int holds(const size_t *set, size_t n, size_t x)
{
    for (size_t i = 0; i < n; i++)
        if (set[i] == x)
            return 1;
    return 0;
}

static int publish_event(media_fed *v, int k, long long T, size_t volume, bool reached,
                         char *err, size_t err_size)
{
    lcac_fom_CollisionEvent ev;
    memset(&ev, 0, sizeof ev);
    ev.craft_id = v->opt.craft_id + k;
    ev.tick = T;
    snprintf(ev.volume, sizeof ev.volume, "%.48s", v->w.ground.features.collisions[volume].name);
    ev.reached = reached;
    const dds_return_t rc = dds_write(v->event_wr, &ev);
    if (rc != DDS_RETCODE_OK) {
        snprintf(err, err_size, "tick %lld: writing %s: %s", T, LCAC_TOPIC_COLLISION_EVENT,
                 dds_strretcode(rc));
        return -1;
    }
    if (v->ncraft > 1)
        lcac_fed_log(v->fed, "tick %lld: craft %d %s collision volume '%s'", T, (int)ev.craft_id,
                     reached ? "reached" : "left", ev.volume);
    else
        lcac_fed_log(v->fed, "tick %lld: %s collision volume '%s'", T,
                     reached ? "reached" : "left", ev.volume);
    v->events++;
    return 0;
}

/* CollisionEvents for the change from the previous frame's set: the ones
 * left (FALSE), then the ones newly reached (TRUE), in the media's order. */
static int collision_events(media_fed *v, int k, long long T, char *err, size_t err_size)
{
    const lcac_media_sample *m = &v->sample;
    media_craft *c = &v->crafts[k];
    for (size_t i = 0; i < c->n_reached; i++)
        if (!holds(m->collisions, m->n_collisions, c->reached[i]) &&
            publish_event(v, k, T, c->reached[i], false, err, err_size) != 0)
            return -1;
    for (size_t i = 0; i < m->n_collisions; i++)
        if (!holds(c->reached, c->n_reached, m->collisions[i]) &&
            publish_event(v, k, T, m->collisions[i], true, err, err_size) != 0)
            return -1;
    memcpy(c->reached, m->collisions, m->n_collisions * sizeof m->collisions[0]);
    c->n_reached = m->n_collisions;
    return 0;
}

/* One frame T of craft k: state(T), the media step, TerrainMedia(T), the
 * events; the budget ends budget_end_s (from the frame's release). */
static int media_craft_frame(void *ctx, int k, long long T, double budget_end_s, char *err,
                             size_t err_size)
{
    media_fed *v = ctx;
    const lcac_fom_CraftState *m =
        lcac_fed_world_state(&v->w, &v->opt, k, T, T, budget_end_s, err, err_size);
    if (!m)
        return -1;
    lcac_craft_state s;
    lcac_fed_state_from_fom(m, &s);
    if (lcac_media_step(&v->w.ground.terrain, &v->w.ground.features, &s,
                        v->w.gc_offset_body_ft[k], T, &v->sample) != 0) {
        snprintf(err, err_size, "tick %lld: %zu features within %.0f ft of the craft, at most %d",
                 T, v->sample.n_features_total, LCAC_INFLUENCE_RADIUS_FT,
                 LCAC_MAX_FEATURES_PER_STEP);
        return -1;
    }
    if (publish_media(v, k, T, err, err_size) != 0 ||
        collision_events(v, k, T, err, err_size) != 0)
        return -1;
    return 0;
}

/* RESET: the collision volumes reached are forgotten, as at frame 0. */
static void media_reset(void *ctx, long long T)
{
    media_fed *v = ctx;
    (void)T;
    for (int k = 0; k < v->ncraft; k++)
        v->crafts[k].n_reached = 0;
}

static void media_report(void *ctx, int last)
{
    media_fed *v = ctx;
    if (!last)
        lcac_fed_world_report(&v->w, v->fed);
}

/* SAVE: every craft's collision volumes reached (the events are changes
 * of it), in craft order. */
static int save_state(void *ctx, FILE *f, long long tick)
{
    media_fed *v = ctx;
    (void)tick;
    for (int k = 0; k < v->ncraft; k++) {
        const media_craft *c = &v->crafts[k];
        if (lcac_fed_save_put(f, &c->n_reached, sizeof c->n_reached) != 0 ||
            lcac_fed_save_put(f, c->reached, c->n_reached * sizeof c->reached[0]) != 0)
            return -1;
    }
    return 0;
}

static int restore_state(void *ctx, FILE *f, long long from_tick, long long at_tick)
{
    media_fed *v = ctx;
    (void)from_tick;
    (void)at_tick;
    for (int k = 0; k < v->ncraft; k++) {
        media_craft *c = &v->crafts[k];
        size_t n = 0;
        if (lcac_fed_save_get(f, &n, sizeof n) != 0 || n > LCAC_MAX_COLLISIONS ||
            lcac_fed_save_get(f, c->reached, n * sizeof c->reached[0]) != 0)
            return -1;
        c->n_reached = n;
    }
    return 0;
}

static const lcac_fed_run_hooks media_hooks = {save_state, restore_state};

/* The readers of media's outputs and what each needs next (fed_rejoin.h):
 * overland's frame T reads media(T - 5), the recorder's row T media(T). */
static long long overland_needs(long long done)
{
    return done;
}

static long long recorder_needs(long long done)
{
    return done + LCAC_FRAME_TICKS;
}

static const lcac_fed_rejoin_reader media_readers[] = {{"overland", overland_needs},
                                                       {"recorder", recorder_needs}};

/* --rejoin: the place in the run, and the one memory of the previous
 * incarnation, the collision volumes reached at frame S - 5, rebuilt by
 * stepping state(S - 5) again (media is a pure function of the state). */
static int rejoin(void *ctx, lcac_fed_run *run, long long *first, char *err, size_t err_size)
{
    media_fed *v = ctx;
    lcac_fed_rejoin_place place;
    if (lcac_fed_rejoin_start(run, v->fed, LCAC_FRAME_TICKS * v->w.world.frames,
                              media_readers, sizeof media_readers / sizeof media_readers[0],
                              v->opt.timeout_s, &place, err, err_size) != 0)
        return -1;
    const long long S = place.tick;
    media_craft *c = &v->crafts[0]; /* --rejoin runs one craft (fed.c) */
    c->n_reached = 0; /* as at the run's first frame */
    if (S > run->origin) {
        const long long prev = S - LCAC_FRAME_TICKS;
        const lcac_fom_CraftState *m = lcac_fed_input_wait(&v->w.state_in, prev, v->opt.timeout_s);
        if (!m) {
            snprintf(err, err_size, "rejoin at tick %lld: state(%lld) not in motion's history "
                     "within %.1f s", S, prev, v->opt.timeout_s);
            return -1;
        }
        lcac_craft_state s;
        lcac_fed_state_from_fom(m, &s);
        if (lcac_media_step(&v->w.ground.terrain, &v->w.ground.features, &s,
                            v->w.gc_offset_body_ft[0], prev, &v->sample) != 0) {
            snprintf(err, err_size, "rejoin: tick %lld: too many features", prev);
            return -1;
        }
        memcpy(c->reached, v->sample.collisions, v->sample.n_collisions * sizeof c->reached[0]);
        c->n_reached = v->sample.n_collisions;
    }
    lcac_fed_set_state(v->fed, lcac_fom_RUNNING, S - LCAC_FRAME_TICKS);
    lcac_fed_log(v->fed, "rejoined at tick %lld: %zu collision volume(s) reached at tick %lld "
                 "rebuilt from its state", S, c->n_reached, S - LCAC_FRAME_TICKS);
    *first = S;
    return 0;
}

/* Media's part of the frame loop (fed_frames.h): a 30 Hz step per craft. */
static void media_frames(void *ctx, lcac_fed_frames *fr)
{
    media_fed *v = ctx;
    fr->period_ticks = LCAC_FRAME_TICKS;
    fr->budget = LCAC_FED_BUDGET_MEDIA;
    fr->batch = &v->batch;
    fr->reset = media_reset;
    fr->craft = media_craft_frame;
    fr->report = media_report;
    fr->ack[fr->nack++] = v->media_wr;
    fr->ack[fr->nack++] = v->event_wr;
}

int lcac_media_federate(const lcac_fed_options *o, char *err, size_t err_size)
{
    media_fed *v = calloc(1, sizeof *v);
    if (!v) {
        snprintf(err, err_size, "out of memory");
        return -1;
    }
    const lcac_fed_world_life life = {
        .w = &v->w, .opt = &v->opt, .fed = &v->fed, .crafts = (void **)&v->crafts,
        .craft_size = sizeof *v->crafts, .ncraft = &v->ncraft, .open = open_io,
        .rejoin = rejoin, .hooks = &media_hooks, .frames = media_frames, .ctx = v};
    const int rc = lcac_fed_world_federate(&life, o, err, err_size);
    free(v);
    return rc;
}
