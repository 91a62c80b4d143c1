/*
 * ground.c - a scenario's ground as a triangle database (ground.h).
 */
#include "ground.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "builtin.h"
#include "lcac/terrain_analytic.h"

#define FEATURE_BUCKET_FT 64.0

double lcac_ground_alt_ft(const void *ctx, double north_ft, double east_ft)
{
    const lcac_ground *g = ctx;
    return lcac_terrain_alt_ft(&g->terrain, north_ft, east_ft);
}

/* The analytic terrain on the grid: vertices on the surface, types at centroids. */
static int lay_analytic(const lcac_scenario *sc, lcac_terrain_db *db, char *err, size_t err_size)
{
    const double *x = sc->extent_ft, cell = LCAC_TERRAIN_CELL_FT;
    const int rows = (int)ceil((x[1] - x[0]) / cell) + 1, cols = (int)ceil((x[3] - x[2]) / cell) + 1;
    if (lcac_terrain_alloc(db, rows, cols, cell, x[0], x[2]) != 0) {
        snprintf(err, err_size, "scenario '%s': cannot allocate a %d x %d terrain", sc->name, rows,
                 cols);
        return -1;
    }
    db->types = sc->types;
    for (int r = 0; r < rows; r++)
        for (int c = 0; c < cols; c++)
            db->alt_ft[(long)r * cols + c] =
                lcac_analytic_terrain_alt_ft(&sc->terrain, x[0] + r * cell, x[2] + c * cell);
    for (int r = 0; r + 1 < rows; r++)
        for (int c = 0; c + 1 < cols; c++) {
            /* half 0 south-east of the SW-NE diagonal, half 1 north-west */
            const double n0 = x[0] + r * cell, e0 = x[2] + c * cell;
            db->tri_type[lcac_terrain_tri_index(db, r, c, 0)] = (uint8_t)lcac_analytic_terrain_type(
                &sc->terrain, n0 + cell / 3.0, e0 + 2.0 * cell / 3.0);
            db->tri_type[lcac_terrain_tri_index(db, r, c, 1)] = (uint8_t)lcac_analytic_terrain_type(
                &sc->terrain, n0 + 2.0 * cell / 3.0, e0 + cell / 3.0);
        }
    lcac_terrain_build_planes(db);
    return 0;
}

/* A file the scenario names: absolute, or beside the scenario. */
static void scenario_path(const lcac_scenario *sc, const char *name, char *path, size_t size)
{
    if (name[0] == '/' || !sc->base_dir[0])
        snprintf(path, size, "%s", name);
    else
        snprintf(path, size, "%s/%s", sc->base_dir, name);
}

/* The built-in copy of a terrain file the scenario names, when there is
 * no such file beside the scenario (built-in scenarios have no folder). */
static const lcac_builtin_file *builtin_terrain_file(const lcac_scenario *sc, const char *name,
                                                     char *label, size_t label_size)
{
    char path[2 * LCAC_PATH_LEN + 2];
    scenario_path(sc, name, path, sizeof path);
    if (sc->base_dir[0]) {
        FILE *f = fopen(path, "r");
        if (f) {
            fclose(f);
            return NULL;
        }
    }
    char key[LCAC_PATH_LEN + 16];
    snprintf(key, sizeof key, "terrain/%s", name);
    snprintf(label, label_size, "builtin:%s", key);
    return lcac_builtin_find(key);
}

/* A database named by the scenario: a file beside the scenario, or built in. */
static int load_database(const lcac_scenario *sc, lcac_terrain_db *db, char *err, size_t err_size)
{
    char label[LCAC_PATH_LEN + 32];
    const lcac_builtin_file *f = builtin_terrain_file(sc, sc->database, label, sizeof label);
    if (f)
        return lcac_terrain_parse(label, f->text, f->len, db, err, err_size);
    char path[2 * LCAC_PATH_LEN + 2];
    scenario_path(sc, sc->database, path, sizeof path);
    return lcac_terrain_load(path, db, err, err_size);
}

/* The database's feature file (its cylinders and collision volumes), if any. */
static int load_feature_file(const lcac_scenario *sc, lcac_ground *g, char *err, size_t err_size)
{
    memset(&g->features, 0, sizeof g->features);
    if (!sc->features_file[0])
        return 0;
    char label[LCAC_PATH_LEN + 32];
    const lcac_builtin_file *f = builtin_terrain_file(sc, sc->features_file, label, sizeof label);
    if (f)
        return lcac_feature_db_parse(label, f->text, f->len, &g->terrain, &g->features, err,
                                     err_size);
    char path[2 * LCAC_PATH_LEN + 2];
    scenario_path(sc, sc->features_file, path, sizeof path);
    return lcac_feature_db_load(path, &g->terrain, &g->features, err, err_size);
}

/* Room for more elements in *items (n used), or -1. */
static int grow(void **items, size_t n, size_t more, size_t size)
{
    if (more == 0)
        return 0;
    void *p = realloc(*items, (n + more) * size);
    if (!p)
        return -1;
    *items = p;
    return 0;
}

/* The scenario's cylinders (after the file's), standing on the database's surface. */
static int place_features(const lcac_scenario *sc, lcac_ground *g, char *err, size_t err_size)
{
    lcac_feature_db *fdb = &g->features;
    if (grow((void **)&fdb->features, fdb->n_features, sc->n_features, sizeof *fdb->features) != 0 ||
        grow((void **)&fdb->collisions, fdb->n_collisions, sc->n_collisions,
             sizeof *fdb->collisions) != 0) {
        snprintf(err, err_size, "scenario '%s': out of memory for features", sc->name);
        return -1;
    }
    for (size_t i = 0; i < sc->n_features; i++) {
        lcac_feature f = sc->features[i];
        const double alt = lcac_terrain_alt_ft(&g->terrain, f.base_ned_ft[0], f.base_ned_ft[1]);
        if (!isfinite(alt)) {
            snprintf(err, err_size, "scenario '%s': feature %zu at N %.1f E %.1f ft is off the terrain",
                     sc->name, i, f.base_ned_ft[0], f.base_ned_ft[1]);
            return -1;
        }
        f.base_ned_ft[2] = -alt;
        fdb->features[fdb->n_features++] = f;
    }
    if (sc->n_collisions > 0)
        memcpy(fdb->collisions + fdb->n_collisions, sc->collisions,
               sc->n_collisions * sizeof *fdb->collisions);
    fdb->n_collisions += sc->n_collisions;
    if (lcac_feature_db_index(fdb, FEATURE_BUCKET_FT) != 0) {
        snprintf(err, err_size, "scenario '%s': cannot index the features", sc->name);
        return -1;
    }
    return 0;
}

int lcac_ground_build(const lcac_scenario *sc, lcac_ground *g, char *err, size_t err_size)
{
    memset(g, 0, sizeof *g);
    const int rc = sc->database[0] ? load_database(sc, &g->terrain, err, err_size)
                                   : lay_analytic(sc, &g->terrain, err, err_size);
    if (rc != 0 || load_feature_file(sc, g, err, err_size) != 0 ||
        place_features(sc, g, err, err_size) != 0) {
        lcac_ground_destroy(g);
        return -1;
    }
    return 0;
}

int lcac_ground_take_origin(lcac_scenario *sc, char *err, size_t err_size)
{
    if (sc->origin_given || !sc->database[0])
        return 0;
    lcac_terrain_db db;
    if (load_database(sc, &db, err, err_size) != 0)
        return -1;
    if (db.has_geodetic) {
        sc->origin_lat_deg = db.geodetic_lat_deg;
        sc->origin_lon_deg = db.geodetic_lon_deg;
        sc->origin_alt_m = db.geodetic_alt_m;
    }
    lcac_terrain_destroy(&db);
    return 0;
}

void lcac_ground_destroy(lcac_ground *g)
{
    lcac_terrain_destroy(&g->terrain);
    lcac_feature_db_destroy(&g->features);
}
