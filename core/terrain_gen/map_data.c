/*
 * map_data.c - the data files of a terrain map's layers (picture_map.h).
 */
#include "picture_map.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "tg_error.h"

/* Contours: about this many over the altitudes in the window, and none on
 * ground level to within this (ft). */
#define MAP_CONTOURS 8.0
#define MAP_LEVEL_FT 0.05

void lcac_map_layers_init(lcac_map_layers *l, const char *dir, const char *stem,
                          const char *raster_png, int raster_w_px, const lcac_terrain_db *db)
{
    memset(l, 0, sizeof *l);
    snprintf(l->dir, sizeof l->dir, "%s", dir ? dir : "");
    snprintf(l->raster_png, sizeof l->raster_png, "%s", raster_png ? raster_png : "");
    snprintf(l->alt_dat, sizeof l->alt_dat, "%s-alt.dat", stem);
    snprintf(l->contours_dat, sizeof l->contours_dat, "%s-contours.dat", stem);
    snprintf(l->features_dat, sizeof l->features_dat, "%s-features.dat", stem);
    snprintf(l->collisions_dat, sizeof l->collisions_dat, "%s-collisions.dat", stem);
    l->raster_box = lcac_gen_db_box(db);
    l->raster_ft_per_px =
        raster_w_px > 0 ? (l->raster_box.east_ft - l->raster_box.west_ft) / raster_w_px : 0.0;
}

/* A layer's file, name relative to l->dir, opened to write. */
static FILE *open_layer(const lcac_map_layers *l, const char *name)
{
    char path[2 * LCAC_MAP_PATH_LEN + 2];
    snprintf(path, sizeof path, "%s%s%s", l->dir, l->dir[0] ? "/" : "", name);
    return fopen(path, "w");
}

/* The vertex rows [*r0, *r1] and columns [*c0, *c1] over the window and
 * one cell beyond, clamped to db; *r1 < *r0 when none is. */
static void window_vertices(const lcac_terrain_db *db, const lcac_ne_box *w, int *r0, int *r1,
                            int *c0, int *c1)
{
    const double cell = db->cell_ft;
    *r0 = (int)fmax(0.0, floor((w->south_ft - db->origin_north_ft) / cell) - 1.0);
    *r1 = (int)fmin(db->rows - 1.0, ceil((w->north_ft - db->origin_north_ft) / cell) + 1.0);
    *c0 = (int)fmax(0.0, floor((w->west_ft - db->origin_east_ft) / cell) - 1.0);
    *c1 = (int)fmin(db->cols - 1.0, ceil((w->east_ft - db->origin_east_ft) / cell) + 1.0);
}

/* The grid's altitudes into l->alt_dat, their range and the contour step;
 * the types of the triangles among them into l->type_shown. */
static int write_alt(const lcac_terrain_db *db, const lcac_map_frame *m, lcac_map_layers *l,
                     char *err, size_t err_size)
{
    FILE *f = open_layer(l, l->alt_dat);
    if (!f)
        return lcac_tg_fail(err, err_size, "%s: %s", l->alt_dat, strerror(errno));
    int r0, r1, c0, c1;
    window_vertices(db, &m->window, &r0, &r1, &c0, &c1);
    l->alt_lo_ft = INFINITY;
    l->alt_hi_ft = -INFINITY;
    for (int r = r0; r <= r1 && c1 > c0 && r1 > r0; r++) {
        for (int c = c0; c <= c1; c++) {
            const double alt = db->alt_ft[(long)r * db->cols + c];
            l->alt_lo_ft = fmin(l->alt_lo_ft, alt);
            l->alt_hi_ft = fmax(l->alt_hi_ft, alt);
            fprintf(f, "%.3f %.3f %.4f\n", db->origin_east_ft + c * db->cell_ft,
                    db->origin_north_ft + r * db->cell_ft, alt);
            for (int h = 0; h < 2 && r < r1 && c < c1; h++) {
                const int type = db->tri_type[lcac_terrain_tri_index(db, r, c, h)];
                if (type < LCAC_MAX_TERRAIN_TYPES)
                    l->type_shown[type] = 1;
            }
        }
        fputc('\n', f);
    }
    const double span = l->alt_hi_ft - l->alt_lo_ft;
    l->contour_ft = span > MAP_LEVEL_FT ? lcac_map_nice_up(span / MAP_CONTOURS) : 0.0;
    if (fclose(f) != 0)
        return lcac_tg_fail(err, err_size, "%s: %s", l->alt_dat, strerror(errno));
    return 0;
}

/* 1 when a circle reaches into the window. */
static int in_window(const lcac_ne_box *w, double north, double east, double radius)
{
    return north + radius >= w->south_ft && north - radius <= w->north_ft &&
           east + radius >= w->west_ft && east - radius <= w->east_ft;
}

/* "east north radius" of each circle in the window to path; *count of them. */
static int write_circles(const lcac_map_layers *l, const char *path, const double (*ner)[3],
                         size_t n, const lcac_ne_box *w, size_t *count, char *err,
                         size_t err_size)
{
    FILE *f = open_layer(l, path);
    if (!f)
        return lcac_tg_fail(err, err_size, "%s: %s", path, strerror(errno));
    *count = 0;
    for (size_t i = 0; i < n; i++)
        if (in_window(w, ner[i][0], ner[i][1], ner[i][2])) {
            fprintf(f, "%.3f %.3f %.3f\n", ner[i][1], ner[i][0], fabs(ner[i][2]));
            (*count)++;
        }
    if (fclose(f) != 0)
        return lcac_tg_fail(err, err_size, "%s: %s", path, strerror(errno));
    return 0;
}

/* The features' and the collision volumes' circles (north, east, radius). */
static int write_features(const lcac_feature_db *fdb, const lcac_map_frame *m,
                          lcac_map_layers *l, char *err, size_t err_size)
{
    const size_t nf = fdb ? fdb->n_features : 0, nc = fdb ? fdb->n_collisions : 0;
    double (*ner)[3] = malloc((nf + nc + 1) * sizeof *ner);
    if (!ner)
        return lcac_tg_fail(err, err_size, "%s: out of memory", l->features_dat);
    for (size_t i = 0; i < nf; i++) {
        const lcac_feature *f = &fdb->features[i];
        memcpy(ner[i], (double[3]){f->base_ned_ft[0], f->base_ned_ft[1], f->radius_ft},
               sizeof ner[i]);
    }
    for (size_t i = 0; i < nc; i++) {
        const lcac_collision_volume *c = &fdb->collisions[i];
        memcpy(ner[nf + i], (double[3]){c->north_ft, c->east_ft, c->radius_ft}, sizeof ner[i]);
    }
    const int rc = write_circles(l, l->features_dat, ner, nf, &m->window, &l->n_features, err,
                                 err_size) == 0 &&
                           write_circles(l, l->collisions_dat, ner + nf, nc, &m->window,
                                         &l->n_collisions, err, err_size) == 0
                       ? 0
                       : -1;
    free(ner);
    return rc;
}

int lcac_map_data_write(const lcac_terrain_db *db, const lcac_feature_db *features,
                        const lcac_map_frame *m, lcac_map_layers *l, char *err, size_t err_size)
{
    if (write_alt(db, m, l, err, err_size) != 0)
        return -1;
    return write_features(features, m, l, err, err_size);
}
