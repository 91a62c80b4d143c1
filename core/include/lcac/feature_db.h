/*
 * feature_db.h - every special feature of a database, and the collision
 * volumes, with the spatial index that answers "which are near the craft"
 * (the paper: "A data file with information on all the special feature
 * cylinders in the visual database is generated and used to determine
 * which features are within the craft influence region").
 *
 * The index is a uniform grid of square buckets over the features'
 * extent; a query visits only the buckets its circle touches, so its cost
 * is bounded by the features near the craft, not by the total.
 * Collision volumes (trees, buildings: upright cylinders too) are a
 * separate list: reaching one is an event, never a force.
 *
 * The file format is text, documented in deploy/terrain/FEATURES.md.
 */
#ifndef LCAC_FEATURE_DB_H
#define LCAC_FEATURE_DB_H

#include <math.h>
#include <stddef.h>
#include <stdio.h>

#include "lcac/collision.h"
#include "lcac/feature.h"
#include "lcac/terrain.h"

/* 2: the file ends with the record "end FEATURES COLLISIONS", so that a
 * truncated file is refused rather than read short */
#define LCAC_FEATURE_FORMAT_VERSION 2


typedef struct lcac_feature_db {
    lcac_feature *features;
    size_t n_features;
    lcac_collision_volume *collisions;
    size_t n_collisions;
    /* the index: bucket b holds bucket_items[bucket_start[b] .. bucket_start[b+1]) */
    double bucket_ft, min_north_ft, min_east_ft;
    int bucket_rows, bucket_cols;
    size_t *bucket_start;
    size_t *bucket_items;      /* feature indices; a feature is in every bucket its circle touches */
} lcac_feature_db;

/* The bucket row (axis 0, North) or column (axis 1, East) that holds
 * coordinate x: floor((x - min) / bucket_ft), clamped to the grid.
 * Monotone in x; the index, its queries and the file's overlap check all
 * use this one map. */
static inline int lcac_feature_db_bucket(const lcac_feature_db *db, int axis, double x)
{
    const double min = axis == 0 ? db->min_north_ft : db->min_east_ft;
    const int n = axis == 0 ? db->bucket_rows : db->bucket_cols;
    const double k = floor((x - min) / db->bucket_ft);
    if (!(k >= 0.0))
        return 0;
    if (k >= (double)(n - 1))
        return n - 1;
    return (int)k;
}

/* Build the index over db->features (call after filling them).  0 or -1. */
int lcac_feature_db_index(lcac_feature_db *db, double bucket_ft);
void lcac_feature_db_destroy(lcac_feature_db *db);

/*
 * Features whose circle comes within radius_ft of (north, east), copied to
 * out (at most max; returns how many there are, which may exceed max).
 * *examined (may be NULL) counts the candidates the query looked at.
 */
size_t lcac_feature_db_query(const lcac_feature_db *db, double north_ft, double east_ft,
                             double radius_ft, lcac_feature *out, size_t max, size_t *examined);

/* Collision volumes whose circle overlaps the polygon (NED horizontal
 * corners, counter- or clockwise); indices into db->collisions in out.
 * Returns the count (may exceed max). */
size_t lcac_feature_db_collisions(const lcac_feature_db *db, const double corners_ne[][2],
                                  int n_corners, size_t *out, size_t max);

/*
 * The feature file: "FILE:LINE: message" errors for malformed lines,
 * NaN, radius >= 20 ft or <= 0, zero height, overlapping cylinders (naming
 * both lines).  The base Down of each feature is minus the terrain's
 * altitude under its centre (a centre outside the terrain or over water is
 * an error); terrain may be NULL: the base Down is then 0.
 */
int lcac_feature_db_load(const char *path, const lcac_terrain_db *terrain, lcac_feature_db *db,
                         char *err, size_t err_size);
int lcac_feature_db_parse(const char *name, const char *text, size_t len,
                          const lcac_terrain_db *terrain, lcac_feature_db *db, char *err,
                          size_t err_size);
int lcac_feature_db_write(const lcac_feature_db *db, FILE *f);

#endif
