/*
 * lcac-motion: the motion federate (motion.h).  Exit 0 on a clean finish,
 * 1 on an error, 2 on a usage error.
 */
#include <stdio.h>

#include "motion.h"

int main(int argc, char **argv)
{
    lcac_fed_install_signals();
    lcac_fed_standby_options sb;
    if (lcac_fed_take_standby_options(&argc, argv, "lcac-motion", "motion", &sb) != 0)
        return 2;
    lcac_fed_options o;
    const int rc = lcac_fed_parse_args(argc, argv, "motion", lcac_motion_usage, &o);
    if (rc != 0)
        return rc > 0 ? 0 : 2;
    char err[512];
    if (lcac_motion_federate_with(&o, &sb, err, sizeof err) != 0) {
        fprintf(stderr, "lcac-motion: %s\n", err);
        return 1;
    }
    return 0;
}
