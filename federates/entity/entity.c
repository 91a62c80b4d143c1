/*
 * entity.c - the entity view federate (entity.h): a frame federate on the
 * runtime's frame loop (fed_frames.h), shaped as the DIS gateway
 * (dis_federate.c).  Its inputs are CraftState and OverlandForces (the
 * hull's contact: on cushion or hull-borne); per craft and frame it fills
 * an EntityState (entity_state.h) and writes it.
 */
#include "entity.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "entity_state.h"
#include "fed_fom.h"
#include "fed_frames.h"
#include "fed_input.h"
#include "fed_run.h"
#include "fed_world.h"
#include "fom.h"
#include "world.h"

/* The status every 8 frames, as the recorder and the DIS gateway: a
 * lockstep scenario holds the run for a view that falls behind
 * (scenario.c), since the state and force writers keep 64 frames. */
#define ENTITY_STATUS_FRAMES 8

typedef struct entity_fed {
    const lcac_fed_options *o;
    const lcac_dis_options *d;
    lcac_fed *f;
    lcac_world world;
    lcac_geodesy *geo;
    lcac_fed_input state, forces;
    int inputs_made; /* of state and forces, opened in that order */
    dds_entity_t writer;
    lcac_fed_run run;
    lcac_entity_memory *memory; /* per craft of the set */
    int ncraft;
    long long written, frames_reported;
} entity_fed;

/* Craft k's frame T: its state and forces in, its EntityState out. */
static int entity_craft_frame(void *ctx, int k, long long T, double budget_end_s, char *err,
                              size_t err_size)
{
    entity_fed *v = ctx;
    const lcac_fom_CraftState *m = lcac_fed_input_frame_k(&v->state, k, T, v->o->mode,
                                                          budget_end_s, v->o->timeout_s, err,
                                                          err_size);
    const lcac_fom_OverlandForces *fo =
        m ? lcac_fed_input_frame_k(&v->forces, k, T, v->o->mode, budget_end_s, v->o->timeout_s,
                                   err, err_size)
          : NULL;
    if (!fo)
        return -1;
    lcac_craft_state s;
    lcac_fed_state_from_fom(m, &s);
    lcac_fom_EntityState e;
    const int craft_id = v->o->craft_id + k;
    if (lcac_entity_fill(v->geo, v->d, craft_id, T, &s,
                         lcac_dis_on_cushion(fo->hull_fz_lbf, fo->cushion_fz_lbf),
                         &v->memory[k], &e) != 0) {
        snprintf(err, err_size, "tick %lld: PROJ could not place craft %d", T, craft_id);
        return -1;
    }
    const dds_return_t rc = dds_write(v->writer, &e);
    if (rc != DDS_RETCODE_OK) {
        snprintf(err, err_size, "tick %lld: writing %s of craft %d: %s", T,
                 LCAC_TOPIC_ENTITY_STATE, craft_id, dds_strretcode(rc));
        return -1;
    }
    v->written++;
    return 0;
}

/* RESET: the craft start again; no acceleration from before it. */
static void entity_reset(void *ctx, long long T)
{
    entity_fed *v = ctx;
    (void)T;
    memset(v->memory, 0, (size_t)v->ncraft * sizeof *v->memory);
}

static void entity_report(void *ctx, int last)
{
    entity_fed *v = ctx;
    if (++v->frames_reported % ENTITY_STATUS_FRAMES == 0)
        lcac_fed_flush_status(v->f);
    lcac_fed_input *const ins[] = {&v->state, &v->forces};
    lcac_fed_inputs_report(v->f, ins, 2, last);
    if (last)
        lcac_fed_log(v->f, "wrote %lld %s samples of %d craft", v->written,
                     LCAC_TOPIC_ENTITY_STATE, v->ncraft);
}

static int entity_open(entity_fed *v, char *err, size_t err_size)
{
    const lcac_scenario *sc = &v->world.scenario;
    const lcac_dis_origin origin = {sc->origin_lat_deg, sc->origin_lon_deg, sc->origin_alt_m};
    v->geo = lcac_geodesy_new(&origin, err, err_size);
    v->ncraft = v->o->craft_count > 0 ? v->o->craft_count : 1;
    v->memory = calloc((size_t)v->ncraft, sizeof *v->memory);
    if (!v->geo)
        return -1;
    if (!v->memory) {
        snprintf(err, err_size, "out of memory");
        return -1;
    }
    v->f = lcac_fed_join(v->o, err, err_size);
    if (!v->f)
        return -1;
    lcac_fed_input *const ins[] = {&v->state, &v->forces};
    const dds_topic_descriptor_t *const types[] = {&lcac_fom_CraftState_desc,
                                                   &lcac_fom_OverlandForces_desc};
    if (lcac_fed_inputs_open(ins, types, 2, v->f, v->o->craft_id, &v->inputs_made, err,
                             err_size) != 0)
        return -1;
    v->writer = lcac_fed_open_writer(v->f, &lcac_fom_EntityState_desc, LCAC_TOPIC_ENTITY_STATE,
                                     "lcac::entity_view", err, err_size);
    if (v->writer < 0)
        return -1;
    lcac_fed_set_state(v->f, lcac_fom_READY, 0);
    return lcac_fed_wait_all_joined(v->f, v->o->timeout_s, err, err_size) != 0 ||
                   lcac_fed_run_start(&v->run, v->f, v->world.frames * LCAC_FRAME_TICKS,
                                      v->o->timeout_s, err, err_size) != 0
               ? -1
               : 0;
}

static void entity_close(entity_fed *v)
{
    if (v->inputs_made > 1)
        lcac_fed_input_destroy(&v->forces);
    if (v->inputs_made > 0)
        lcac_fed_input_destroy(&v->state);
    if (v->f)
        lcac_fed_resign(v->f);
    lcac_geodesy_free(v->geo);
    free(v->memory);
    lcac_world_destroy(&v->world);
}

int lcac_entity_federate(const lcac_fed_options *o, const lcac_dis_options *d, char *err,
                         size_t err_size)
{
    entity_fed v = {.o = o, .d = d};
    int rc = lcac_fed_world_load(&v.world, o, err, err_size) != 0 ||
                     entity_open(&v, err, err_size) != 0
                 ? -1
                 : 0;
    if (rc == 0) {
        lcac_fed_set_state(v.f, lcac_fom_RUNNING, 0);
        const lcac_fed_frames frames = {
            .fed = v.f, .run = &v.run, .first = 0, .period_ticks = LCAC_FRAME_TICKS,
            .budget = LCAC_FED_BUDGET_DIS, .ncraft = v.ncraft, .ctx = &v,
            .reset = entity_reset, .craft = entity_craft_frame, .report = entity_report,
            .ack = {v.writer}, .nack = 1};
        rc = lcac_fed_frames_run(&frames, err, err_size);
    }
    entity_close(&v);
    return rc;
}
