/*
 * lcac-entity: the entity view federate (entity.h).  Exit statuses:
 * lcac/exit_codes.h.
 */
#include <stdio.h>

#include "entity.h"
#include "entity_options.h"
#include "fed_world.h"
#include "lcac/exit_codes.h"

int main(int argc, char **argv)
{
    lcac_fed_install_signals();
    lcac_dis_options d;
    char err[512];
    if (lcac_entity_take_options(&argc, argv, &d, err, sizeof err) != 0)
        return lcac_usage_error(argv[0], "%s", err);
    lcac_fed_options o;
    const int rc = lcac_fed_parse_args(argc, argv, "entity", lcac_entity_usage, &o);
    if (rc != 0)
        return rc > 0 ? LCAC_EXIT_OK : LCAC_EXIT_USAGE;
    const int world = lcac_fed_check_world(&o);
    if (world != LCAC_EXIT_OK)
        return world;
    if (lcac_entity_federate(&o, &d, err, sizeof err) != 0) {
        lcac_fed_log_options(&o, LCAC_LOG_ERROR, "%s", err);
        return LCAC_EXIT_FAILED;
    }
    return LCAC_EXIT_OK;
}
