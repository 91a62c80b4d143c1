/*
 * fed_world.h - what the two terrain federates (media, visual) set up
 * alike: the world they measure (the craft's geometry, the terrain types,
 * the scenario and its ground: terrain database and feature index),
 * their two inputs (every craft's CraftState and WeightBalance, and the GC
 * offset each craft's weight gives) and the start of their run, fresh or
 * rejoining.  And what every federate loads first: the world with the
 * run's --duration (lcac_fed_world_load, lcac_fed_check_world).
 */
#ifndef LCAC_FED_WORLD_H
#define LCAC_FED_WORLD_H

#include "fed.h"
#include "fed_frames.h"
#include "fed_input.h"
#include "fed_run.h"
#include "ground.h"
#include "world.h"

typedef struct lcac_fed_world {
    lcac_world world;          /* the craft, the types, the scenario, its frames */
    lcac_ground ground;
    lcac_fed_input state_in, weight_in;
    lcac_fed_run run;               /* the run's course (its origin), once started */
    double (*gc_offset_body_ft)[3]; /* per craft of the set, from its WeightBalance */
    int ncraft;
    int have_ground, have_inputs;
} lcac_fed_world;

/* What every federate loads before it joins: the world of o's scenario
 * (lcac_world_load) with o's --duration over the scenario's, so that every
 * federate of a run counts the same frames.  0, or -1 with err (the file
 * and line of bad input); lcac_world_destroy frees what was loaded either
 * way. */
int lcac_fed_world_load(lcac_world *w, const lcac_fed_options *o, char *err, size_t err_size);

/* A federate program's check before it starts: o's world loads.
 * LCAC_EXIT_OK, or LCAC_EXIT_INPUT with the error in the federate's log,
 * so that a bad file exits with its own status before any join. */
int lcac_fed_check_world(const lcac_fed_options *o);

/* How a federate rejoining a run (o->rejoin, fed_rejoin.h) finds its place
 * and rebuilds its memory: run started, *first its first tick. */
typedef int (*lcac_fed_world_rejoin_fn)(void *ctx, lcac_fed_run *run, long long *first,
                                        char *err, size_t err_size);

/* CraftState(tick) of craft k, waited for until budget_end_s (real time)
 * or o's timeout (lockstep), or NULL with "ROLE tick AT, craft ID: why"
 * in err (at: the federate's own tick, for the message). */
const lcac_fom_CraftState *lcac_fed_world_state(lcac_fed_world *w, const lcac_fed_options *o,
                                                int k, long long tick, long long at,
                                                double budget_end_s, char *err, size_t err_size);

/* The late inputs and missed deadlines of both inputs, into the status. */
void lcac_fed_world_report(lcac_fed_world *w, lcac_fed *f);

/* What a terrain federate gives lcac_fed_world_federate: its world, its
 * options and federate, its per-craft array, how it opens its entities and
 * rejoins a run, its SAVE and RESTORE, and its part of the frame loop. */
typedef struct lcac_fed_world_life {
    lcac_fed_world *w;
    lcac_fed_options *opt;     /* o with the ground's terrain hash */
    lcac_fed **fed;
    void **crafts;             /* o's craft_count elements of craft_size, zeroed */
    size_t craft_size;
    int *ncraft;
    int (*open)(void *ctx, char *err, size_t err_size); /* its writers, its craft's start */
    lcac_fed_world_rejoin_fn rejoin;
    const lcac_fed_run_hooks *hooks;
    /* its part of the frames (period, budget, batch, steps, report, the
     * writers to wait for): the runtime sets fed, run, first and ncraft */
    void (*frames)(void *ctx, lcac_fed_frames *fr);
    void *ctx;
} lcac_fed_world_life;

/* A terrain federate's whole life: its craft array made, the world
 * loaded (the craft, the types, the scenario and its ground), the federate
 * joined as *opt (o with the ground's terrain hash), the world's inputs
 * (every craft's CraftState and WeightBalance) and then its own entities
 * opened, the run started (fresh, or by rejoin with o->rejoin) and its
 * frames run (fed_frames.h); then,
 * whatever failed, the inputs closed, the federate resigned, the world and
 * the craft array freed.  0, or -1 with err. */
int lcac_fed_world_federate(const lcac_fed_world_life *life, const lcac_fed_options *o, char *err,
                            size_t err_size);

#endif
