/*
 * dem.c - heights from a DEM, read with GDAL (terrain_gen.h).
 *
 * The paper's visual database is "isosceles right triangles which are 41
 * feet on a side" ("TERRAIN"); real ground comes as a DEM, a raster of
 * elevations at some other spacing.  This file resamples one onto the
 * 41 ft vertex grid:
 *
 *   1. GDAL opens the file (any raster it reads) and gives band 1, its
 *      nodata value, scale and offset, and the geotransform, which maps
 *      pixel (i, j) (i to the east, j down the raster) to map x, y.  A
 *      pixel's value stands at its centre (GDAL's PixelIsArea convention;
 *      it shifts PixelIsPoint GeoTIFFs and ESRI grids' xllcenter itself).
 *   2. Vertex (0, 0) is the DEM's south-west corner; vertex (r, c) lies
 *      r * 41 ft north and c * 41 ft east of it, converted to map units
 *      with the given unit (GDAL does not reliably know it).  For a
 *      north-up raster (the usual negative pixel height) raster line 0 is
 *      the north edge, so vertex row r falls at line
 *      height - r * 41 / pixel height: the rows are filled from the north
 *      (the top of the file) to the south, two raster lines in memory at
 *      a time, so a DEM of any size needs little memory.
 *   3. The vertex takes the bilinear interpolation of the four pixel
 *      centres around it; within half a pixel of the edge the last two
 *      centres are extrapolated linearly.  That is exact for a plane and
 *      for any bilinear surface, and it is what "bilinear interpolation of
 *      the DEM" means.  GDAL's own bilinear RasterIO was not used: when the
 *      DEM is finer than 41 ft it widens its kernel to the reduction ratio
 *      (an area average, not an interpolation), and it samples at buffer
 *      pixel centres, not at grid vertices on the DEM's corner.
 *
 * Nodata (a sample equal to the band's nodata value, or NaN) under a
 * vertex is an error naming the pixel, unless the caller gives a fill
 * altitude; a type map rule ("below ALT water") can then mark the filled
 * ground as water.  The demo DEM (lcac_dem_make_demo) is written here too.
 */
#include "terrain_gen.h"
#include "tg_error.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <cpl_conv.h>
#include <cpl_error.h>
#include <gdal.h>
#include <ogr_srs_api.h>

static const double two_pi = 6.283185307179586476925286766559;

/* GDAL's last error message, or a stand-in when it gave none. */
static const char *gdal_msg(void)
{
    const char *m = CPLGetLastErrorMsg();
    return (m && m[0]) ? m : "GDAL gave no reason";
}

void lcac_dem_options_init(lcac_dem_options *o)
{
    memset(o, 0, sizeof *o);
    o->h_unit_ft = LCAC_FT_PER_M;
    o->v_unit_ft = LCAC_FT_PER_M;
}

/* ------------------------------------------------------------ reading */

typedef struct dem_src {
    const char *path;
    GDALDatasetH ds;
    GDALRasterBandH band;
    int w, h;
    double gt[6];
    int has_nodata;
    double nodata, scale, offset, v_unit_ft;
    double *line[2]; /* two raster lines, as elevations in ft (NaN: nodata) */
    int line_no[2];  /* which lines they are; -1: none */
} dem_src;

/* Open path as a raster with a band 1.  GDAL's messages are captured
 * for ours rather than printed. */
static int src_open(dem_src *s, const char *path, char *err, size_t err_size)
{
    struct stat st;
    memset(s, 0, sizeof *s);
    s->path = path;
    s->line_no[0] = s->line_no[1] = -1;
    if (stat(path, &st) != 0)
        return lcac_tg_fail(err, err_size, "%s: cannot read the DEM: %s", path, strerror(errno));
    CPLErrorReset();
    s->ds = GDALOpenEx(path, GDAL_OF_RASTER | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR, NULL, NULL,
                       NULL);
    if (!s->ds)
        return lcac_tg_fail(err, err_size, "%s: not a raster GDAL can read: %s", path, gdal_msg());
    if (GDALGetRasterCount(s->ds) < 1)
        return lcac_tg_fail(err, err_size, "%s: the raster has no band", path);
    s->band = GDALGetRasterBand(s->ds, 1);
    s->w = GDALGetRasterXSize(s->ds);
    s->h = GDALGetRasterYSize(s->ds);
    s->nodata = GDALGetRasterNoDataValue(s->band, &s->has_nodata);
    int has;
    s->scale = GDALGetRasterScale(s->band, &has);
    s->offset = GDALGetRasterOffset(s->band, &has);
    return 0;
}

static void src_close(dem_src *s)
{
    free(s->line[0]);
    free(s->line[1]);
    if (s->ds)
        GDALClose(s->ds);
    s->ds = NULL;
    s->line[0] = s->line[1] = NULL;
}

/* The geotransform: north-up or south-up, not rotated, in a projected
 * (not geographic) CRS.  Fills the CRS's unit into info. */
static int src_georef(dem_src *s, lcac_dem_info *info, char *err, size_t err_size)
{
    if (GDALGetGeoTransform(s->ds, s->gt) != CE_None)
        return lcac_tg_fail(
            err, err_size,
            "%s: no georeferencing (geotransform): the pixel size and corner are unknown", s->path);
    if (s->gt[2] != 0.0 || s->gt[4] != 0.0)
        return lcac_tg_fail(
            err, err_size, "%s: the raster is rotated; warp it north-up first (gdalwarp)", s->path);
    if (!(s->gt[1] > 0.0 && isfinite(s->gt[1])) || !(s->gt[5] != 0.0 && isfinite(s->gt[5])))
        return lcac_tg_fail(err, err_size, "%s: bad pixel size %g x %g in the geotransform",
                            s->path, s->gt[1], s->gt[5]);
    OGRSpatialReferenceH srs = GDALGetSpatialRef(s->ds);
    if (srs && OSRIsGeographic(srs))
        return lcac_tg_fail(err, err_size,
                            "%s: the DEM is in geographic coordinates (degrees); reproject it to a "
                            "projected CRS in metres or feet first (gdalwarp -t_srs EPSG:326NN)",
                            s->path);
    info->crs_unit_m = (srs && OSRIsProjected(srs)) ? OSRGetLinearUnits(srs, NULL) : 0.0;
    return 0;
}

/* Read raster line j into slot k, converted to ft (nodata as NaN). */
static int src_read_line(dem_src *s, int k, int j, char *err, size_t err_size)
{
    CPLErrorReset();
    if (GDALRasterIO(s->band, GF_Read, 0, j, s->w, 1, s->line[k], s->w, 1, GDT_Float64, 0, 0) !=
        CE_None)
        return lcac_tg_fail(err, err_size, "%s: reading raster line %d: %s", s->path, j,
                            gdal_msg());
    for (int i = 0; i < s->w; i++) {
        const double v = s->line[k][i];
        const int nd = isnan(v) || (s->has_nodata && v == s->nodata);
        s->line[k][i] = nd ? (double)NAN : (v * s->scale + s->offset) * s->v_unit_ft;
    }
    s->line_no[k] = j;
    return 0;
}

/* Make raster lines j0 and j1 the cached pair; *a and *b point at them. */
static int src_lines(dem_src *s, int j0, int j1, const double **a, const double **b, char *err,
                     size_t err_size)
{
    const int want[2] = {j0, j1};
    for (int n = 0; n < 2; n++) {
        if (s->line_no[0] == want[n] || s->line_no[1] == want[n])
            continue;
        const int other = want[1 - n];
        const int k = (s->line_no[0] == other) ? 1 : 0;
        if (src_read_line(s, k, want[n], err, err_size) != 0)
            return -1;
    }
    *a = s->line[s->line_no[0] == j0 ? 0 : 1];
    *b = s->line[s->line_no[0] == j1 ? 0 : 1];
    return 0;
}

/* --------------------------------------------------------- resampling */

/* One axis of the interpolation: pixel coordinate p (pixel centres at
 * k + 0.5) among n pixels gives the two indices and the weight of the
 * second; t runs beyond [0, 1] within half a pixel of the edge. */
typedef struct axis_pos {
    int i0, i1;
    double t;
} axis_pos;

static axis_pos axis_at(double p, int n)
{
    axis_pos a = {0, 0, 0.0};
    if (n < 2)
        return a;
    const double f = p - 0.5;
    a.i0 = (int)floor(f);
    if (a.i0 < 0)
        a.i0 = 0;
    if (a.i0 > n - 2)
        a.i0 = n - 2;
    a.i1 = a.i0 + 1;
    a.t = f - a.i0;
    return a;
}

/* Bilinear value from lines a (at weight 1 - ty) and b (ty); NaN when a
 * sample with a nonzero weight is nodata, *bad then saying which (bit 0:
 * the second column, bit 1: line b). */
static double bilinear(const double *a, const double *b, axis_pos x, double ty, int *bad)
{
    const double w[4] = {(1.0 - ty) * (1.0 - x.t), (1.0 - ty) * x.t, ty * (1.0 - x.t), ty * x.t};
    const double v[4] = {a[x.i0], a[x.i1], b[x.i0], b[x.i1]};
    double sum = 0.0;
    for (int k = 0; k < 4; k++) {
        if (w[k] == 0.0)
            continue;
        if (isnan(v[k])) {
            *bad = k;
            return (double)NAN;
        }
        sum += w[k] * v[k];
    }
    return sum;
}

typedef struct dem_job {
    dem_src *src;
    const lcac_dem_options *o;
    lcac_terrain_db *db;
    lcac_dem_info *info;
    double px_per_col, lines_per_row; /* pixels per 41 ft, east and north */
} dem_job;

/* The error for nodata pixel (bad as bilinear gives it) under vertex (r, c). */
static int nodata_error(const dem_job *j, int r, int c, axis_pos x, axis_pos y, int bad, char *err,
                        size_t err_size)
{
    return lcac_tg_fail(
        err, err_size,
        "%s: nodata at pixel (%d, %d) under vertex row %d column %d (N %.1f E %.1f ft); "
        "give a fill altitude (lcac-terrain --nodata-alt FT)",
        j->src->path, (bad & 1) ? x.i1 : x.i0, (bad & 2) ? y.i1 : y.i0, r, c,
        j->db->origin_north_ft + r * j->db->cell_ft, j->db->origin_east_ft + c * j->db->cell_ft);
}

/* The raster line coordinate of vertex row r. */
static double row_line(const dem_job *j, int r)
{
    return j->src->gt[5] < 0.0 ? j->src->h - r * j->lines_per_row : r * j->lines_per_row;
}

/* Fill vertex row r from the DEM. */
static int fill_row(dem_job *j, int r, char *err, size_t err_size)
{
    dem_src *s = j->src;
    const axis_pos y = axis_at(row_line(j, r), s->h);
    const double *a, *b;
    if (src_lines(s, y.i0, y.i1, &a, &b, err, err_size) != 0)
        return -1;
    double *alt = j->db->alt_ft + (long)r * j->db->cols;
    for (int c = 0; c < j->db->cols; c++) {
        const axis_pos x = axis_at(c * j->px_per_col, s->w);
        int bad = 0;
        double v = bilinear(a, b, x, y.t, &bad);
        if (isnan(v)) {
            if (!j->o->fill_nodata)
                return nodata_error(j, r, c, x, y, bad, err, err_size);
            v = j->o->nodata_alt_ft;
            j->info->nodata_filled++;
        } else if (!(fabs(v) <= LCAC_TERRAIN_MAX_ABS_ALT_FT)) {
            return lcac_tg_fail(
                err, err_size,
                "%s: height %g ft near pixel (%d, %d) is not an altitude (beyond +-%g ft; "
                "are the units right?)",
                s->path, v, x.i0, y.i0, LCAC_TERRAIN_MAX_ABS_ALT_FT);
        }
        alt[c] = v;
    }
    return 0;
}

/* Vertex rows in the order of increasing raster line, so each line is
 * read once. */
static int fill_rows(dem_job *j, char *err, size_t err_size)
{
    const int rows = j->db->rows;
    const long long total = (long long)j->src->w * j->src->h;
    for (int k = 0; k < rows; k++) {
        const int r = j->src->gt[5] < 0.0 ? rows - 1 - k : k;
        if (fill_row(j, r, err, err_size) != 0)
            return -1;
        if (j->o->progress)
            j->o->progress(total * (k + 1) / rows, total, j->o->progress_ctx);
    }
    return 0;
}

/* The grid the DEM holds: whole 41 ft cells from its south-west corner. */
static int dem_grid(dem_job *j, int *rows, int *cols, char *err, size_t err_size)
{
    const dem_src *s = j->src;
    const double hu = j->o->h_unit_ft, cell = LCAC_TERRAIN_CELL_FT;
    const double east_ft = s->w * s->gt[1] * hu, north_ft = s->h * fabs(s->gt[5]) * hu;
    lcac_dem_info *in = j->info;
    in->width_px = s->w;
    in->height_px = s->h;
    in->pixel_east_ft = s->gt[1] * hu;
    in->pixel_north_ft = fabs(s->gt[5]) * hu;
    in->box = (lcac_ne_box){j->o->origin_north_ft, j->o->origin_north_ft + north_ft,
                            j->o->origin_east_ft, j->o->origin_east_ft + east_ft};
    const double nr = floor(north_ft / cell + 1e-9) + 1.0, nc = floor(east_ft / cell + 1e-9) + 1.0;
    if (nr < 2.0 || nc < 2.0)
        return lcac_tg_fail(err, err_size,
                            "%s: the DEM covers %.1f x %.1f ft (N x E): less than one %g ft cell",
                            s->path, north_ft, east_ft, cell);
    if (nr > LCAC_TERRAIN_MAX_SIDE || nc > LCAC_TERRAIN_MAX_SIDE)
        return lcac_tg_fail(
            err, err_size,
            "%s: the DEM covers %.0f x %.0f ft (N x E), %.0f x %.0f vertices at %g ft: more "
            "than the database's %d a side; crop it (gdal_translate -projwin)",
            s->path, north_ft, east_ft, nr, nc, cell, LCAC_TERRAIN_MAX_SIDE);
    *rows = (int)nr;
    *cols = (int)nc;
    j->px_per_col = cell / in->pixel_east_ft;
    j->lines_per_row = cell / in->pixel_north_ft;
    return 0;
}

static int check_options(const char *path, const lcac_dem_options *o, char *err, size_t err_size)
{
    if (!(o->h_unit_ft > 0.0 && isfinite(o->h_unit_ft)) ||
        !(o->v_unit_ft > 0.0 && isfinite(o->v_unit_ft)))
        return lcac_tg_fail(err, err_size, "%s: the DEM's units must be positive", path);
    if (!(fabs(o->origin_north_ft) <= LCAC_TERRAIN_MAX_ABS_ORIGIN_FT) ||
        !(fabs(o->origin_east_ft) <= LCAC_TERRAIN_MAX_ABS_ORIGIN_FT))
        return lcac_tg_fail(err, err_size, "%s: the origin must be within +-%g ft", path,
                            LCAC_TERRAIN_MAX_ABS_ORIGIN_FT);
    if (o->fill_nodata && !(fabs(o->nodata_alt_ft) <= LCAC_TERRAIN_MAX_ABS_ALT_FT))
        return lcac_tg_fail(err, err_size, "%s: the nodata altitude must be within +-%g ft", path,
                            LCAC_TERRAIN_MAX_ABS_ALT_FT);
    return 0;
}

/* The altitude range of the vertices. */
static void alt_range(const lcac_terrain_db *db, lcac_dem_info *info)
{
    const long n = (long)db->rows * db->cols;
    info->min_alt_ft = info->max_alt_ft = db->alt_ft[0];
    for (long i = 1; i < n; i++) {
        info->min_alt_ft = fmin(info->min_alt_ft, db->alt_ft[i]);
        info->max_alt_ft = fmax(info->max_alt_ft, db->alt_ft[i]);
    }
}

/* The WGS84 point of the terrain's north 0, east 0, altitude 0 when the
 * DEM's CRS is known: vertex (0, 0), the DEM's south-west corner, lies at
 * (origin_north_ft, origin_east_ft), so the terrain's (0, 0) is that far
 * south-west of the corner in map units; GDAL's transformation (PROJ)
 * gives its latitude and longitude; the DEM's height 0 is the terrain's
 * altitude 0.  The terrain's north is the grid's: in a projected CRS it
 * differs from true north by the grid convergence (under 3 deg within a
 * UTM zone).  No CRS, or one PROJ cannot convert: no geodetic point. */
static void dem_geodetic(const dem_job *j, lcac_terrain_db *db)
{
    const dem_src *s = j->src;
    OGRSpatialReferenceH srs = GDALGetSpatialRef(s->ds);
    if (!srs || !OSRIsProjected(srs))
        return;
    const double hu = j->o->h_unit_ft;
    const double south_edge = s->gt[5] < 0.0 ? s->gt[3] + s->h * s->gt[5] : s->gt[3];
    double x = s->gt[0] - j->o->origin_east_ft / hu, y = south_edge - j->o->origin_north_ft / hu;
    OGRSpatialReferenceH wgs84 = OSRNewSpatialReference(NULL);
    OGRCoordinateTransformationH to_wgs84 = NULL;
    if (wgs84 && OSRImportFromEPSG(wgs84, 4326) == OGRERR_NONE) {
        OSRSetAxisMappingStrategy(wgs84, OAMS_TRADITIONAL_GIS_ORDER); /* x longitude, y latitude */
        to_wgs84 = OCTNewCoordinateTransformation(srs, wgs84);
    }
    if (to_wgs84 && OCTTransform(to_wgs84, 1, &x, &y, NULL) && isfinite(x) && isfinite(y)) {
        db->has_geodetic = 1;
        db->geodetic_lat_deg = y;
        db->geodetic_lon_deg = x;
        db->geodetic_alt_m = 0.0;
    }
    if (to_wgs84)
        OCTDestroyCoordinateTransformation(to_wgs84);
    if (wgs84)
        OSRDestroySpatialReference(wgs84);
}

static int build(dem_job *j, const lcac_terrain_types *types, char *err, size_t err_size)
{
    int rows = 0, cols = 0;
    dem_src *s = j->src;
    const int type = j->o->type_name ? lcac_terrain_types_find(types, j->o->type_name) : 0;
    if (type < 0)
        return lcac_tg_fail(err, err_size, "%s: no terrain type '%s' in the type table", s->path,
                            j->o->type_name);
    if (src_georef(s, j->info, err, err_size) != 0 || dem_grid(j, &rows, &cols, err, err_size) != 0)
        return -1;
    s->v_unit_ft = j->o->v_unit_ft;
    s->line[0] = malloc(sizeof(double) * (size_t)s->w);
    s->line[1] = malloc(sizeof(double) * (size_t)s->w);
    if (!s->line[0] || !s->line[1] ||
        lcac_terrain_alloc(j->db, rows, cols, LCAC_TERRAIN_CELL_FT, j->o->origin_north_ft,
                           j->o->origin_east_ft) != 0)
        return lcac_tg_fail(err, err_size, "%s: out of memory for %d x %d vertices", s->path, rows,
                            cols);
    j->db->types = *types;
    memset(j->db->tri_type, type, (size_t)(rows - 1) * (size_t)(cols - 1) * 2);
    if (fill_rows(j, err, err_size) != 0)
        return -1;
    alt_range(j->db, j->info);
    lcac_terrain_build_planes(j->db);
    dem_geodetic(j, j->db);
    return 0;
}

/* Contract in terrain_gen.h. */
int lcac_dem_build(const char *path, const lcac_dem_options *o, const lcac_terrain_types *types,
                   lcac_terrain_db *db, lcac_dem_info *info, char *err, size_t err_size)
{
    lcac_dem_info local;
    info = info ? info : &local;
    memset(info, 0, sizeof *info);
    memset(db, 0, sizeof *db);
    if (check_options(path, o, err, err_size) != 0)
        return -1;
    GDALAllRegister();
    CPLPushErrorHandler(CPLQuietErrorHandler);
    dem_src src;
    dem_job job = {&src, o, db, info, 0.0, 0.0};
    int rc = src_open(&src, path, err, err_size);
    if (rc == 0)
        rc = build(&job, types, err, err_size);
    src_close(&src);
    CPLPopErrorHandler();
    if (rc != 0 && db->alt_ft) {
        lcac_terrain_destroy(db);
        memset(db, 0, sizeof *db);
    }
    return rc;
}

/* ------------------------------------------------------------ demo DEM */

static double smoothstep(double u)
{
    u = u < 0.0 ? 0.0 : (u > 1.0 ? 1.0 : u);
    return u * u * (3.0 - 2.0 * u);
}

/*
 * The demo surface, metres.  The water line wanders about 250 m north of
 * the south edge; south of it the sea bed falls 1:50.  Inland the ground
 * rises 1:83, and 400 m from the shore the valley walls (45 m high, an
 * inverted Gaussian of 350 m) and rolling hills on them (up to 5 m) have
 * fully risen.  The valley winds north-south about x = 1500 m; a river
 * bed 2.5 m deep and about 30 m wide runs down its floor and fades out
 * into the sea.
 */
double lcac_dem_demo_alt_m(double x, double y)
{
    const double shore = 250.0 + 40.0 * sin(two_pi * x / 1500.0);
    const double inland = y - shore;
    const double d = x - (1500.0 + 180.0 * sin(two_pi * y / 1300.0));
    const double river = 2.5 * exp(-(d / 14.0) * (d / 14.0));
    if (inland < 0.0)
        return 0.02 * inland - river * exp(inland / 60.0);
    const double walls = 45.0 * (1.0 - exp(-(d / 350.0) * (d / 350.0)));
    const double roll = sin(two_pi * x / 900.0) * sin(two_pi * y / 700.0 + 1.0);
    const double hills = walls + 5.0 * roll * roll * smoothstep(fabs(d) / 300.0);
    return 0.012 * inland + smoothstep(inland / 400.0) * hills - river;
}

/* The demo's heights, raster order (line 0 north), Float32. */
static float *demo_pixels(void)
{
    const int w = LCAC_DEMO_DEM_WIDTH_PX, h = LCAC_DEMO_DEM_HEIGHT_PX;
    const double px = LCAC_DEMO_DEM_PIXEL_M;
    float *z = malloc(sizeof(float) * (size_t)w * (size_t)h);
    if (!z)
        return NULL;
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++)
            z[(size_t)j * w + i] = (float)lcac_dem_demo_alt_m((i + 0.5) * px, (h - j - 0.5) * px);
    return z;
}

/* Georeference ds in UTM 18N with its south-west corner at a round false
 * position. */
static int demo_georef(GDALDatasetH ds)
{
    const double gt[6] = {400000.0, LCAC_DEMO_DEM_PIXEL_M,
                          0.0,      4090000.0 + LCAC_DEMO_DEM_HEIGHT_PX * LCAC_DEMO_DEM_PIXEL_M,
                          0.0,      -LCAC_DEMO_DEM_PIXEL_M};
    OGRSpatialReferenceH srs = OSRNewSpatialReference(NULL);
    int rc =
        (srs && OSRImportFromEPSG(srs, 32618) == OGRERR_NONE &&
         GDALSetSpatialRef(ds, srs) == CE_None && GDALSetGeoTransform(ds, (double *)gt) == CE_None)
            ? 0
            : -1;
    if (srs)
        OSRDestroySpatialReference(srs);
    return rc;
}

static int demo_write(GDALDatasetH ds, const float *z)
{
    GDALRasterBandH b = GDALGetRasterBand(ds, 1);
    GDALSetMetadataItem(ds, "TIFFTAG_IMAGEDESCRIPTION",
                        "LCAC demo valley: a synthetic coastal valley (not real ground), "
                        "elevations in metres, made by lcac-terrain --make-demo-dem",
                        NULL);
    GDALSetRasterUnitType(b, "m");
    GDALSetDescription(b, "elevation");
    return GDALRasterIO(b, GF_Write, 0, 0, LCAC_DEMO_DEM_WIDTH_PX, LCAC_DEMO_DEM_HEIGHT_PX,
                        (void *)z, LCAC_DEMO_DEM_WIDTH_PX, LCAC_DEMO_DEM_HEIGHT_PX, GDT_Float32, 0,
                        0) == CE_None
               ? 0
               : -1;
}

/* Close ds; -1 when GDAL reported a failure while flushing it (GDAL 3.6's
 * GDALClose returns nothing). */
static int close_checked(GDALDatasetH ds)
{
    CPLErrorReset();
    GDALClose(ds);
    return CPLGetLastErrorType() >= CE_Failure ? -1 : 0;
}

static int make_demo(const char *path, char *err, size_t err_size)
{
    char *opts[] = {"COMPRESS=DEFLATE", "PREDICTOR=3", "ZLEVEL=9", NULL};
    GDALDriverH drv = GDALGetDriverByName("GTiff");
    if (!drv)
        return lcac_tg_fail(err, err_size, "%s: GDAL has no GTiff driver", path);
    float *z = demo_pixels();
    if (!z)
        return lcac_tg_fail(err, err_size, "%s: out of memory", path);
    CPLErrorReset();
    GDALDatasetH ds = GDALCreate(drv, path, LCAC_DEMO_DEM_WIDTH_PX, LCAC_DEMO_DEM_HEIGHT_PX, 1,
                                 GDT_Float32, opts);
    int rc = ds ? 0 : lcac_tg_fail(err, err_size, "%s: cannot create: %s", path, gdal_msg());
    if (rc == 0 && demo_georef(ds) != 0)
        rc = lcac_tg_fail(err, err_size, "%s: cannot set the georeferencing (EPSG:32618): %s", path,
                          gdal_msg());
    if (rc == 0 && demo_write(ds, z) != 0)
        rc = lcac_tg_fail(err, err_size, "%s: writing: %s", path, gdal_msg());
    if (ds && close_checked(ds) != 0 && rc == 0)
        rc = lcac_tg_fail(err, err_size, "%s: writing: %s", path, gdal_msg());
    free(z);
    return rc;
}

/* Contract in terrain_gen.h. */
int lcac_dem_make_demo(const char *path, char *err, size_t err_size)
{
    GDALAllRegister();
    CPLPushErrorHandler(CPLQuietErrorHandler);
    const int rc = make_demo(path, err, err_size);
    CPLPopErrorHandler();
    return rc;
}
