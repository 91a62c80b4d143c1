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

int lcac_fed_world_load(lcac_fed_world *w, const lcac_fed_options *o, lcac_fed_options *opt,
                        char *err, size_t err_size)
{
    memset(w, 0, sizeof *w);
    if (lcac_load_craft(NULL, &w->craft, err, err_size) != 0 ||
        lcac_load_types(NULL, &w->types, err, err_size) != 0 ||
        lcac_load_scenario(o->scenario, &w->types, &w->scenario, err, err_size) != 0)
        return -1;
    w->have_scenario = 1;
    if (lcac_ground_build(&w->scenario, &w->ground, err, err_size) != 0)
        return -1;
    w->have_ground = 1;
    *opt = *o;
    opt->terrain_hash = lcac_terrain_hash(&w->ground.terrain);
    return 0;
}

int lcac_fed_world_inputs(lcac_fed_world *w, lcac_fed *f, int craft_id, int ncraft, char *err,
                          size_t err_size)
{
    w->ncraft = ncraft > 0 ? ncraft : 1;
    w->gc_offset_body_ft = calloc((size_t)w->ncraft, sizeof *w->gc_offset_body_ft);
    if (!w->gc_offset_body_ft) {
        snprintf(err, err_size, "out of memory");
        return -1;
    }
    if (lcac_fed_input_init(&w->state_in, f, &lcac_fom_CraftState_desc, LCAC_TOPIC_CRAFT_STATE,
                            "lcac::forces_owned_primary", sizeof(lcac_fom_CraftState),
                            offsetof(lcac_fom_CraftState, tick),
                            offsetof(lcac_fom_CraftState, craft_id), craft_id,
                            lcac_fed_validate_state, err, err_size) != 0)
        return -1;
    if (lcac_fed_input_init(&w->weight_in, f, &lcac_fom_WeightBalance_desc,
                            LCAC_TOPIC_WEIGHT_BALANCE, "lcac::static_data",
                            sizeof(lcac_fom_WeightBalance), offsetof(lcac_fom_WeightBalance, tick),
                            offsetof(lcac_fom_WeightBalance, craft_id), craft_id,
                            lcac_fed_validate_weight, err, err_size) != 0) {
        lcac_fed_input_fini(&w->state_in);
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

int lcac_fed_world_start(lcac_fed_world *w, lcac_fed *f, const lcac_fed_options *o,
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
    if (lcac_fed_run_start(run, f, LCAC_FRAME_TICKS * lcac_sim_frame_count(&w->scenario),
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

void lcac_fed_world_close_inputs(lcac_fed_world *w)
{
    if (!w->have_inputs)
        return;
    lcac_fed_input_fini(&w->weight_in);
    lcac_fed_input_fini(&w->state_in);
    w->have_inputs = 0;
}

void lcac_fed_world_free(lcac_fed_world *w)
{
    lcac_fed_world_close_inputs(w);
    if (w->have_ground)
        lcac_ground_free(&w->ground);
    if (w->have_scenario)
        lcac_scenario_free(&w->scenario);
    w->have_ground = w->have_scenario = 0;
    free(w->gc_offset_body_ft);
    w->gc_offset_body_ft = NULL;
}
