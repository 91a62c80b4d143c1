/*
 * fed_admit.c - the roles, who publishes what, and the writers' participants
 * (fed_admit.h).
 */
#include "fed_admit.h"

#include <inttypes.h>
#include <stdio.h>
#include <string.h>

#include "fom.h"

/* The roles beside the federates' (lcac_fed_roles) that take part: the
 * pilot's station, the launcher, the instructor's console, the DIS
 * gateway (which publishes none of the topics) and the entity view
 * (lcac-entity, EntityState's publisher, which no federate reads), and
 * the replay (fed_roles.h). */
static const char *const other_roles[] = {"pilot", "launcher", "instructor-console", "dis",
                                          "entity", LCAC_FED_ROLE_REPLAY};

int lcac_fed_admit_role_known(const char *role)
{
    if (lcac_fed_role_index(role) >= 0)
        return 1;
    for (size_t i = 0; role && i < sizeof other_roles / sizeof other_roles[0]; i++)
        if (strcmp(role, other_roles[i]) == 0)
            return 1;
    return 0;
}

int lcac_fed_admit_role_claims(const char *role)
{
    return strcmp(role, "overland") == 0 || strcmp(role, "motion") == 0 ? 2 : 1;
}

/* The holder of s's role that leaves s no claim, or NULL. */
static const char *role_holder(const lcac_fom_FederateStatus *s, const char *self_name,
                               const char *self_role, const lcac_fed_claim *claims, size_t n)
{
    int held = 0;
    const char *holder = NULL;
    if (strcmp(self_role, s->role) == 0) {
        held++;
        holder = self_name;
    }
    for (size_t i = 0; i < n; i++)
        if (strcmp(claims[i].role, s->role) == 0 && strcmp(claims[i].name, s->federate) != 0) {
            held++;
            holder = claims[i].name;
        }
    return held >= lcac_fed_admit_role_claims(s->role) ? holder : NULL;
}

int lcac_fed_admit_check(const lcac_fom_FederateStatus *s, uint64_t fom_hash,
                         uint64_t terrain_hash, const char *self_name, const char *self_role,
                         const lcac_fed_claim *claims, size_t n, char *msg, size_t size)
{
    const char *holder = NULL;
    if (!lcac_fed_admit_role_known(s->role))
        snprintf(msg, size, "role '%s' is not a role of the federation", s->role);
    else if (s->fom_hash != fom_hash)
        snprintf(msg, size,
                 "object model hash 0x%016" PRIx64 " differs from ours 0x%016" PRIx64
                 ": built from another idl/lcac.idl",
                 (uint64_t)s->fom_hash, fom_hash);
    else if (terrain_hash != 0 && s->terrain_hash != 0 && s->terrain_hash != terrain_hash)
        snprintf(msg, size,
                 "terrain database hash 0x%016" PRIx64 " differs from ours 0x%016" PRIx64
                 ": another terrain database",
                 (uint64_t)s->terrain_hash, terrain_hash);
    else if ((holder = role_holder(s, self_name, self_role, claims, n)) != NULL)
        snprintf(msg, size, "role '%s' is held by '%s'", s->role, holder);
    else
        return 0;
    return -1;
}

int lcac_fom_role_publishes(const char *topic, const char *role)
{
    if (!topic || !role)
        return 0;
    if (strcmp(topic, LCAC_TOPIC_FEDERATE_STATUS) == 0)
        return lcac_fed_admit_role_known(role); /* every federate's own */
    /* a recording republished: every topic's samples are the replay's */
    if (strcmp(role, LCAC_FED_ROLE_REPLAY) == 0)
        return 1;
    /* the pilot's controls: from whoever holds the pilot role, the
     * scenario (lcac_fed_hold_role) or an external pilot, never both */
    if (strcmp(topic, LCAC_TOPIC_PILOT_CONTROLS) == 0)
        return strcmp(role, "pilot") == 0;
    const char *owner = lcac_fom_topic_publisher(topic);
    if (owner && strcmp(owner, role) == 0)
        return 1;
    if (strcmp(topic, LCAC_TOPIC_FEDERATION_CONTROL) == 0)
        return strcmp(role, "instructor-console") == 0; /* requests, serial < 0 */
    return 0;
}

int lcac_fed_guid_equal(const dds_guid_t *a, const dds_guid_t *b)
{
    return memcmp(a->v, b->v, sizeof a->v) == 0;
}

lcac_fed_writer_entry *lcac_fed_writer_find(lcac_fed_writer_cache *c, dds_entity_t reader,
                                            dds_instance_handle_t writer)
{
    for (size_t i = 0; i < c->n; i++)
        if (c->e[i].writer == writer && c->e[i].reader == reader)
            return &c->e[i];
    return NULL;
}

int lcac_fed_writer_participant(lcac_fed_writer_cache *c, dds_entity_t reader,
                                dds_instance_handle_t writer, dds_guid_t *participant)
{
    const lcac_fed_writer_entry *known = lcac_fed_writer_find(c, reader, writer);
    if (known) {
        *participant = known->participant;
        return 0;
    }
    dds_builtintopic_endpoint_t *ep = dds_get_matched_publication_data(reader, writer);
    if (!ep)
        return -1;
    *participant = ep->participant_key;
    dds_builtintopic_free_endpoint(ep);
    size_t at = c->n;
    if (c->n < LCAC_FED_WRITER_CACHE)
        c->n++;
    else
        at = c->next++ % LCAC_FED_WRITER_CACHE;
    c->e[at] = (lcac_fed_writer_entry){reader, writer, *participant, 0};
    return 0;
}

void lcac_fed_writer_cache_refresh(lcac_fed_writer_cache *c, dds_entity_t reader)
{
    dds_instance_handle_t wrs[LCAC_FED_WRITER_CACHE];
    const dds_return_t n = dds_get_matched_publications(reader, wrs, LCAC_FED_WRITER_CACHE);
    for (dds_return_t i = 0; i < n && i < LCAC_FED_WRITER_CACHE; i++) {
        dds_guid_t who;
        (void)lcac_fed_writer_participant(c, reader, wrs[i], &who);
    }
}
