/*
 * scenario.h - the scenario federate: the initial conditions and the pilot.
 *
 * It builds the scenario's ground and mass properties, computes the
 * initial conditions (lcac_initial_conditions: the KINSOL hover trim or the
 * resting start) and publishes them once as InitialConditions (static_data,
 * kept for late joiners).  Then for every frame T it publishes
 * PilotControls(T): the scenario's timeline at T and, when the scenario has
 * a pilot, the heading and track holds from state(T - 5) (the initial state
 * at T = 0), exactly as lcac-sim's frame (core/sim/sim.c).  It reads
 * CraftState(T - 5) from motion for T > 0.  It is also the instructor
 * (instructor.h): START, and the timeline's and lcac-instructor's FREEZE,
 * RUN, RESET and STOP.  With an external pilot it publishes no
 * PilotControls: another program does (another vendor's DDS, README.md).
 */
#ifndef LCAC_FED_SCENARIO_H
#define LCAC_FED_SCENARIO_H

#include <stddef.h>

#include "fed.h"
#include "fed_snapshots.h"

/* Run the scenario federate with options o for the scenario's frames.
 * 0 on a clean finish; -1 with a message in err (bad scenario, no trim,
 * an input that did not come within o->timeout_s, DDS failure, refused). */
int lcac_scenario_federate(const lcac_fed_options *o, char *err, size_t err_size);

typedef struct lcac_scenario_fed_options {
    int external_pilot;      /* --pilot external: PilotControls come from another program */
    double snapshot_every_s; /* --snapshot-every S: the snapshots' period (fed_snapshots.h);
                              * 0 none */
} lcac_scenario_fed_options;

/* The defaults: the scenario flies the craft, a snapshot every 10 s. */
#define LCAC_SCENARIO_FED_OPTIONS_DEFAULT                                                          \
    ((lcac_scenario_fed_options){.snapshot_every_s = LCAC_FED_SNAPSHOT_EVERY_S_DEFAULT})

/* The scenario federate's own options, as --help shows them. */
#define LCAC_SCENARIO_OPTIONS_USAGE                                                                \
    "  --pilot WHO            scenario (default): the scenario's timeline flies the craft;\n"   \
    "                         external: another program publishes PilotControls(T)\n"          \
    "  --snapshot-every S     the instructor's snapshots, for a rewind: every S seconds\n"     \
    "                         of run time (0 none, up to 3600; default 10)\n"

/* Take --pilot and --snapshot-every out of argv into *so (which holds the
 * defaults or earlier values): 0, or LCAC_EXIT_USAGE with the message. */
int lcac_scenario_take_options(int *argc, char **argv, lcac_scenario_fed_options *so);

int lcac_scenario_federate_with(const lcac_fed_options *o, const lcac_scenario_fed_options *so,
                                char *err, size_t err_size);

#endif
