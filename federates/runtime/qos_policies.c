/*
 * qos_policies.c - each DDS-XML policy element applied to a Cyclone
 * dds_qos_t, and the table of which entity kinds each policy belongs to
 * (qos_private.h).  The tables here (policies and their entities, the
 * enumerations) are the one place the XML names map to Cyclone's.
 */
#include "qos_private.h"

#include <errno.h>
#include <limits.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xmlerror.h>

/* ---- enumerations -------------------------------------------------------- */

static const enum_value reliability_kinds[] = {
    {"BEST_EFFORT_RELIABILITY_QOS", DDS_RELIABILITY_BEST_EFFORT},
    {"RELIABLE_RELIABILITY_QOS", DDS_RELIABILITY_RELIABLE},
};
static const enum_value history_kinds[] = {
    {"KEEP_LAST_HISTORY_QOS", DDS_HISTORY_KEEP_LAST},
    {"KEEP_ALL_HISTORY_QOS", DDS_HISTORY_KEEP_ALL},
};
static const enum_value durability_kinds[] = {
    {"VOLATILE_DURABILITY_QOS", DDS_DURABILITY_VOLATILE},
    {"TRANSIENT_LOCAL_DURABILITY_QOS", DDS_DURABILITY_TRANSIENT_LOCAL},
    {"TRANSIENT_DURABILITY_QOS", DDS_DURABILITY_TRANSIENT},
    {"PERSISTENT_DURABILITY_QOS", DDS_DURABILITY_PERSISTENT},
};
static const enum_value liveliness_kinds[] = {
    {"AUTOMATIC_LIVELINESS_QOS", DDS_LIVELINESS_AUTOMATIC},
    {"MANUAL_BY_PARTICIPANT_LIVELINESS_QOS", DDS_LIVELINESS_MANUAL_BY_PARTICIPANT},
    {"MANUAL_BY_TOPIC_LIVELINESS_QOS", DDS_LIVELINESS_MANUAL_BY_TOPIC},
};
static const enum_value ownership_kinds[] = {
    {"SHARED_OWNERSHIP_QOS", DDS_OWNERSHIP_SHARED},
    {"EXCLUSIVE_OWNERSHIP_QOS", DDS_OWNERSHIP_EXCLUSIVE},
};
static const enum_value destination_order_kinds[] = {
    {"BY_RECEPTION_TIMESTAMP_DESTINATIONORDER_QOS", DDS_DESTINATIONORDER_BY_RECEPTION_TIMESTAMP},
    {"BY_SOURCE_TIMESTAMP_DESTINATIONORDER_QOS", DDS_DESTINATIONORDER_BY_SOURCE_TIMESTAMP},
};

/* ---- policies ------------------------------------------------------------ */

/*
 * Each applies one policy element to q: the fields it names over the
 * value q already holds (inherited), else over the DDS default.
 */
typedef int (*policy_fn)(const load_ctx *c, xmlNodePtr p, dds_qos_t *q, enum lcac_qos_entity e);

#define DEFAULT_MAX_BLOCKING DDS_MSECS(100)

static int apply_reliability(const load_ctx *c, xmlNodePtr p, dds_qos_t *q, enum lcac_qos_entity e)
{
    static const char *const names[] = {"kind", "max_blocking_time"};
    xmlNodePtr f[2];
    dds_reliability_kind_t kind =
        e == LCAC_QOS_WRITER ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT;
    dds_duration_t blocking = DEFAULT_MAX_BLOCKING;
    int k;

    if (qos_policy_fields(c, p, names, 2, f) < 0)
        return -1;
    (void)dds_qget_reliability(q, &kind, &blocking);
    if (f[0]) {
        if (qos_read_enum(c, f[0], reliability_kinds, N_OF(reliability_kinds), &k) < 0)
            return -1;
        kind = (dds_reliability_kind_t)k;
    }
    if (f[1] && qos_read_duration(c, f[1], &blocking) < 0)
        return -1;
    dds_qset_reliability(q, kind, blocking);
    return 0;
}

static int apply_history(const load_ctx *c, xmlNodePtr p, dds_qos_t *q, enum lcac_qos_entity e)
{
    static const char *const names[] = {"kind", "depth"};
    xmlNodePtr f[2];
    dds_history_kind_t kind = DDS_HISTORY_KEEP_LAST;
    int32_t depth = 1;
    int k;

    (void)e;
    if (qos_policy_fields(c, p, names, 2, f) < 0)
        return -1;
    (void)dds_qget_history(q, &kind, &depth);
    if (f[0]) {
        if (qos_read_enum(c, f[0], history_kinds, N_OF(history_kinds), &k) < 0)
            return -1;
        kind = (dds_history_kind_t)k;
    }
    if (f[1] && qos_read_int(c, f[1], 1, false, &depth) < 0)
        return -1;
    dds_qset_history(q, kind, depth);
    return 0;
}

static int apply_durability(const load_ctx *c, xmlNodePtr p, dds_qos_t *q, enum lcac_qos_entity e)
{
    static const char *const names[] = {"kind"};
    xmlNodePtr f[1];
    dds_durability_kind_t kind = DDS_DURABILITY_VOLATILE;
    int k;

    (void)e;
    if (qos_policy_fields(c, p, names, 1, f) < 0)
        return -1;
    (void)dds_qget_durability(q, &kind);
    if (f[0]) {
        if (qos_read_enum(c, f[0], durability_kinds, N_OF(durability_kinds), &k) < 0)
            return -1;
        kind = (dds_durability_kind_t)k;
    }
    dds_qset_durability(q, kind);
    return 0;
}

static int apply_durability_service(const load_ctx *c, xmlNodePtr p, dds_qos_t *q,
                                    enum lcac_qos_entity e)
{
    static const char *const names[] = {"service_cleanup_delay", "history_kind", "history_depth",
                                        "max_samples", "max_instances",
                                        "max_samples_per_instance"};
    xmlNodePtr f[6];
    dds_duration_t cleanup = 0;
    dds_history_kind_t kind = DDS_HISTORY_KEEP_LAST;
    int32_t depth = 1, max_samples = -1, max_instances = -1, max_per_instance = -1;
    int k;

    (void)e;
    if (qos_policy_fields(c, p, names, 6, f) < 0)
        return -1;
    (void)dds_qget_durability_service(q, &cleanup, &kind, &depth, &max_samples, &max_instances,
                                      &max_per_instance);
    if (f[0] && qos_read_duration(c, f[0], &cleanup) < 0)
        return -1;
    if (f[1]) {
        if (qos_read_enum(c, f[1], history_kinds, N_OF(history_kinds), &k) < 0)
            return -1;
        kind = (dds_history_kind_t)k;
    }
    if ((f[2] && qos_read_int(c, f[2], 1, false, &depth) < 0) ||
        (f[3] && qos_read_int(c, f[3], 1, true, &max_samples) < 0) ||
        (f[4] && qos_read_int(c, f[4], 1, true, &max_instances) < 0) ||
        (f[5] && qos_read_int(c, f[5], 1, true, &max_per_instance) < 0))
        return -1;
    dds_qset_durability_service(q, cleanup, kind, depth, max_samples, max_instances,
                                max_per_instance);
    return 0;
}

static int apply_resource_limits(const load_ctx *c, xmlNodePtr p, dds_qos_t *q,
                                 enum lcac_qos_entity e)
{
    /* initial_samples and initial_instances are allocation hints Cyclone has
     * no equivalent of: checked, then ignored. */
    static const char *const names[] = {"max_samples", "max_instances", "max_samples_per_instance",
                                        "initial_samples", "initial_instances"};
    xmlNodePtr f[5];
    int32_t max_samples = -1, max_instances = -1, max_per_instance = -1, hint;

    (void)e;
    if (qos_policy_fields(c, p, names, 5, f) < 0)
        return -1;
    (void)dds_qget_resource_limits(q, &max_samples, &max_instances, &max_per_instance);
    if ((f[0] && qos_read_int(c, f[0], 1, true, &max_samples) < 0) ||
        (f[1] && qos_read_int(c, f[1], 1, true, &max_instances) < 0) ||
        (f[2] && qos_read_int(c, f[2], 1, true, &max_per_instance) < 0) ||
        (f[3] && qos_read_int(c, f[3], 1, false, &hint) < 0) ||
        (f[4] && qos_read_int(c, f[4], 1, false, &hint) < 0))
        return -1;
    dds_qset_resource_limits(q, max_samples, max_instances, max_per_instance);
    return 0;
}

/* The policies that are one duration field: which field, and Cyclone's
 * getter and setter. */
static int one_duration(const load_ctx *c, xmlNodePtr p, const char *field, dds_duration_t *d)
{
    const char *const names[] = {field};
    xmlNodePtr f[1];

    if (qos_policy_fields(c, p, names, 1, f) < 0)
        return -1;
    return f[0] ? qos_read_duration(c, f[0], d) : 0;
}

static int apply_deadline(const load_ctx *c, xmlNodePtr p, dds_qos_t *q, enum lcac_qos_entity e)
{
    dds_duration_t d = DDS_INFINITY;

    (void)e;
    (void)dds_qget_deadline(q, &d);
    if (one_duration(c, p, "period", &d) < 0)
        return -1;
    dds_qset_deadline(q, d);
    return 0;
}

static int apply_latency_budget(const load_ctx *c, xmlNodePtr p, dds_qos_t *q,
                                enum lcac_qos_entity e)
{
    dds_duration_t d = 0;

    (void)e;
    (void)dds_qget_latency_budget(q, &d);
    if (one_duration(c, p, "duration", &d) < 0)
        return -1;
    dds_qset_latency_budget(q, d);
    return 0;
}

static int apply_lifespan(const load_ctx *c, xmlNodePtr p, dds_qos_t *q, enum lcac_qos_entity e)
{
    dds_duration_t d = DDS_INFINITY;

    (void)e;
    (void)dds_qget_lifespan(q, &d);
    if (one_duration(c, p, "duration", &d) < 0)
        return -1;
    dds_qset_lifespan(q, d);
    return 0;
}

static int apply_time_based_filter(const load_ctx *c, xmlNodePtr p, dds_qos_t *q,
                                   enum lcac_qos_entity e)
{
    dds_duration_t d = 0;

    (void)e;
    (void)dds_qget_time_based_filter(q, &d);
    if (one_duration(c, p, "minimum_separation", &d) < 0)
        return -1;
    dds_qset_time_based_filter(q, d);
    return 0;
}

static int apply_liveliness(const load_ctx *c, xmlNodePtr p, dds_qos_t *q, enum lcac_qos_entity e)
{
    static const char *const names[] = {"kind", "lease_duration"};
    xmlNodePtr f[2];
    dds_liveliness_kind_t kind = DDS_LIVELINESS_AUTOMATIC;
    dds_duration_t lease = DDS_INFINITY;
    int k;

    (void)e;
    if (qos_policy_fields(c, p, names, 2, f) < 0)
        return -1;
    (void)dds_qget_liveliness(q, &kind, &lease);
    if (f[0]) {
        if (qos_read_enum(c, f[0], liveliness_kinds, N_OF(liveliness_kinds), &k) < 0)
            return -1;
        kind = (dds_liveliness_kind_t)k;
    }
    if (f[1] && qos_read_duration(c, f[1], &lease) < 0)
        return -1;
    dds_qset_liveliness(q, kind, lease);
    return 0;
}

static int apply_ownership(const load_ctx *c, xmlNodePtr p, dds_qos_t *q, enum lcac_qos_entity e)
{
    static const char *const names[] = {"kind"};
    xmlNodePtr f[1];
    dds_ownership_kind_t kind = DDS_OWNERSHIP_SHARED;
    int k;

    (void)e;
    if (qos_policy_fields(c, p, names, 1, f) < 0)
        return -1;
    (void)dds_qget_ownership(q, &kind);
    if (f[0]) {
        if (qos_read_enum(c, f[0], ownership_kinds, N_OF(ownership_kinds), &k) < 0)
            return -1;
        kind = (dds_ownership_kind_t)k;
    }
    dds_qset_ownership(q, kind);
    return 0;
}

static int apply_destination_order(const load_ctx *c, xmlNodePtr p, dds_qos_t *q,
                                   enum lcac_qos_entity e)
{
    static const char *const names[] = {"kind"};
    xmlNodePtr f[1];
    dds_destination_order_kind_t kind = DDS_DESTINATIONORDER_BY_RECEPTION_TIMESTAMP;
    int k;

    (void)e;
    if (qos_policy_fields(c, p, names, 1, f) < 0)
        return -1;
    (void)dds_qget_destination_order(q, &kind);
    if (f[0]) {
        if (qos_read_enum(c, f[0], destination_order_kinds, N_OF(destination_order_kinds), &k) < 0)
            return -1;
        kind = (dds_destination_order_kind_t)k;
    }
    dds_qset_destination_order(q, kind);
    return 0;
}

/* ownership_strength and transport_priority: one <value>, a long that the
 * DDS-XML schema restricts to non-negative. */
static int one_value(const load_ctx *c, xmlNodePtr p, int32_t *v)
{
    static const char *const names[] = {"value"};
    xmlNodePtr f[1];

    if (qos_policy_fields(c, p, names, 1, f) < 0)
        return -1;
    return f[0] ? qos_read_int(c, f[0], 0, false, v) : 0;
}

static int apply_ownership_strength(const load_ctx *c, xmlNodePtr p, dds_qos_t *q,
                                    enum lcac_qos_entity e)
{
    int32_t v = 0;

    (void)e;
    (void)dds_qget_ownership_strength(q, &v);
    if (one_value(c, p, &v) < 0)
        return -1;
    dds_qset_ownership_strength(q, v);
    return 0;
}

static int apply_transport_priority(const load_ctx *c, xmlNodePtr p, dds_qos_t *q,
                                    enum lcac_qos_entity e)
{
    int32_t v = 0;

    (void)e;
    (void)dds_qget_transport_priority(q, &v);
    if (one_value(c, p, &v) < 0)
        return -1;
    dds_qset_transport_priority(q, v);
    return 0;
}

static int apply_writer_data_lifecycle(const load_ctx *c, xmlNodePtr p, dds_qos_t *q,
                                       enum lcac_qos_entity e)
{
    static const char *const names[] = {"autodispose_unregistered_instances"};
    xmlNodePtr f[1];
    bool autodispose = true;

    (void)e;
    if (qos_policy_fields(c, p, names, 1, f) < 0)
        return -1;
    (void)dds_qget_writer_data_lifecycle(q, &autodispose);
    if (f[0] && qos_read_bool(c, f[0], &autodispose) < 0)
        return -1;
    dds_qset_writer_data_lifecycle(q, autodispose);
    return 0;
}

static int apply_reader_data_lifecycle(const load_ctx *c, xmlNodePtr p, dds_qos_t *q,
                                       enum lcac_qos_entity e)
{
    static const char *const names[] = {"autopurge_nowriter_samples_delay",
                                        "autopurge_disposed_samples_delay"};
    xmlNodePtr f[2];
    dds_duration_t nowriter = DDS_INFINITY, disposed = DDS_INFINITY;

    (void)e;
    if (qos_policy_fields(c, p, names, 2, f) < 0)
        return -1;
    (void)dds_qget_reader_data_lifecycle(q, &nowriter, &disposed);
    if ((f[0] && qos_read_duration(c, f[0], &nowriter) < 0) ||
        (f[1] && qos_read_duration(c, f[1], &disposed) < 0))
        return -1;
    dds_qset_reader_data_lifecycle(q, nowriter, disposed);
    return 0;
}

#define T (1u << LCAC_QOS_TOPIC)
#define R (1u << LCAC_QOS_READER)
#define W (1u << LCAC_QOS_WRITER)

/* Every policy this loader maps, with the entities it belongs to (the DDS
 * specification's table of QoS policies). */
static const struct policy {
    const char *name;
    unsigned entities;
    policy_fn apply;
} policies[] = {
    {"durability", T | R | W, apply_durability},
    {"durability_service", T | W, apply_durability_service},
    {"deadline", T | R | W, apply_deadline},
    {"latency_budget", T | R | W, apply_latency_budget},
    {"liveliness", T | R | W, apply_liveliness},
    {"reliability", T | R | W, apply_reliability},
    {"destination_order", T | R | W, apply_destination_order},
    {"history", T | R | W, apply_history},
    {"resource_limits", T | R | W, apply_resource_limits},
    {"transport_priority", T | W, apply_transport_priority},
    {"lifespan", T | W, apply_lifespan},
    {"ownership", T | R | W, apply_ownership},
    {"ownership_strength", W, apply_ownership_strength},
    {"time_based_filter", R, apply_time_based_filter},
    {"writer_data_lifecycle", W, apply_writer_data_lifecycle},
    {"reader_data_lifecycle", R, apply_reader_data_lifecycle},
};

#undef T
#undef R
#undef W

/* DDS policies that exist but that a federation profile must not set, and why. */
static const struct refused {
    const char *name;
    const char *why;
} refused_policies[] = {
    {"partition", "the federate runtime sets the partition from the exercise name"},
    {"presentation", "a publisher/subscriber policy, not used by the federation"},
    {"entity_factory", "a participant/publisher/subscriber policy, not used by the federation"},
    {"user_data", "not used by the federation (this loader does not map it)"},
    {"topic_data", "not used by the federation (this loader does not map it)"},
    {"group_data", "not used by the federation (this loader does not map it)"},
};

/* Apply every policy element of one entity element (<datawriter_qos> ...) to q. */
int qos_apply_entity(const load_ctx *c, xmlNodePtr ent, enum lcac_qos_entity e, dds_qos_t *q)
{
    xmlNodePtr seen[N_OF(policies)] = {0};
    xmlNodePtr p = NULL;
    int bad = 0;
    size_t i;

    while ((p = qos_next_element(c, ent, p, &bad)) != NULL) {
        for (i = 0; i < N_OF(policies) && strcmp(qos_nm(p), policies[i].name) != 0; i++)
            ;
        if (i == N_OF(policies)) {
            size_t j;
            for (j = 0; j < N_OF(refused_policies); j++)
                if (strcmp(qos_nm(p), refused_policies[j].name) == 0)
                    return qos_fail(c, p, "<%s> is not allowed in a profile: %s", qos_nm(p),
                                refused_policies[j].why);
            return qos_fail(c, p, "unknown element <%s> in <%s>", qos_nm(p), qos_nm(ent));
        }
        if (!(policies[i].entities & (1u << e)))
            return qos_fail(c, p, "<%s> is not a policy of <%s>", qos_nm(p), qos_nm(ent));
        if (seen[i])
            return qos_fail(c, p, "<%s> given twice in <%s> (first at line %ld)", qos_nm(p), qos_nm(ent),
                        xmlGetLineNo(seen[i]));
        seen[i] = p;
        if (policies[i].apply(c, p, q, e) < 0)
            return -1;
    }
    return bad;
}

