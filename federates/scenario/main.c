/* lcac-scenario: the scenario federate (scenario.h). */
#include <stdio.h>
#include <string.h>

#include "fed_args.h"
#include "fed_world.h"
#include "lcac/exit_codes.h"
#include "scenario.h"

static const char extra_usage[] =
    "Publishes InitialConditions once (the scenario's trim) and PilotControls\n"
    "for every frame, reading CraftState(T-5) from motion for the pilot, and\n"
    "is the instructor: START, and the FREEZE, RUN and RESET of the scenario's\n"
    "instructor timeline and of lcac-instructor's requests, with a snapshot of every\n"
    "federate's state every --snapshot-every seconds for a rewind.\n" LCAC_SCENARIO_OPTIONS_USAGE;

int main(int argc, char **argv)
{
    lcac_fed_install_signals();
    lcac_scenario_fed_options so = LCAC_SCENARIO_FED_OPTIONS_DEFAULT;
    if (lcac_scenario_take_options(&argc, argv, &so) != 0)
        return LCAC_EXIT_USAGE;
    lcac_fed_options o;
    const int rc = lcac_fed_parse_args(argc, argv, "scenario", extra_usage, &o);
    if (rc != 0)
        return rc > 0 ? LCAC_EXIT_OK : LCAC_EXIT_USAGE;
    const int world = lcac_fed_check_world(&o);
    if (world != LCAC_EXIT_OK)
        return world;
    char err[512];
    if (lcac_scenario_federate_with(&o, &so, err, sizeof err) != 0) {
        lcac_fed_log_options(&o, LCAC_LOG_ERROR, "%s", err);
        return LCAC_EXIT_FAILED;
    }
    return LCAC_EXIT_OK;
}
