/*
 * fed_admit.h - who may speak in an exercise.
 *
 * A shared training network carries participants that are not part of the
 * exercise: a stale build, a test tool, another vendor's writer.  None of
 * them may change the run.  So a federate admits a peer from its status,
 * and only then hears it:
 *
 *   the role      one of the federation's (lcac_fed_admit_role_known);
 *   the hashes    its object model and (both having one) terrain database
 *                 equal to this federate's;
 *   the claim     a role is held by one participant at a time, two for the
 *                 roles that run a hot standby beside the primary
 *                 (lcac_fed_admit_role_claims); a later claimant under
 *                 another name is refused (the same name from a new
 *                 participant is that federate restarted).
 *
 * A peer that fails is refused: ignored from then on, its samples too,
 * logged once with the reason (both hashes, or the role and its holder)
 * and counted; the exercise goes on as before.  A federate never refuses
 * itself because of a peer.
 *
 * And a sample counts only when its writer belongs to an admitted
 * participant of a role that publishes its topic
 * (lcac_fom_role_publishes): whatever its values, anyone else's is
 * refused and counted, so a second writer cannot make a run depend on
 * which sample arrived first.
 *
 * The writer of a sample is known by its publication handle; its
 * participant (GUID) is asked of DDS once per writer and reader and kept
 * in a small cache (lcac_fed_writer_cache), so that the per-frame path
 * does not allocate.
 */
#ifndef LCAC_FED_ADMIT_H
#define LCAC_FED_ADMIT_H

#include <stddef.h>
#include <stdint.h>

#include <dds/dds.h>

#include "lcac.h"

#include "fed_roles.h"

/* Writers remembered, per federate; a flood of writers only costs lookups. */
#define LCAC_FED_WRITER_CACHE 128

/* 1 when role is a role of the federation (the eight federates, the
 * external pilot, the instructor's console, the launcher), else 0. */
int lcac_fed_admit_role_known(const char *role);

/* How many participants may hold role at once: 2 for the roles that run a
 * hot standby (overland, motion), else 1. */
int lcac_fed_admit_role_claims(const char *role);

/* 1 when role publishes topic (the topic table in idl/README.md; the
 * pilot's controls from the role "pilot", held by the scenario while its
 * timeline flies the craft or by an external pilot; the console's
 * requests on the control topic), else 0. */
int lcac_fom_role_publishes(const char *topic, const char *role);

/* A role held by an active peer (alive, not leaving), for the claim rule. */
typedef struct lcac_fed_claim {
    const char *name, *role;
} lcac_fed_claim;

/* Whether status s may be admitted by a federate (self_name, self_role,
 * its hashes) whose active peers hold claims[0..n): 0, or -1 with the
 * reason in msg ("role 'x' is not a role of the federation", "object
 * model hash A differs from ours B", "role 'overland' is held by 'ov'").
 * A claim of s's own name does not count: that is the federate
 * restarted. */
int lcac_fed_admit_check(const lcac_fom_FederateStatus *s, uint64_t fom_hash,
                         uint64_t terrain_hash, const char *self_name, const char *self_role,
                         const lcac_fed_claim *claims, size_t n, char *msg, size_t size);

typedef struct lcac_fed_writer_entry {
    dds_entity_t reader;
    dds_instance_handle_t writer;
    dds_guid_t participant;
    int admitted; /* 1 once its samples on reader were found its topic owner's: for good */
} lcac_fed_writer_entry;

typedef struct lcac_fed_writer_cache {
    lcac_fed_writer_entry e[LCAC_FED_WRITER_CACHE];
    size_t n, next; /* entries used; the next to replace when full */
} lcac_fed_writer_cache;

/* The participant of the writer of a sample read on reader (its sample
 * info's publication_handle): from the cache, else from DDS (then kept).
 * 0, or -1 when DDS does not know the writer (no longer matched). */
int lcac_fed_writer_participant(lcac_fed_writer_cache *c, dds_entity_t reader,
                                dds_instance_handle_t writer, dds_guid_t *participant);

/* Learn now the participant of every writer matched with reader: a
 * writer that leaves before its samples are taken (a console that
 * publishes a request and exits) is then still known. */
void lcac_fed_writer_cache_refresh(lcac_fed_writer_cache *c, dds_entity_t reader);

/* The cache's entry of writer on reader, or NULL (not asked of DDS yet). */
lcac_fed_writer_entry *lcac_fed_writer_find(lcac_fed_writer_cache *c, dds_entity_t reader,
                                            dds_instance_handle_t writer);

/* 1 when a and b are the same participant. */
int lcac_fed_guid_equal(const dds_guid_t *a, const dds_guid_t *b);

#endif
