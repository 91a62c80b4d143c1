/*
 * fed_world.h - what the two terrain federates (media, visual) set up
 * alike: the world they measure (the craft's geometry, the terrain types,
 * the scenario and its ground: terrain database and feature index),
 * their two inputs (every craft's CraftState and WeightBalance, and the GC
 * offset each craft's weight gives) and the start of their run, fresh or
 * rejoining.
 */
#ifndef LCAC_FED_WORLD_H
#define LCAC_FED_WORLD_H

#include "fed.h"
#include "fed_input.h"
#include "fed_run.h"
#include "ground.h"
#include "load.h"
#include "sim.h"

typedef struct lcac_fed_world {
    lcac_craft_params craft;
    lcac_terrain_types types;
    lcac_scenario scenario;
    lcac_ground ground;
    lcac_fed_input state_in, weight_in;
    double (*gc_offset_body_ft)[3]; /* per craft of the set, from its WeightBalance */
    int ncraft;
    int have_scenario, have_ground, have_inputs;
} lcac_fed_world;

/* Load the craft, the types, o's scenario and its ground into w (zeroed
 * first); *opt becomes *o with the ground's terrain hash, which the
 * federate joins with.  0, or -1 with err (the file and line of bad
 * input); lcac_fed_world_free frees what was loaded either way. */
int lcac_fed_world_load(lcac_fed_world *w, const lcac_fed_options *o, lcac_fed_options *opt,
                        char *err, size_t err_size);

/* The CraftState and WeightBalance inputs of the ncraft craft from
 * craft_id (lcac_fed_input_init, the forces_owned_primary and static_data
 * profiles, range-checked).  0, or -1 with err. */
int lcac_fed_world_inputs(lcac_fed_world *w, lcac_fed *f, int craft_id, int ncraft, char *err,
                          size_t err_size);

/* How a federate rejoining a run (o->rejoin, fed_rejoin.h) finds its place
 * and rebuilds its memory: run started, *first its first tick. */
typedef int (*lcac_fed_world_rejoin_fn)(void *ctx, lcac_fed_run *run, long long *first,
                                        char *err, size_t err_size);

/* The start of the run: fresh (READY, every federate joined, the weights,
 * START, RUNNING at tick 0: *first = 0) or, with o->rejoin, the weights
 * and then rejoin(ctx, ...).  0 to run the frames from *first; 1 when asked
 * to stop meanwhile; -1 with err. */
int lcac_fed_world_start(lcac_fed_world *w, lcac_fed *f, const lcac_fed_options *o,
                         lcac_fed_run *run, lcac_fed_world_rejoin_fn rejoin, void *ctx,
                         long long *first, char *err, size_t err_size);

/* The late inputs and missed deadlines of both inputs, into the status. */
void lcac_fed_world_report(lcac_fed_world *w, lcac_fed *f);

/* The inputs (before the federate resigns: they are its readers)... */
void lcac_fed_world_close_inputs(lcac_fed_world *w);
/* ...and the rest (after). */
void lcac_fed_world_free(lcac_fed_world *w);

#endif
