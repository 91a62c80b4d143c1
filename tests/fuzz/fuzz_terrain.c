/*
 * fuzz_terrain - libFuzzer target: any bytes as a terrain database file
 * (deploy/terrain/FORMAT.md, the paper's "TERRAIN" triangle grid).  The
 * reader must answer with a database or a "FILE:LINE: message" error,
 * never a crash, a read past the data, a hang or a leak; an accepted
 * database must answer a query at its centre, hash, and on error be left
 * zeroed.
 */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "lcac/terrain.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const lcac_terrain_db zero;
    lcac_terrain_db db;
    char err[256];

    if (lcac_terrain_parse("fuzz.ter", (const char *)data, size, &db, err, sizeof err) != 0) {
        if (memcmp(&db, &zero, sizeof db) != 0 || strncmp(err, "fuzz.ter:", 9) != 0)
            abort();
        return 0;
    }
    const double n = db.origin_north_ft + 0.5 * (db.rows - 1) * db.cell_ft;
    const double e = db.origin_east_ft + 0.5 * (db.cols - 1) * db.cell_ft;
    lcac_ground_point g;
    lcac_terrain_query(&db, n, e, &g);
    if (g.type < 0 || g.type >= db.types.n_types)
        abort();
    (void)lcac_terrain_hash(&db);
    lcac_terrain_destroy(&db);
    return 0;
}
