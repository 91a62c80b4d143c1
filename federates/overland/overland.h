/*
 * overland.h - the overland federate: the cushion core (lcac_cushion_step,
 * the paper's overland dynamics model) behind the federation's topics.
 *
 * For each frame T it reads the craft state(T), the visual's terrain
 * points with tick < T (tick 0 at T = 0), the media(T - 5) (media(0) at
 * T = 0), the fan flow(T) and the weight and balance, turns the 15 points
 * into the 25 grid heights with the terrain feedback model, steps the
 * cushion and publishes the overland forces(T) and the bag pressure(T).
 * The same calls with the same inputs as lcac-sim (core/sim/sim.c).
 */
#ifndef LCAC_OVERLAND_FEDERATE_H
#define LCAC_OVERLAND_FEDERATE_H

#include <stddef.h>

#include "fed.h"
#include "lcac/solver.h"

/* The options lcac-overland adds to the common ones (for --help). */
extern const char lcac_overland_usage[];

/*
 * Run the overland federate with options o until the scenario's last
 * frame, a stop (signal or STOP command) or an error.  Returns 0 on a
 * clean finish or stop, -1 with a message in err (an input that did not
 * come within o->timeout_s, naming the topic and the tick; the cushion
 * step refusing its input; the craft reaching water, where the overwater
 * model this project does not have would take over; a refused peer).
 */
int lcac_overland_federate(const lcac_fed_options *o, char *err, size_t err_size);

/* Its own options: the pressure solution (lcac/solver.h; the federation's
 * runs use the default, the paper's real-time scheme). */
typedef struct lcac_overland_fed_options {
    enum lcac_solver_kind solver;
    int substeps;
    int standby;           /* a hot standby of the primary called primary (fed_standby.h) */
    char primary[LCAC_FED_NAME_LEN];
} lcac_overland_fed_options;

int lcac_overland_federate_with(const lcac_fed_options *o, const lcac_overland_fed_options *oo,
                                char *err, size_t err_size);

#endif
