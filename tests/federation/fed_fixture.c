/*
 * fed_fixture.c - a federate of the runtime tests (fed_fixture.h).
 */
#include "fed_fixture.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

lcac_fed *fed_fixture_join(const char *name, const char *role, const char *exercise, int domain,
                           int first, int count)
{
    lcac_fed_options o;
    memset(&o, 0, sizeof o);
    snprintf(o.role, sizeof o.role, "%s", role);
    snprintf(o.name, sizeof o.name, "%s", name);
    o.domain_id = domain;
    snprintf(o.exercise, sizeof o.exercise, "%s", exercise);
    o.craft_id = first;
    o.craft_count = count;
    snprintf(o.qos_path, sizeof o.qos_path, "%s", LCAC_QOS_FILE_PATH);
    o.timeout_s = 5.0;
    o.quiet = getenv("TEST_VERBOSE") == NULL;
    char err[512];
    lcac_fed *f = lcac_fed_join(&o, err, sizeof err);
    if (!f)
        fail_msg("join: %s", err);
    return f;
}
