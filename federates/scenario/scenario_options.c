/*
 * scenario_options.c - the scenario federate's own options, for
 * lcac-scenario and for lcac-host hosting it (scenario.h).
 */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fed_args.h"
#include "lcac/exit_codes.h"
#include "scenario.h"

int lcac_scenario_take_options(int *argc, char **argv, lcac_scenario_fed_options *so)
{
    const char *pilot = NULL, *every = NULL;
    if (lcac_fed_take_option(argc, argv, "--pilot", &pilot) < 0)
        return lcac_usage_error(argv[0], "option '--pilot' needs a value");
    if (lcac_fed_take_option(argc, argv, "--snapshot-every", &every) < 0)
        return lcac_usage_error(argv[0], "option '--snapshot-every' needs a value");
    if (pilot && strcmp(pilot, "external") != 0 && strcmp(pilot, "scenario") != 0)
        return lcac_usage_error(argv[0], "--pilot: scenario or external, got '%s'", pilot);
    if (pilot)
        so->external_pilot = strcmp(pilot, "external") == 0;
    if (every) {
        char *end;
        errno = 0;
        const double s = strtod(every, &end);
        if (errno || end == every || *end != '\0' || !(s >= 0.0 && s <= 3600.0))
            return lcac_usage_error(argv[0], "--snapshot-every: seconds in [0, 3600], got '%s'",
                                    every);
        so->snapshot_every_s = s;
    }
    return 0;
}
