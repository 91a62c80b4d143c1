/*
 * terrain.h - the terrain database: land as a grid of isosceles right
 * triangles 41 ft on a side (the paper, "Surface Data").
 *
 * Vertices sit on a regular grid, rows along North, columns along East,
 * cell_ft apart, vertex (0, 0) at (origin_north_ft, origin_east_ft).  Each
 * square cell is split by its diagonal from its south-west to its
 * north-east corner into two triangles: 0 south-east of the diagonal, 1
 * north-west.  Each triangle is the plane through its three vertices,
 * stored as alt = a + b (north - n0) + c (east - e0) with (n0, e0) the
 * cell's south-west corner, so neighbouring triangles share their edges
 * exactly (hinged) and elevation and slope at any point are exact to
 * rounding.  Every triangle carries a terrain type (an index into types).
 *
 * The database file is text, documented in deploy/terrain/FORMAT.md and
 * read by lcac_terrain_load with file-and-line errors.
 */
#ifndef LCAC_TERRAIN_H
#define LCAC_TERRAIN_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "lcac/scenario.h"

#define LCAC_TERRAIN_CELL_FT 41.0
#define LCAC_TERRAIN_FORMAT_VERSION 1
#define LCAC_TERRAIN_MAX_VERTICES (4096L * 4096L)
/* Limits shared by lcac_terrain_alloc, lcac_terrain_write and the file
 * reader: vertices per side, cell size (ft, the paper's is 41), |altitude|
 * (ft) and |origin| (ft). */
#define LCAC_TERRAIN_MIN_SIDE 2
#define LCAC_TERRAIN_MAX_SIDE 4096
#define LCAC_TERRAIN_MAX_CELL_FT 1000.0
#define LCAC_TERRAIN_MAX_ABS_ALT_FT 30000.0
#define LCAC_TERRAIN_MAX_ABS_ORIGIN_FT 1.0e9

typedef struct lcac_plane {
    double a, b, c;      /* alt_ft = a + b dn + c de, dn, de from the cell's south-west corner */
} lcac_plane;

typedef struct lcac_terrain_db {
    double origin_north_ft, origin_east_ft; /* vertex (0, 0) */
    double cell_ft;                          /* 41 */
    int rows, cols;                          /* vertices along North, along East */
    double *alt_ft;                          /* rows x cols vertex altitudes, row-major */
    uint8_t *tri_type;                       /* (rows-1) x (cols-1) x 2 triangle types */
    lcac_plane *planes;                      /* same indexing as tri_type */
    lcac_terrain_types types;
    /* The WGS84 point of the terrain's north 0, east 0, altitude 0, when the
     * database knows it (made from a georeferenced DEM); a scenario with
     * no `origin:` of its own takes it.  Not part of the hash: it places
     * the ground on the Earth, it does not change the ground. */
    int has_geodetic;
    double geodetic_lat_deg, geodetic_lon_deg, geodetic_alt_m;
} lcac_terrain_db;

/* What the ground is at one point. */
typedef struct lcac_ground_point {
    double alt_ft;             /* altitude, ft */
    double dalt_dnorth;        /* slope, ft/ft */
    double dalt_deast;
    int type;                  /* terrain type index; -1 outside the database */
    long triangle;             /* triangle index; -1 outside */
} lcac_ground_point;

/* Allocate rows x cols vertices (altitudes 0, types 0).  0, or -1 when the
 * size is out of range or memory runs out. */
int lcac_terrain_alloc(lcac_terrain_db *db, int rows, int cols, double cell_ft,
                       double origin_north_ft, double origin_east_ft);
void lcac_terrain_destroy(lcac_terrain_db *db);

/* Compute every triangle's plane from the vertex altitudes (call after
 * setting them). */
void lcac_terrain_build_planes(lcac_terrain_db *db);

/* The ground at (north, east).  Outside the grid: alt NaN, type -1. */
void lcac_terrain_query(const lcac_terrain_db *db, double north_ft, double east_ft,
                        lcac_ground_point *out);
double lcac_terrain_alt_ft(const lcac_terrain_db *db, double north_ft, double east_ft);
/* (Named _at: lcac_terrain_type is the type-table entry of scenario.h.) */
int lcac_terrain_type_at(const lcac_terrain_db *db, double north_ft, double east_ft);

/* Index of the triangle of cell (row r, column c) and half h. */
static inline long lcac_terrain_tri_index(const lcac_terrain_db *db, int r, int c, int h)
{
    return ((long)r * (db->cols - 1) + c) * 2 + h;
}

/* The database file: write, and read with "FILE:LINE: message" errors. */
int lcac_terrain_write(const lcac_terrain_db *db, FILE *f);
int lcac_terrain_load(const char *path, lcac_terrain_db *db, char *err, size_t err_size);
int lcac_terrain_parse(const char *name, const char *text, size_t len, lcac_terrain_db *db,
                       char *err, size_t err_size);

/* 64-bit FNV-1a hash of the database's content (the federation compares it). */
uint64_t lcac_terrain_hash(const lcac_terrain_db *db);

#endif
