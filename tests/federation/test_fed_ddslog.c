/*
 * test_fed_ddslog - the count of samples Cyclone failed to deserialise,
 * read from its log (fed_ddslog.h): Cyclone's own warning text counts,
 * once per line and by topic; other warnings do not; topics past the
 * table's size count in the total only.  The warnings are logged through
 * Cyclone's public dds_log, the path its receive thread takes.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <stdio.h>
#include <string.h>

#include <dds/dds.h>

#include "fed_ddslog.h"

/* Cyclone's warning for an undecodable sample of topic (q_receive.c's text). */
static void warn_undecodable(const char *topic)
{
    dds_log(DDS_LC_WARNING, __FILE__, __LINE__, "test",
            "data(application, vendor 1.16): 1:2:3:102 #1: deserialization %s/lcac::fom::T "
            "failed (for reasons unknown)\n", topic);
}

static long long count_of(const char *topic)
{
    char name[64];
    long long n;
    for (int i = 0; (n = lcac_fed_ddslog_topic(i, name, sizeof name)) >= 0; i++)
        if (strcmp(name, topic) == 0)
            return n;
    return 0;
}

static void counts_by_topic_and_in_all(void **state)
{
    (void)state;
    lcac_fed_ddslog_install();
    lcac_fed_ddslog_install(); /* a second install changes nothing */
    const long long before = lcac_fed_ddslog_undecodable();
    warn_undecodable("lcac_FederationControl");
    warn_undecodable("lcac_FederationControl");
    warn_undecodable("lcac_FederateStatus");
    dds_log(DDS_LC_WARNING, __FILE__, __LINE__, "test",
            "selected interface \"lo\" is not multicast-capable: disabling multicast\n");
    dds_log(DDS_LC_WARNING, __FILE__, __LINE__, "test", "deserialization of nothing\n");
    assert_int_equal(lcac_fed_ddslog_undecodable() - before, 3);
    assert_int_equal(count_of("lcac_FederationControl"), 2);
    assert_int_equal(count_of("lcac_FederateStatus"), 1);
    assert_int_equal(count_of("lcac_FederationControl/lcac::fom::T"), 0);
    char name[64];
    assert_int_equal(lcac_fed_ddslog_topic(-1, name, sizeof name), -1);
}

static void topics_past_the_table_count_in_all(void **state)
{
    (void)state;
    lcac_fed_ddslog_install();
    const long long before = lcac_fed_ddslog_undecodable();
    for (int i = 0; i < LCAC_FED_DDSLOG_TOPICS + 4; i++) {
        char topic[32];
        snprintf(topic, sizeof topic, "topic_%02d", i);
        warn_undecodable(topic);
    }
    assert_int_equal(lcac_fed_ddslog_undecodable() - before, LCAC_FED_DDSLOG_TOPICS + 4);
    char name[64];
    int named = 0;
    while (lcac_fed_ddslog_topic(named, name, sizeof name) >= 0)
        named++;
    assert_int_equal(named, LCAC_FED_DDSLOG_TOPICS);
    assert_int_equal(count_of("topic_00"), 1);
    assert_int_equal(count_of("topic_19"), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(counts_by_topic_and_in_all),
        cmocka_unit_test(topics_past_the_table_count_in_all),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
