/*
 * qos_private.h - what the QoS loader's files share: the library's
 * profiles, the load's context for messages, and the steps each file
 * offers the others (qos_xml.c reads the DDS-XML document and its values,
 * qos_policies.c applies policy elements to a dds_qos_t, qos.c resolves
 * the profiles and is the public interface, qos.h).
 */
#ifndef LCAC_QOS_PRIVATE_H
#define LCAC_QOS_PRIVATE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include <libxml/tree.h>

#include "qos.h"

/* DDS-XML 1.0 (formal/18-10-01) uses the http URI; later drafts spell it https. */
#define DDSXML_NS       "http://www.omg.org/spec/DDS-XML"
#define DDSXML_NS_HTTPS "https://www.omg.org/spec/DDS-XML"
#define N_ENTITIES     3
#define VALUE_CAP      128   /* longest value text accepted (an enum name is < 64) */
#define MAX_FILE_BYTES ((size_t)64 * 1024 * 1024)

enum resolve_state { UNRESOLVED = 0, RESOLVING, RESOLVED };

typedef struct qos_profile {
    char *name;                    /* "library::profile" */
    long line;                     /* of its <qos_profile> element */
    xmlNodePtr node;               /* while loading only (the document is freed after) */
    enum resolve_state state;
    dds_qos_t *qos[N_ENTITIES];    /* indexed by enum lcac_qos_entity */
} qos_profile;

struct lcac_qos_library {
    char *file;                    /* the name messages carry */
    qos_profile *profiles;
    size_t n, cap;
};

/* What every step of a load needs: where messages go. */
typedef struct load_ctx {
    const char *file;
    char *err;
    size_t err_size;
    lcac_qos_library *lib;
} load_ctx;

/* The XML element of each entity kind, indexed by enum lcac_qos_entity. */
extern const char *const qos_entity_element[N_ENTITIES];

typedef struct enum_value {
    const char *name;
    int value;
} enum_value;

#define N_OF(a) (sizeof(a) / sizeof((a)[0]))

/* ---- qos_xml.c: messages, the document, its elements and values ---------- */

/* printf into err[err_size] (nothing when err is NULL). */
void qos_put_err(char *err, size_t err_size, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* "FILE:LINE: message" for the element at, into the context's buffer; -1. */
int qos_fail(const load_ctx *c, const xmlNode *at, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* The element's name. */
const char *qos_nm(const xmlNode *n);

/* No namespace (RTI's files) or DDS-XML's. */
int qos_ddsxml_ns(const xmlNode *n);

/* The document of text[len], or NULL with "FILE:LINE: malformed XML: ...". */
xmlDocPtr qos_parse_xml(const load_ctx *c, const char *text, size_t len);

/* The next element child of node after prev (NULL: the first), skipping
 * comments and blank text; NULL at the end.  Sets *bad (and the message)
 * on text that is not blank or on an element outside DDS-XML's namespace. */
xmlNodePtr qos_next_element(const load_ctx *c, xmlNodePtr node, xmlNodePtr prev, int *bad);

/* The element children of a policy, each matched to one of names[0..n)
 * into out[] (NULL when absent).  An unknown or repeated element is an
 * error naming it and the policy. */
int qos_policy_fields(const load_ctx *c, xmlNodePtr policy, const char *const *names, size_t n,
                      xmlNodePtr *out);

/* The text of a value element, blanks around it removed, into buf[cap]. */
int qos_value_text(const load_ctx *c, xmlNodePtr v, char *buf, size_t cap);

/* An enumeration value as the DCPS IDL spells it (RTI's "DDS_" prefix
 * accepted too); an unknown one is an error listing the valid ones. */
int qos_read_enum(const load_ctx *c, xmlNodePtr v, const enum_value *tab, size_t n, int *out);

/* A whole number in [min, INT32_MAX], decimal or 0x hex; LENGTH_UNLIMITED
 * is -1 where unlimited_ok. */
int qos_read_int(const load_ctx *c, xmlNodePtr v, int32_t min, bool unlimited_ok, int32_t *out);

int qos_read_bool(const load_ctx *c, xmlNodePtr v, bool *out);

/* A duration element (<period>, <lease_duration> ...): <sec> and/or
 * <nanosec>, either one infinite making it DDS_INFINITY. */
int qos_read_duration(const load_ctx *c, xmlNodePtr v, dds_duration_t *out);

/* ---- qos_policies.c ------------------------------------------------------- */

/* Apply every policy element of one entity element (<datawriter_qos> ...) to q. */
int qos_apply_entity(const load_ctx *c, xmlNodePtr ent, enum lcac_qos_entity e, dds_qos_t *q);

#endif
