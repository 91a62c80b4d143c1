/*
 * initial.h - a run's initial conditions, what every federate takes from
 * before tick 0: the scenario's start state, the cushion and bag pressures
 * and the fan speed, from the KINSOL hover trim (lcac/trim.h) or resting
 * on the hull with the fans stopped.  lcac-sim starts from it, and the
 * scenario federate publishes it as InitialConditions.
 */
#ifndef LCAC_INITIAL_H
#define LCAC_INITIAL_H

#include <stddef.h>

#include "ground.h"
#include "lcac/craft.h"
#include "lcac/cushion.h"
#include "lcac/scenario.h"
#include "lcac/state.h"
#include "lcac/weight.h"

/* The initial conditions (what a federation takes from before tick 0). */
typedef struct lcac_initial {
    lcac_craft_state state;        /* state(0) */
    double p_psf[LCAC_COMPARTMENTS]; /* cushion pressures, gauge */
    double p_bag_psf;
    double fan_speed_rpm;
} lcac_initial;

/* The scenario's start: the KINSOL hover trim, or resting on the hull with
 * the fans stopped, on the ground and with the features near the start.
 * 0, or -1 with a message in err. */
int lcac_initial_conditions(const lcac_craft_params *craft, const lcac_scenario *sc,
                            const lcac_ground *ground, const lcac_mass_props *mass,
                            lcac_initial *out, char *err, size_t err_size);

#endif
