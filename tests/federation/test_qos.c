/*
 * test_qos.c - the QoS profiles (federates/runtime/qos.c, qos/lcac_qos.xml).
 *
 * Three parts:
 *  - the mapping: small DDS-XML texts of the test's own, one policy at a
 *    time, every enumeration value, every duration form (the infinite
 *    constants too), read back with dds_qget_*; inheritance by base_name;
 *  - the errors a user can make in the file, each with its "FILE:LINE:"
 *    and the words that say what is wrong; nothing printed by libxml2;
 *  - the shipped file: the properties the federation needs of it (finite
 *    deadlines on periodic profiles, liveliness on every writer,
 *    transient-local static data, exclusive ownership with strengths 20 and
 *    10 for the hot standby), and a real Cyclone topic, writer and reader
 *    for every profile that match and carry a sample (domain 91, loopback).
 *
 * The test texts start with HEAD, so their line 4 is the first profile and
 * a one-line policy inside the first entity element is on line 6.
 */
#include <errno.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

#include "fed_run.h"
#include "lcac/data_dir.h"
#include "lcac.h"
#include "qos.h"
#include "world.h"

#ifndef LCAC_QOS_FILE_PATH
#error "LCAC_QOS_FILE_PATH must name qos/lcac_qos.xml"
#endif

#define FAKE "t.xml"
#define HEAD                                          \
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"    \
    "<dds xmlns=\"http://www.omg.org/spec/DDS-XML\">\n" \
    "<qos_library name=\"t\">\n"
#define TAIL "</qos_library>\n</dds>\n"

#define TEST_DOMAIN 91
#define LOOPBACK_URI "<General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces></General>"

static const char *const entity_element[3] = {"topic_qos", "datareader_qos", "datawriter_qos"};

/* ---- helpers ------------------------------------------------------------- */

static lcac_qos_library *parse_ok(const char *text)
{
    lcac_qos_library *lib = NULL;
    char err[1024] = "";

    if (lcac_qos_library_parse(FAKE, text, strlen(text), &lib, err, sizeof err) != 0)
        fail_msg("parse failed: %s\n--- text ---\n%s", err, text);
    assert_non_null(lib);
    return lib;
}

/* The QoS of entity e from profile t::p whose entity element holds policies (line 6). */
static dds_qos_t *mapped(const char *policies, enum lcac_qos_entity e)
{
    char text[8192], err[1024] = "";
    lcac_qos_library *lib;
    dds_qos_t *q;
    int n = snprintf(text, sizeof text,
                     HEAD "<qos_profile name=\"p\">\n<%s>\n%s\n</%s>\n</qos_profile>\n" TAIL,
                     entity_element[e], policies, entity_element[e]);

    assert_true(n > 0 && (size_t)n < sizeof text);
    lib = parse_ok(text);
    q = lcac_qos_create(lib, "t::p", e, err, sizeof err);
    if (!q)
        fail_msg("create failed: %s", err);
    lcac_qos_library_free(lib);
    return q;
}

/* Parsing text fails; the message starts "t.xml:LINE: " and holds part. */
static void parse_fails(const char *text, int line, const char *part)
{
    lcac_qos_library *lib = (lcac_qos_library *)&lib;
    char err[1024] = "", prefix[64];

    if (lcac_qos_library_parse(FAKE, text, strlen(text), &lib, err, sizeof err) == 0) {
        lcac_qos_library_free(lib);
        fail_msg("parse succeeded, expected an error with '%s'\n--- text ---\n%s", part, text);
    }
    assert_null(lib);
    snprintf(prefix, sizeof prefix, FAKE ":%d: ", line);
    if (strncmp(err, prefix, strlen(prefix)) != 0 || !strstr(err, part))
        fail_msg("error '%s'\nexpected to start '%s' and hold '%s'", err, prefix, part);
}

/* A one-line policy text in entity e's element fails at line 6 with part. */
static void policy_fails(const char *policies, enum lcac_qos_entity e, const char *part)
{
    char text[8192];

    snprintf(text, sizeof text, HEAD "<qos_profile name=\"p\">\n<%s>\n%s\n</%s>\n</qos_profile>\n" TAIL,
             entity_element[e], policies, entity_element[e]);
    parse_fails(text, 6, part);
}

#define W LCAC_QOS_WRITER
#define R LCAC_QOS_READER
#define T LCAC_QOS_TOPIC

/* ---- mapping: one policy at a time --------------------------------------- */

static void test_reliability(void **state)
{
    dds_reliability_kind_t kind;
    dds_duration_t blocking;
    dds_qos_t *q;
    int e;

    (void)state;
    for (e = 0; e < 3; e++) {
        q = mapped("<reliability><kind>BEST_EFFORT_RELIABILITY_QOS</kind>"
                   "<max_blocking_time><sec>2</sec><nanosec>5</nanosec></max_blocking_time>"
                   "</reliability>",
                   (enum lcac_qos_entity)e);
        assert_true(dds_qget_reliability(q, &kind, &blocking));
        assert_int_equal(kind, DDS_RELIABILITY_BEST_EFFORT);
        assert_true(blocking == DDS_SECS(2) + 5);
        dds_delete_qos(q);
    }
    q = mapped("<reliability><kind>RELIABLE_RELIABILITY_QOS</kind></reliability>", R);
    assert_true(dds_qget_reliability(q, &kind, &blocking));
    assert_int_equal(kind, DDS_RELIABILITY_RELIABLE);
    assert_true(blocking == DDS_MSECS(100)); /* the DDS default */
    dds_delete_qos(q);
    /* RTI's spelling with the DDS_ prefix is the same value */
    q = mapped("<reliability><kind>DDS_RELIABLE_RELIABILITY_QOS</kind></reliability>", T);
    assert_true(dds_qget_reliability(q, &kind, &blocking));
    assert_int_equal(kind, DDS_RELIABILITY_RELIABLE);
    dds_delete_qos(q);
    /* a field left out takes the DDS default of the entity kind */
    q = mapped("<reliability><max_blocking_time><sec>1</sec></max_blocking_time></reliability>", W);
    assert_true(dds_qget_reliability(q, &kind, &blocking));
    assert_int_equal(kind, DDS_RELIABILITY_RELIABLE);
    assert_true(blocking == DDS_SECS(1));
    dds_delete_qos(q);
    q = mapped("<reliability><max_blocking_time><sec>1</sec></max_blocking_time></reliability>", R);
    assert_true(dds_qget_reliability(q, &kind, &blocking));
    assert_int_equal(kind, DDS_RELIABILITY_BEST_EFFORT);
    dds_delete_qos(q);
}

static void test_history(void **state)
{
    dds_history_kind_t kind;
    int32_t depth;
    dds_qos_t *q;

    (void)state;
    q = mapped("<history><kind>KEEP_LAST_HISTORY_QOS</kind><depth>64</depth></history>", W);
    assert_true(dds_qget_history(q, &kind, &depth));
    assert_int_equal(kind, DDS_HISTORY_KEEP_LAST);
    assert_int_equal(depth, 64);
    dds_delete_qos(q);
    q = mapped("<history><kind>KEEP_ALL_HISTORY_QOS</kind></history>", R);
    assert_true(dds_qget_history(q, &kind, &depth));
    assert_int_equal(kind, DDS_HISTORY_KEEP_ALL);
    dds_delete_qos(q);
    q = mapped("<history>\n  <depth> 3 </depth>\n</history>", T);
    assert_true(dds_qget_history(q, &kind, &depth));
    assert_int_equal(kind, DDS_HISTORY_KEEP_LAST);
    assert_int_equal(depth, 3);
    dds_delete_qos(q);
}

static void test_durability(void **state)
{
    static const struct {
        const char *xml;
        dds_durability_kind_t kind;
    } cases[] = {
        {"VOLATILE_DURABILITY_QOS", DDS_DURABILITY_VOLATILE},
        {"TRANSIENT_LOCAL_DURABILITY_QOS", DDS_DURABILITY_TRANSIENT_LOCAL},
        {"TRANSIENT_DURABILITY_QOS", DDS_DURABILITY_TRANSIENT},
        {"PERSISTENT_DURABILITY_QOS", DDS_DURABILITY_PERSISTENT},
    };
    char text[256];
    dds_durability_kind_t kind;
    size_t i;
    int e;

    (void)state;
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++)
        for (e = 0; e < 3; e++) {
            dds_qos_t *q;
            snprintf(text, sizeof text, "<durability><kind>%s</kind></durability>", cases[i].xml);
            q = mapped(text, (enum lcac_qos_entity)e);
            assert_true(dds_qget_durability(q, &kind));
            assert_int_equal(kind, cases[i].kind);
            dds_delete_qos(q);
        }
}

static void test_durability_service(void **state)
{
    dds_duration_t cleanup;
    dds_history_kind_t kind;
    int32_t depth, ms, mi, mspi;
    dds_qos_t *q;

    (void)state;
    q = mapped("<durability_service>"
               "<service_cleanup_delay><sec>4</sec><nanosec>0</nanosec></service_cleanup_delay>"
               "<history_kind>KEEP_LAST_HISTORY_QOS</history_kind><history_depth>7</history_depth>"
               "<max_samples>100</max_samples><max_instances>LENGTH_UNLIMITED</max_instances>"
               "<max_samples_per_instance>20</max_samples_per_instance>"
               "</durability_service>",
               W);
    assert_true(dds_qget_durability_service(q, &cleanup, &kind, &depth, &ms, &mi, &mspi));
    assert_true(cleanup == DDS_SECS(4));
    assert_int_equal(kind, DDS_HISTORY_KEEP_LAST);
    assert_int_equal(depth, 7);
    assert_int_equal(ms, 100);
    assert_int_equal(mi, -1);
    assert_int_equal(mspi, 20);
    dds_delete_qos(q);
    /* fields left out: cleanup 0, keep_last 1, unlimited */
    q = mapped("<durability_service><history_kind>KEEP_ALL_HISTORY_QOS</history_kind>"
               "</durability_service>",
               T);
    assert_true(dds_qget_durability_service(q, &cleanup, &kind, &depth, &ms, &mi, &mspi));
    assert_true(cleanup == 0);
    assert_int_equal(kind, DDS_HISTORY_KEEP_ALL);
    assert_int_equal(depth, 1);
    assert_int_equal(ms, -1);
    assert_int_equal(mi, -1);
    assert_int_equal(mspi, -1);
    dds_delete_qos(q);
}

/* Every way to write a duration, through the deadline's period. */
static void test_durations(void **state)
{
    static const struct {
        const char *xml;
        dds_duration_t ns;
    } cases[] = {
        {"<sec>0</sec><nanosec>100000000</nanosec>", DDS_MSECS(100)},
        {"<sec>3</sec>", DDS_SECS(3)},
        {"<nanosec>60000000</nanosec>", DDS_MSECS(60)},
        {"<sec>DURATION_INFINITY</sec><nanosec>DURATION_INFINITY</nanosec>", DDS_INFINITY},
        {"<sec>DURATION_INFINITE_SEC</sec><nanosec>DURATION_INFINITE_NSEC</nanosec>",
         DDS_INFINITY},
        {"<sec>DURATION_INFINITY</sec>", DDS_INFINITY},
        {"<nanosec>DURATION_INFINITE_NSEC</nanosec>", DDS_INFINITY},
        {"<sec>2147483647</sec><nanosec>2147483647</nanosec>", DDS_INFINITY},
        {"<sec>DURATION_ZERO_SEC</sec><nanosec>DURATION_ZERO_NSEC</nanosec>", 0},
        {"<sec> 7 </sec>", DDS_SECS(7)},
        {"<sec>1</sec><!-- a comment --><nanosec>5</nanosec>", DDS_SECS(1) + 5},
        {"<nanosec>5</nanosec><sec>1</sec>", DDS_SECS(1) + 5},
        {"<sec>2147483646</sec><nanosec>999999999</nanosec>",
         DDS_SECS(2147483646LL) + 999999999},
    };
    char text[512];
    dds_duration_t d;
    size_t i;

    (void)state;
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        dds_qos_t *q;
        snprintf(text, sizeof text, "<deadline><period>%s</period></deadline>", cases[i].xml);
        q = mapped(text, R);
        assert_true(dds_qget_deadline(q, &d));
        if (d != cases[i].ns)
            fail_msg("%s: %lld ns, expected %lld", cases[i].xml, (long long)d,
                     (long long)cases[i].ns);
        dds_delete_qos(q);
    }
}

static void test_deadline_latency_lifespan_filter(void **state)
{
    dds_duration_t d;
    dds_qos_t *q;
    int e;

    (void)state;
    for (e = 0; e < 3; e++) {
        q = mapped("<deadline><period><sec>0</sec><nanosec>60000000</nanosec></period></deadline>"
                   "<latency_budget><duration><sec>0</sec><nanosec>2000000</nanosec></duration>"
                   "</latency_budget>",
                   (enum lcac_qos_entity)e);
        assert_true(dds_qget_deadline(q, &d));
        assert_true(d == DDS_MSECS(60));
        assert_true(dds_qget_latency_budget(q, &d));
        assert_true(d == DDS_MSECS(2));
        dds_delete_qos(q);
    }
    q = mapped("<lifespan><duration><sec>5</sec></duration></lifespan>", W);
    assert_true(dds_qget_lifespan(q, &d));
    assert_true(d == DDS_SECS(5));
    dds_delete_qos(q);
    q = mapped("<lifespan><duration><sec>DURATION_INFINITY</sec></duration></lifespan>", T);
    assert_true(dds_qget_lifespan(q, &d));
    assert_true(d == DDS_INFINITY);
    dds_delete_qos(q);
    q = mapped("<time_based_filter><minimum_separation><nanosec>20000000</nanosec>"
               "</minimum_separation></time_based_filter>",
               R);
    assert_true(dds_qget_time_based_filter(q, &d));
    assert_true(d == DDS_MSECS(20));
    dds_delete_qos(q);
}

static void test_liveliness(void **state)
{
    static const struct {
        const char *xml;
        dds_liveliness_kind_t kind;
    } cases[] = {
        {"AUTOMATIC_LIVELINESS_QOS", DDS_LIVELINESS_AUTOMATIC},
        {"MANUAL_BY_PARTICIPANT_LIVELINESS_QOS", DDS_LIVELINESS_MANUAL_BY_PARTICIPANT},
        {"MANUAL_BY_TOPIC_LIVELINESS_QOS", DDS_LIVELINESS_MANUAL_BY_TOPIC},
    };
    char text[512];
    dds_liveliness_kind_t kind;
    dds_duration_t lease;
    dds_qos_t *q;
    size_t i;

    (void)state;
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        snprintf(text, sizeof text,
                 "<liveliness><kind>%s</kind><lease_duration><sec>0</sec>"
                 "<nanosec>500000000</nanosec></lease_duration></liveliness>",
                 cases[i].xml);
        q = mapped(text, W);
        assert_true(dds_qget_liveliness(q, &kind, &lease));
        assert_int_equal(kind, cases[i].kind);
        assert_true(lease == DDS_MSECS(500));
        dds_delete_qos(q);
    }
    q = mapped("<liveliness><kind>MANUAL_BY_TOPIC_LIVELINESS_QOS</kind></liveliness>", R);
    assert_true(dds_qget_liveliness(q, &kind, &lease));
    assert_true(lease == DDS_INFINITY);
    dds_delete_qos(q);
    q = mapped("<liveliness><lease_duration><sec>1</sec></lease_duration></liveliness>", R);
    assert_true(dds_qget_liveliness(q, &kind, &lease));
    assert_int_equal(kind, DDS_LIVELINESS_AUTOMATIC);
    assert_true(lease == DDS_SECS(1));
    dds_delete_qos(q);
}

static void test_ownership(void **state)
{
    dds_ownership_kind_t kind;
    int32_t strength;
    dds_qos_t *q;
    int e;

    (void)state;
    for (e = 0; e < 3; e++) {
        q = mapped("<ownership><kind>EXCLUSIVE_OWNERSHIP_QOS</kind></ownership>",
                   (enum lcac_qos_entity)e);
        assert_true(dds_qget_ownership(q, &kind));
        assert_int_equal(kind, DDS_OWNERSHIP_EXCLUSIVE);
        assert_false(dds_qget_ownership_strength(q, &strength));
        dds_delete_qos(q);
        q = mapped("<ownership><kind>SHARED_OWNERSHIP_QOS</kind></ownership>",
                   (enum lcac_qos_entity)e);
        assert_true(dds_qget_ownership(q, &kind));
        assert_int_equal(kind, DDS_OWNERSHIP_SHARED);
        dds_delete_qos(q);
    }
    q = mapped("<ownership><kind>EXCLUSIVE_OWNERSHIP_QOS</kind></ownership>"
               "<ownership_strength><value>20</value></ownership_strength>",
               W);
    assert_true(dds_qget_ownership_strength(q, &strength));
    assert_int_equal(strength, 20);
    dds_delete_qos(q);
    q = mapped("<ownership_strength><value>0x10</value></ownership_strength>", W);
    assert_true(dds_qget_ownership_strength(q, &strength));
    assert_int_equal(strength, 16);
    dds_delete_qos(q);
}

static void test_destination_order(void **state)
{
    dds_destination_order_kind_t kind;
    dds_qos_t *q;
    int e;

    (void)state;
    for (e = 0; e < 3; e++) {
        q = mapped("<destination_order><kind>BY_SOURCE_TIMESTAMP_DESTINATIONORDER_QOS</kind>"
                   "</destination_order>",
                   (enum lcac_qos_entity)e);
        assert_true(dds_qget_destination_order(q, &kind));
        assert_int_equal(kind, DDS_DESTINATIONORDER_BY_SOURCE_TIMESTAMP);
        dds_delete_qos(q);
        q = mapped("<destination_order><kind>BY_RECEPTION_TIMESTAMP_DESTINATIONORDER_QOS</kind>"
                   "</destination_order>",
                   (enum lcac_qos_entity)e);
        assert_true(dds_qget_destination_order(q, &kind));
        assert_int_equal(kind, DDS_DESTINATIONORDER_BY_RECEPTION_TIMESTAMP);
        dds_delete_qos(q);
    }
}

static void test_resource_limits_and_priority(void **state)
{
    int32_t ms, mi, mspi, prio;
    dds_qos_t *q;

    (void)state;
    q = mapped("<resource_limits><max_samples>1000</max_samples><max_instances>10</max_instances>"
               "<max_samples_per_instance>100</max_samples_per_instance></resource_limits>"
               "<transport_priority><value>7</value></transport_priority>",
               W);
    assert_true(dds_qget_resource_limits(q, &ms, &mi, &mspi));
    assert_int_equal(ms, 1000);
    assert_int_equal(mi, 10);
    assert_int_equal(mspi, 100);
    assert_true(dds_qget_transport_priority(q, &prio));
    assert_int_equal(prio, 7);
    dds_delete_qos(q);
    /* initial_samples / initial_instances: schema elements Cyclone has no use for */
    q = mapped("<resource_limits><max_samples>LENGTH_UNLIMITED</max_samples>"
               "<initial_samples>10</initial_samples><initial_instances>2</initial_instances>"
               "</resource_limits>",
               R);
    assert_true(dds_qget_resource_limits(q, &ms, &mi, &mspi));
    assert_int_equal(ms, -1);
    assert_int_equal(mi, -1);
    assert_int_equal(mspi, -1);
    dds_delete_qos(q);
}

static void test_data_lifecycles(void **state)
{
    static const struct {
        const char *xml;
        bool value;
    } cases[] = {{"true", true}, {"false", false}, {"1", true}, {"0", false}};
    char text[256];
    bool autodispose;
    dds_duration_t nowriter, disposed;
    dds_qos_t *q;
    size_t i;

    (void)state;
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        snprintf(text, sizeof text,
                 "<writer_data_lifecycle><autodispose_unregistered_instances>%s"
                 "</autodispose_unregistered_instances></writer_data_lifecycle>",
                 cases[i].xml);
        q = mapped(text, W);
        assert_true(dds_qget_writer_data_lifecycle(q, &autodispose));
        assert_int_equal(autodispose, cases[i].value);
        dds_delete_qos(q);
    }
    q = mapped("<reader_data_lifecycle>"
               "<autopurge_nowriter_samples_delay><sec>2</sec></autopurge_nowriter_samples_delay>"
               "<autopurge_disposed_samples_delay><sec>DURATION_INFINITE_SEC</sec>"
               "<nanosec>DURATION_INFINITE_NSEC</nanosec></autopurge_disposed_samples_delay>"
               "</reader_data_lifecycle>",
               R);
    assert_true(dds_qget_reader_data_lifecycle(q, &nowriter, &disposed));
    assert_true(nowriter == DDS_SECS(2));
    assert_true(disposed == DDS_INFINITY);
    dds_delete_qos(q);
}

/* Each entity element goes to its own entity kind only; absent policies stay absent. */
static void test_entities_apart(void **state)
{
    static const char text[] =
        HEAD "<qos_profile name=\"p\">\n"
             "<topic_qos><deadline><period><sec>1</sec></period></deadline></topic_qos>\n"
             "<datareader_qos><deadline><period><sec>2</sec></period></deadline>"
             "<time_based_filter><minimum_separation><sec>1</sec></minimum_separation>"
             "</time_based_filter></datareader_qos>\n"
             "<datawriter_qos><deadline><period><sec>3</sec></period></deadline></datawriter_qos>\n"
             "</qos_profile>\n"
             "<qos_profile name=\"empty\"/>\n" TAIL;
    lcac_qos_library *lib = parse_ok(text);
    dds_duration_t d;
    dds_reliability_kind_t rk;
    dds_qos_t *q;
    char err[256];
    int e;

    (void)state;
    for (e = 0; e < 3; e++) {
        q = lcac_qos_create(lib, "t::p", (enum lcac_qos_entity)e, err, sizeof err);
        assert_non_null(q);
        assert_true(dds_qget_deadline(q, &d));
        assert_true(d == DDS_SECS(e + 1));
        assert_int_equal(dds_qget_time_based_filter(q, &d), e == R);
        assert_false(dds_qget_reliability(q, &rk, &d));
        dds_delete_qos(q);
        q = lcac_qos_create(lib, "::t::empty", (enum lcac_qos_entity)e, err, sizeof err);
        assert_non_null(q);
        assert_false(dds_qget_deadline(q, &d));
        dds_delete_qos(q);
    }
    lcac_qos_library_free(lib);
}

/* base_name: field-by-field over the base, in chain order, forward references,
 * bare names in the same library, other libraries, entity-level base_name. */
static void test_inheritance(void **state)
{
    static const char text[] =
        HEAD "<qos_profile name=\"leaf\" base_name=\"mid\">\n"
             "<datawriter_qos><history><depth>9</depth></history></datawriter_qos>\n"
             "</qos_profile>\n"
             "<qos_profile name=\"mid\" base_name=\"t::base\">\n"
             "<datawriter_qos><liveliness><lease_duration><sec>3</sec></lease_duration>"
             "</liveliness></datawriter_qos>\n"
             "</qos_profile>\n"
             "<qos_profile name=\"base\">\n"
             "<datawriter_qos>"
             "<reliability><kind>RELIABLE_RELIABILITY_QOS</kind>"
             "<max_blocking_time><sec>1</sec></max_blocking_time></reliability>"
             "<liveliness><kind>MANUAL_BY_TOPIC_LIVELINESS_QOS</kind>"
             "<lease_duration><sec>2</sec></lease_duration></liveliness>"
             "<history><kind>KEEP_LAST_HISTORY_QOS</kind><depth>5</depth></history>"
             "</datawriter_qos>\n"
             "<datareader_qos><deadline><period><sec>1</sec></period></deadline></datareader_qos>\n"
             "</qos_profile>\n"
             "<qos_profile name=\"other\">\n"
             "<datareader_qos><deadline><period><sec>4</sec></period></deadline></datareader_qos>\n"
             "</qos_profile>\n"
             "<qos_profile name=\"mixed\" base_name=\"base\">\n"
             "<datareader_qos base_name=\"t::other\"><history><depth>2</depth></history>"
             "</datareader_qos>\n"
             "</qos_profile>\n"
             "</qos_library>\n"
             "<qos_library name=\"u\">\n"
             "<qos_profile name=\"x\" base_name=\"t::leaf\">\n"
             "<datawriter_qos><reliability><kind>BEST_EFFORT_RELIABILITY_QOS</kind>"
             "</reliability></datawriter_qos>\n"
             "</qos_profile>\n" TAIL;
    lcac_qos_library *lib = parse_ok(text);
    dds_reliability_kind_t rk;
    dds_liveliness_kind_t lk;
    dds_history_kind_t hk;
    dds_duration_t d;
    int32_t depth;
    dds_qos_t *q;
    char err[256];

    (void)state;
    q = lcac_qos_create(lib, "t::leaf", W, err, sizeof err);
    assert_non_null(q);
    assert_true(dds_qget_reliability(q, &rk, &d));
    assert_int_equal(rk, DDS_RELIABILITY_RELIABLE);
    assert_true(d == DDS_SECS(1));
    assert_true(dds_qget_liveliness(q, &lk, &d));
    assert_int_equal(lk, DDS_LIVELINESS_MANUAL_BY_TOPIC); /* kind kept from base */
    assert_true(d == DDS_SECS(3));                        /* lease from mid */
    assert_true(dds_qget_history(q, &hk, &depth));
    assert_int_equal(hk, DDS_HISTORY_KEEP_LAST);
    assert_int_equal(depth, 9);
    dds_delete_qos(q);
    q = lcac_qos_create(lib, "t::leaf", R, err, sizeof err);
    assert_true(dds_qget_deadline(q, &d));
    assert_true(d == DDS_SECS(1));
    dds_delete_qos(q);
    /* the base itself is unchanged by its children */
    q = lcac_qos_create(lib, "t::base", W, err, sizeof err);
    assert_true(dds_qget_history(q, &hk, &depth));
    assert_int_equal(depth, 5);
    assert_true(dds_qget_liveliness(q, &lk, &d));
    assert_true(d == DDS_SECS(2));
    dds_delete_qos(q);
    /* entity-level base_name replaces the profile's base for that entity */
    q = lcac_qos_create(lib, "t::mixed", R, err, sizeof err);
    assert_true(dds_qget_deadline(q, &d));
    assert_true(d == DDS_SECS(4));
    assert_true(dds_qget_history(q, &hk, &depth));
    assert_int_equal(depth, 2);
    dds_delete_qos(q);
    q = lcac_qos_create(lib, "t::mixed", W, err, sizeof err);
    assert_true(dds_qget_history(q, &hk, &depth));
    assert_int_equal(depth, 5);
    dds_delete_qos(q);
    /* across libraries */
    q = lcac_qos_create(lib, "u::x", W, err, sizeof err);
    assert_true(dds_qget_reliability(q, &rk, &d));
    assert_int_equal(rk, DDS_RELIABILITY_BEST_EFFORT);
    assert_true(d == DDS_SECS(1));
    assert_true(dds_qget_history(q, &hk, &depth));
    assert_int_equal(depth, 9);
    dds_delete_qos(q);
    lcac_qos_library_free(lib);
}

/* A root <qos_library> (as the OMG example file has it) and no namespace (as RTI's files). */
static void test_document_forms(void **state)
{
    static const char bare_library[] =
        "<qos_library name=\"L\">\n"
        "  <qos_profile name=\"P\"><datawriter_qos><ownership_strength><value>3</value>"
        "</ownership_strength></datawriter_qos></qos_profile>\n"
        "</qos_library>\n";
    static const char https_namespace[] =
        "<dds xmlns=\"https://www.omg.org/spec/DDS-XML\">\n"
        "  <qos_library name=\"L\"><qos_profile name=\"P\"/></qos_library>\n"
        "  <node_library/>\n"
        "</dds>\n";
    static const char no_namespace[] =
        "<?xml version=\"1.0\"?>\n"
        "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\"\n"
        "     xsi:noNamespaceSchemaLocation=\"whatever.xsd\">\n"
        "  <types/>\n"
        "  <qos_library name=\"L\"><qos_profile name=\"P\"/></qos_library>\n"
        "</dds>\n";
    lcac_qos_library *lib;
    dds_qos_t *q;
    int32_t v = 0;
    char err[256];

    (void)state;
    lib = parse_ok(bare_library);
    q = lcac_qos_create(lib, "L::P", W, err, sizeof err);
    assert_non_null(q);
    assert_true(dds_qget_ownership_strength(q, &v));
    assert_int_equal(v, 3);
    dds_delete_qos(q);
    lcac_qos_library_free(lib);
    lib = parse_ok(https_namespace);
    lcac_qos_library_free(lib);
    lib = parse_ok(no_namespace);
    q = lcac_qos_create(lib, "L::P", R, err, sizeof err);
    assert_non_null(q);
    dds_delete_qos(q);
    lcac_qos_library_free(lib);
}

/* ---- errors -------------------------------------------------------------- */

static void test_malformed_xml(void **state)
{
    (void)state;
    parse_fails(HEAD "<qos_profile name=\"p\">\n<datawriter_qos>\n</datareader_qos>\n"
                     "</qos_profile>\n" TAIL,
                6, "malformed XML: Opening and ending tag mismatch");
    parse_fails(HEAD "<qos_profile name=\"p\">\n", 5, "malformed XML");
    parse_fails("", 1, "malformed XML");
    parse_fails("<dds>\n<qos_library name=\"t\" name=\"u\"/>\n</dds>\n", 2, "malformed XML");
    /* an undeclared namespace prefix is not namespace-well-formed */
    parse_fails("<dds xsi:schemaLocation=\"x\">\n</dds>\n", 1, "malformed XML");
    parse_fails("<dds>\n<qos_library name=\"t\">&bogus;</qos_library>\n</dds>\n", 2,
                "malformed XML");
}

/* libxml2 prints nothing of its own on stderr. */
static void test_libxml_is_silent(void **state)
{
    char path[] = "/tmp/test_qos_stderr_XXXXXX";
    char err[512];
    lcac_qos_library *lib;
    int fd = mkstemp(path), saved;
    off_t size;
    static const char bad[] = "<dds>\n<oops>\n</dds>\n";

    (void)state;
    assert_true(fd >= 0);
    fflush(stderr);
    saved = dup(2);
    assert_true(saved >= 0);
    assert_true(dup2(fd, 2) >= 0);
    assert_int_equal(lcac_qos_library_parse(FAKE, bad, strlen(bad), &lib, err, sizeof err), -1);
    assert_int_equal(lcac_qos_library_parse(FAKE, "", 0, &lib, err, sizeof err), -1);
    fflush(stderr);
    size = lseek(fd, 0, SEEK_END);
    assert_true(dup2(saved, 2) >= 0);
    close(saved);
    close(fd);
    unlink(path);
    assert_int_equal(size, 0);
}

static void test_unknown_elements(void **state)
{
    (void)state;
    policy_fails("<reliablity><kind>RELIABLE_RELIABILITY_QOS</kind></reliablity>", W,
                 "unknown element <reliablity> in <datawriter_qos>");
    policy_fails("<reliability><kinds>RELIABLE_RELIABILITY_QOS</kinds></reliability>", R,
                 "unknown element <kinds> in <reliability>");
    policy_fails("<deadline><period><msec>5</msec></period></deadline>", T,
                 "unknown element <msec> in <period>");
    policy_fails("<resource_limits><max_sample>5</max_sample></resource_limits>", W,
                 "unknown element <max_sample> in <resource_limits>");
    policy_fails("<history><depth><value>3</value></depth></history>", W,
                 "<depth> in <history> must hold a value, not <value>");
    policy_fails("<history>3</history>", W, "unexpected text in <history>");
    policy_fails("<ownership_strength><value>1</value></ownership_strength>", R,
                 "<ownership_strength> is not a policy of <datareader_qos>");
    policy_fails("<time_based_filter><minimum_separation><sec>1</sec></minimum_separation>"
                 "</time_based_filter>",
                 W, "<time_based_filter> is not a policy of <datawriter_qos>");
    policy_fails("<lifespan><duration><sec>1</sec></duration></lifespan>", R,
                 "<lifespan> is not a policy of <datareader_qos>");
    policy_fails("<partition><name><element>x</element></name></partition>", W,
                 "<partition> is not allowed in a profile: the federate runtime sets the partition");
    policy_fails("<history><depth>1</depth></history><history><depth>2</depth></history>", W,
                 "<history> given twice in <datawriter_qos> (first at line 6)");
    policy_fails("<history><depth>1</depth><depth>2</depth></history>", W,
                 "<depth> given twice in <history>");
    parse_fails(HEAD "<qos_profile name=\"p\">\n<publisher_qos/>\n</qos_profile>\n" TAIL, 5,
                "<publisher_qos> is not supported");
    parse_fails(HEAD "<qos_profile name=\"p\">\n<datawriter_qos/>\n<datawriter_qos/>\n"
                     "</qos_profile>\n" TAIL,
                6, "<datawriter_qos> given twice in QoS profile 't::p' (first at line 5)");
    parse_fails(HEAD "<qos_profile name=\"p\">\n<datawriter_qos topic_filter=\"A*\"/>\n"
                     "</qos_profile>\n" TAIL,
                5, "attribute 'topic_filter' of <datawriter_qos> is not supported");
    parse_fails(HEAD "<qos_profile name=\"p\" is_default_qos=\"true\"/>\n" TAIL, 4,
                "attribute 'is_default_qos' of <qos_profile> is not supported");
    parse_fails(HEAD "<profile name=\"p\"/>\n" TAIL, 4,
                "<profile> in <qos_library> is not supported (only <qos_profile>)");
    parse_fails(HEAD "<qos_profile name=\"p\">\n<qos_snippets/>\n</qos_profile>\n" TAIL, 5,
                "<qos_snippets> is not supported");
    parse_fails("<?xml version=\"1.0\"?>\n<dds>\n<qos_librar name=\"t\"/>\n</dds>\n", 3,
                "unknown element <qos_librar> in <dds>");
    parse_fails("<?xml version=\"1.0\"?>\n<profiles/>\n", 2, "root element is <profiles>");
    parse_fails("<?xml version=\"1.0\"?>\n<dds xmlns=\"http://www.omg.org/dds/\"/>\n", 2,
                "namespace 'http://www.omg.org/dds/'");
    parse_fails(HEAD "<qos_profile/>\n" TAIL, 4, "<qos_profile> without a name");
    parse_fails("<dds>\n<qos_library>\n</qos_library>\n</dds>\n", 2,
                "<qos_library> without a name");
    parse_fails(HEAD "<qos_profile name=\"a::b\"/>\n" TAIL, 4, "must not contain '::'");
}

static void test_bad_values(void **state)
{
    (void)state;
    policy_fails("<reliability><kind>SOMETIMES_RELIABLE</kind></reliability>", W,
                 "<kind> in <reliability>: 'SOMETIMES_RELIABLE' is not one of "
                 "BEST_EFFORT_RELIABILITY_QOS, RELIABLE_RELIABILITY_QOS");
    policy_fails("<history><kind>KEEP_SOME_HISTORY_QOS</kind></history>", W,
                 "'KEEP_SOME_HISTORY_QOS' is not one of KEEP_LAST_HISTORY_QOS, KEEP_ALL_HISTORY_QOS");
    policy_fails("<durability><kind>volatile_durability_qos</kind></durability>", R,
                 "<kind> in <durability>: 'volatile_durability_qos' is not one of");
    policy_fails("<liveliness><kind>MANUAL</kind></liveliness>", W,
                 "<kind> in <liveliness>: 'MANUAL' is not one of AUTOMATIC_LIVELINESS_QOS");
    policy_fails("<ownership><kind>EXCLUSIVE</kind></ownership>", T, "<kind> in <ownership>");
    policy_fails("<destination_order><kind>BY_SOURCE</kind></destination_order>", T,
                 "<kind> in <destination_order>");
    policy_fails("<durability_service><history_kind>ALL</history_kind></durability_service>", W,
                 "<history_kind> in <durability_service>");
    policy_fails("<reliability><kind></kind></reliability>", W, "<kind> in <reliability> is empty");
    policy_fails("<history><depth>0</depth></history>", W,
                 "<depth> in <history>: 0 is out of range (1 to 2147483647)");
    policy_fails("<history><depth>lots</depth></history>", W,
                 "<depth> in <history>: 'lots' is not a whole number");
    policy_fails("<history><depth>LENGTH_UNLIMITED</depth></history>", W, "not a whole number");
    policy_fails("<history><depth>99999999999</depth></history>", W, "out of range");
    policy_fails("<resource_limits><max_samples>-1</max_samples></resource_limits>", W,
                 "<max_samples> in <resource_limits>: -1 is out of range (1 to 2147483647, or "
                 "LENGTH_UNLIMITED)");
    /* the DDS-XML schema makes strength and priority non-negative */
    policy_fails("<ownership_strength><value>-5</value></ownership_strength>", W,
                 "<value> in <ownership_strength>: -5 is out of range (0 to 2147483647)");
    policy_fails("<transport_priority><value>-1</value></transport_priority>", T,
                 "<value> in <transport_priority>: -1 is out of range");
    policy_fails("<resource_limits><initial_samples>0</initial_samples></resource_limits>", W,
                 "<initial_samples> in <resource_limits>: 0 is out of range");
    policy_fails("<ownership_strength><value>strong</value></ownership_strength>", W,
                 "<value> in <ownership_strength>: 'strong' is not a whole number");
    policy_fails("<writer_data_lifecycle><autodispose_unregistered_instances>yes"
                 "</autodispose_unregistered_instances></writer_data_lifecycle>",
                 W, "'yes' is not true, false, 1 or 0");
}

static void test_bad_durations(void **state)
{
    (void)state;
    policy_fails("<deadline><period><sec>-1</sec></period></deadline>", W,
                 "<sec> in <period>: '-1' is a negative duration");
    policy_fails("<deadline><period><sec>0</sec><nanosec>-5</nanosec></period></deadline>", W,
                 "<nanosec> in <period>: '-5' is a negative duration");
    policy_fails("<deadline><period><sec>abc</sec></period></deadline>", W,
                 "<sec> in <period>: 'abc' is not a duration (a whole number, DURATION_INFINITY or "
                 "DURATION_INFINITE_SEC)");
    policy_fails("<deadline><period><sec>0.5</sec></period></deadline>", R,
                 "'0.5' is not a duration");
    policy_fails("<deadline><period><nanosec>0x10</nanosec></period></deadline>", R,
                 "'0x10' is not a duration");
    policy_fails("<deadline><period><nanosec>DURATION_INFINITE_SEC</nanosec></period></deadline>",
                 R, "is not a duration (a whole number, DURATION_INFINITY or DURATION_INFINITE_NSEC)");
    policy_fails("<deadline><period><nanosec>1000000000</nanosec></period></deadline>", T,
                 "<nanosec> in <period>: 1000000000 is out of range (0 to 999999999)");
    policy_fails("<deadline><period><sec>99999999999</sec></period></deadline>", T,
                 "out of range");
    policy_fails("<deadline><period></period></deadline>", W,
                 "<period> in <deadline> needs <sec> and/or <nanosec>");
    policy_fails("<deadline><period><sec/></period></deadline>", W, "<sec> in <period> is empty");
    policy_fails("<liveliness><lease_duration><sec>x</sec></lease_duration></liveliness>", W,
                 "<sec> in <lease_duration>");
    policy_fails("<reliability><max_blocking_time><sec>-2</sec></max_blocking_time></reliability>",
                 W, "<sec> in <max_blocking_time>: '-2' is a negative duration");
}

static void test_bad_profiles(void **state)
{
    (void)state;
    parse_fails(HEAD "<qos_profile name=\"p\" base_name=\"t::nope\"/>\n" TAIL, 4,
                "base_name 't::nope' of QoS profile 't::p': no such profile in this file");
    parse_fails(HEAD "<qos_profile name=\"p\" base_name=\"nope\"/>\n" TAIL, 4,
                "base_name 'nope' of QoS profile 't::p'");
    parse_fails(HEAD "<qos_profile name=\"q\"/>\n"
                     "<qos_profile name=\"p\">\n<datareader_qos base_name=\"u::q\"/>\n"
                     "</qos_profile>\n" TAIL,
                6, "base_name 'u::q' of QoS profile 't::p': no such profile");
    parse_fails(HEAD "<qos_profile name=\"a\" base_name=\"b\"/>\n"
                     "<qos_profile name=\"b\" base_name=\"t::a\"/>\n" TAIL,
                5, "base_name 't::a' of QoS profile 't::b' makes a cycle");
    parse_fails(HEAD "<qos_profile name=\"a\" base_name=\"a\"/>\n" TAIL, 4, "makes a cycle");
    parse_fails(HEAD "<qos_profile name=\"p\"/>\n<qos_profile name=\"q\"/>\n"
                     "<qos_profile name=\"p\"/>\n" TAIL,
                6, "duplicate QoS profile 't::p' (first defined at line 4)");
    parse_fails(HEAD "<qos_profile name=\"p\"/>\n</qos_library>\n<qos_library name=\"t\">\n"
                     "<qos_profile name=\"p\"/>\n" TAIL,
                7, "duplicate QoS profile 't::p'");
}

static void test_unknown_profile(void **state)
{
    static const char text[] = HEAD "<qos_profile name=\"a\"/>\n<qos_profile name=\"b\"/>\n" TAIL;
    lcac_qos_library *lib = parse_ok(text);
    char err[512] = "";

    (void)state;
    assert_null(lcac_qos_create(lib, "t::c", W, err, sizeof err));
    assert_string_equal(err, "no QoS profile 't::c' in t.xml (profiles: t::a, t::b)");
    assert_null(lcac_qos_create(lib, "a", R, err, sizeof err));
    assert_string_equal(err, "no QoS profile 'a' in t.xml (profiles: t::a, t::b)");
    /* a short buffer is truncated, not overrun */
    assert_null(lcac_qos_create(lib, "t::c", W, err, 12));
    assert_int_equal(strlen(err), 11);
    assert_null(lcac_qos_create(lib, "t::a", (enum lcac_qos_entity)7, err, sizeof err));
    assert_non_null(strstr(err, "entity kind 7"));
    lcac_qos_library_free(lib);
    lcac_qos_library_free(NULL);
}

static void test_load_files(void **state)
{
    char path[] = "/tmp/test_qos_XXXXXX";
    char err[512] = "", expect[600];
    lcac_qos_library *lib = NULL;
    static const char bad[] = HEAD "<qos_profile name=\"p\">\n<datawriter_qos>\n"
                                   "<history><kind>KEEP_SOME</kind></history>\n"
                                   "</datawriter_qos>\n</qos_profile>\n" TAIL;
    int fd;

    (void)state;
    assert_int_equal(lcac_qos_library_load("/nonexistent/lcac_qos.xml", &lib, err, sizeof err), -1);
    assert_null(lib);
    assert_string_equal(err, "/nonexistent/lcac_qos.xml: cannot open: No such file or directory");
    fd = mkstemp(path);
    assert_true(fd >= 0);
    assert_int_equal(write(fd, bad, strlen(bad)), (ssize_t)strlen(bad));
    close(fd);
    assert_int_equal(lcac_qos_library_load(path, &lib, err, sizeof err), -1);
    snprintf(expect, sizeof expect, "%s:6: <kind> in <history>: 'KEEP_SOME' is not one of", path);
    if (strncmp(err, expect, strlen(expect)) != 0)
        fail_msg("error '%s', expected to start '%s'", err, expect);
    unlink(path);
}

/* 1 when the two files hold the same bytes. */
static int files_equal(const char *a, const char *b)
{
    FILE *fa = fopen(a, "rb"), *fb = fopen(b, "rb");
    int same = fa && fb;
    while (same) {
        const int ca = fgetc(fa), cb = fgetc(fb);
        same = ca == cb;
        if (ca == EOF)
            break;
    }
    if (fa)
        fclose(fa);
    if (fb)
        fclose(fb);
    return same;
}

static void test_default_path(void **state)
{
    const char *p;

    (void)state;
    assert_int_equal(setenv("LCAC_QOS_FILE", "/somewhere/q.xml", 1), 0);
    assert_string_equal(lcac_qos_default_path(), "/somewhere/q.xml");
    assert_int_equal(setenv("LCAC_QOS_FILE", "", 1), 0);
    p = lcac_qos_default_path();
    assert_int_equal(unsetenv("LCAC_QOS_FILE"), 0);
    assert_string_equal(lcac_qos_default_path(), p);
    /* with no LCAC_QOS_FILE: the data folder beside the program, which the
     * build lays out as an installed prefix's share/lcac (lcac/data_dir.h),
     * holding the source's file */
    const char *tail = "/share/lcac/qos/lcac_qos.xml";
    assert_true(strlen(p) > strlen(tail));
    assert_string_equal(p + strlen(p) - strlen(tail), tail);
    assert_null(strstr(p, "/.."));
    assert_true(files_equal(p, LCAC_QOS_FILE_PATH));
}

/* LCAC_DATA_DIR wins over the program's location; one that is not a
 * folder is named but not found. */
static void test_data_dir_from_environment(void **state)
{
    char dir[4096], path[4096], tmpl[] = "/tmp/lcac-data-dir.XXXXXX";

    (void)state;
    assert_non_null(mkdtemp(tmpl));
    assert_int_equal(setenv("LCAC_DATA_DIR", tmpl, 1), 0);
    assert_int_equal(lcac_data_dir(dir, sizeof dir), 0);
    assert_string_equal(dir, tmpl);
    assert_int_equal(lcac_data_path("qos/lcac_qos.xml", path, sizeof path), 0);
    assert_string_equal(path + strlen(tmpl), "/qos/lcac_qos.xml");
    assert_int_equal(rmdir(tmpl), 0);
    assert_int_equal(lcac_data_dir(dir, sizeof dir), -1);
    assert_string_equal(dir, tmpl);
    assert_int_equal(lcac_data_dir(dir, 8), -1); /* does not fit */
    assert_string_equal(dir, "");
    assert_int_equal(unsetenv("LCAC_DATA_DIR"), 0);
    assert_int_equal(lcac_data_dir(dir, sizeof dir), 0);
    assert_true(strlen(dir) > strlen("/share/lcac"));
    assert_string_equal(dir + strlen(dir) - strlen("/share/lcac"), "/share/lcac");
}

/* ---- the shipped file ---------------------------------------------------- */

static const char *const shipped_profiles[] = {
    "lcac::state_30hz",   "lcac::points_50hz",           "lcac::forces_owned",
    "lcac::forces_owned_primary", "lcac::forces_owned_standby", "lcac::forces_owned_takeover",
    "lcac::static_data",
    "lcac::control",      "lcac::status",
};
#define N_SHIPPED (sizeof shipped_profiles / sizeof shipped_profiles[0])

static int load_shipped(void **state)
{
    lcac_qos_library *lib = NULL;
    char err[1024] = "";

    if (lcac_qos_library_load(LCAC_QOS_FILE_PATH, &lib, err, sizeof err) != 0) {
        print_error("%s\n", err);
        return -1;
    }
    *state = lib;
    return 0;
}

static int free_shipped(void **state)
{
    lcac_qos_library_free(*state);
    return 0;
}

static dds_qos_t *shipped(void **state, const char *profile, enum lcac_qos_entity e)
{
    char err[1024] = "";
    dds_qos_t *q = lcac_qos_create(*state, profile, e, err, sizeof err);

    if (!q)
        fail_msg("%s", err);
    return q;
}

/* The lag the lockstep scenario allows a recorder (fed_run.h) fits what
 * every periodic writer keeps per craft, in its history and for late
 * joiners, with two frames to spare for writers ahead of the scenario: a
 * recorder that far behind loses nothing. */
static void test_shipped_histories_hold_the_recorder_lag(void **state)
{
    static const struct {
        const char *profile;
        int ticks_per_sample;
    } periodic[] = {
        {"lcac::state_30hz", LCAC_FRAME_TICKS},
        {"lcac::points_50hz", 3},
        {"lcac::forces_owned_primary", LCAC_FRAME_TICKS},
        {"lcac::forces_owned_standby", LCAC_FRAME_TICKS},
        {"lcac::forces_owned_takeover", LCAC_FRAME_TICKS},
    };
    const long need = LCAC_FED_RECORDER_LAG_TICKS + 2 * LCAC_FRAME_TICKS;
    for (size_t i = 0; i < sizeof periodic / sizeof periodic[0]; i++) {
        dds_qos_t *q = shipped(state, periodic[i].profile, LCAC_QOS_WRITER);
        dds_history_kind_t kind, ds_kind;
        int32_t depth, ds_depth, max_samples, max_instances, max_per_instance;
        dds_duration_t cleanup;
        assert_true(dds_qget_history(q, &kind, &depth));
        assert_true(dds_qget_durability_service(q, &cleanup, &ds_kind, &ds_depth, &max_samples,
                                                &max_instances, &max_per_instance));
        dds_delete_qos(q);
        if (kind != DDS_HISTORY_KEEP_LAST || (long)depth * periodic[i].ticks_per_sample < need)
            fail_msg("%s writer: history %d samples of %d ticks, under the %ld the recorder's lag "
                     "needs", periodic[i].profile, depth, periodic[i].ticks_per_sample, need);
        if (ds_kind != DDS_HISTORY_KEEP_LAST || (long)ds_depth * periodic[i].ticks_per_sample < need)
            fail_msg("%s writer: durability history %d samples, under the %ld ticks the recorder's "
                     "lag needs", periodic[i].profile, ds_depth, need);
    }
}

/* Periodic profiles: a finite deadline of 2 to 3 periods, the same offered and requested. */
static void test_shipped_deadlines(void **state)
{
    static const struct {
        const char *profile;
        double period_s;
    } periodic[] = {
        {"lcac::state_30hz", 1.0 / 30},
        {"lcac::points_50hz", 1.0 / 50},
        {"lcac::forces_owned", 1.0 / 30},
        {"lcac::forces_owned_primary", 1.0 / 30},
        {"lcac::forces_owned_standby", 1.0 / 30},
    };
    size_t i;
    int e;

    for (i = 0; i < sizeof periodic / sizeof periodic[0]; i++)
        for (e = 0; e < 3; e++) {
            dds_qos_t *q = shipped(state, periodic[i].profile, (enum lcac_qos_entity)e);
            dds_duration_t d;
            double s;
            assert_true(dds_qget_deadline(q, &d));
            s = (double)d / 1e9;
            if (d == DDS_INFINITY || s < 2 * periodic[i].period_s - 1e-9 ||
                s > 3 * periodic[i].period_s + 1e-9)
                fail_msg("%s %s: deadline %g s, not 2 to 3 periods of %g s", periodic[i].profile,
                         entity_element[e], s, periodic[i].period_s);
            dds_delete_qos(q);
        }
}

/* Every profile: reliable; every writer has liveliness with a finite lease,
 * and its reader requests the same kind with a lease no shorter. */
static void test_shipped_liveliness_and_reliability(void **state)
{
    size_t i;

    for (i = 0; i < N_SHIPPED; i++) {
        dds_qos_t *w = shipped(state, shipped_profiles[i], W);
        dds_qos_t *r = shipped(state, shipped_profiles[i], R);
        dds_liveliness_kind_t wk, rk;
        dds_duration_t wl, rl, d;
        dds_reliability_kind_t rel;

        if (!dds_qget_liveliness(w, &wk, &wl) || wl == DDS_INFINITY || wl <= 0)
            fail_msg("%s: the writer has no liveliness with a finite lease", shipped_profiles[i]);
        assert_true(dds_qget_liveliness(r, &rk, &rl));
        assert_int_equal(rk, wk);
        assert_true(rl >= wl);
        assert_true(dds_qget_reliability(w, &rel, &d));
        assert_int_equal(rel, DDS_RELIABILITY_RELIABLE);
        assert_true(dds_qget_reliability(r, &rel, &d));
        assert_int_equal(rel, DDS_RELIABILITY_RELIABLE);
        dds_delete_qos(w);
        dds_delete_qos(r);
    }
}

static void test_shipped_durability(void **state)
{
    static const char *const kept[] = {"lcac::static_data", "lcac::control", "lcac::status"};
    dds_durability_kind_t dk;
    dds_history_kind_t hk, shk;
    dds_duration_t cleanup;
    int32_t depth, sdepth, ms, mi, mspi;
    size_t i;
    int e;

    for (i = 0; i < sizeof kept / sizeof kept[0]; i++)
        for (e = 0; e < 3; e++) {
            dds_qos_t *q = shipped(state, kept[i], (enum lcac_qos_entity)e);
            assert_true(dds_qget_durability(q, &dk));
            assert_int_equal(dk, DDS_DURABILITY_TRANSIENT_LOCAL);
            assert_true(dds_qget_history(q, &hk, &depth));
            if (e != R) {
                /* what a late joiner gets is the durability service's history */
                assert_true(dds_qget_durability_service(q, &cleanup, &shk, &sdepth, &ms, &mi, &mspi));
                assert_int_equal(shk, hk);
                if (hk == DDS_HISTORY_KEEP_LAST)
                    assert_int_equal(sdepth, depth);
            }
            if (strcmp(kept[i], "lcac::control") == 0) {
                assert_int_equal(hk, DDS_HISTORY_KEEP_ALL);
            } else {
                assert_int_equal(hk, DDS_HISTORY_KEEP_LAST);
                assert_int_equal(depth, 1);
            }
            dds_delete_qos(q);
        }
    /* periodic state is transient local, so a reader matched late still gets
     * every frame from tick 0, with a writer history deep enough for
     * lockstep, and readers keep all (a recorder that falls behind) */
    for (e = 0; e < 3; e++) {
        dds_qos_t *q = shipped(state, "lcac::state_30hz", (enum lcac_qos_entity)e);
        dds_destination_order_kind_t order;
        assert_true(dds_qget_durability(q, &dk));
        assert_int_equal(dk, DDS_DURABILITY_TRANSIENT_LOCAL);
        assert_true(dds_qget_history(q, &hk, &depth));
        if (e == LCAC_QOS_READER) { /* a reader behind the writers loses nothing */
            assert_int_equal(hk, DDS_HISTORY_KEEP_ALL);
        } else {
            assert_int_equal(hk, DDS_HISTORY_KEEP_LAST);
            assert_true(depth >= 16);
        }
        assert_true(dds_qget_destination_order(q, &order));
        assert_int_equal(order, DDS_DESTINATIONORDER_BY_RECEPTION_TIMESTAMP);
        dds_delete_qos(q);
    }
}

static void test_shipped_status_lease(void **state)
{
    dds_qos_t *q = shipped(state, "lcac::status", W);
    dds_liveliness_kind_t k;
    dds_duration_t lease;

    assert_true(dds_qget_liveliness(q, &k, &lease));
    assert_true(lease <= DDS_MSECS(500));
    dds_delete_qos(q);
}

/* The hot-standby outputs: exclusive everywhere, strengths 20 and 10 on the writers. */
static void test_shipped_ownership(void **state)
{
    static const struct {
        const char *profile;
        int32_t strength;
    } owned[] = {
        {"lcac::forces_owned_primary", 20},
        {"lcac::forces_owned_standby", 10},
        {"lcac::forces_owned_takeover", 30}, /* above the primary: a standby that took over */
    };
    dds_ownership_kind_t k;
    int32_t s;
    size_t i;
    int e;

    for (i = 0; i < sizeof owned / sizeof owned[0]; i++) {
        for (e = 0; e < 3; e++) {
            dds_qos_t *q = shipped(state, owned[i].profile, (enum lcac_qos_entity)e);
            assert_true(dds_qget_ownership(q, &k));
            assert_int_equal(k, DDS_OWNERSHIP_EXCLUSIVE);
            dds_delete_qos(q);
        }
        {
            dds_qos_t *q = shipped(state, owned[i].profile, W);
            assert_true(dds_qget_ownership_strength(q, &s));
            assert_int_equal(s, owned[i].strength);
            dds_delete_qos(q);
        }
    }
    /* the reader and topic of the owned topics are the same whichever profile they name */
    for (e = 0; e < 2; e++) {
        dds_qos_t *a = shipped(state, "lcac::forces_owned", (enum lcac_qos_entity)e);
        dds_qos_t *b = shipped(state, "lcac::forces_owned_primary", (enum lcac_qos_entity)e);
        dds_qos_t *c = shipped(state, "lcac::forces_owned_standby", (enum lcac_qos_entity)e);
        assert_true(dds_qos_equal(a, b));
        assert_true(dds_qos_equal(a, c));
        dds_delete_qos(a);
        dds_delete_qos(b);
        dds_delete_qos(c);
    }
    /* the other profiles are shared */
    for (i = 0; i < N_SHIPPED; i++)
        if (!strstr(shipped_profiles[i], "forces_owned")) {
            dds_qos_t *q = shipped(state, shipped_profiles[i], R);
            if (dds_qget_ownership(q, &k))
                assert_int_equal(k, DDS_OWNERSHIP_SHARED);
            dds_delete_qos(q);
        }
}

/* Cyclone takes every profile: topic, writer and reader are created, match
 * (requested and offered QoS compatible) and carry a sample. */
static void test_shipped_in_cyclone(void **state)
{
    static const struct {
        const char *writer, *reader;
    } pairs[] = {
        {"lcac::state_30hz", "lcac::state_30hz"},
        {"lcac::points_50hz", "lcac::points_50hz"},
        {"lcac::static_data", "lcac::static_data"},
        {"lcac::control", "lcac::control"},
        {"lcac::status", "lcac::status"},
        {"lcac::forces_owned_primary", "lcac::forces_owned"},
        {"lcac::forces_owned_standby", "lcac::forces_owned_primary"},
    };
    dds_entity_t pp;
    size_t i;

    setenv("CYCLONEDDS_URI", LOOPBACK_URI, 0);
    pp = dds_create_participant(TEST_DOMAIN, NULL, NULL);
    if (pp < 0)
        fail_msg("dds_create_participant: %s", dds_strretcode(pp));
    for (i = 0; i < sizeof pairs / sizeof pairs[0]; i++) {
        char name[64];
        dds_qos_t *tq = shipped(state, pairs[i].writer, T);
        dds_qos_t *wq = shipped(state, pairs[i].writer, W);
        dds_qos_t *rq = shipped(state, pairs[i].reader, R);
        dds_entity_t topic, wr, rd;
        dds_publication_matched_status_t pm;
        lcac_fom_BagPressure out = {.craft_id = 1, .tick = 5, .p_bag_psf = 40.0};
        lcac_fom_BagPressure in;
        void *samples[1] = {&in};
        dds_sample_info_t info;
        dds_qos_t *got;
        dds_duration_t want, have;
        int waited, n = 0;

        snprintf(name, sizeof name, "test_qos_%zu", i);
        topic = dds_create_topic(pp, &lcac_fom_BagPressure_desc, name, tq, NULL);
        if (topic < 0)
            fail_msg("%s: dds_create_topic: %s", pairs[i].writer, dds_strretcode(topic));
        wr = dds_create_writer(pp, topic, wq, NULL);
        if (wr < 0)
            fail_msg("%s: dds_create_writer: %s", pairs[i].writer, dds_strretcode(wr));
        rd = dds_create_reader(pp, topic, rq, NULL);
        if (rd < 0)
            fail_msg("%s: dds_create_reader: %s", pairs[i].reader, dds_strretcode(rd));
        for (waited = 0; waited < 1000; waited++) {
            assert_int_equal(dds_get_publication_matched_status(wr, &pm), DDS_RETCODE_OK);
            if (pm.current_count >= 1)
                break;
            dds_sleepfor(DDS_MSECS(10));
        }
        if (pm.current_count < 1)
            fail_msg("%s writer and %s reader do not match", pairs[i].writer, pairs[i].reader);
        /* the writer runs with the profile's deadline */
        got = dds_create_qos();
        assert_int_equal(dds_get_qos(wr, got), DDS_RETCODE_OK);
        want = DDS_INFINITY;
        (void)dds_qget_deadline(wq, &want);
        assert_true(dds_qget_deadline(got, &have));
        assert_true(have == want);
        dds_delete_qos(got);
        assert_int_equal(dds_write(wr, &out), DDS_RETCODE_OK);
        for (waited = 0; waited < 500 && n <= 0; waited++) {
            n = dds_take(rd, samples, &info, 1, 1);
            if (n <= 0)
                dds_sleepfor(DDS_MSECS(10));
        }
        if (n != 1 || !info.valid_data || in.tick != 5 || in.p_bag_psf != 40.0)
            fail_msg("%s: the sample did not arrive", pairs[i].writer);
        dds_delete_qos(tq);
        dds_delete_qos(wq);
        dds_delete_qos(rq);
        assert_int_equal(dds_delete(rd), DDS_RETCODE_OK);
        assert_int_equal(dds_delete(wr), DDS_RETCODE_OK);
        assert_int_equal(dds_delete(topic), DDS_RETCODE_OK);
    }
    assert_int_equal(dds_delete(pp), DDS_RETCODE_OK);
}

int main(void)
{
    const struct CMUnitTest mapping[] = {
        cmocka_unit_test(test_reliability),
        cmocka_unit_test(test_history),
        cmocka_unit_test(test_durability),
        cmocka_unit_test(test_durability_service),
        cmocka_unit_test(test_durations),
        cmocka_unit_test(test_deadline_latency_lifespan_filter),
        cmocka_unit_test(test_liveliness),
        cmocka_unit_test(test_ownership),
        cmocka_unit_test(test_destination_order),
        cmocka_unit_test(test_resource_limits_and_priority),
        cmocka_unit_test(test_data_lifecycles),
        cmocka_unit_test(test_entities_apart),
        cmocka_unit_test(test_inheritance),
        cmocka_unit_test(test_document_forms),
        cmocka_unit_test(test_malformed_xml),
        cmocka_unit_test(test_libxml_is_silent),
        cmocka_unit_test(test_unknown_elements),
        cmocka_unit_test(test_bad_values),
        cmocka_unit_test(test_bad_durations),
        cmocka_unit_test(test_bad_profiles),
        cmocka_unit_test(test_unknown_profile),
        cmocka_unit_test(test_load_files),
        cmocka_unit_test(test_default_path),
        cmocka_unit_test(test_data_dir_from_environment),
    };
    const struct CMUnitTest shipped_file[] = {
        cmocka_unit_test(test_shipped_deadlines),
        cmocka_unit_test(test_shipped_histories_hold_the_recorder_lag),
        cmocka_unit_test(test_shipped_liveliness_and_reliability),
        cmocka_unit_test(test_shipped_durability),
        cmocka_unit_test(test_shipped_status_lease),
        cmocka_unit_test(test_shipped_ownership),
        cmocka_unit_test(test_shipped_in_cyclone),
    };
    int failed = cmocka_run_group_tests_name("qos mapping and errors", mapping, NULL, NULL);

    failed += cmocka_run_group_tests_name("qos shipped file", shipped_file, load_shipped,
                                          free_shipped);
    return failed;
}
