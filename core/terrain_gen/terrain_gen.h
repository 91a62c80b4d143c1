/*
 * terrain_gen.h - building terrain databases (lcac/terrain.h) for
 * lcac-terrain: heights from a DEM read with GDAL or from a built-in
 * procedural terrain, terrain types from a type map, and a PNG picture of
 * the result.
 *
 * The paper ("TERRAIN", "Surface Data") has the visual database's land as
 * isosceles right triangles 41 ft on a side, each a plane through its
 * three vertices, each with a terrain type whose friction the overland
 * model uses.  This library makes such a database:
 *
 *   heights   lcac_dem_build (dem.c) resamples a DEM onto the 41 ft vertex
 *             grid by bilinear interpolation; lcac_procedural_build
 *             (procedural.c) evaluates a named closed-form terrain there.
 *   types     the height builders give every triangle a type; then
 *             lcac_typemap_apply (typemap.c) may override them from an
 *             image of type indices or from a text list of rules.
 *   picture   lcac_picture_write (picture.c) draws it for a human: hill-
 *             shaded, tinted by type, features and collision volumes drawn.
 *
 * Frames and units: NED, feet; altitudes up positive.  Vertex row r lies
 * at north = origin_north_ft + r * 41, column c at east = origin_east_ft
 * + c * 41, so row 0 is the database's south edge.
 *
 * Every function that can fail returns 0 or -1 with a message in err that
 * names the file (and the line, for text files); err may be NULL only
 * when err_size is 0.  On failure a builder leaves the database freed
 * (all zero) and a type map leaves the types as they were.
 */
#ifndef LCAC_TERRAIN_GEN_H
#define LCAC_TERRAIN_GEN_H

#include <stddef.h>

#include "lcac/feature_db.h"
#include "lcac/scenario.h"
#include "lcac/terrain.h"

#define LCAC_FT_PER_M (1.0 / 0.3048) /* the international foot */

/* A rectangle on the ground, NED feet. */
typedef struct lcac_ne_box {
    double south_ft, north_ft, west_ft, east_ft;
} lcac_ne_box;

/* Long jobs report progress: done of total units of work (DEM pixels). */
typedef void (*lcac_gen_progress_fn)(long long done, long long total, void *ctx);

/* The rectangle the database's vertices span. */
lcac_ne_box lcac_gen_db_box(const lcac_terrain_db *db);

/* Triangle h of cell (r, c), as terrain.h splits a cell: h 0 has the
 * cell's south-west, south-east and north-east corners, h 1 its south-
 * west, north-east and north-west.  Its centroid (NED ft) and the
 * altitudes of its three vertices (ft). */
void lcac_gen_tri_centroid(const lcac_terrain_db *db, int r, int c, int h, double *north_ft,
                           double *east_ft);
void lcac_gen_tri_alts(const lcac_terrain_db *db, int r, int c, int h, double alt_ft[3]);

/* ---------------------------------------------------------------- DEM */

/*
 * How to read a DEM.  The DEM's georeferencing (its geotransform) gives
 * the pixel size and the corner in the DEM's map units; the map's x axis
 * is taken as East and y as North (true of UTM and of most projected
 * CRSs; the grid convergence is ignored).  GDAL does not reliably know
 * the units, so they are given: h_unit_ft for the geotransform, v_unit_ft
 * for the elevations (band 1, after the band's own scale and offset).
 */
typedef struct lcac_dem_options {
    double h_unit_ft; /* ft per map unit: LCAC_FT_PER_M for metres, 1 for feet */
    double v_unit_ft; /* ft per elevation unit */
    int fill_nodata;  /* 0: a nodata sample is an error; 1: its vertex gets nodata_alt_ft */
    double nodata_alt_ft;
    double origin_north_ft; /* NED of the DEM's south-west corner = vertex (0, 0) */
    double origin_east_ft;
    const char *type_name;         /* every triangle's type; NULL: the table's first */
    lcac_gen_progress_fn progress; /* may be NULL */
    void *progress_ctx;
} lcac_dem_options;

/* What lcac_dem_build found in the DEM. */
typedef struct lcac_dem_info {
    int width_px, height_px;
    double pixel_east_ft, pixel_north_ft; /* pixel size on the ground */
    lcac_ne_box box;                      /* the ground the DEM's pixels cover, NED ft */
    double crs_unit_m;                    /* the CRS's linear unit in metres; 0 when it has none */
    long nodata_filled;                   /* vertices that took nodata_alt_ft */
    double min_alt_ft, max_alt_ft;
} lcac_dem_info;

/* Defaults: metres, nodata an error, origin (0, 0), type 0, no progress. */
void lcac_dem_options_init(lcac_dem_options *o);

/*
 * Build *db from the DEM at path (any raster GDAL reads: GeoTIFF, ESRI
 * ASCII grid, ...).  Vertices span the DEM from its south-west corner in
 * whole 41 ft cells (the partial cell at the north and east edges is
 * dropped).  Each vertex takes the bilinear interpolation of the four
 * pixel centres around it (values are at pixel centres; within half a
 * pixel of the DEM's edge the nearest two are extrapolated linearly, so a
 * plane or a bilinear surface is reproduced exactly everywhere).  A
 * sample is nodata when it equals the band's nodata value or is NaN; a
 * vertex that needs one is an error unless o->fill_nodata.  Every
 * triangle gets the type o->type_name (NULL: type 0) of types; the planes
 * are built.  info may be NULL.
 * Errors: the file missing or unreadable, no georeferencing, a rotated
 * or geographic (degrees) raster, a DEM smaller than one cell or more
 * than LCAC_TERRAIN_MAX_SIDE vertices a side, nodata, heights beyond
 * LCAC_TERRAIN_MAX_ABS_ALT_FT, an origin beyond
 * LCAC_TERRAIN_MAX_ABS_ORIGIN_FT, a type name not in types.
 */
int lcac_dem_build(const char *path, const lcac_dem_options *o, const lcac_terrain_types *types,
                   lcac_terrain_db *db, lcac_dem_info *info, char *err, size_t err_size);

/*
 * The demo DEM shipped as deploy/terrain/dem/demo_valley.tif: a synthetic
 * coastal valley, 3 km x 2 km at 10 m pixels, Float32 metres, in UTM zone
 * 18N (EPSG:32618), DEFLATE-compressed GeoTIFF.  Sea along the south
 * edge, a beach, a valley with a river bed running to the sea, hills on
 * both sides.  0 or -1 with err naming path.
 */
#define LCAC_DEMO_DEM_WIDTH_PX 300
#define LCAC_DEMO_DEM_HEIGHT_PX 200
#define LCAC_DEMO_DEM_PIXEL_M 10.0
int lcac_dem_make_demo(const char *path, char *err, size_t err_size);

/* Altitude (metres) of the demo surface at x east, y north metres from its
 * south-west corner: what the demo DEM's pixel centres hold (to Float32). */
double lcac_dem_demo_alt_m(double x_m, double y_m);

/* --------------------------------------------------------- procedural */

/*
 * Parameters of the procedural terrains (each reads only its own):
 *   flat        alt = base_alt_ft
 *   slope       alt = base_alt_ft + grade_north * N + grade_east * E
 *   undulation  alt = base_alt_ft + amplitude_ft * sin(2 pi s / wavelength_ft),
 *               s = N cos(heading) + E sin(heading)  (terrain_analytic.h's
 *               closed form, so a database and the analytic terrain agree)
 *   beach       a fixed layout (below); reads none.
 * The first three span size_north_ft x size_east_ft (rounded up to whole
 * cells) centred on the origin, with a vertex at (0, 0), all of type
 * type_name (NULL: the table's first type).
 */
typedef struct lcac_procedural_params {
    double size_north_ft, size_east_ft;
    double base_alt_ft;
    double grade_north, grade_east; /* ft/ft */
    double amplitude_ft, wavelength_ft;
    double heading_deg; /* the crests' normal, from North */
    const char *type_name;
} lcac_procedural_params;

/* 2050 x 2050 ft (50 cells), base 0, grades 0, amplitude 1 ft, wavelength
 * 200 ft, heading 0, type NULL. */
void lcac_procedural_params_init(lcac_procedural_params *p);

/*
 * The beach: a shore running East-West, sea to the south.
 *   north < 0         sea bed, down 1:40 to the south edge; water
 *   0 .. 150          wet sand, up 1:40 from altitude 0 at the water line
 *   150 .. 600        sand dunes on a 1:90 rise: crests 3 to 6 ft high
 *                     (varying along East), 205-250 ft apart, meeting the
 *                     ground on either side with zero slope
 *   600 .. 1100       grass, up 1:200
 *   1100 .. north     marsh, flat at the grass's top
 *   the ramp          concrete, flat across, in the three cell columns
 *                     whose centres lie within 60 ft of east 0 (east
 *                     -61.5 .. 61.5 on the grid): from 1000 it rises 1:20
 *                     from the grass to 1100, then is flat to the north
 *                     edge, an embankment above the marsh.
 * Altitudes: 3.75 ft at 150, 8.75 at 600 (under the dunes), 11.25 at 1100
 * and on the marsh; the ramp 10.75 at 1000, 15.75 from 1100 (4.5 ft above
 * the marsh); the sea bed -6.15 at the south edge.
 * The grid covers north -246 .. 1435 (a vertex row on the water line) and
 * east -512.5 .. 512.5 (vertex columns on the ramp's edges), i.e. the
 * stated extent north -246 .. 1400, east -500 .. 500 in whole cells.  A
 * triangle takes the band of its centroid; south of the water line it is
 * water when its three vertices are at or below altitude 0.
 */
#define LCAC_BEACH_SOUTH_FT (-246.0)
#define LCAC_BEACH_NORTH_FT 1400.0
#define LCAC_BEACH_EAST_FT 500.0 /* the extent is -500 .. 500 */
#define LCAC_BEACH_WET_SAND_END_FT 150.0
#define LCAC_BEACH_DUNES_END_FT 600.0
#define LCAC_BEACH_GRASS_END_FT 1100.0
#define LCAC_BEACH_RAMP_START_FT 1000.0
#define LCAC_BEACH_RAMP_TOP_FT 1100.0
#define LCAC_BEACH_RAMP_HALF_WIDTH_FT 60.0
#define LCAC_BEACH_RAMP_EDGE_FT 61.5 /* the ramp's edge on the grid */

/* Altitude (ft) of the beach's closed form at (north, east), before
 * sampling on the grid: what its vertices hold. */
double lcac_beach_alt_ft(double north_ft, double east_ft);

/*
 * Build *db as the procedural terrain name with types.  Errors: an
 * unknown name, a size that is not positive or too large, a wavelength
 * that is not positive, non-finite parameters, altitudes beyond
 * LCAC_TERRAIN_MAX_ABS_ALT_FT, a type name (or, for the
 * beach, one of concrete, sand, marsh, grass, water) missing from types.
 */
int lcac_procedural_build(const char *name, const lcac_procedural_params *p,
                          const lcac_terrain_types *types, lcac_terrain_db *db, char *err,
                          size_t err_size);

/* ------------------------------------------------------------ type map */

/*
 * Override the triangles' types from the type map at path, in one of two
 * forms told apart by the file's first line:
 *
 *  - a rule list (text whose first line that is not blank or a comment
 *    is the word "bands"; see lcac_typemap_parse_bands);
 *  - otherwise an image: any raster GDAL reads, band 1 holding integer
 *    type indices (0 .. types.n_types - 1; nodata pixels keep the
 *    triangle's type).  The image is stretched over cover (north at its
 *    top row), whatever its own georeferencing: give the DEM's box for a
 *    DEM-built database (make the map on the DEM's extent, e.g. with
 *    gdal_rasterize -te or gdalwarp -te), the database's box otherwise.
 *    Each triangle takes the pixel under its centroid (nearest neighbour);
 *    a centroid outside cover keeps its type.
 * Errors name the file (and pixel or line): unreadable, not an integer,
 * not a type index.
 */
int lcac_typemap_apply(const char *path, const lcac_ne_box *cover, lcac_terrain_db *db, char *err,
                       size_t err_size);

/*
 * The rule list, from text in memory (name stands for the file in
 * messages).  One rule a line, '#' starts a comment, applied in file order
 * so a later rule overrides an earlier one; TYPE is a name from db->types;
 * bounds are ft and may be -inf or inf; a range includes FROM, excludes TO:
 *
 *     bands
 *     default TYPE                    every triangle
 *     north FROM TO TYPE              centroid's north in [FROM, TO)
 *     east FROM TO TYPE               centroid's east in [FROM, TO)
 *     box SOUTH NORTH WEST EAST TYPE  centroid in the box
 *     below ALT TYPE                  all three vertices at or below ALT ft
 *     above ALT TYPE                  all three vertices at or above ALT ft
 *
 * Errors are "NAME:LINE: message"; on error db's types are unchanged.
 */
int lcac_typemap_parse_bands(const char *name, const char *text, size_t len, lcac_terrain_db *db,
                             char *err, size_t err_size);

/* ------------------------------------------------------------- picture */

typedef struct lcac_picture_options {
    int px_per_cell;                 /* 0: the largest up to 8 that keeps within max_px */
    int max_px;                      /* the largest width or height; 0: 4096 */
    const lcac_feature_db *features; /* features and collision volumes; may be NULL */
} lcac_picture_options;

/*
 * Write a PNG picture of db to path, north up, px_per_cell pixels per 41
 * ft cell: each pixel the terrain-type colour (water blue, sand yellow,
 * grass green, marsh olive, concrete grey; other types from a palette)
 * hillshaded (light from the north-west, relief exaggerated 4 times) and
 * brightened with altitude; special features as red circles (filled dots
 * when under 2.5 px), collision volumes as dark outlines.  No world file.
 * *width_px and *height_px (may be NULL) receive the size.  When gnuplot
 * is on PATH it also draws FILE-map.png beside it: the same ground with a
 * legend of the types, a height scale, a scale bar, a north arrow and
 * north/east coordinates (picture_map.h).  Errors: the picture larger than
 * max_px at 1 px per cell, the file not writable, gnuplot failing.
 */
int lcac_picture_write(const char *path, const lcac_terrain_db *db, const lcac_picture_options *o,
                       int *width_px, int *height_px, char *err, size_t err_size);

#endif
