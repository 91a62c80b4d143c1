/*
 * qos.h - the federation's QoS profiles, read from qos/lcac_qos.xml.
 *
 * The file is in the OMG DDS-XML QoS profile syntax (DDS Consolidated XML
 * Syntax, "qos_library" / "qos_profile" / "datareader_qos" ...), so another
 * vendor's DDS can load the same file.  Cyclone DDS 0.10 cannot read such a
 * file itself, so this module parses it with libxml2 and builds dds_qos_t
 * from it; every federate gets its QoS here by profile name and sets none
 * in its own code.
 */
#ifndef LCAC_FED_QOS_H
#define LCAC_FED_QOS_H

#include <stddef.h>

#include <dds/dds.h>

typedef struct lcac_qos_library lcac_qos_library;

enum lcac_qos_entity { LCAC_QOS_TOPIC = 0, LCAC_QOS_READER = 1, LCAC_QOS_WRITER = 2 };

/* Parse the profile file.  0, or -1 with "FILE:LINE: message" in err
 * (malformed XML, an unknown element or policy value, a bad duration). */
int lcac_qos_library_load(const char *path, lcac_qos_library **out, char *err, size_t err_size);
int lcac_qos_library_parse(const char *name, const char *text, size_t len, lcac_qos_library **out,
                           char *err, size_t err_size);
void lcac_qos_library_free(lcac_qos_library *lib);

/* A new dds_qos_t for the profile "library::profile" (e.g. "lcac::state_30hz")
 * and the entity kind, profile inheritance (base_name) applied; the caller
 * deletes it with dds_delete_qos.  NULL with a message naming the profile
 * when it is unknown. */
dds_qos_t *lcac_qos_create(const lcac_qos_library *lib, const char *profile,
                           enum lcac_qos_entity entity, char *err, size_t err_size);

/* The data folder's qos/lcac_qos.xml (lcac/data_dir.h), or LCAC_QOS_FILE
 * from the environment when it is set and not empty. */
const char *lcac_qos_default_path(void);

#endif
