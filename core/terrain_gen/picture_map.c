/*
 * picture_map.c - lcac-terrain's annotated map beside its raster picture
 * (picture_map.h).
 */
#include "picture_map.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "gnuplot_run.h"
#include "tg_error.h"

/* The files of the map beside raster_png: STEM-map.png, its script and
 * its data, STEM being raster_png without ".png". */
typedef struct map_files {
    char stem[LCAC_MAP_PATH_LEN], png[LCAC_MAP_PATH_LEN + 8];
    char script[LCAC_MAP_PATH_LEN + 8], raster[LCAC_MAP_PATH_LEN + 16];
} map_files;

static void name_files(const char *raster_png, map_files *f)
{
    size_t n = strlen(raster_png);
    if (n >= 4 && strcmp(raster_png + n - 4, ".png") == 0)
        n -= 4;
    snprintf(f->png, sizeof f->png, "%.*s-map.png", (int)n, raster_png);
    snprintf(f->stem, sizeof f->stem, "%.*s-map.%ld", (int)n, raster_png, (long)getpid());
    snprintf(f->script, sizeof f->script, "%s.gp", f->stem);
    snprintf(f->raster, sizeof f->raster, "%s-raster.png", f->stem);
}

/* The last component of a path. */
static const char *base_name(const char *path)
{
    const char *slash = strrchr(path, '/');
    return slash ? slash + 1 : path;
}

/* The map's script: the whole database, its name and size above. */
static int write_script(const map_files *f, const lcac_map_frame *m, const lcac_map_layers *l,
                        const lcac_terrain_db *db, char *err, size_t err_size)
{
    FILE *gp = fopen(f->script, "w");
    if (!gp)
        return lcac_tg_fail(err, err_size, "%s: %s", f->script, strerror(errno));
    char title[LCAC_MAP_PATH_LEN + 64], subtitle[256];
    const char *name = base_name(f->png);
    size_t n = strlen(name);
    n -= n >= 8 && strcmp(name + n - 8, "-map.png") == 0 ? 8 : 0;
    snprintf(title, sizeof title, "terrain database %.*s", (int)n, name);
    snprintf(subtitle, sizeof subtitle,
             "%d x %d vertices (north x east), %.0f ft cells; altitude %.2f .. %.2f ft; "
             "%zu special features, %zu collision volumes",
             db->rows, db->cols, db->cell_ft, l->alt_lo_ft, l->alt_hi_ft, l->n_features,
             l->n_collisions);
    const lcac_map_text text = {title, subtitle, 0, 0.0, 0.0, 0.0};
    fprintf(gp, "# lcac-terrain's map %s\n", f->png);
    lcac_map_gp_begin(gp, m, l, &text, f->png);
    lcac_map_gp_layers(gp, l, &db->types);
    fprintf(gp, "\n");
    if (fclose(gp) != 0)
        return lcac_tg_fail(err, err_size, "%s: %s", f->script, strerror(errno));
    return 0;
}

int lcac_picture_map_beside(const char *raster_png, const lcac_terrain_db *db,
                            const lcac_picture_options *o, char *err, size_t err_size)
{
    if (!lcac_gnuplot_on_path())
        return 0;
    map_files f;
    name_files(raster_png, &f);
    int raster_w_px = 0;
    if (lcac_picture_raster_write(f.raster, db, o, &raster_w_px, NULL, err, err_size) != 0)
        return -1;
    lcac_map_frame m;
    const lcac_ne_box box = lcac_gen_db_box(db);
    lcac_map_frame_around(&box, 0.0, &m);
    lcac_map_layers l;
    lcac_map_layers_init(&l, NULL, f.stem, f.raster, raster_w_px, db);
    const char *const intermediates[] = {f.script,       l.alt_dat,        l.contours_dat,
                                         l.features_dat, l.collisions_dat, f.raster};
    if (lcac_map_data_write(db, o->features, &m, &l, err, err_size) != 0 ||
        write_script(&f, &m, &l, db, err, err_size) != 0)
        return -1;
    if (lcac_gnuplot_run(f.script, err, err_size) != 0) {
        const size_t used = strlen(err);
        snprintf(err + used, err_size - used, " (its data kept: %s-*)", f.stem);
        return -1;
    }
    for (size_t k = 0; k < sizeof intermediates / sizeof intermediates[0]; k++)
        remove(intermediates[k]);
    return 0;
}
