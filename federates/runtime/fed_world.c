/*
 * fed_world.c - the terrain federates' world and inputs (fed_world.h).
 */
#include "fed_world.h"

#include <stddef.h>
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

int lcac_fed_world_inputs(lcac_fed_world *w, lcac_fed *f, int craft_id, char *err,
                          size_t err_size)
{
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
}
