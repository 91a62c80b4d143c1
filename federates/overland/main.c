/*
 * lcac-overland: the overland federate (overland.h).  Exit statuses:
 * lcac/exit_codes.h.
 */
#include <stdio.h>
#include <stdlib.h>

#include "fed_args.h"
#include "fed_world.h"
#include "lcac/exit_codes.h"
#include "overland.h"

int main(int argc, char **argv)
{
    lcac_fed_install_signals();
    const char *solver = NULL, *substeps = NULL;
    if (lcac_fed_take_option(&argc, argv, "--solver", &solver) < 0 ||
        lcac_fed_take_option(&argc, argv, "--substeps", &substeps) < 0) {
        return lcac_usage_error(argv[0], "--solver and --substeps need a value");
    }
    lcac_overland_fed_options oo = {LCAC_SOLVER_REALTIME, 1, {0, "overland"}};
    if (lcac_fed_take_standby_options(&argc, argv, "lcac-overland", "overland", &oo.sb) != 0)
        return LCAC_EXIT_USAGE;
    if (solver && lcac_solver_parse(solver, &oo.solver) != 0) {
        return lcac_usage_error(argv[0], "--solver: realtime, single or reference, got '%s'",
                                solver);
    }
    if (substeps) {
        char *end;
        const long n = strtol(substeps, &end, 10);
        if (end == substeps || *end || n < 1 || n > LCAC_SOLVER_MAX_SUBSTEPS) {
            return lcac_usage_error(argv[0], "--substeps: an integer 1..%d, got '%s'",
                                    LCAC_SOLVER_MAX_SUBSTEPS, substeps);
        }
        oo.substeps = (int)n;
    }
    lcac_fed_options o;
    const int rc = lcac_fed_parse_args(argc, argv, "overland", lcac_overland_usage, &o);
    if (rc != 0)
        return rc > 0 ? LCAC_EXIT_OK : LCAC_EXIT_USAGE;
    const int world = lcac_fed_check_world(&o);
    if (world != LCAC_EXIT_OK)
        return world;
    char err[512];
    if (lcac_overland_federate_with(&o, &oo, err, sizeof err) != 0) {
        lcac_fed_log_options(&o, LCAC_LOG_ERROR, "%s", err);
        return LCAC_EXIT_FAILED;
    }
    return LCAC_EXIT_OK;
}
