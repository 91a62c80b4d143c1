/*
 * entity_options.c - lcac-entity's identity options (entity_options.h):
 * the DIS gateway's parser, less its options about PDUs.
 */
#include "entity_options.h"

#include <stdio.h>
#include <string.h>

const char lcac_entity_usage[] =
    "Publishes every craft's state as lcac_EntityState (WGS84, SI units), every frame,\n"
    "with QoS any DDS reader matches (qos/lcac_qos.xml, lcac::entity_view).\n"
    "  --dis-site N           the entity ids' site, 1..65534 (default 1)\n"
    "  --dis-application N    their application, 1..65534 (default 1); the entity\n"
    "                         number is the craft id\n"
    "  --dis-force N          force id, 0..255 (default 1, friendly)\n"
    "  --entity-type K.D.C.C.S.S.E   SISO-REF-010 entity type (default 1.3.225.11.1.0.0,\n"
    "                         Landing Craft Air Cushion)\n"
    "  (the DIS gateway's, so that lcac-dis and lcac-entity name each craft alike)\n";

/* The gateway's options this federate has no use for. */
static const char *const PDU_OPTIONS[] = {"--dis", "--every-frame", "--dis-version",
                                          "--dis-exercise"};

int lcac_entity_take_options(int *argc, char **argv, lcac_dis_options *d, char *err,
                             size_t err_size)
{
    lcac_dis_options_default(d);
    for (int i = 1; i < *argc; i++)
        for (size_t k = 0; k < sizeof PDU_OPTIONS / sizeof PDU_OPTIONS[0]; k++)
            if (strcmp(argv[i], PDU_OPTIONS[k]) == 0) {
                snprintf(err, err_size, "%s is the DIS gateway's (lcac-dis); lcac-entity "
                         "sends no PDUs", argv[i]);
                return -1;
            }
    return lcac_dis_take_options(argc, argv, d, err, err_size);
}
