/* lcac-scenario: the scenario federate (scenario.h). */
#include <stdio.h>
#include <string.h>

#include "fed_args.h"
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
        fprintf(stderr, "lcac-scenario: option '--pilot' needs a value (try --help)\n");
        return 2;
    }
    lcac_scenario_fed_options so = {0};
    if (pilot && strcmp(pilot, "external") == 0) {
        so.external_pilot = 1;
    } else if (pilot && strcmp(pilot, "scenario") != 0) {
        fprintf(stderr, "lcac-scenario: --pilot: scenario or external, got '%s'\n", pilot);
        return 2;
    }
    lcac_fed_options o;
    const int rc = lcac_fed_parse_args(argc, argv, "scenario", extra_usage, &o);
    if (rc != 0)
        return rc > 0 ? 0 : 2;
    char err[512];
    if (lcac_scenario_federate_with(&o, &so, err, sizeof err) != 0) {
        fprintf(stderr, "lcac-scenario: %s\n", err);
        return 1;
    }
    return 0;
}
