/*
 * fed_world.c - the terrain federates' world and inputs (fed_world.h).
 */
#include "fed_world.h"

#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fed_fom.h"
#include "fom.h"
#include "lcac/exit_codes.h"

int lcac_fed_world_load(lcac_world *w, const lcac_fed_options *o, char *err, size_t err_size)
{
    if (lcac_world_load(w, o->scenario, err, err_size) != 0)
        return -1;
    return lcac_world_set_duration(w, o->duration_s, err, err_size);
}

int lcac_fed_check_world(const lcac_fed_options *o)
{
    char err[512];
    lcac_world w;
    const int rc = lcac_fed_world_load(&w, o, err, sizeof err);
    lcac_world_destroy(&w);
    if (rc == 0)
        return LCAC_EXIT_OK;
    lcac_fed_log_options(o, LCAC_LOG_ERROR, "%s", err);
    return LCAC_EXIT_INPUT;
}

/* Load the craft, the types, o's scenario and its ground into w (zeroed
 * first); *opt becomes *o with the ground's terrain hash, which the
 * federate joins with.  0, or -1 with err (the file and line of bad
 * input); world_destroy frees what was loaded either way. */
static int world_load(lcac_fed_world *w, const lcac_fed_options *o, lcac_fed_options *opt,
                      char *err, size_t err_size)
{
    memset(w, 0, sizeof *w);
    if (lcac_fed_world_load(&w->world, o, err, err_size) != 0)
        return -1;
    if (lcac_ground_build(&w->world.scenario, &w->ground, err, err_size) != 0)
        return -1;
    w->have_ground = 1;
    *opt = *o;
    opt->terrain_hash = lcac_terrain_hash(&w->ground.terrain);
    return 0;
}

/* The CraftState and WeightBalance inputs of the ncraft craft from
 * craft_id (lcac_fed_input_open: their topics' readers' profiles and
 * checks).  0, or -1 with err. */
static int world_inputs(lcac_fed_world *w, lcac_fed *f, int craft_id, int ncraft, char *err,
                        size_t err_size)
{
    w->ncraft = ncraft > 0 ? ncraft : 1;
    w->gc_offset_body_ft = calloc((size_t)w->ncraft, sizeof *w->gc_offset_body_ft);
    if (!w->gc_offset_body_ft) {
        snprintf(err, err_size, "out of memory");
        return -1;
    }
    if (lcac_fed_input_open(&w->state_in, f, &lcac_fom_CraftState_desc, craft_id, err,
                            err_size) != 0)
        return -1;
    if (lcac_fed_input_open(&w->weight_in, f, &lcac_fom_WeightBalance_desc, craft_id, err,
                            err_size) != 0) {
        lcac_fed_input_destroy(&w->state_in);
        return -1;
    }
    w->have_inputs = 1;
    return 0;
}

/* Every craft's weight and balance (static data, published once and kept
 * for late joiners), waited for up to timeout_s: its GC offset. */
static int wait_weights(lcac_fed_world *w, double timeout_s, char *err, size_t err_size)
{
    for (int k = 0; k < w->ncraft; k++) {
        const lcac_fom_WeightBalance *b =
            lcac_fed_input_static_k(&w->weight_in, k, timeout_s, err, err_size);
        if (!b)
            return -1;
        memcpy(w->gc_offset_body_ft[k], b->gc_offset_body_ft, sizeof w->gc_offset_body_ft[k]);
    }
    return 0;
}

/* The start of the run: fresh (READY, every federate joined, the weights,
 * START, RUNNING at tick 0: *first = 0) or, with o->rejoin, the weights
 * and then rejoin(ctx, ...).  0 to run the frames from *first; 1 when asked
 * to stop meanwhile; -1 with err. */
static int world_start(lcac_fed_world *w, lcac_fed *f, const lcac_fed_options *o,
                       lcac_fed_run *run, lcac_fed_world_rejoin_fn rejoin, void *ctx,
                       long long *first, char *err, size_t err_size)
{
    *first = 0;
    if (o->rejoin) {
        if (wait_weights(w, o->timeout_s, err, err_size) != 0 ||
            rejoin(ctx, run, first, err, err_size) != 0)
            return lcac_fed_should_stop(f) ? 1 : -1;
        return 0;
    }
    lcac_fed_set_state(f, lcac_fom_READY, 0);
    if (lcac_fed_wait_all_joined(f, o->timeout_s, err, err_size) != 0 ||
        wait_weights(w, o->timeout_s, err, err_size) != 0)
        return -1;
    if (lcac_fed_run_start(run, f, LCAC_FRAME_TICKS * w->world.frames,
                           o->timeout_s, err, err_size) != 0)
        return lcac_fed_should_stop(f) ? 1 : -1;
    lcac_fed_set_state(f, lcac_fom_RUNNING, 0);
    return 0;
}

void lcac_fed_world_report(lcac_fed_world *w, lcac_fed *f)
{
    lcac_fed_input *const ins[] = {&w->state_in, &w->weight_in};
    lcac_fed_inputs_report(f, ins, 2, 0);
}

/* The inputs (before the federate resigns: they are its readers)... */
static void close_inputs(lcac_fed_world *w)
{
    if (!w->have_inputs)
        return;
    lcac_fed_input_destroy(&w->weight_in);
    lcac_fed_input_destroy(&w->state_in);
    w->have_inputs = 0;
}

/* ...and the rest (after). */
static void world_destroy(lcac_fed_world *w)
{
    close_inputs(w);
    if (w->have_ground)
        lcac_ground_destroy(&w->ground);
    lcac_world_destroy(&w->world);
    w->have_ground = 0;
    free(w->gc_offset_body_ft);
    w->gc_offset_body_ft = NULL;
}

/* The run started (fresh or rejoining), then the frames to its end. */
static int world_frames(const lcac_fed_world_life *life, char *err, size_t err_size)
{
    lcac_fed_run *run = &life->w->run;
    long long first = 0;
    const int started = world_start(life->w, *life->fed, life->opt, run, life->rejoin, life->ctx,
                                    &first, err, err_size);
    if (started != 0)
        return started > 0 ? 0 : -1;
    lcac_fed_run_set_hooks(run, life->hooks, life->ctx);
    lcac_fed_frames fr;
    memset(&fr, 0, sizeof fr);
    life->frames(life->ctx, &fr);
    fr.fed = *life->fed;
    fr.run = run;
    fr.first = first;
    fr.ncraft = *life->ncraft;
    fr.ctx = life->ctx;
    return lcac_fed_frames_run(&fr, err, err_size);
}

int lcac_fed_world_federate(const lcac_fed_world_life *life, const lcac_fed_options *o, char *err,
                            size_t err_size)
{
    *life->ncraft = o->craft_count > 0 ? o->craft_count : 1;
    *life->crafts = calloc((size_t)*life->ncraft, life->craft_size);
    if (!*life->crafts) {
        snprintf(err, err_size, "out of memory");
        return -1;
    }
    int rc = world_load(life->w, o, life->opt, err, err_size);
    if (rc == 0) {
        *life->fed = lcac_fed_join(life->opt, err, err_size);
        rc = *life->fed ? 0 : -1;
    }
    if (rc == 0)
        rc = world_inputs(life->w, *life->fed, life->opt->craft_id, *life->ncraft, err,
                                   err_size);
    if (rc == 0)
        rc = life->open(life->ctx, err, err_size);
    if (rc == 0)
        rc = world_frames(life, err, err_size);
    close_inputs(life->w);
    if (*life->fed)
        lcac_fed_resign(*life->fed);
    *life->fed = NULL;
    world_destroy(life->w);
    free(*life->crafts);
    *life->crafts = NULL;
    return rc;
}

const lcac_fom_CraftState *lcac_fed_world_state(lcac_fed_world *w, const lcac_fed_options *o,
                                                int k, long long tick, long long at,
                                                double budget_end_s, char *err, size_t err_size)
{
    char why[256];
    const lcac_fom_CraftState *m = lcac_fed_input_frame_k(&w->state_in, k, tick, o->mode,
                                                          budget_end_s, o->timeout_s, why,
                                                          sizeof why);
    if (!m)
        snprintf(err, err_size, "%s tick %lld, craft %d: %s", o->role, at, o->craft_id + k, why);
    return m;
}
