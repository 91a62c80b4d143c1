/*
 * fed_roles.c - the federation's roles (fed_roles.h).
 */
#include "fed_roles.h"

#include <string.h>

const char *const lcac_fed_roles[LCAC_FED_N_ROLES] = {"scenario",   "weight",   "visual", "media",
                                                      "propulsion", "overland", "motion", "recorder"};

int lcac_fed_role_index(const char *role)
{
    for (int i = 0; role && i < LCAC_FED_N_ROLES; i++)
        if (strcmp(role, lcac_fed_roles[i]) == 0)
            return i;
    return -1;
}
