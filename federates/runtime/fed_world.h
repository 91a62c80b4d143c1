/*
 * fed_world.h - what the two terrain federates (media, visual) set up
 * alike: the world they measure (the craft's geometry, the terrain types,
 * the scenario and its ground: terrain database and feature index) and
 * their two inputs (every craft's CraftState and WeightBalance).
 */
#ifndef LCAC_FED_WORLD_H
#define LCAC_FED_WORLD_H

#include "fed.h"
#include "fed_input.h"
#include "ground.h"
#include "load.h"
#include "sim.h"

typedef struct lcac_fed_world {
    lcac_craft_params craft;
    lcac_terrain_types types;
    lcac_scenario scenario;
    lcac_ground ground;
    lcac_fed_input state_in, weight_in;
    int have_scenario, have_ground, have_inputs;
} lcac_fed_world;

/* Load the craft, the types, o's scenario and its ground into w (zeroed
 * first); *opt becomes *o with the ground's terrain hash, which the
 * federate joins with.  0, or -1 with err (the file and line of bad
 * input); lcac_fed_world_free frees what was loaded either way. */
int lcac_fed_world_load(lcac_fed_world *w, const lcac_fed_options *o, lcac_fed_options *opt,
                        char *err, size_t err_size);

/* The CraftState and WeightBalance inputs of the set of craft from
 * craft_id (lcac_fed_input_init, the forces_owned_primary and static_data
 * profiles, range-checked).  0, or -1 with err. */
int lcac_fed_world_inputs(lcac_fed_world *w, lcac_fed *f, int craft_id, char *err,
                          size_t err_size);

/* The inputs (before the federate resigns: they are its readers)... */
void lcac_fed_world_close_inputs(lcac_fed_world *w);
/* ...and the rest (after). */
void lcac_fed_world_free(lcac_fed_world *w);

#endif
