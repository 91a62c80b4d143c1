/* lcac-weight: the weight-and-balance federate (weight.h). */
#include <stdio.h>

#include "fed_world.h"
#include "lcac/exit_codes.h"
#include "weight.h"

static const char extra_usage[] =
    "Publishes WeightBalance once (kept for late joiners) and stays joined\n"
    "until the other federates have left, a STOP command, or --timeout\n"
    "seconds with no other federate alive.\n";

int main(int argc, char **argv)
{
    lcac_fed_install_signals();
    lcac_fed_options o;
    const int rc = lcac_fed_parse_args(argc, argv, "weight", extra_usage, &o);
    if (rc != 0)
        return rc > 0 ? LCAC_EXIT_OK : LCAC_EXIT_USAGE;
    const int world = lcac_fed_check_world(&o);
    if (world != LCAC_EXIT_OK)
        return world;
    char err[512];
    if (lcac_weight_federate(&o, err, sizeof err) != 0) {
        lcac_fed_log_options(&o, LCAC_LOG_ERROR, "%s", err);
        return LCAC_EXIT_FAILED;
    }
    return LCAC_EXIT_OK;
}
