/*
 * overland_input.h - the one place where the overland step's input is put
 * together from what the overland model reads in a frame: the craft state,
 * the 25 grid heights of the terrain feedback, the media sample, the fan
 * flow and the mass properties.  lcac-sim and the overland federate both
 * call it, so their inputs are the same numbers by construction.
 */
#ifndef LCAC_OVERLAND_INPUT_H
#define LCAC_OVERLAND_INPUT_H

#include "lcac/cushion.h"
#include "lcac/media.h"
#include "lcac/scenario.h"

/*
 * Fill *in for one overland frame.  Friction under each skirt segment is
 * the media's; the skirt drag coefficient is its terrain type's in types
 * (0 off the database or for a type index types does not hold); the
 * features are the media's (in->features points into *media, which must
 * outlive the step).  dt_s is the frame period, s.
 */
void lcac_overland_input(const lcac_craft_state *state,
                         const double terrain_alt_ft[LCAC_GRID_POINTS],
                         const lcac_media_sample *media, const lcac_terrain_types *types,
                         const lcac_fan_flow *fan, const lcac_mass_props *mass, double dt_s,
                         lcac_cushion_input *in);

#endif
