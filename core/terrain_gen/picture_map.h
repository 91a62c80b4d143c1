/*
 * picture_map.h - the terrain as a map to read, drawn by gnuplot: the
 * raster picture (picture.c) on axes of north and east feet, altitude
 * contours coloured on a height scale, a legend of the terrain types
 * (their colours, names and friction) and of the features, a scale bar in
 * feet, a north arrow and the geodetic origin when it is known.
 *
 * lcac-terrain --picture FILE.png writes the raster FILE.png as it always
 * has (one pixel per FILE's own scale, row 0 the north edge: what tests
 * and other tools read) and, when gnuplot is on PATH, the map FILE-map.png
 * beside it (lcac_picture_map_beside).  lcac-federation draws a run's
 * trajectory on the same map: it frames the map around the track
 * (map_frame.h), writes the layers' data (lcac_map_data_write), the map's
 * settings and layers into its own script (lcac_map_gp_begin,
 * lcac_map_gp_layers) and adds its layers to the plot.
 *
 * The data files are text for gnuplot, whitespace-separated, ft:
 *   STEM-alt.dat         "east north alt" per vertex in the window, a
 *                        blank line after each row (a grid for contours)
 *   STEM-contours.dat    gnuplot's contour lines of it ("east north alt")
 *   STEM-features.dat    "east north radius" of each special feature
 *   STEM-collisions.dat  the same of each collision volume
 */
#ifndef LCAC_PICTURE_MAP_H
#define LCAC_PICTURE_MAP_H

#include <stddef.h>
#include <stdio.h>

#include "map_frame.h"
#include "terrain_gen.h"

#define LCAC_MAP_PATH_LEN 1024

/* lcac_picture_write without the map: the raster alone (the contract of
 * lcac_picture_write in terrain_gen.h). */
int lcac_picture_raster_write(const char *path, const lcac_terrain_db *db,
                              const lcac_picture_options *o, int *width_px, int *height_px,
                              char *err, size_t err_size);

/* The map of all of db beside the raster picture raster_png: to
 * RASTER-map.png (raster_png's ".png" replaced), when gnuplot is on PATH.
 * It draws its own copy of the raster (as lcac_picture_raster_write with
 * o) and writes its script and data beside it, all named with the
 * process id so that two runs at once (a parallel build) cannot read each
 * other's half-written files, and removes them once it is drawn (keeps
 * them, and says so in err, when gnuplot fails).  0 (also when there is
 * no gnuplot), or -1 with err. */
int lcac_picture_map_beside(const char *raster_png, const lcac_terrain_db *db,
                            const lcac_picture_options *o, char *err, size_t err_size);

/* The layers of a map: their files and what was found writing them. */
typedef struct lcac_map_layers {
    /* the folder the script runs in: the files below are written at
     * DIR/NAME and named NAME in the script ("": the current folder) */
    char dir[LCAC_MAP_PATH_LEN];
    char raster_png[LCAC_MAP_PATH_LEN]; /* "": no raster under the map */
    char alt_dat[LCAC_MAP_PATH_LEN], contours_dat[LCAC_MAP_PATH_LEN];
    char features_dat[LCAC_MAP_PATH_LEN], collisions_dat[LCAC_MAP_PATH_LEN];
    lcac_ne_box raster_box;          /* the ground the raster covers: db's */
    double raster_ft_per_px;
    double alt_lo_ft, alt_hi_ft;     /* vertices in the window */
    double contour_ft;               /* between contours; 0: level ground, none */
    size_t n_features, n_collisions; /* in the files */
    int type_shown[LCAC_MAX_TERRAIN_TYPES]; /* 1: a triangle of the type is in the window */
} lcac_map_layers;

/* What the map says above it. */
typedef struct lcac_map_text {
    const char *title;    /* first line */
    const char *subtitle; /* second line; NULL none */
    int has_geodetic;     /* 1: lat, lon and alt of north 0, east 0 are known */
    double origin_lat_deg, origin_lon_deg, origin_alt_m;
} lcac_map_text;

/* The layers' files named from stem (relative to dir, which may be NULL),
 * the raster's path and size (width in px, as lcac_picture_raster_write
 * drew it over db; raster_png may be NULL). */
void lcac_map_layers_init(lcac_map_layers *l, const char *dir, const char *stem,
                          const char *raster_png, int raster_w_px, const lcac_terrain_db *db);

/* The altitude grid, the features and the collision volumes within the
 * frame's window into their files, and what they hold into l.  features
 * may be NULL.  0, or -1 with err naming the file. */
int lcac_map_data_write(const lcac_terrain_db *db, const lcac_feature_db *features,
                        const lcac_map_frame *m, lcac_map_layers *l, char *err,
                        size_t err_size);

/* The map's gnuplot settings, to gp: the PNG png_out at the frame's size,
 * the contours computed into their file, the window at one scale both
 * ways, the tics, the title, the height scale, the legend's place, the
 * scale bar and the north arrow. */
void lcac_map_gp_begin(FILE *gp, const lcac_map_frame *m, const lcac_map_layers *l,
                       const lcac_map_text *t, const char *png_out);

/* "plot " and the map's layers (raster, contours, features, collision
 * volumes, a legend entry per terrain type shown), with no newline: the
 * caller adds its own layers (", ...") and ends the line. */
void lcac_map_gp_layers(FILE *gp, const lcac_map_layers *l, const lcac_terrain_types *types);

#endif
