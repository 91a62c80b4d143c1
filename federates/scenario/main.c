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
    "instructor timeline and of lcac-instructor's requests.\n"
    "  --pilot WHO     scenario (default): the scenario's timeline flies the craft;\n"
    "                  external: another program publishes PilotControls(T)\n";

int main(int argc, char **argv)
{
    lcac_fed_install_signals();
    const char *pilot = NULL;
    if (lcac_fed_take_option(&argc, argv, "--pilot", &pilot) < 0) {
        return lcac_usage_error(argv[0], "option '--pilot' needs a value");
    }
    lcac_scenario_fed_options so = {0};
    if (pilot && strcmp(pilot, "external") == 0) {
        so.external_pilot = 1;
    } else if (pilot && strcmp(pilot, "scenario") != 0) {
        return lcac_usage_error(argv[0], "--pilot: scenario or external, got '%s'", pilot);
    }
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
