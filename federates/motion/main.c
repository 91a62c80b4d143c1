/*
 * lcac-motion: the motion federate (motion.h).  Exit statuses:
 * lcac/exit_codes.h.
 */
#include <stdio.h>

#include "fed_world.h"
#include "lcac/exit_codes.h"
#include "motion.h"

int main(int argc, char **argv)
{
    lcac_fed_install_signals();
    lcac_fed_standby_options sb;
    if (lcac_fed_take_standby_options(&argc, argv, "lcac-motion", "motion", &sb) != 0)
        return LCAC_EXIT_USAGE;
    lcac_fed_options o;
    const int rc = lcac_fed_parse_args(argc, argv, "motion", lcac_motion_usage, &o);
    if (rc != 0)
        return rc > 0 ? LCAC_EXIT_OK : LCAC_EXIT_USAGE;
    const int world = lcac_fed_check_world(&o);
    if (world != LCAC_EXIT_OK)
        return world;
    char err[512];
    if (lcac_motion_federate_with(&o, &sb, err, sizeof err) != 0) {
        lcac_fed_log_options(&o, LCAC_LOG_ERROR, "%s", err);
        return LCAC_EXIT_FAILED;
    }
    return LCAC_EXIT_OK;
}
