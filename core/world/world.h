/*
 * world.h - what every program of a run loads before it runs: the craft,
 * the terrain types and the scenario (load.h: a file the user names or the
 * built-in copy), and the schedule they share: logical ticks of 1/150 s,
 * frames T = 0, 5, 10, ... (30 Hz) and visual ticks t = 0, 3, 6, ...
 * (50 Hz), as many frames as the scenario's duration holds.  lcac-sim and
 * every federate take the world from here, so they read the same files the
 * same way (federates/README.md, "The schedule every federate follows").
 */
#ifndef LCAC_WORLD_H
#define LCAC_WORLD_H

#include <stddef.h>

#include "lcac/craft.h"
#include "lcac/scenario.h"
#include "lcac/weight.h"

#define LCAC_TICKS_PER_S 150
#define LCAC_FRAME_TICKS 5
#define LCAC_VISUAL_TICKS 3

/* Frames in the scenario's duration. */
long long lcac_sim_frame_count(const lcac_scenario *scenario);

typedef struct lcac_world {
    lcac_craft_params craft;
    lcac_terrain_types types;
    lcac_scenario scenario;
    long long frames;   /* lcac_sim_frame_count(&scenario), at least 1 */
    int loaded;         /* the scenario is held: lcac_world_destroy frees it */
} lcac_world;

/* The built-in craft and terrain types and the scenario (a built-in name
 * or a file, lcac_load_scenario) into w, zeroed first.  0, or -1 with the
 * file and line of bad input, or "scenario 'NAME' has no frame", in err;
 * lcac_world_destroy frees what was loaded either way. */
int lcac_world_load(lcac_world *w, const char *scenario, char *err, size_t err_size);

/* The run's length given on the command line (--duration) over the
 * scenario's, as lcac-sim and every federate of a run take it, and the
 * frames it holds; duration_s <= 0 leaves the scenario's.  0, or -1 with
 * "scenario 'NAME' has no frame in S s" in err. */
int lcac_world_set_duration(lcac_world *w, double duration_s, char *err, size_t err_size);

/* The craft's mass properties at the scenario's gross weight and CG shift
 * (lcac_mass_props_from_weight).  0, or -1 with "scenario 'NAME': bad
 * weight W lbf" in err. */
int lcac_scenario_mass(const lcac_craft_params *craft, const lcac_scenario *sc,
                       lcac_mass_props *mass, char *err, size_t err_size);

void lcac_world_destroy(lcac_world *w);

#endif
