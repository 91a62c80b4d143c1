/*
 * picture.c - a PNG picture of a terrain database (terrain_gen.h).
 *
 * "The visual system shades the various triangles to reflect the type of
 * terrain and the slope of the land" (the paper, "Surface Data"); the
 * picture does the same so an engineer can check a generated database at
 * a glance: the colour of each pixel is its triangle's type colour,
 * hillshaded from the triangle's slope (light from the north-west at 45
 * degrees, the slope exaggerated so 1:40 ground shows) and brightened
 * with altitude; special features are red circles, collision volumes
 * dark ones.  The image is drawn into a GDAL MEM dataset and copied out
 * with the PNG driver; row 0 is the north edge.  A reader's map of it,
 * with axes, legend and scales, is drawn beside it by gnuplot
 * (picture_map.h); the type colours are picture_colour.c's, which the
 * map's legend shares.
 */
#include "terrain_gen.h"
#include "picture_colour.h"
#include "picture_map.h"
#include "tg_error.h"

#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cpl_error.h>
#include <gdal.h>

#define PICTURE_MAX_SCALE 8
#define PICTURE_DEFAULT_MAX_PX 4096
#define PICTURE_RELIEF 4.0 /* slope exaggeration of the hillshade */
#define PICTURE_DOT_PX 2.5 /* circles smaller than this are drawn as dots */

typedef lcac_rgb rgb;

/* An image in three planes (GDAL band order), and how it maps to NED. */
typedef struct canvas {
    int w, h, scale;
    uint8_t *plane[3];
    double north_ft, west_ft, ft_per_px; /* the top-left corner */
} canvas;

/* Hillshade of a slope, 1 on flat ground: the cosine between the normal
 * and a light from azimuth 315 degrees, elevation 45, over that of flat. */
static double hillshade(double dalt_dnorth, double dalt_deast)
{
    const double gn = PICTURE_RELIEF * dalt_dnorth, ge = PICTURE_RELIEF * dalt_deast;
    const double l = sqrt(0.5); /* north 0.5, east -0.5, up sqrt(0.5) */
    const double dot = (-gn * 0.5 + ge * 0.5 + l) / sqrt(gn * gn + ge * ge + 1.0);
    const double s = dot / l;
    return s < 0.0 ? 0.0 : s;
}

static uint8_t channel(double v)
{
    return (uint8_t)(v < 0.0 ? 0.0 : (v > 255.0 ? 255.0 : v + 0.5));
}

static void put(canvas *cv, int x, int y, rgb c)
{
    if (x < 0 || y < 0 || x >= cv->w || y >= cv->h)
        return;
    const size_t i = (size_t)y * cv->w + x;
    cv->plane[0][i] = channel(c.r);
    cv->plane[1][i] = channel(c.g);
    cv->plane[2][i] = channel(c.b);
}

/* The altitude range of the vertices (min, span). */
static void alt_span(const lcac_terrain_db *db, double *lo, double *span)
{
    const long n = (long)db->rows * db->cols;
    double hi = db->alt_ft[0];
    *lo = db->alt_ft[0];
    for (long i = 1; i < n; i++) {
        *lo = fmin(*lo, db->alt_ft[i]);
        hi = fmax(hi, db->alt_ft[i]);
    }
    *span = hi - *lo;
}

/* Every pixel from the terrain under its centre. */
static void paint_terrain(canvas *cv, const lcac_terrain_db *db)
{
    double lo, span;
    alt_span(db, &lo, &span);
    lcac_ground_point g;
    for (int y = 0; y < cv->h; y++)
        for (int x = 0; x < cv->w; x++) {
            lcac_terrain_query(db, cv->north_ft - (y + 0.5) * cv->ft_per_px,
                               cv->west_ft + (x + 0.5) * cv->ft_per_px, &g);
            const rgb base = lcac_picture_type_colour(&db->types, g.type);
            const double height = span > 0.0 ? (g.alt_ft - lo) / span : 0.5;
            const double k =
                (0.35 + 0.65 * hillshade(g.dalt_dnorth, g.dalt_deast)) * (0.8 + 0.35 * height);
            put(cv, x, y, (rgb){base.r * k, base.g * k, base.b * k});
        }
}

/* A circle at (north, east) of radius_ft: an outline 1.5 px wide, or a
 * filled dot when it would be too small to read. */
static void draw_circle(canvas *cv, double north, double east, double radius_ft, rgb c)
{
    const double cx = (east - cv->west_ft) / cv->ft_per_px,
                 cy = (cv->north_ft - north) / cv->ft_per_px;
    const double rad = fabs(radius_ft) / cv->ft_per_px;
    const int dot = rad < PICTURE_DOT_PX;
    const double reach = dot ? PICTURE_DOT_PX : rad + 1.0;
    for (int y = (int)floor(cy - reach); y <= (int)ceil(cy + reach); y++)
        for (int x = (int)floor(cx - reach); x <= (int)ceil(cx + reach); x++) {
            const double d = hypot(x + 0.5 - cx, y + 0.5 - cy);
            if (dot ? d <= PICTURE_DOT_PX : fabs(d - rad) <= 0.75)
                put(cv, x, y, c);
        }
}

static void paint_features(canvas *cv, const lcac_feature_db *f)
{
    if (!f)
        return;
    for (size_t i = 0; i < f->n_collisions; i++)
        draw_circle(cv, f->collisions[i].north_ft, f->collisions[i].east_ft,
                    f->collisions[i].radius_ft, (rgb){30, 30, 30});
    for (size_t i = 0; i < f->n_features; i++)
        draw_circle(cv, f->features[i].base_ned_ft[0], f->features[i].base_ned_ft[1],
                    f->features[i].radius_ft, (rgb){220, 20, 20});
}

/* Pixels per cell: as asked, or the largest up to 8 that fits. */
static int choose_scale(const lcac_terrain_db *db, const lcac_picture_options *o, char *err,
                        size_t err_size)
{
    const int max_px = o->max_px > 0 ? o->max_px : PICTURE_DEFAULT_MAX_PX;
    const int cells = (db->rows > db->cols ? db->rows : db->cols) - 1;
    int s = o->px_per_cell;
    if (s <= 0) {
        s = max_px / cells;
        s = s > PICTURE_MAX_SCALE ? PICTURE_MAX_SCALE : s;
    }
    if (s < 1 || (long)s * cells > max_px)
        return lcac_tg_fail(
            err, err_size,
            "the picture of %d cells at %d px per cell is larger than %d px on a side", cells,
            s < 1 ? 1 : s, max_px);
    return s;
}

static int canvas_init(canvas *cv, const lcac_terrain_db *db, int scale)
{
    memset(cv, 0, sizeof *cv);
    cv->scale = scale;
    cv->w = (db->cols - 1) * scale;
    cv->h = (db->rows - 1) * scale;
    cv->ft_per_px = db->cell_ft / scale;
    cv->north_ft = db->origin_north_ft + (db->rows - 1) * db->cell_ft;
    cv->west_ft = db->origin_east_ft;
    for (int k = 0; k < 3; k++)
        if (!(cv->plane[k] = malloc((size_t)cv->w * (size_t)cv->h)))
            return -1;
    return 0;
}

static void canvas_free(canvas *cv)
{
    for (int k = 0; k < 3; k++)
        free(cv->plane[k]);
}

/* The canvas through a MEM dataset into a PNG file. */
static int write_png(const char *path, const canvas *cv, char *err, size_t err_size)
{
    GDALDriverH mem = GDALGetDriverByName("MEM"), png = GDALGetDriverByName("PNG");
    if (!mem || !png)
        return lcac_tg_fail(err, err_size, "%s: GDAL lacks the MEM or PNG driver", path);
    CPLErrorReset();
    GDALDatasetH ds = GDALCreate(mem, "", cv->w, cv->h, 3, GDT_Byte, NULL);
    if (!ds)
        return lcac_tg_fail(err, err_size, "%s: out of memory for %d x %d px", path, cv->w, cv->h);
    int rc = 0;
    for (int k = 0; k < 3 && rc == 0; k++)
        if (GDALRasterIO(GDALGetRasterBand(ds, k + 1), GF_Write, 0, 0, cv->w, cv->h, cv->plane[k],
                         cv->w, cv->h, GDT_Byte, 0, 0) != CE_None)
            rc = lcac_tg_fail(err, err_size, "%s: drawing: %s", path, CPLGetLastErrorMsg());
    GDALDatasetH out = rc == 0 ? GDALCreateCopy(png, path, ds, FALSE, NULL, NULL, NULL) : NULL;
    if (rc == 0 && !out)
        rc =
            lcac_tg_fail(err, err_size, "%s: cannot write the PNG: %s", path, CPLGetLastErrorMsg());
    if (out) {
        CPLErrorReset();
        GDALClose(out);
        if (CPLGetLastErrorType() >= CE_Failure)
            rc = lcac_tg_fail(err, err_size, "%s: writing the PNG: %s", path, CPLGetLastErrorMsg());
    }
    GDALClose(ds);
    return rc;
}

/* Contract in picture_map.h. */
int lcac_picture_raster_write(const char *path, const lcac_terrain_db *db,
                              const lcac_picture_options *o, int *width_px, int *height_px,
                              char *err, size_t err_size)
{
    const int scale = choose_scale(db, o, err, err_size);
    if (scale < 0)
        return -1;
    canvas cv;
    if (canvas_init(&cv, db, scale) != 0) {
        canvas_free(&cv);
        return lcac_tg_fail(err, err_size, "%s: out of memory for the picture", path);
    }
    paint_terrain(&cv, db);
    paint_features(&cv, o->features);
    GDALAllRegister();
    CPLPushErrorHandler(CPLQuietErrorHandler);
    const int rc = write_png(path, &cv, err, err_size);
    CPLPopErrorHandler();
    if (rc == 0 && width_px)
        *width_px = cv.w;
    if (rc == 0 && height_px)
        *height_px = cv.h;
    canvas_free(&cv);
    return rc;
}

/* Contract in terrain_gen.h; the annotated map beside it, picture_map.h. */
int lcac_picture_write(const char *path, const lcac_terrain_db *db, const lcac_picture_options *o,
                       int *width_px, int *height_px, char *err, size_t err_size)
{
    if (lcac_picture_raster_write(path, db, o, width_px, height_px, err, err_size) != 0)
        return -1;
    return lcac_picture_map_beside(path, db, o, err, err_size);
}
