/*
 * test_terrain_gen.c - the terrain database generator (core/terrain_gen/):
 * DEM resampling, the procedural terrains, type maps and the picture.
 *
 * The DEMs are written here with GDAL (GeoTIFF and ESRI ASCII grid) from
 * analytic surfaces, so every vertex has an oracle: a plane and a bilinear
 * surface are reproduced exactly (to rounding), a smooth surface within
 * the bilinear interpolation bound.  Then the orientation (row 0 south,
 * from the raster's last line), the units, nodata, and every error a user
 * can meet: a missing, corrupt, truncated or unreferenced DEM names the
 * file.  The beach is checked band by band against terrain_gen.h's layout,
 * and the picture is read back with GDAL.
 */
#include <dirent.h>
#include <math.h>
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

#include <cpl_conv.h>
#include <cpl_error.h>
#include <gdal.h>
#include <ogr_srs_api.h>
#include <proj.h>

#include "lcac/config.h"
#include "lcac/feature_db.h"
#include "lcac/terrain.h"
#include "terrain_gen.h"

#define FT LCAC_FT_PER_M
#define CELL LCAC_TERRAIN_CELL_FT

static const double pi = 3.141592653589793238462643383280;

/* cmocka 1.1 compares only integers: a double within tol of the expected. */
#define assert_near(a, b, tol) near_or_fail((a), (b), (tol), #a, __FILE__, __LINE__)

static void near_or_fail(double a, double b, double tol, const char *expr, const char *file,
                         int line)
{
    if (!(fabs(a - b) <= tol))
        fail_msg("%s:%d: %s = %.17g, expected %.17g (within %g)", file, line, expr, a, b, tol);
}

#define assert_contains(s, part) contains_or_fail((s), (part), __FILE__, __LINE__)

static void contains_or_fail(const char *s, const char *part, const char *file, int line)
{
    if (!strstr(s, part))
        fail_msg("%s:%d: message '%s' does not contain '%s'", file, line, s, part);
}

/* ---- fixtures ----------------------------------------------------------- */

static char tmp_dir[64];
static lcac_terrain_types types;

static const char *tmp_path(const char *name)
{
    static char buf[8][sizeof tmp_dir + 256];
    static int k;
    k = (k + 1) % 8;
    snprintf(buf[k], sizeof buf[k], "%s/%s", tmp_dir, name);
    return buf[k];
}

static int setup(void **st)
{
    (void)st;
    char err[LCAC_ERR_LEN];
    snprintf(tmp_dir, sizeof tmp_dir, "/tmp/lcac-terrain-gen-XXXXXX");
    if (!mkdtemp(tmp_dir))
        return -1;
    if (lcac_config_load_types(LCAC_DEPLOY_DIR "/terrain/types.yaml", &types, err, sizeof err) !=
        0) {
        fprintf(stderr, "%s\n", err);
        return -1;
    }
    GDALAllRegister();
    return 0;
}

static int teardown(void **st)
{
    (void)st;
    DIR *d = opendir(tmp_dir);
    struct dirent *e;
    while (d && (e = readdir(d)))
        if (strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0)
            unlink(tmp_path(e->d_name));
    if (d)
        closedir(d);
    rmdir(tmp_dir);
    return 0;
}

static int type_of(const char *name)
{
    const int t = lcac_terrain_types_find(&types, name);
    assert_true(t >= 0);
    return t;
}

/* A surface in map units, x east and y north. */
typedef double (*surface_fn)(double x, double y);

/* A raster w x h, geotransform gt, each pixel centre from f (or nodata
 * where mark(i, j)), written by driver (Create, or CreateCopy from MEM for
 * drivers such as AAIGrid that only copy). */
typedef struct dem_spec {
    int w, h;
    double gt[6];
    surface_fn f;
    GDALDataType type;
    int has_nodata;
    double nodata;
    int hole_i, hole_j; /* a pixel set to nodata (or NaN); -1: none */
    int epsg;           /* 0: no CRS */
} dem_spec;

static dem_spec spec_utm(int w, int h, double px_m, surface_fn f)
{
    dem_spec s;
    memset(&s, 0, sizeof s);
    s.w = w;
    s.h = h;
    s.gt[0] = 500000.0;
    s.gt[1] = px_m;
    s.gt[3] = 4000000.0 + h * px_m;
    s.gt[5] = -px_m;
    s.f = f;
    s.type = GDT_Float64;
    s.hole_i = s.hole_j = -1;
    s.epsg = 32618;
    return s;
}

static double *spec_pixels(const dem_spec *s)
{
    double *v = malloc(sizeof(double) * (size_t)s->w * (size_t)s->h);
    assert_non_null(v);
    for (int j = 0; j < s->h; j++)
        for (int i = 0; i < s->w; i++) {
            const double x = s->gt[0] + (i + 0.5) * s->gt[1], y = s->gt[3] + (j + 0.5) * s->gt[5];
            v[(size_t)j * s->w + i] = s->f(x, y);
        }
    if (s->hole_i >= 0)
        v[(size_t)s->hole_j * s->w + s->hole_i] = s->has_nodata ? s->nodata : (double)NAN;
    return v;
}

static void spec_georef(GDALDatasetH ds, const dem_spec *s)
{
    if (s->gt[1] != 0.0)
        assert_int_equal(GDALSetGeoTransform(ds, (double *)s->gt), CE_None);
    if (s->epsg) {
        OGRSpatialReferenceH srs = OSRNewSpatialReference(NULL);
        assert_int_equal(OSRImportFromEPSG(srs, s->epsg), OGRERR_NONE);
        assert_int_equal(GDALSetSpatialRef(ds, srs), CE_None);
        OSRDestroySpatialReference(srs);
    }
}

static void write_dem(const char *path, const char *driver, const dem_spec *s)
{
    double *v = spec_pixels(s);
    const int copy = strcmp(driver, "AAIGrid") == 0;
    GDALDriverH drv = GDALGetDriverByName(copy ? "MEM" : driver);
    assert_non_null(drv);
    GDALDatasetH ds = GDALCreate(drv, copy ? "" : path, s->w, s->h, 1, s->type, NULL);
    assert_non_null(ds);
    spec_georef(ds, s);
    GDALRasterBandH b = GDALGetRasterBand(ds, 1);
    if (s->has_nodata)
        GDALSetRasterNoDataValue(b, s->nodata);
    assert_int_equal(GDALRasterIO(b, GF_Write, 0, 0, s->w, s->h, v, s->w, s->h, GDT_Float64, 0, 0),
                     CE_None);
    if (copy) {
        GDALDatasetH out =
            GDALCreateCopy(GDALGetDriverByName(driver), path, ds, FALSE, NULL, NULL, NULL);
        assert_non_null(out);
        GDALClose(out);
    }
    GDALClose(ds);
    free(v);
}

/* Map coordinates of vertex (r, c) of a DEM-built db, for spec s read
 * with h_unit_ft ft per map unit. */
static void vertex_map(const dem_spec *s, double h_unit_ft, int r, int c, double *x, double *y)
{
    const double south = s->gt[5] < 0.0 ? s->gt[3] + s->h * s->gt[5] : s->gt[3];
    *x = s->gt[0] + c * CELL / h_unit_ft;
    *y = south + r * CELL / h_unit_ft;
}

static int build_dem(const char *path, const lcac_dem_options *o, lcac_terrain_db *db,
                     lcac_dem_info *info, char *err)
{
    return lcac_dem_build(path, o, &types, db, info, err, LCAC_ERR_LEN);
}

/* Max |vertex - oracle| (ft) over the vertices, the oracle f in metres. */
static double max_error(const lcac_terrain_db *db, const dem_spec *s, int interior_only)
{
    double worst = 0.0;
    for (int r = 0; r < db->rows; r++)
        for (int c = 0; c < db->cols; c++) {
            double x, y;
            vertex_map(s, FT, r, c, &x, &y);
            const double dx = (x - s->gt[0]) / s->gt[1], dy = r * CELL / FT / fabs(s->gt[5]);
            if (interior_only && (dx < 0.5 || dx > s->w - 0.5 || dy < 0.5 || dy > s->h - 0.5))
                continue;
            worst = fmax(worst, fabs(db->alt_ft[(long)r * db->cols + c] - s->f(x, y) * FT));
        }
    return worst;
}

/* ---- surfaces (metres, UTM-sized coordinates) ---------------------------- */

static double plane_m(double x, double y)
{
    return 3.0 + 0.01 * (x - 500000.0) + 0.02 * (y - 4000000.0);
}

static double rising_north_m(double x, double y)
{
    (void)x;
    return 0.05 * (y - 4000000.0);
}

static double bilinear_m(double x, double y)
{
    const double u = x - 500000.0, v = y - 4000000.0;
    return 1.0 + 2e-4 * u * v + 0.01 * u - 0.003 * v;
}

/* 5 m high, wavelengths 800 m east and 600 m north. */
static double smooth_m(double x, double y)
{
    return 5.0 * sin(2.0 * pi * (x - 500000.0) / 800.0) * cos(2.0 * pi * (y - 4000000.0) / 600.0);
}

static double flat_10(double x, double y)
{
    (void)x;
    (void)y;
    return 10.0;
}

/* Feet: an ESRI grid in feet.  Its pixel centres hold multiples of 1/8,
 * exact in the Float32 that GDAL reads an ASCII grid's decimals into. */
static double plane_ft(double x, double y)
{
    return -4.0 + 0.25 * (x - 1000.0) - 0.125 * (y - 2000.0);
}

/* ---- DEM: resampling -------------------------------------------------- */

/* A plane in a GeoTIFF: every vertex exact to rounding; the grid spans the
 * DEM in whole cells from its south-west corner. */
static void test_dem_plane_exact(void **st)
{
    (void)st;
    const char *path = tmp_path("plane.tif");
    const dem_spec s = spec_utm(40, 30, 10.0, plane_m);
    write_dem(path, "GTiff", &s);
    lcac_dem_options o;
    lcac_dem_options_init(&o);
    lcac_terrain_db db;
    lcac_dem_info info;
    char err[LCAC_ERR_LEN];
    assert_int_equal(build_dem(path, &o, &db, &info, err), 0);
    assert_int_equal(db.cols, (int)floor(400.0 * FT / CELL) + 1); /* 33 */
    assert_int_equal(db.rows, (int)floor(300.0 * FT / CELL) + 1); /* 25 */
    assert_near(db.origin_north_ft, 0.0, 0.0);
    assert_near(db.origin_east_ft, 0.0, 0.0);
    assert_near(db.cell_ft, CELL, 0.0);
    assert_near(max_error(&db, &s, 0), 0.0, 1e-9);
    assert_near(info.box.north_ft, 300.0 * FT, 1e-9);
    assert_near(info.box.east_ft, 400.0 * FT, 1e-9);
    assert_near(info.pixel_east_ft, 10.0 * FT, 1e-12);
    assert_near(info.crs_unit_m, 1.0, 0.0);
    assert_int_equal(info.nodata_filled, 0);
    assert_int_equal(db.types.n_types, types.n_types);
    /* the planes are built: the query answers the plane's slope */
    lcac_ground_point g;
    lcac_terrain_query(&db, 500.0, 600.0, &g);
    assert_near(g.dalt_deast, 0.01, 1e-12);
    assert_near(g.dalt_dnorth, 0.02, 1e-12);
    assert_int_equal(g.type, 0);
    lcac_terrain_destroy(&db);
}

/* Ground rising to the north rises with north_ft: row 0 comes from the
 * raster's last (southern) line; a south-up raster gives the same. */
static void test_dem_north_is_up(void **st)
{
    (void)st;
    const char *path = tmp_path("north.tif"), *path2 = tmp_path("south_up.tif");
    dem_spec s = spec_utm(20, 50, 10.0, rising_north_m);
    write_dem(path, "GTiff", &s);
    dem_spec t = s;
    t.gt[3] = 4000000.0;
    t.gt[5] = 10.0; /* line 0 at the south edge */
    write_dem(path2, "GTiff", &t);
    lcac_dem_options o;
    lcac_dem_options_init(&o);
    lcac_terrain_db a, b;
    char err[LCAC_ERR_LEN];
    assert_int_equal(build_dem(path, &o, &a, NULL, err), 0);
    assert_int_equal(build_dem(path2, &o, &b, NULL, err), 0);
    assert_true(lcac_terrain_alt_ft(&a, 1000.0, 100.0) > lcac_terrain_alt_ft(&a, 100.0, 100.0));
    assert_near(lcac_terrain_alt_ft(&a, 1000.0, 100.0), 0.05 * 1000.0, 1e-9);
    assert_near(a.alt_ft[0], 0.0, 1e-9); /* the south-west corner */
    assert_near(a.alt_ft[(long)(a.rows - 1) * a.cols], 0.05 * (a.rows - 1) * CELL, 1e-9);
    assert_int_equal(a.rows, b.rows);
    for (long i = 0; i < (long)a.rows * a.cols; i++)
        assert_near(b.alt_ft[i], a.alt_ft[i], 1e-9);
    lcac_terrain_destroy(&a);
    lcac_terrain_destroy(&b);
}

/* A bilinear surface is reproduced exactly, at the edges too. */
static void test_dem_bilinear_exact(void **st)
{
    (void)st;
    const char *path = tmp_path("bilinear.tif");
    const dem_spec s = spec_utm(33, 27, 7.5, bilinear_m);
    write_dem(path, "GTiff", &s);
    lcac_dem_options o;
    lcac_dem_options_init(&o);
    lcac_terrain_db db;
    char err[LCAC_ERR_LEN];
    assert_int_equal(build_dem(path, &o, &db, NULL, err), 0);
    assert_near(max_error(&db, &s, 0), 0.0, 1e-9);
    lcac_terrain_destroy(&db);
}

/* A smooth surface: within the bilinear bound h^2/8 (|fxx| + |fyy|)
 * inside, and 3/8 of h^2 (...) within half a pixel of the edge where the
 * edge pixels are extrapolated. */
static void test_dem_smooth_bounded(void **st)
{
    (void)st;
    const char *path = tmp_path("smooth.tif");
    const dem_spec s = spec_utm(120, 90, 10.0, smooth_m);
    write_dem(path, "GTiff", &s);
    lcac_dem_options o;
    lcac_dem_options_init(&o);
    lcac_terrain_db db;
    char err[LCAC_ERR_LEN];
    assert_int_equal(build_dem(path, &o, &db, NULL, err), 0);
    const double kx = 2.0 * pi / 800.0, ky = 2.0 * pi / 600.0;
    const double curv = 5.0 * (kx * kx + ky * ky), h2 = 10.0 * 10.0;
    const double inside = max_error(&db, &s, 1), all = max_error(&db, &s, 0);
    assert_true(inside <= h2 / 8.0 * curv * FT);
    assert_true(all <= 3.0 * h2 / 8.0 * curv * FT);
    assert_true(inside > 1e-6); /* the test would not see a wrong interpolation otherwise */
    lcac_terrain_destroy(&db);
}

/* An ESRI ASCII grid in feet (--dem-units ft): a plane, exact. */
static void test_dem_ascii_grid_feet(void **st)
{
    (void)st;
    const char *path = tmp_path("plane.asc");
    dem_spec s = spec_utm(30, 25, 20.0, plane_ft);
    s.gt[0] = 1000.0;
    s.gt[3] = 2000.0 + 25 * 20.0;
    s.epsg = 0;
    write_dem(path, "AAIGrid", &s);
    lcac_dem_options o;
    lcac_dem_options_init(&o);
    o.h_unit_ft = o.v_unit_ft = 1.0;
    lcac_terrain_db db;
    lcac_dem_info info;
    char err[LCAC_ERR_LEN];
    assert_int_equal(build_dem(path, &o, &db, &info, err), 0);
    assert_int_equal(db.cols, (int)floor(600.0 / CELL) + 1);
    assert_int_equal(db.rows, (int)floor(500.0 / CELL) + 1);
    assert_near(info.crs_unit_m, 0.0, 0.0);
    for (int r = 0; r < db.rows; r++)
        for (int c = 0; c < db.cols; c++) {
            double x, y;
            vertex_map(&s, 1.0, r, c, &x, &y);
            assert_near(db.alt_ft[(long)r * db.cols + c], plane_ft(x, y), 1e-9);
        }
    lcac_terrain_destroy(&db);
}

/* Metres to feet: 10 m is 32.808 ft; 400 m across is 33 vertices, 400 ft
 * is 10; heights in feet over a metre grid (--dem-zunits ft). */
static void test_dem_units(void **st)
{
    (void)st;
    const char *path = tmp_path("flat10.tif");
    const dem_spec s = spec_utm(40, 30, 10.0, flat_10);
    write_dem(path, "GTiff", &s);
    lcac_dem_options o;
    lcac_dem_options_init(&o);
    lcac_terrain_db db;
    char err[LCAC_ERR_LEN];
    assert_int_equal(build_dem(path, &o, &db, NULL, err), 0);
    assert_near(db.alt_ft[0], 10.0 / 0.3048, 1e-9);
    assert_int_equal(db.cols, 33);
    lcac_terrain_destroy(&db);
    o.h_unit_ft = o.v_unit_ft = 1.0;
    assert_int_equal(build_dem(path, &o, &db, NULL, err), 0);
    assert_near(db.alt_ft[0], 10.0, 1e-12);
    assert_int_equal(db.cols, 10);
    lcac_terrain_destroy(&db);
    o.h_unit_ft = FT;
    assert_int_equal(build_dem(path, &o, &db, NULL, err), 0);
    assert_near(db.alt_ft[0], 10.0, 1e-12);
    assert_int_equal(db.cols, 33);
    lcac_terrain_destroy(&db);
}

/* The origin option moves the database; the band's scale and offset are
 * applied to the raw values. */
static void test_dem_origin_and_scale(void **st)
{
    (void)st;
    const char *path = tmp_path("scaled.tif");
    dem_spec s = spec_utm(40, 30, 10.0, plane_m);
    write_dem(path, "GTiff", &s);
    lcac_dem_options o;
    lcac_dem_options_init(&o);
    o.origin_north_ft = -1000.0;
    o.origin_east_ft = 250.0;
    lcac_terrain_db db;
    lcac_dem_info info;
    char err[LCAC_ERR_LEN];
    assert_int_equal(build_dem(path, &o, &db, &info, err), 0);
    assert_near(db.origin_north_ft, -1000.0, 0.0);
    assert_near(db.origin_east_ft, 250.0, 0.0);
    assert_near(info.box.south_ft, -1000.0, 0.0);
    assert_near(info.box.west_ft, 250.0, 0.0);
    assert_near(lcac_terrain_alt_ft(&db, -1000.0, 250.0), plane_m(500000.0, 4000000.0) * FT, 1e-9);
    lcac_terrain_destroy(&db);

    /* raw * 0.5 + 1 metres */
    GDALDatasetH ds = GDALOpen(path, GA_Update);
    assert_non_null(ds);
    GDALSetRasterScale(GDALGetRasterBand(ds, 1), 0.5);
    GDALSetRasterOffset(GDALGetRasterBand(ds, 1), 1.0);
    GDALClose(ds);
    lcac_dem_options_init(&o);
    assert_int_equal(build_dem(path, &o, &db, NULL, err), 0);
    assert_near(db.alt_ft[0], (plane_m(500000.0, 4000000.0) * 0.5 + 1.0) * FT, 1e-9);
    lcac_terrain_destroy(&db);
}

/* The WGS84 point of the terrain's north 0, east 0 from a DEM's CRS,
 * against PROJ's own conversion of the map point 1000 ft north and 250 ft
 * west of the DEM's south-west corner (the vertex (0, 0) placed at north
 * -1000, east 250); a DEM without a CRS gives none. */
static void test_dem_geodetic(void **st)
{
    (void)st;
    const char *path = tmp_path("placed.tif");
    dem_spec s = spec_utm(40, 30, 10.0, plane_m);
    write_dem(path, "GTiff", &s);
    lcac_dem_options o;
    lcac_dem_options_init(&o);
    o.origin_north_ft = -1000.0;
    o.origin_east_ft = 250.0;
    lcac_terrain_db db;
    char err[LCAC_ERR_LEN];
    assert_int_equal(build_dem(path, &o, &db, NULL, err), 0);
    assert_true(db.has_geodetic);
    PJ *p = proj_create_crs_to_crs(NULL, "EPSG:32618", "EPSG:4326", NULL);
    assert_non_null(p);
    PJ *norm = proj_normalize_for_visualization(NULL, p); /* longitude first */
    assert_non_null(norm);
    const PJ_COORD c = proj_trans(norm, PJ_FWD,
                                  proj_coord(500000.0 - 250.0 / FT, 4000000.0 + 1000.0 / FT, 0, 0));
    assert_near(db.geodetic_lat_deg, c.lpzt.phi, 1e-9);
    assert_near(db.geodetic_lon_deg, c.lpzt.lam, 1e-9);
    assert_near(db.geodetic_alt_m, 0.0, 0.0);
    assert_true(fabs(db.geodetic_lat_deg - 36.14) < 0.1); /* 4,000 km north of the equator */
    proj_destroy(norm);
    proj_destroy(p);
    lcac_terrain_destroy(&db);
    s.epsg = 0;
    write_dem(path, "GTiff", &s);
    assert_int_equal(build_dem(path, &o, &db, NULL, err), 0);
    assert_false(db.has_geodetic);
    lcac_terrain_destroy(&db);
}

/* The triangles take the type named, else the table's first. */
static void test_dem_type(void **st)
{
    (void)st;
    const char *path = tmp_path("typed.tif");
    const dem_spec s = spec_utm(20, 20, 10.0, flat_10);
    write_dem(path, "GTiff", &s);
    lcac_dem_options o;
    lcac_dem_options_init(&o);
    o.type_name = "marsh";
    lcac_terrain_db db;
    char err[LCAC_ERR_LEN];
    assert_int_equal(build_dem(path, &o, &db, NULL, err), 0);
    const long n_tri = (long)(db.rows - 1) * (db.cols - 1) * 2;
    for (long i = 0; i < n_tri; i++)
        assert_int_equal(db.tri_type[i], type_of("marsh"));
    lcac_terrain_destroy(&db);
    o.type_name = "tarmac";
    assert_int_equal(build_dem(path, &o, &db, NULL, err), -1);
    assert_contains(err, "typed.tif: no terrain type 'tarmac'");
    assert_null(db.alt_ft);
}

/* ---- DEM: nodata and errors ---------------------------------------------- */

/* Nodata under a vertex is an error naming the file; with a fill
 * altitude the vertices that need the hole take it, the others are exact. */
static void test_dem_nodata(void **st)
{
    (void)st;
    const char *path = tmp_path("hole.tif");
    dem_spec s = spec_utm(40, 30, 10.0, plane_m);
    s.has_nodata = 1;
    s.nodata = -9999.0;
    s.hole_i = 12;
    s.hole_j = 9;
    write_dem(path, "GTiff", &s);
    lcac_dem_options o;
    lcac_dem_options_init(&o);
    lcac_terrain_db db;
    lcac_dem_info info;
    char err[LCAC_ERR_LEN];
    assert_int_equal(build_dem(path, &o, &db, NULL, err), -1);
    assert_contains(err, path);
    assert_contains(err, "nodata");
    assert_null(db.alt_ft);
    o.fill_nodata = 1;
    o.nodata_alt_ft = -3.0;
    assert_int_equal(build_dem(path, &o, &db, &info, err), 0);
    assert_true(info.nodata_filled >= 1 && info.nodata_filled <= 4);
    long filled = 0;
    for (int r = 0; r < db.rows; r++)
        for (int c = 0; c < db.cols; c++) {
            double x, y;
            vertex_map(&s, FT, r, c, &x, &y);
            const double v = db.alt_ft[(long)r * db.cols + c];
            if (v == -3.0)
                filled++;
            else
                assert_near(v, plane_m(x, y) * FT, 1e-9);
        }
    assert_int_equal(filled, info.nodata_filled);
    lcac_terrain_destroy(&db);
}

/* NaN in a float DEM is nodata too, without a nodata value. */
static void test_dem_nan_is_nodata(void **st)
{
    (void)st;
    const char *path = tmp_path("nan.tif");
    dem_spec s = spec_utm(40, 30, 10.0, plane_m);
    s.type = GDT_Float32;
    s.hole_i = 0;
    s.hole_j = 29; /* the south-west pixel: under vertex (0, 0) */
    write_dem(path, "GTiff", &s);
    lcac_dem_options o;
    lcac_dem_options_init(&o);
    lcac_terrain_db db;
    char err[LCAC_ERR_LEN];
    assert_int_equal(build_dem(path, &o, &db, NULL, err), -1);
    /* rows are filled from the north: row 1 meets the hole first */
    assert_contains(err, "nodata at pixel (0, 29) under vertex row 1 column 0 (N 41.0 E 0.0 ft)");
}

static void expect_dem_error(const char *path, const char *part)
{
    lcac_dem_options o;
    lcac_dem_options_init(&o);
    lcac_terrain_db db;
    char err[LCAC_ERR_LEN] = "";
    assert_int_equal(build_dem(path, &o, &db, NULL, err), -1);
    assert_contains(err, path);
    assert_contains(err, part);
    assert_null(db.alt_ft);
    assert_int_equal(db.rows, 0);
}

static void write_bytes(const char *path, const void *data, size_t n)
{
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(data, 1, n, f), n);
    assert_int_equal(fclose(f), 0);
}

/* Missing, corrupt, truncated: each error names the file. */
static void test_dem_bad_files(void **st)
{
    (void)st;
    expect_dem_error(tmp_path("absent.tif"), "No such file");
    const char junk[] = "this is not a GeoTIFF, just some text\n";
    write_bytes(tmp_path("corrupt.tif"), junk, sizeof junk - 1);
    expect_dem_error(tmp_path("corrupt.tif"), "not a raster GDAL can read");
    write_bytes(tmp_path("empty.asc"), "", 0);
    expect_dem_error(tmp_path("empty.asc"), "not a raster GDAL can read");

    /* a real GeoTIFF cut short: its header reads, its lines do not */
    const char *cut = tmp_path("truncated.tif");
    const dem_spec s = spec_utm(200, 200, 10.0, plane_m);
    write_dem(cut, "GTiff", &s);
    assert_int_equal(truncate(cut, 4096), 0);
    expect_dem_error(cut, "");
}

/* No georeferencing, rotated, geographic, too small: each refused. */
static void test_dem_bad_georef(void **st)
{
    (void)st;
    dem_spec s = spec_utm(20, 20, 10.0, plane_m);
    s.gt[1] = 0.0; /* spec_georef leaves the transform unset */
    s.epsg = 0;
    write_dem(tmp_path("nogeo.tif"), "GTiff", &s);
    expect_dem_error(tmp_path("nogeo.tif"), "no georeferencing");

    s = spec_utm(20, 20, 10.0, plane_m);
    s.gt[2] = 0.1;
    write_dem(tmp_path("rotated.tif"), "GTiff", &s);
    expect_dem_error(tmp_path("rotated.tif"), "rotated");

    s = spec_utm(20, 20, 0.0001, plane_m);
    s.gt[0] = -76.0;
    s.gt[3] = 37.0;
    s.epsg = 4326;
    write_dem(tmp_path("degrees.tif"), "GTiff", &s);
    expect_dem_error(tmp_path("degrees.tif"), "geographic");

    s = spec_utm(3, 3, 3.0, plane_m); /* 9 m: less than a 41 ft cell */
    write_dem(tmp_path("tiny.tif"), "GTiff", &s);
    expect_dem_error(tmp_path("tiny.tif"), "less than one");
}

/* Heights that cannot be altitudes (a unit mistake) are refused. */
static double huge_m(double x, double y)
{
    (void)x;
    (void)y;
    return 1.0e5;
}

static void test_dem_bad_heights(void **st)
{
    (void)st;
    const dem_spec s = spec_utm(20, 20, 10.0, huge_m);
    write_dem(tmp_path("huge.tif"), "GTiff", &s);
    expect_dem_error(tmp_path("huge.tif"), "not an altitude");
}

/* Progress: reported monotonically up to the whole. */
typedef struct progress_log {
    long long last, total;
    int calls, monotonic;
} progress_log;

static void log_progress(long long done, long long total, void *ctx)
{
    progress_log *p = ctx;
    p->monotonic = p->monotonic && done >= p->last;
    p->last = done;
    p->total = total;
    p->calls++;
}

static void test_dem_progress(void **st)
{
    (void)st;
    const char *path = tmp_path("progress.tif");
    const dem_spec s = spec_utm(40, 30, 10.0, plane_m);
    write_dem(path, "GTiff", &s);
    lcac_dem_options o;
    lcac_dem_options_init(&o);
    progress_log log = {0, 0, 0, 1};
    o.progress = log_progress;
    o.progress_ctx = &log;
    lcac_terrain_db db;
    char err[LCAC_ERR_LEN];
    assert_int_equal(build_dem(path, &o, &db, NULL, err), 0);
    assert_int_equal(log.calls, db.rows);
    assert_true(log.monotonic);
    assert_int_equal(log.last, 40 * 30);
    assert_int_equal(log.total, 40 * 30);
    lcac_terrain_destroy(&db);
}

/* The demo DEM: small, DEFLATE, UTM 18N, and it builds into a database
 * with the sea in the south and hills in the east and west. */
static void test_demo_dem(void **st)
{
    (void)st;
    const char *path = tmp_path("demo.tif");
    char err[LCAC_ERR_LEN];
    assert_int_equal(lcac_dem_make_demo(path, err, sizeof err), 0);
    struct stat sb;
    assert_int_equal(stat(path, &sb), 0);
    assert_true(sb.st_size < 500 * 1024);
    GDALDatasetH ds = GDALOpen(path, GA_ReadOnly);
    assert_non_null(ds);
    assert_int_equal(GDALGetRasterXSize(ds), LCAC_DEMO_DEM_WIDTH_PX);
    const char *code = OSRGetAuthorityCode(GDALGetSpatialRef(ds), NULL);
    assert_non_null(code);
    assert_string_equal(code, "32618");
    GDALClose(ds);
    lcac_dem_options o;
    lcac_dem_options_init(&o);
    lcac_terrain_db db;
    lcac_dem_info info;
    assert_int_equal(build_dem(path, &o, &db, &info, err), 0);
    assert_int_equal(db.cols, (int)floor(3000.0 * FT / CELL) + 1);
    assert_int_equal(db.rows, (int)floor(2000.0 * FT / CELL) + 1);
    assert_true(info.min_alt_ft < -10.0 && info.max_alt_ft > 100.0 && info.max_alt_ft < 80.0 * FT);
    assert_true(db.alt_ft[0] < 0.0);                               /* sea at the south-west */
    assert_true(db.alt_ft[(long)(db.rows - 1) * db.cols] > 100.0); /* a hill at the north-west */
    /* the valley floor is lower than its walls */
    const double n = 1500.0 * FT, floor_e = (1500.0 + 180.0 * sin(2.0 * pi * 1500.0 / 1300.0)) * FT;
    assert_true(lcac_terrain_alt_ft(&db, n, floor_e) + 50.0 <
                lcac_terrain_alt_ft(&db, n, 300.0 * FT));
    assert_near(lcac_terrain_alt_ft(&db, 1000.0 * FT, 500.0 * FT),
                lcac_dem_demo_alt_m(500.0, 1000.0) * FT, 0.5);
    lcac_terrain_destroy(&db);
}

/* ---- procedural ------------------------------------------------------------ */

static void build_proc(const char *name, const lcac_procedural_params *p, lcac_terrain_db *db)
{
    char err[LCAC_ERR_LEN];
    if (lcac_procedural_build(name, p, &types, db, err, sizeof err) != 0)
        fail_msg("%s", err);
}

static void test_procedural_flat_and_slope(void **st)
{
    (void)st;
    lcac_procedural_params p;
    lcac_procedural_params_init(&p);
    p.base_alt_ft = 7.0;
    p.size_north_ft = 1000.0;
    p.size_east_ft = 400.0;
    p.type_name = "grass";
    lcac_terrain_db db;
    build_proc("flat", &p, &db);
    assert_int_equal(db.rows, 26); /* ceil(1000 / 41) = 25 cells */
    assert_int_equal(db.cols, 11);
    assert_near(lcac_terrain_alt_ft(&db, 0.0, 0.0), 7.0, 0.0);
    assert_true(fmod(db.origin_north_ft, CELL) == 0.0 && db.origin_north_ft < 0.0);
    assert_int_equal(lcac_terrain_type_at(&db, 10.0, 10.0), type_of("grass"));
    lcac_terrain_destroy(&db);

    p.grade_north = 0.05;
    p.grade_east = -0.02;
    p.type_name = NULL;
    build_proc("slope", &p, &db);
    const long n_tri = (long)(db.rows - 1) * (db.cols - 1) * 2;
    for (long i = 0; i < n_tri; i++) {
        assert_near(db.planes[i].b, 0.05, 1e-12);
        assert_near(db.planes[i].c, -0.02, 1e-12);
        assert_int_equal(db.tri_type[i], 0);
    }
    assert_near(lcac_terrain_alt_ft(&db, 100.0, 50.0), 7.0 + 5.0 - 1.0, 1e-9);
    lcac_terrain_destroy(&db);
}

static void test_procedural_undulation(void **st)
{
    (void)st;
    lcac_procedural_params p;
    lcac_procedural_params_init(&p);
    p.amplitude_ft = 2.0;
    p.wavelength_ft = 41.0 * 8.0;
    p.heading_deg = 0.0;
    lcac_terrain_db db;
    build_proc("undulation", &p, &db);
    /* crests a quarter wavelength north of the origin, on a vertex row */
    assert_near(lcac_terrain_alt_ft(&db, 82.0, 0.0), 2.0, 1e-9);
    assert_near(lcac_terrain_alt_ft(&db, 246.0, 30.0), -2.0, 1e-9);
    assert_near(lcac_terrain_alt_ft(&db, 0.0, 500.0), 0.0, 1e-9);
    lcac_terrain_destroy(&db);
}

static void test_procedural_errors(void **st)
{
    (void)st;
    lcac_procedural_params p;
    lcac_procedural_params_init(&p);
    lcac_terrain_db db;
    char err[LCAC_ERR_LEN];
    assert_int_equal(lcac_procedural_build("volcano", &p, &types, &db, err, sizeof err), -1);
    assert_contains(err, "no procedural terrain 'volcano'");
    p.type_name = "lava";
    assert_int_equal(lcac_procedural_build("flat", &p, &types, &db, err, sizeof err), -1);
    assert_contains(err, "no terrain type 'lava'");
    p.type_name = NULL;
    p.size_north_ft = -5.0;
    assert_int_equal(lcac_procedural_build("flat", &p, &types, &db, err, sizeof err), -1);
    assert_contains(err, "size");
    lcac_procedural_params_init(&p);
    p.wavelength_ft = 0.0;
    assert_int_equal(lcac_procedural_build("undulation", &p, &types, &db, err, sizeof err), -1);
    assert_contains(err, "wavelength");
    lcac_procedural_params_init(&p);
    p.grade_north = 100.0;
    assert_int_equal(lcac_procedural_build("slope", &p, &types, &db, err, sizeof err), -1);
    assert_contains(err, "beyond");
    assert_null(db.alt_ft);

    lcac_terrain_types few = types;
    few.n_types = 4; /* no water */
    lcac_procedural_params_init(&p);
    assert_int_equal(lcac_procedural_build("beach", &p, &few, &db, err, sizeof err), -1);
    assert_contains(err, "no terrain type 'water'");
}

/* ---- the beach ------------------------------------------------------------- */

static int in_ramp_columns(double east_ft)
{
    return fabs(east_ft) < LCAC_BEACH_RAMP_HALF_WIDTH_FT;
}

/* Extent, the water line, water south of it and nowhere else. */
static void test_beach_water(void **st)
{
    (void)st;
    lcac_procedural_params p;
    lcac_procedural_params_init(&p);
    lcac_terrain_db db;
    build_proc("beach", &p, &db);
    const lcac_ne_box box = lcac_gen_db_box(&db);
    assert_true(box.south_ft <= LCAC_BEACH_SOUTH_FT && box.north_ft >= LCAC_BEACH_NORTH_FT);
    assert_true(box.west_ft <= -LCAC_BEACH_EAST_FT && box.east_ft >= LCAC_BEACH_EAST_FT);
    const int r0 = (int)lround(-db.origin_north_ft / CELL);
    assert_near(db.origin_north_ft + r0 * CELL, 0.0, 0.0); /* a vertex row on the water line */
    for (int c = 0; c < db.cols; c++)
        assert_near(db.alt_ft[(long)r0 * db.cols + c], 0.0, 0.0);
    const int water = type_of("water");
    for (int r = 0; r + 1 < db.rows; r++)
        for (int c = 0; c + 1 < db.cols; c++)
            for (int h = 0; h < 2; h++) {
                double n, e, alt[3];
                lcac_gen_tri_centroid(&db, r, c, h, &n, &e);
                lcac_gen_tri_alts(&db, r, c, h, alt);
                const int t = db.tri_type[lcac_terrain_tri_index(&db, r, c, h)];
                assert_int_equal(t == water, n < 0.0);
                if (t == water)
                    assert_true(alt[0] <= 0.0 && alt[1] <= 0.0 && alt[2] <= 0.0);
            }
    lcac_terrain_destroy(&db);
}

/* Sand to 600, grass to 1100, marsh north of it, concrete on the ramp
 * from 1000; the ramp flat across, rising 1:20, then flat. */
static void test_beach_bands_and_ramp(void **st)
{
    (void)st;
    lcac_procedural_params p;
    lcac_procedural_params_init(&p);
    lcac_terrain_db db;
    build_proc("beach", &p, &db);
    const int sand = type_of("sand"), grass = type_of("grass"), marsh = type_of("marsh"),
              concrete = type_of("concrete");
    const double top = lcac_beach_alt_ft(LCAC_BEACH_RAMP_TOP_FT, 0.0);
    int n_flat = 0, n_rising = 0;
    for (int r = 0; r + 1 < db.rows; r++)
        for (int c = 0; c + 1 < db.cols; c++)
            for (int h = 0; h < 2; h++) {
                double n, e;
                lcac_gen_tri_centroid(&db, r, c, h, &n, &e);
                const long i = lcac_terrain_tri_index(&db, r, c, h);
                const int t = db.tri_type[i];
                const double s = db.origin_north_ft + r * CELL; /* the cell's south edge */
                if (n < 0.0)
                    continue;
                if (in_ramp_columns(e) && n >= LCAC_BEACH_RAMP_START_FT) {
                    assert_int_equal(t, concrete);
                    if (s >= LCAC_BEACH_RAMP_START_FT) /* all its vertices on the ramp */
                        assert_near(db.planes[i].c, 0.0, 1e-12);
                    if (s >= LCAC_BEACH_RAMP_TOP_FT) {
                        assert_near(db.planes[i].b, 0.0, 1e-12);
                        assert_near(db.planes[i].a, top, 1e-12);
                        n_flat++;
                    } else if (s >= LCAC_BEACH_RAMP_START_FT &&
                               s + CELL <= LCAC_BEACH_RAMP_TOP_FT) {
                        assert_near(db.planes[i].b, 1.0 / 20.0, 1e-12);
                        n_rising++;
                    }
                } else if (n < LCAC_BEACH_DUNES_END_FT) {
                    assert_int_equal(t, sand);
                } else if (n < LCAC_BEACH_GRASS_END_FT) {
                    assert_int_equal(t, grass);
                } else {
                    assert_int_equal(t, marsh);
                }
            }
    assert_int_equal(n_flat, 3 * 2 * 8);   /* 3 columns, 8 cells from 1107 to 1435 */
    assert_int_equal(n_rising, 3 * 2 * 1); /* the cells 1025 .. 1066: wholly on the 1:20 */
    assert_near(top - lcac_beach_alt_ft(LCAC_BEACH_RAMP_START_FT, 0.0), 5.0, 1e-12);
    lcac_terrain_destroy(&db);
}

/* The closed form: wet sand 1:40 from 0; dunes 3 to 6 ft high over their
 * rise, meeting the ground with zero slope at both ends of the band. */
static void test_beach_profile(void **st)
{
    (void)st;
    assert_near(lcac_beach_alt_ft(0.0, 300.0), 0.0, 0.0);
    assert_near(lcac_beach_alt_ft(100.0, 300.0), 2.5, 1e-12);
    assert_near(lcac_beach_alt_ft(-100.0, 300.0), -2.5, 1e-12);
    const double rise0 = LCAC_BEACH_WET_SAND_END_FT / 40.0;
    for (double e = -500.0; e <= 500.0; e += 25.0) {
        if (fabs(e) <= LCAC_BEACH_RAMP_EDGE_FT)
            continue;
        double crest = 0.0;
        for (double n = LCAC_BEACH_WET_SAND_END_FT; n <= LCAC_BEACH_DUNES_END_FT; n += 0.5) {
            const double rise = rise0 + (n - LCAC_BEACH_WET_SAND_END_FT) / 90.0;
            crest = fmax(crest, lcac_beach_alt_ft(n, e) - rise);
        }
        assert_true(crest >= 3.0 - 1e-6 && crest <= 6.0 + 1e-6);
    }
    /* smooth joins: the slope either side of each band edge */
    const double d = 1e-4;
    for (int k = 0; k < 2; k++) {
        const double n = k == 0 ? LCAC_BEACH_WET_SAND_END_FT : LCAC_BEACH_DUNES_END_FT;
        const double below = (lcac_beach_alt_ft(n, 200.0) - lcac_beach_alt_ft(n - d, 200.0)) / d;
        const double above = (lcac_beach_alt_ft(n + d, 200.0) - lcac_beach_alt_ft(n, 200.0)) / d;
        const double rise_above = 1.0 / 90.0, rise_below = k == 0 ? 1.0 / 40.0 : 1.0 / 90.0;
        assert_near(below, rise_below, 1e-3);
        assert_near(above, k == 0 ? rise_above : 1.0 / 200.0, 1e-3);
    }
}

/* End to end: the beach through its file and back is the same database,
 * and a feature file read onto it stands its bases on the ground. */
static void test_beach_file_and_features(void **st)
{
    (void)st;
    lcac_procedural_params p;
    lcac_procedural_params_init(&p);
    lcac_terrain_db db, back;
    build_proc("beach", &p, &db);
    const char *path = tmp_path("beach.ltdb");
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    assert_int_equal(lcac_terrain_write(&db, f), 0);
    assert_int_equal(fclose(f), 0);
    char err[LCAC_ERR_LEN];
    if (lcac_terrain_load(path, &back, err, sizeof err) != 0)
        fail_msg("%s", err);
    assert_true(lcac_terrain_hash(&back) == lcac_terrain_hash(&db));
    lcac_terrain_destroy(&back);

    const char text[] = "lcac-features 2\n"
                        "feature 300 -200 6 4 3\n"
                        "feature 1200 0 3 1 2\n"
                        "end 2 0\n";
    lcac_feature_db fdb;
    if (lcac_feature_db_parse("f.txt", text, sizeof text - 1, &db, &fdb, err, sizeof err) != 0)
        fail_msg("%s", err);
    assert_int_equal(fdb.n_features, 2);
    assert_near(fdb.features[0].base_ned_ft[2], -lcac_terrain_alt_ft(&db, 300.0, -200.0), 1e-9);
    assert_near(fdb.features[1].base_ned_ft[2], -lcac_beach_alt_ft(1200.0, 0.0), 1e-9);
    lcac_feature_db_destroy(&fdb);
    lcac_terrain_destroy(&db);
}

/* ---- type maps -------------------------------------------------------- */

static void slope_db(lcac_terrain_db *db)
{
    lcac_procedural_params p;
    lcac_procedural_params_init(&p);
    p.grade_north = 0.01;
    p.size_north_ft = p.size_east_ft = 820.0; /* -410 .. 410 */
    build_proc("slope", &p, db);
}

static void test_typemap_bands(void **st)
{
    (void)st;
    lcac_terrain_db db;
    slope_db(&db);
    const char text[] = "# a test map\n"
                        "\n"
                        "bands\n"
                        "default grass   # everything\n"
                        "north 0 150 sand\n"
                        "box 200 inf -60 60 concrete\n"
                        "east -inf -300 marsh\n"
                        "below -3 water\n";
    char err[LCAC_ERR_LEN];
    assert_int_equal(
        lcac_typemap_parse_bands("map.txt", text, sizeof text - 1, &db, err, sizeof err), 0);
    assert_int_equal(lcac_terrain_type_at(&db, -100.0, 0.0), type_of("grass"));
    assert_int_equal(lcac_terrain_type_at(&db, 100.0, 0.0), type_of("sand"));
    assert_int_equal(lcac_terrain_type_at(&db, 300.0, 10.0), type_of("concrete"));
    assert_int_equal(lcac_terrain_type_at(&db, 300.0, 100.0), type_of("grass"));
    assert_int_equal(lcac_terrain_type_at(&db, 100.0, -380.0), type_of("marsh"));
    assert_int_equal(lcac_terrain_type_at(&db, -390.0, 0.0), type_of("water")); /* alt -3.9 */
    lcac_terrain_destroy(&db);
}

static void expect_bands_error(const char *text, const char *part)
{
    lcac_terrain_db db;
    slope_db(&db);
    const long n_tri = (long)(db.rows - 1) * (db.cols - 1) * 2;
    char err[LCAC_ERR_LEN] = "";
    assert_int_equal(lcac_typemap_parse_bands("map.txt", text, strlen(text), &db, err, sizeof err),
                     -1);
    assert_contains(err, part);
    for (long i = 0; i < n_tri; i++)
        assert_int_equal(db.tri_type[i], 0); /* unchanged */
    lcac_terrain_destroy(&db);
}

static void test_typemap_bands_errors(void **st)
{
    (void)st;
    expect_bands_error("", "map.txt: empty");
    expect_bands_error("# only\n", "map.txt: empty");
    expect_bands_error("default sand\n", "map.txt:1: expected 'bands'");
    expect_bands_error("bands\ndefault sand\nslope 3 sand\n", "map.txt:3: unknown rule 'slope'");
    expect_bands_error("bands\nnorth 0 10 mud\n",
                       "map.txt:2: no terrain type 'mud' (the table has concrete");
    expect_bands_error("bands\nnorth zero 10 sand\n", "map.txt:2: expected a number");
    expect_bands_error("bands\nnorth 0 nan sand\n", "map.txt:2: expected a number");
    expect_bands_error("bands\nnorth 0 sand\n", "map.txt:2: expected 'north FROM TO TYPE'");
    expect_bands_error("bands\n\nbox 10 0 0 1 sand\n",
                       "map.txt:3: 'box SOUTH NORTH WEST EAST TYPE': the range 10 .. 0 is empty");
    expect_bands_error("bands\nbelow 0 sand extra\n", "map.txt:2: expected 'below ALT TYPE'");
}

/* An image of type indices, stretched over the cover box; nodata keeps
 * the type; a value that is no type is an error naming file and pixel. */
static void write_type_image(const char *path, const uint8_t *v, int w, int h, int nodata)
{
    GDALDatasetH ds = GDALCreate(GDALGetDriverByName("GTiff"), path, w, h, 1, GDT_Byte, NULL);
    assert_non_null(ds);
    if (nodata >= 0)
        GDALSetRasterNoDataValue(GDALGetRasterBand(ds, 1), nodata);
    assert_int_equal(GDALRasterIO(GDALGetRasterBand(ds, 1), GF_Write, 0, 0, w, h, (void *)v, w, h,
                                  GDT_Byte, 0, 0),
                     CE_None);
    GDALClose(ds);
}

static void test_typemap_image(void **st)
{
    (void)st;
    lcac_terrain_db db;
    slope_db(&db);
    const lcac_ne_box box = lcac_gen_db_box(&db);
    /* north row: sand | 255 (nodata); south row: marsh | grass */
    const uint8_t v[4] = {(uint8_t)type_of("sand"), 255, (uint8_t)type_of("marsh"),
                          (uint8_t)type_of("grass")};
    const char *path = tmp_path("types.tif");
    write_type_image(path, v, 2, 2, 255);
    char err[LCAC_ERR_LEN];
    assert_int_equal(lcac_typemap_apply(path, &box, &db, err, sizeof err), 0);
    assert_int_equal(lcac_terrain_type_at(&db, 200.0, -200.0), type_of("sand"));
    assert_int_equal(lcac_terrain_type_at(&db, 200.0, 200.0), 0); /* nodata: kept */
    assert_int_equal(lcac_terrain_type_at(&db, -200.0, -200.0), type_of("marsh"));
    assert_int_equal(lcac_terrain_type_at(&db, -200.0, 200.0), type_of("grass"));

    const uint8_t bad[4] = {0, 1, 9, 0};
    const char *bad_path = tmp_path("badtypes.tif");
    write_type_image(bad_path, bad, 2, 2, -1);
    assert_int_equal(lcac_typemap_apply(bad_path, &box, &db, err, sizeof err), -1);
    assert_contains(err, bad_path);
    assert_contains(err, "pixel (0, 1) holds 9: not a type index");

    /* a rule list on disk is told apart from an image by its first line */
    const char rules[] = "# rules\nbands\ndefault water\n";
    const char *rules_path = tmp_path("rules.txt");
    write_bytes(rules_path, rules, sizeof rules - 1);
    assert_int_equal(lcac_typemap_apply(rules_path, &box, &db, err, sizeof err), 0);
    assert_int_equal(lcac_terrain_type_at(&db, 0.0, 0.0), type_of("water"));
    const char broken[] = "bands\ndefault water\nnorth 1\n";
    write_bytes(rules_path, broken, sizeof broken - 1);
    assert_int_equal(lcac_typemap_apply(rules_path, &box, &db, err, sizeof err), -1);
    assert_contains(err, "rules.txt:3:");

    const char junk[] = "neither rules nor raster\n";
    write_bytes(tmp_path("junk.map"), junk, sizeof junk - 1);
    assert_int_equal(lcac_typemap_apply(tmp_path("junk.map"), &box, &db, err, sizeof err), -1);
    assert_contains(err, "junk.map: neither a 'bands' rule list nor a raster");
    assert_int_equal(lcac_typemap_apply(tmp_path("nothere.map"), &box, &db, err, sizeof err), -1);
    assert_contains(err, "nothere.map: cannot read the type map: No such file");
    lcac_terrain_destroy(&db);
}

/* ---- picture ------------------------------------------------------------ */

static void read_pixel(GDALDatasetH ds, int x, int y, uint8_t rgb[3])
{
    for (int k = 0; k < 3; k++)
        assert_int_equal(GDALRasterIO(GDALGetRasterBand(ds, k + 1), GF_Read, x, y, 1, 1, &rgb[k], 1,
                                      1, GDT_Byte, 0, 0),
                         CE_None);
}

static void test_picture(void **st)
{
    (void)st;
    lcac_procedural_params p;
    lcac_procedural_params_init(&p);
    lcac_terrain_db db;
    build_proc("beach", &p, &db);
    lcac_feature f = {{700.0, -300.0, 0.0}, 15.0, 3.0, 0};
    lcac_collision_volume cv = {900.0, 300.0, 30.0, 40.0, "tower"};
    lcac_feature_db fdb;
    memset(&fdb, 0, sizeof fdb);
    fdb.features = &f;
    fdb.n_features = 1;
    fdb.collisions = &cv;
    fdb.n_collisions = 1;
    lcac_picture_options o = {4, 0, &fdb};
    const char *path = tmp_path("beach.png");
    int w, h;
    char err[LCAC_ERR_LEN];
    assert_int_equal(lcac_picture_write(path, &db, &o, &w, &h, err, sizeof err), 0);
    assert_int_equal(w, (db.cols - 1) * 4);
    assert_int_equal(h, (db.rows - 1) * 4);
    GDALDatasetH ds = GDALOpen(path, GA_ReadOnly);
    assert_non_null(ds);
    assert_string_equal(GDALGetDriverShortName(GDALGetDatasetDriver(ds)), "PNG");
    assert_int_equal(GDALGetRasterXSize(ds), w);
    assert_int_equal(GDALGetRasterYSize(ds), h);
    assert_int_equal(GDALGetRasterCount(ds), 3);
    uint8_t c[3];
    read_pixel(ds, w / 2, h - 2, c); /* the south edge: sea */
    assert_true(c[2] > c[0] && c[2] > c[1]);
    read_pixel(ds, 2, 2, c); /* the north-west: marsh, no blue */
    assert_true(c[0] > c[2] && c[1] > c[2]);
    /* the feature's circle (15 ft: 1.5 cells, 6 px) at its east edge */
    const double ft_px = CELL / 4.0;
    const int fx = (int)((f.base_ned_ft[1] + f.radius_ft - db.origin_east_ft) / ft_px);
    const int fy = (int)((db.origin_north_ft + (db.rows - 1) * CELL - f.base_ned_ft[0]) / ft_px);
    read_pixel(ds, fx, fy, c);
    assert_true(c[0] > 150 && c[1] < 80 && c[2] < 80);
    const int vx = (int)((cv.east_ft + cv.radius_ft - db.origin_east_ft) / ft_px);
    const int vy = (int)((db.origin_north_ft + (db.rows - 1) * CELL - cv.north_ft) / ft_px);
    read_pixel(ds, vx, vy, c);
    assert_true(c[0] < 60 && c[1] < 60 && c[2] < 60);
    GDALClose(ds);

    /* automatic scale: the most up to 8 within the limit */
    lcac_picture_options a = {0, 200, NULL};
    assert_int_equal(lcac_picture_write(path, &db, &a, &w, &h, err, sizeof err), 0);
    assert_int_equal(h, (db.rows - 1) * 4); /* 41 cells: 4 px fit in 200 */
    lcac_picture_options too_small = {0, 20, NULL};
    assert_int_equal(lcac_picture_write(path, &db, &too_small, &w, &h, err, sizeof err), -1);
    assert_contains(err, "larger than 20 px");
    lcac_picture_options auto_default = {0, 0, NULL};
    assert_int_equal(lcac_picture_write(tmp_path("no/such/dir.png"), &db, &auto_default, &w, &h,
                                        err, sizeof err),
                     -1);
    assert_contains(err, "no/such/dir.png");
    lcac_terrain_destroy(&db);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_dem_plane_exact),
        cmocka_unit_test(test_dem_north_is_up),
        cmocka_unit_test(test_dem_bilinear_exact),
        cmocka_unit_test(test_dem_smooth_bounded),
        cmocka_unit_test(test_dem_ascii_grid_feet),
        cmocka_unit_test(test_dem_units),
        cmocka_unit_test(test_dem_origin_and_scale),
        cmocka_unit_test(test_dem_geodetic),
        cmocka_unit_test(test_dem_type),
        cmocka_unit_test(test_dem_nodata),
        cmocka_unit_test(test_dem_nan_is_nodata),
        cmocka_unit_test(test_dem_bad_files),
        cmocka_unit_test(test_dem_bad_georef),
        cmocka_unit_test(test_dem_bad_heights),
        cmocka_unit_test(test_dem_progress),
        cmocka_unit_test(test_demo_dem),
        cmocka_unit_test(test_procedural_flat_and_slope),
        cmocka_unit_test(test_procedural_undulation),
        cmocka_unit_test(test_procedural_errors),
        cmocka_unit_test(test_beach_water),
        cmocka_unit_test(test_beach_bands_and_ramp),
        cmocka_unit_test(test_beach_profile),
        cmocka_unit_test(test_beach_file_and_features),
        cmocka_unit_test(test_typemap_bands),
        cmocka_unit_test(test_typemap_bands_errors),
        cmocka_unit_test(test_typemap_image),
        cmocka_unit_test(test_picture),
    };
    const int rc = cmocka_run_group_tests(tests, setup, teardown);
    GDALDestroyDriverManager();
    return rc;
}
