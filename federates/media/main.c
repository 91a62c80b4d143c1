/*
 * main.c - lcac-media: the media federate as a program (media.h).
 */
#include <stdio.h>

#include "fed_world.h"
#include "lcac/exit_codes.h"
#include "media.h"

int main(int argc, char **argv)
{
    lcac_fed_options o;
    lcac_fed_install_signals();
    const int rc = lcac_fed_parse_args(
        argc, argv, "media",
        "Publishes TerrainMedia at 30 Hz (and CollisionEvent on a change) from CraftState.\n", &o);
    if (rc != 0)
        return rc > 0 ? LCAC_EXIT_OK : LCAC_EXIT_USAGE;
    const int world = lcac_fed_check_world(&o);
    if (world != LCAC_EXIT_OK)
        return world;
    char err[512];
    if (lcac_media_federate(&o, err, sizeof err) != 0) {
        lcac_fed_log_options(&o, LCAC_LOG_ERROR, "%s", err);
        return LCAC_EXIT_FAILED;
    }
    return LCAC_EXIT_OK;
}
