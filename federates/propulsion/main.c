/* lcac-propulsion: the propulsion federate (propulsion.h). */
#include <stdio.h>

#include "fed_world.h"
#include "lcac/exit_codes.h"
#include "propulsion.h"

static const char extra_usage[] =
    "Publishes FanFlow(T) and PropulsionForces(T) for every frame from\n"
    "PilotControls(T), CraftState(T), BagPressure(T-5), WeightBalance and\n"
    "InitialConditions.\n";

int main(int argc, char **argv)
{
    lcac_fed_install_signals();
    lcac_fed_options o;
    const int rc = lcac_fed_parse_args(argc, argv, "propulsion", extra_usage, &o);
    if (rc != 0)
        return rc > 0 ? LCAC_EXIT_OK : LCAC_EXIT_USAGE;
    const int world = lcac_fed_check_world(&o);
    if (world != LCAC_EXIT_OK)
        return world;
    char err[512];
    if (lcac_propulsion_federate(&o, err, sizeof err) != 0) {
        lcac_fed_log_options(&o, LCAC_LOG_ERROR, "%s", err);
        return LCAC_EXIT_FAILED;
    }
    return LCAC_EXIT_OK;
}
