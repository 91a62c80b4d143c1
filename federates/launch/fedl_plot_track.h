/*
 * fedl_plot_track.h - a run's trajectory CSV (lcac-sim's columns,
 * core/sim/csv.c) read for the plots: the columns the derived series need,
 * by name, and where the others are for gnuplot.
 */
#ifndef LCAC_FEDL_PLOT_TRACK_H
#define LCAC_FEDL_PLOT_TRACK_H

#include <stddef.h>

#include "terrain_gen.h"

/* The columns read from every row, in this order. */
enum lcac_fedl_track_column {
    LCAC_TRACK_T_S,
    LCAC_TRACK_NORTH_FT,
    LCAC_TRACK_EAST_FT,
    LCAC_TRACK_ALT_FT,
    LCAC_TRACK_ROLL_RAD,
    LCAC_TRACK_PITCH_RAD,
    LCAC_TRACK_YAW_RAD,
    LCAC_TRACK_U_FPS,
    LCAC_TRACK_V_FPS,
    LCAC_TRACK_W_FPS,
    LCAC_TRACK_ESCAPE_AREA_FT2,
    LCAC_TRACK_COLUMNS
};

typedef struct lcac_fedl_track {
    double (*rows)[LCAC_TRACK_COLUMNS];
    size_t n;
    lcac_ne_box box; /* the CG's extent, ft */
    char header[4096]; /* the CSV's first line, for lcac_fedl_track_column_number */
} lcac_fedl_track;

/* Every row of the CSV at path into t (free with lcac_fedl_track_free).
 * 0, or -1 with err: the file missing, a needed column missing, no row. */
int lcac_fedl_track_read(const char *path, lcac_fedl_track *t, char *err, size_t err_size);
void lcac_fedl_track_free(lcac_fedl_track *t);

/* The 1-based number of the column called name in header (gnuplot's
 * "using" counts from 1), or 0 when there is none. */
int lcac_fedl_track_column_number(const char *header, const char *name);

#endif
