/*
 * entity_options.h - lcac-entity's own command line: the identity its
 * entities carry, with the DIS gateway's options and defaults (site 1,
 * application 1, force 1, entity type 1.3.225.11.1.0.0; dis_options.h), so
 * that the two name each craft alike.
 */
#ifndef LCAC_ENTITY_OPTIONS_H
#define LCAC_ENTITY_OPTIONS_H

#include <stddef.h>

#include "dis_options.h"

/* d at the gateway's defaults, then --dis-site, --dis-application,
 * --dis-force and --entity-type taken out of argv into it.  The gateway's
 * options about PDUs (--dis, --every-frame, --dis-version, --dis-exercise)
 * are refused: this federate sends none.  0, or -1 with a message in err. */
int lcac_entity_take_options(int *argc, char **argv, lcac_dis_options *d, char *err,
                             size_t err_size);

extern const char lcac_entity_usage[];

#endif
