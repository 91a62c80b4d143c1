/*
 * procedural.c - the built-in terrains of lcac-terrain (terrain_gen.h):
 * flat, slope, undulation and a beach with a landing ramp.
 *
 * The paper's trainer needs "enough different terrain slopes and types to
 * give the crew a wide experience base" ("Conclusion"); these give the
 * tests and a new user ground with known answers without a DEM.  Flat,
 * slope and undulation evaluate the closed forms of terrain_analytic.h
 * at the 41 ft vertices, so a simulation on the database and one on the
 * analytic terrain see the same ground (exactly, for flat and slope,
 * whose planes a triangle reproduces).  The beach has every terrain type
 * of deploy/terrain/types.yaml; its layout is in terrain_gen.h.
 */
#include "terrain_gen.h"
#include "tg_error.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "lcac/terrain_analytic.h"

static const double pi = 3.141592653589793238462643383280;

void lcac_procedural_params_init(lcac_procedural_params *p)
{
    memset(p, 0, sizeof *p);
    p->size_north_ft = p->size_east_ft = 50.0 * LCAC_TERRAIN_CELL_FT;
    p->amplitude_ft = 1.0;
    p->wavelength_ft = 200.0;
}

/* A type by name, or -1 with the message. */
static int find_type(const lcac_terrain_types *types, const char *terrain, const char *name,
                     char *err, size_t err_size)
{
    const int t = lcac_terrain_types_find(types, name);
    if (t < 0)
        lcac_tg_fail(err, err_size,
                     "procedural terrain '%s': no terrain type '%s' in the type table", terrain,
                     name);
    return t;
}

/* Every triangle of db to type t. */
static void set_all_types(lcac_terrain_db *db, int t)
{
    memset(db->tri_type, t, (size_t)(db->rows - 1) * (size_t)(db->cols - 1) * 2);
}

/* ------------------------------------------------- flat, slope, undulation */

/* Cells to span size_ft, or -1 when it is not a sensible size. */
static int cells_for(double size_ft)
{
    if (!(size_ft > 0.0 && size_ft <= (LCAC_TERRAIN_MAX_SIDE - 1) * LCAC_TERRAIN_CELL_FT))
        return -1;
    return (int)ceil(size_ft / LCAC_TERRAIN_CELL_FT - 1e-9);
}

/* Allocate db over p's size, centred on the origin with a vertex on it. */
static int alloc_centred(const char *name, const lcac_procedural_params *p, lcac_terrain_db *db,
                         char *err, size_t err_size)
{
    const int cn = cells_for(p->size_north_ft), ce = cells_for(p->size_east_ft);
    const double cell = LCAC_TERRAIN_CELL_FT;
    if (cn < 1 || ce < 1)
        return lcac_tg_fail(
            err, err_size,
            "procedural terrain '%s': size %g x %g ft is not in (0, %g] (%d vertices a side)", name,
            p->size_north_ft, p->size_east_ft, (LCAC_TERRAIN_MAX_SIDE - 1) * cell,
            LCAC_TERRAIN_MAX_SIDE);
    if (lcac_terrain_alloc(db, cn + 1, ce + 1, cell, -(cn / 2) * cell, -(ce / 2) * cell) != 0)
        return lcac_tg_fail(err, err_size, "procedural terrain '%s': out of memory", name);
    return 0;
}

/* p as an analytic terrain of kind, checked. */
static int analytic_of(const char *name, const lcac_procedural_params *p,
                       enum lcac_terrain_kind kind, lcac_analytic_terrain *t, char *err,
                       size_t err_size)
{
    memset(t, 0, sizeof *t);
    t->kind = kind;
    t->base_alt_ft = p->base_alt_ft;
    t->slope_north = p->grade_north;
    t->slope_east = p->grade_east;
    t->amplitude_ft = p->amplitude_ft;
    t->wavelength_ft = p->wavelength_ft;
    t->wave_heading_rad = p->heading_deg * pi / 180.0;
    if (!isfinite(p->base_alt_ft) || !isfinite(p->grade_north) || !isfinite(p->grade_east) ||
        !isfinite(p->amplitude_ft) || !isfinite(p->heading_deg))
        return lcac_tg_fail(err, err_size, "procedural terrain '%s': parameters must be finite",
                            name);
    if (kind == LCAC_TERRAIN_UNDULATION && !(p->wavelength_ft > 0.0 && isfinite(p->wavelength_ft)))
        return lcac_tg_fail(err, err_size,
                            "procedural terrain '%s': wavelength %g ft must be positive", name,
                            p->wavelength_ft);
    return 0;
}

static int build_analytic(const char *name, enum lcac_terrain_kind kind,
                          const lcac_procedural_params *p, const lcac_terrain_types *types,
                          lcac_terrain_db *db, char *err, size_t err_size)
{
    lcac_analytic_terrain t;
    const int type = p->type_name ? find_type(types, name, p->type_name, err, err_size) : 0;
    if (type < 0 || analytic_of(name, p, kind, &t, err, err_size) != 0 ||
        alloc_centred(name, p, db, err, err_size) != 0)
        return -1;
    for (int r = 0; r < db->rows; r++)
        for (int c = 0; c < db->cols; c++) {
            const double n = db->origin_north_ft + r * db->cell_ft;
            const double e = db->origin_east_ft + c * db->cell_ft;
            const double alt = lcac_analytic_terrain_alt_ft(&t, n, e);
            if (!(fabs(alt) <= LCAC_TERRAIN_MAX_ABS_ALT_FT))
                return lcac_tg_fail(
                    err, err_size,
                    "procedural terrain '%s': altitude %g ft at N %g E %g is beyond +-%g ft", name,
                    alt, n, e, LCAC_TERRAIN_MAX_ABS_ALT_FT);
            db->alt_ft[(long)r * db->cols + c] = alt;
        }
    db->types = *types;
    set_all_types(db, type);
    return 0;
}

/* -------------------------------------------------------------- beach */

#define BEACH_EAST_WEST_FT (LCAC_BEACH_RAMP_EDGE_FT + 11.0 * LCAC_TERRAIN_CELL_FT) /* 512.5 */
#define BEACH_ROWS 42 /* -246 .. 1435 */
#define BEACH_COLS 26 /* -512.5 .. 512.5 */

/* Dunes, ft above their rise, at u in [0, 1] across the band: two crests
 * (sin^2 of 2 pi u', zero with zero slope at both ends) of height 3 to 6
 * ft varying along East, the crest lines bent by warping u into
 * u' = u + a u (1 - u), which keeps the ends and makes the local
 * wavelength 225 / (1 + a (1 - 2u)) ft, 205 to 250 ft. */
static double dunes_ft(double u, double east_ft)
{
    const double height = 4.5 + 1.5 * sin(2.0 * pi * east_ft / 600.0 + 0.7);
    const double a = 0.1 * sin(2.0 * pi * east_ft / 800.0);
    const double s = sin(2.0 * pi * (u + a * u * (1.0 - u)));
    return height * s * s;
}

/* The ground off the ramp. */
static double beach_ground_ft(double n, double e)
{
    const double sand_top = LCAC_BEACH_WET_SAND_END_FT / 40.0; /* 3.75 */
    const double dune_top =
        sand_top + (LCAC_BEACH_DUNES_END_FT - LCAC_BEACH_WET_SAND_END_FT) / 90.0; /* 8.75 */
    const double grass_top =
        dune_top + (LCAC_BEACH_GRASS_END_FT - LCAC_BEACH_DUNES_END_FT) / 200.0; /* 11.25 */
    if (n <= LCAC_BEACH_WET_SAND_END_FT)
        return n / 40.0;
    if (n <= LCAC_BEACH_DUNES_END_FT) {
        const double u = (n - LCAC_BEACH_WET_SAND_END_FT) /
                         (LCAC_BEACH_DUNES_END_FT - LCAC_BEACH_WET_SAND_END_FT);
        return sand_top + (n - LCAC_BEACH_WET_SAND_END_FT) / 90.0 + dunes_ft(u, e);
    }
    if (n <= LCAC_BEACH_GRASS_END_FT)
        return dune_top + (n - LCAC_BEACH_DUNES_END_FT) / 200.0;
    return grass_top;
}

/* Contract in terrain_gen.h. */
double lcac_beach_alt_ft(double n, double e)
{
    if (fabs(e) > LCAC_BEACH_RAMP_EDGE_FT + 1e-6 || n < LCAC_BEACH_RAMP_START_FT)
        return beach_ground_ft(n, e);
    const double foot = beach_ground_ft(LCAC_BEACH_RAMP_START_FT, 0.0);
    return foot + (fmin(n, LCAC_BEACH_RAMP_TOP_FT) - LCAC_BEACH_RAMP_START_FT) / 20.0;
}

typedef struct beach_types {
    int concrete, sand, marsh, grass, water;
} beach_types;

static int beach_find_types(const lcac_terrain_types *types, beach_types *b, char *err,
                            size_t err_size)
{
    if ((b->concrete = find_type(types, "beach", "concrete", err, err_size)) < 0 ||
        (b->sand = find_type(types, "beach", "sand", err, err_size)) < 0 ||
        (b->marsh = find_type(types, "beach", "marsh", err, err_size)) < 0 ||
        (b->grass = find_type(types, "beach", "grass", err, err_size)) < 0 ||
        (b->water = find_type(types, "beach", "water", err, err_size)) < 0)
        return -1;
    return 0;
}

/* The type of triangle h of cell (r, c): its centroid's band. */
static int beach_tri_type(const lcac_terrain_db *db, const beach_types *b, int r, int c, int h)
{
    double n, e, alt[3];
    lcac_gen_tri_centroid(db, r, c, h, &n, &e);
    if (n < 0.0) {
        lcac_gen_tri_alts(db, r, c, h, alt);
        return (alt[0] <= 0.0 && alt[1] <= 0.0 && alt[2] <= 0.0) ? b->water : b->sand;
    }
    if (fabs(e) < LCAC_BEACH_RAMP_HALF_WIDTH_FT && n >= LCAC_BEACH_RAMP_START_FT)
        return b->concrete;
    if (n < LCAC_BEACH_DUNES_END_FT)
        return b->sand;
    return n < LCAC_BEACH_GRASS_END_FT ? b->grass : b->marsh;
}

static int build_beach(const lcac_terrain_types *types, lcac_terrain_db *db, char *err,
                       size_t err_size)
{
    beach_types b;
    if (beach_find_types(types, &b, err, err_size) != 0)
        return -1;
    if (lcac_terrain_alloc(db, BEACH_ROWS, BEACH_COLS, LCAC_TERRAIN_CELL_FT, LCAC_BEACH_SOUTH_FT,
                           -BEACH_EAST_WEST_FT) != 0)
        return lcac_tg_fail(err, err_size, "procedural terrain 'beach': out of memory");
    for (int r = 0; r < db->rows; r++)
        for (int c = 0; c < db->cols; c++)
            db->alt_ft[(long)r * db->cols + c] = lcac_beach_alt_ft(
                db->origin_north_ft + r * db->cell_ft, db->origin_east_ft + c * db->cell_ft);
    db->types = *types;
    for (int r = 0; r + 1 < db->rows; r++)
        for (int c = 0; c + 1 < db->cols; c++)
            for (int h = 0; h < 2; h++)
                db->tri_type[lcac_terrain_tri_index(db, r, c, h)] =
                    (uint8_t)beach_tri_type(db, &b, r, c, h);
    return 0;
}

/* ------------------------------------------------------------ the entry */

static int build_named(const char *name, const lcac_procedural_params *p,
                       const lcac_terrain_types *types, lcac_terrain_db *db, char *err,
                       size_t err_size)
{
    if (strcmp(name, "flat") == 0)
        return build_analytic(name, LCAC_TERRAIN_FLAT, p, types, db, err, err_size);
    if (strcmp(name, "slope") == 0)
        return build_analytic(name, LCAC_TERRAIN_SLOPE, p, types, db, err, err_size);
    if (strcmp(name, "undulation") == 0)
        return build_analytic(name, LCAC_TERRAIN_UNDULATION, p, types, db, err, err_size);
    if (strcmp(name, "beach") == 0)
        return build_beach(types, db, err, err_size);
    return lcac_tg_fail(err, err_size,
                        "no procedural terrain '%s' (there are flat, slope, undulation, beach)",
                        name);
}

/* Contract in terrain_gen.h. */
int lcac_procedural_build(const char *name, const lcac_procedural_params *p,
                          const lcac_terrain_types *types, lcac_terrain_db *db, char *err,
                          size_t err_size)
{
    memset(db, 0, sizeof *db);
    if (build_named(name, p, types, db, err, err_size) != 0) {
        if (db->alt_ft)
            lcac_terrain_destroy(db);
        memset(db, 0, sizeof *db);
        return -1;
    }
    lcac_terrain_build_planes(db);
    return 0;
}
