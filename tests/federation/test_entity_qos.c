/*
 * test_entity_qos - the entity view's profile (qos/lcac_qos.xml,
 * lcac::entity_view) against readers that know nothing of it: a Cyclone
 * reader with the default QoS but reliability RELIABLE and durability
 * TRANSIENT_LOCAL, created after the writer wrote, matches it with no
 * incompatible QoS on either end and takes at once the last sample of each
 * craft and nothing older (keep last 1 per instance for a late reader);
 * the same reader on a writer of the craft's own topics (forces_owned:
 * exclusive ownership) is refused with REQUESTED_INCOMPATIBLE_QOS on the
 * ownership policy, which is why the view exists.  And the profile's
 * policies: shared ownership, no deadline, automatic liveliness with an
 * infinite lease, keep last 1 in the history and the durability service.
 * Domain 165, loopback.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>
#include <dds/dds.h>

#include "fom.h"
#include "lcac.h"
#include "qos.h"

#define TEST_DOMAIN 165
#define WAIT_STEPS 500 /* of 10 ms */

static lcac_qos_library *lib;
/* the writers' participant, and the tool's: a process of its own would
 * be another participant, and Cyclone reports incompatible QoS only
 * between participants */
static dds_entity_t participant, tool_participant;

static dds_qos_t *profile(const char *name, enum lcac_qos_entity e)
{
    char err[512] = "";
    dds_qos_t *q = lcac_qos_create(lib, name, e, err, sizeof err);
    if (!q)
        fail_msg("%s", err);
    return q;
}

/* A tool's reader of the topic named name: Cyclone's defaults
 * everywhere (its topic too), reliable and transient local. */
static dds_entity_t tool_reader(const dds_topic_descriptor_t *desc, const char *name)
{
    const dds_entity_t topic = dds_create_topic(tool_participant, desc, name, NULL, NULL);
    assert_true(topic > 0);
    dds_qos_t *q = dds_create_qos();
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
    const dds_entity_t rd = dds_create_reader(tool_participant, topic, q, NULL);
    dds_delete_qos(q);
    assert_true(rd > 0);
    return rd;
}

static dds_entity_t profile_writer(dds_entity_t topic, const char *name)
{
    dds_qos_t *q = profile(name, LCAC_QOS_WRITER);
    const dds_entity_t wr = dds_create_writer(participant, topic, q, NULL);
    dds_delete_qos(q);
    assert_true(wr > 0);
    return wr;
}

static lcac_fom_EntityState entity(int craft_id, long long tick)
{
    lcac_fom_EntityState e;
    memset(&e, 0, sizeof e);
    e.craft_id = craft_id;
    e.tick = tick;
    e.time_s = (double)tick / 150.0;
    snprintf(e.marking, sizeof e.marking, "LCAC %d", craft_id);
    return e;
}

static void the_profile_asks_nothing_of_a_reader(void **state)
{
    (void)state;
    for (int k = 0; k < 3; k++) {
        dds_qos_t *q = profile("lcac::entity_view", (enum lcac_qos_entity)k);
        dds_ownership_kind_t own;
        dds_liveliness_kind_t live;
        dds_duration_t lease, deadline = DDS_INFINITY;
        dds_durability_kind_t dur;
        dds_history_kind_t hist;
        int32_t depth;
        assert_true(dds_qget_ownership(q, &own));
        assert_int_equal(own, DDS_OWNERSHIP_SHARED);
        assert_true(dds_qget_liveliness(q, &live, &lease));
        assert_int_equal(live, DDS_LIVELINESS_AUTOMATIC);
        assert_true(lease == DDS_INFINITY);
        (void)dds_qget_deadline(q, &deadline);
        assert_true(deadline == DDS_INFINITY);
        assert_true(dds_qget_durability(q, &dur));
        assert_int_equal(dur, DDS_DURABILITY_TRANSIENT_LOCAL);
        assert_true(dds_qget_history(q, &hist, &depth));
        if (k != LCAC_QOS_READER) { /* what the writer keeps per craft */
            assert_int_equal(hist, DDS_HISTORY_KEEP_LAST);
            assert_int_equal(depth, 1);
        }
        dds_delete_qos(q);
    }
}

/* Wait until rd holds n samples; then take them into got. */
static int take_n(dds_entity_t rd, lcac_fom_EntityState *got, int n)
{
    void *ptrs[8];
    dds_sample_info_t infos[8];
    for (int i = 0; i < 8; i++)
        ptrs[i] = &got[i];
    int have = 0;
    for (int waited = 0; waited < WAIT_STEPS && have < n; waited++) {
        const dds_return_t k = dds_take(rd, ptrs + have, infos + have, (size_t)(8 - have),
                                        (uint32_t)(8 - have));
        have += k > 0 ? (int)k : 0;
        if (have < n)
            dds_sleepfor(DDS_MSECS(10));
    }
    dds_sleepfor(DDS_MSECS(100)); /* nothing more is on its way */
    const dds_return_t more = dds_take(rd, ptrs + have, infos + have, (size_t)(8 - have),
                                       (uint32_t)(8 - have));
    return have + (more > 0 ? (int)more : 0);
}

static void a_default_reader_joins_late_and_gets_each_crafts_last(void **state)
{
    (void)state;
    dds_qos_t *tq = profile("lcac::entity_view", LCAC_QOS_TOPIC);
    const dds_entity_t topic = dds_create_topic(participant, &lcac_fom_EntityState_desc,
                                                LCAC_TOPIC_ENTITY_STATE, tq, NULL);
    dds_delete_qos(tq);
    assert_true(topic > 0);
    const dds_entity_t wr = profile_writer(topic, "lcac::entity_view");
    const lcac_fom_EntityState sent[] = {entity(1, 0), entity(2, 0), entity(1, 5),
                                         entity(2, 5), entity(1, 10)};
    for (size_t i = 0; i < sizeof sent / sizeof sent[0]; i++)
        assert_int_equal(dds_write(wr, &sent[i]), DDS_RETCODE_OK);
    const dds_entity_t rd = tool_reader(&lcac_fom_EntityState_desc, LCAC_TOPIC_ENTITY_STATE);
    lcac_fom_EntityState got[8];
    assert_int_equal(take_n(rd, got, 2), 2);
    for (int i = 0; i < 2; i++) /* instance order is Cyclone's */
        assert_true(got[i].craft_id == 1 ? got[i].tick == 10 : got[i].tick == 5);
    assert_int_not_equal(got[0].craft_id, got[1].craft_id);
    dds_requested_incompatible_qos_status_t ri;
    dds_offered_incompatible_qos_status_t oi;
    dds_subscription_matched_status_t m;
    assert_int_equal(dds_get_requested_incompatible_qos_status(rd, &ri), DDS_RETCODE_OK);
    assert_int_equal(dds_get_offered_incompatible_qos_status(wr, &oi), DDS_RETCODE_OK);
    assert_int_equal(dds_get_subscription_matched_status(rd, &m), DDS_RETCODE_OK);
    assert_int_equal(ri.total_count, 0);
    assert_int_equal(oi.total_count, 0);
    assert_int_equal(m.current_count, 1);
    /* then the frames, as they are written */
    const lcac_fom_EntityState next = entity(2, 10);
    assert_int_equal(dds_write(wr, &next), DDS_RETCODE_OK);
    assert_int_equal(take_n(rd, got, 1), 1);
    assert_true(got[0].craft_id == 2 && got[0].tick == 10);
    dds_delete(rd);
    dds_delete(wr);
    dds_delete(topic);
}

/* The craft's own topics shut such a reader out: exclusive ownership. */
static void the_same_reader_is_refused_by_an_owned_topic(void **state)
{
    (void)state;
    dds_qos_t *tq = profile("lcac::forces_owned", LCAC_QOS_TOPIC);
    const dds_entity_t topic = dds_create_topic(participant, &lcac_fom_CraftState_desc,
                                                LCAC_TOPIC_CRAFT_STATE, tq, NULL);
    dds_delete_qos(tq);
    assert_true(topic > 0);
    const dds_entity_t wr = profile_writer(topic, "lcac::forces_owned_primary");
    const dds_entity_t rd = tool_reader(&lcac_fom_CraftState_desc, LCAC_TOPIC_CRAFT_STATE);
    dds_requested_incompatible_qos_status_t ri = {0};
    dds_offered_incompatible_qos_status_t oi = {0};
    for (int waited = 0; waited < WAIT_STEPS && (ri.total_count == 0 || oi.total_count == 0);
         waited++) {
        assert_int_equal(dds_get_requested_incompatible_qos_status(rd, &ri), DDS_RETCODE_OK);
        assert_int_equal(dds_get_offered_incompatible_qos_status(wr, &oi), DDS_RETCODE_OK);
        if (ri.total_count == 0 || oi.total_count == 0)
            dds_sleepfor(DDS_MSECS(10));
    }
    print_message("requested incompatible %u (policy %u), offered incompatible %u (policy %u)\n",
                  (unsigned)ri.total_count, (unsigned)ri.last_policy_id,
                  (unsigned)oi.total_count, (unsigned)oi.last_policy_id);
    assert_int_equal(ri.total_count, 1);
    assert_int_equal(ri.last_policy_id, DDS_OWNERSHIP_QOS_POLICY_ID);
    assert_int_equal(oi.total_count, 1);
    assert_int_equal(oi.last_policy_id, DDS_OWNERSHIP_QOS_POLICY_ID);
    dds_delete(rd);
    dds_delete(wr);
    dds_delete(topic);
}

static int setup(void **state)
{
    (void)state;
    char err[1024] = "";
    if (lcac_qos_library_load(LCAC_QOS_FILE_PATH, &lib, err, sizeof err) != 0) {
        print_error("%s\n", err);
        return -1;
    }
    participant = dds_create_participant(TEST_DOMAIN, NULL, NULL);
    tool_participant = dds_create_participant(TEST_DOMAIN, NULL, NULL);
    return participant > 0 && tool_participant > 0 ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    dds_delete(tool_participant);
    dds_delete(participant);
    lcac_qos_library_free(lib);
    return 0;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(the_profile_asks_nothing_of_a_reader),
        cmocka_unit_test(a_default_reader_joins_late_and_gets_each_crafts_last),
        cmocka_unit_test(the_same_reader_is_refused_by_an_owned_topic),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
