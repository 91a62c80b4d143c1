/*
 * motion.h - the motion federate: the craft's equations of motion (core
 * lcac_motion_step, SUNDIALS CVODE) as a federate.
 *
 * Reads InitialConditions and WeightBalance (static data), then for each
 * frame T the overland forces(T) and the propulsion forces(T); publishes
 * CraftState(0), the initial state, then state(T + 5) integrated from
 * state(T) with the sum of the two wrenches held over the frame.  The
 * same call with the same inputs as lcac-sim (core/sim/sim.c), so a
 * lockstep run reproduces lcac-sim's states bit for bit.
 */
#ifndef LCAC_MOTION_FEDERATE_H
#define LCAC_MOTION_FEDERATE_H

#include <stddef.h>

#include "fed.h"
#include "fed_standby.h"

/* The options lcac-motion adds to the common ones (for --help). */
extern const char lcac_motion_usage[];

/*
 * Run the motion federate with options o until the scenario's last frame,
 * a stop (signal or STOP command) or an error.  Returns 0 on a clean
 * finish or stop, -1 with a message in err (an input that did not come
 * within o->timeout_s, naming the topic and the tick; the integrator
 * failing; overland reporting a refused step; a refused peer).
 */
int lcac_motion_federate(const lcac_fed_options *o, char *err, size_t err_size);

/* As a hot standby of the primary motion (fed_standby.h) when sb->standby. */
int lcac_motion_federate_with(const lcac_fed_options *o, const lcac_fed_standby_options *sb,
                              char *err, size_t err_size);

#endif
