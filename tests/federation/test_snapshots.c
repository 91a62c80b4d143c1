/*
 * test_snapshots.c - the snapshots' names, the instructor's book and each
 * federate's pruning (federates/runtime/fed_snapshots.h).  Oracles: the
 * run time of a snapshot is its tick less the origin then, and the rewind
 * takes the latest at or before the time asked, taken before the RESTORE;
 * the pruning leaves exactly the newest LCAC_FED_SNAPSHOTS_KEPT + 1 of a
 * federate's files and never another federate's or another save's.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

#include "fed_snapshots.h"

static void test_names(void **state)
{
    char name[64];
    (void)state;
    lcac_fed_snapshot_name(1215, name, sizeof name);
    assert_string_equal(name, "snapshot-1215");
    assert_true(lcac_fed_snapshot_tick(name) == 1215);
    assert_true(lcac_fed_snapshot_tick("snapshot-") == -1);
    assert_true(lcac_fed_snapshot_tick("snapshot-12x") == -1);
    assert_true(lcac_fed_snapshot_tick("snapshot--5") == -1);
    assert_true(lcac_fed_snapshot_tick("midway") == -1);
}

static void test_book(void **state)
{
    lcac_fed_snapshot_book b = {0};
    (void)state;
    assert_int_equal(lcac_fed_snapshot_find(&b, 1000, 5000), -1);
    lcac_fed_snapshot_note(&b, 315, 0);  /* run time 315 */
    lcac_fed_snapshot_note(&b, 630, 0);  /* 630 */
    /* a rewind at 900 to run time 315 makes the origin 900 - 315 = 585 */
    lcac_fed_snapshot_note(&b, 945, 585); /* run time 360 */
    assert_int_equal(lcac_fed_snapshot_find(&b, 300, 5000), -1);  /* before all: a RESET */
    assert_int_equal(lcac_fed_snapshot_find(&b, 340, 5000), 0);   /* 315 */
    assert_int_equal(lcac_fed_snapshot_find(&b, 400, 5000), 2);   /* 360, after the jump */
    assert_int_equal(lcac_fed_snapshot_find(&b, 700, 5000), 1);   /* 630 */
    assert_int_equal(lcac_fed_snapshot_find(&b, 400, 945), 0);    /* 945 not taken before 945 */
    lcac_fed_snapshot_note(&b, 1260, 945); /* run time 315 again: the newest of equals */
    assert_int_equal(lcac_fed_snapshot_find(&b, 340, 5000), 3);
    for (int k = 0; k < 2 * LCAC_FED_SNAPSHOTS_KEPT; k++)
        lcac_fed_snapshot_note(&b, 2000 + 45 * k, 0);
    assert_int_equal(b.n, LCAC_FED_SNAPSHOTS_KEPT);
    assert_true(b.kept[0].tick == 2000 + 45 * LCAC_FED_SNAPSHOTS_KEPT);
    assert_true(b.kept[b.n - 1].tick == 2000 + 45 * (2 * LCAC_FED_SNAPSHOTS_KEPT - 1));
}

static void touch(const char *dir, const char *name, const char *federate)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    mkdir(path, 0755);
    snprintf(path, sizeof path, "%s/%s/%s.save", dir, name, federate);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fclose(f);
}

static int exists(const char *dir, const char *name, const char *federate)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s/%s.save", dir, name, federate);
    return access(path, F_OK) == 0;
}

static void test_prune(void **state)
{
    char dir[] = "/tmp/lcac-snapshots.XXXXXX", name[64];
    const int n = LCAC_FED_SNAPSHOTS_KEPT + 6;
    (void)state;
    assert_non_null(mkdtemp(dir));
    for (int k = 0; k < n; k++) {
        lcac_fed_snapshot_name(45 * (k + 1), name, sizeof name);
        touch(dir, name, "motion");
        if (k < 2)
            touch(dir, name, "overland"); /* another federate's, in the oldest two */
    }
    touch(dir, "midway", "motion"); /* a save of its own name */
    assert_int_equal(lcac_fed_snapshot_prune(dir, "motion"), n - (LCAC_FED_SNAPSHOTS_KEPT + 1));
    for (int k = 0; k < n; k++) {
        lcac_fed_snapshot_name(45 * (k + 1), name, sizeof name);
        assert_int_equal(exists(dir, name, "motion"), k >= n - (LCAC_FED_SNAPSHOTS_KEPT + 1));
        if (k < 2)
            assert_true(exists(dir, name, "overland"));
    }
    assert_true(exists(dir, "midway", "motion"));
    lcac_fed_snapshot_name(45 * 3, name, sizeof name); /* emptied: its folder removed */
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    assert_int_equal(access(path, F_OK), -1);
    assert_int_equal(lcac_fed_snapshot_prune(dir, "motion"), 0);
    assert_int_equal(lcac_fed_snapshot_prune("/nonexistent/lcac", "motion"), -1);
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    assert_int_equal(system(cmd), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_names),
        cmocka_unit_test(test_book),
        cmocka_unit_test(test_prune),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
