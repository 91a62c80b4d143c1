/*
 * fuzz_features.c - libFuzzer target for the special-feature file reader
 * (core/src/feature_file.c, format in deploy/terrain/FEATURES.md).
 *
 * The reader must take any bytes: no read past len, no terminating NUL
 * needed, every failure a "FILE:LINE: message" and an empty database.  A
 * file it accepts must write back and read back to the same database
 * (the round trip the paper's "data file with information on all the
 * special feature cylinders" relies on), and every query must stay inside
 * the index.  Build by hand, for example:
 *   clang -g -O1 -fsanitize=fuzzer,address,undefined -Icore/include \
 *     tests/fuzz/fuzz_features.c core/src/feature_db.c core/src/feature_file.c \
 *     core/src/terrain.c -lm -o fuzz_features
 *   ./fuzz_features -max_total_time=60
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lcac/feature_db.h"

static void check_empty(const lcac_feature_db *db)
{
    if (db->features || db->collisions || db->bucket_start || db->bucket_items ||
        db->n_features || db->n_collisions)
        abort();
}

/* Write db, read it back, compare. */
static void round_trip(const lcac_feature_db *db)
{
    char *buf = NULL;
    FILE *f = tmpfile();
    if (!f)
        return;
    if (lcac_feature_db_write(db, f) != 0)
        abort();
    const long len = ftell(f);
    buf = malloc(len > 0 ? (size_t)len : 1);
    rewind(f);
    if (!buf || fread(buf, 1, (size_t)len, f) != (size_t)len)
        abort();
    fclose(f);
    lcac_feature_db back;
    char err[256];
    if (lcac_feature_db_parse("rt", buf, (size_t)len, NULL, &back, err, sizeof err) != 0)
        abort();
    if (back.n_features != db->n_features || back.n_collisions != db->n_collisions)
        abort();
    for (size_t i = 0; i < db->n_features; i++)
        if (back.features[i].base_ned_ft[0] != db->features[i].base_ned_ft[0] ||
            back.features[i].radius_ft != db->features[i].radius_ft ||
            back.features[i].type != db->features[i].type)
            abort();
    for (size_t i = 0; i < db->n_collisions; i++)
        if (strcmp(back.collisions[i].name, db->collisions[i].name) != 0)
            abort();
    lcac_feature_db_destroy(&back);
    free(buf);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    /* an exact-size heap copy so that any read past len is caught */
    char *text = malloc(size ? size : 1);
    if (!text)
        return 0;
    if (size)
        memcpy(text, data, size);
    lcac_feature_db db;
    char err[160];
    if (lcac_feature_db_parse("fuzz.features", text, size, NULL, &db, err, sizeof err) != 0) {
        if (strncmp(err, "fuzz.features:", 14) != 0)
            abort();
        check_empty(&db);
    } else {
        lcac_feature out[8];
        for (size_t i = 0; i < db.n_features && i < 8; i++)
            (void)lcac_feature_db_query(&db, db.features[i].base_ned_ft[0],
                                        db.features[i].base_ned_ft[1], 60.0, out, 8, NULL);
        round_trip(&db);
        lcac_feature_db_destroy(&db);
    }
    free(text);
    return 0;
}
