/*
 * map_frame.h - the window and the layout of a terrain map (picture_map.h):
 * which ground it shows, how many pixels the plot takes, where the tics
 * and the scale bar fall.
 *
 * A map is drawn at one scale both ways (a foot east is as many pixels as
 * a foot north), so a long, thin track would make a sliver of a picture:
 * the window is widened on its narrow side until its sides are within
 * LCAC_MAP_MAX_ASPECT of each other, and the plot then takes up to
 * LCAC_MAP_MAX_PLOT_W_PX x LCAC_MAP_MAX_PLOT_H_PX.  Tic labels are spaced
 * so that they cannot overlap: east tics at least LCAC_MAP_EAST_TIC_PX
 * apart (a label such as "-12000" is under 60 px at the map's font),
 * north tics LCAC_MAP_NORTH_TIC_PX.
 */
#ifndef LCAC_MAP_FRAME_H
#define LCAC_MAP_FRAME_H

#include "terrain_gen.h"

#define LCAC_MAP_MAX_ASPECT 2.0
#define LCAC_MAP_MAX_PLOT_W_PX 1200
#define LCAC_MAP_MAX_PLOT_H_PX 1000
#define LCAC_MAP_EAST_TIC_PX 110
#define LCAC_MAP_NORTH_TIC_PX 60
/* Room around the plot: tic labels and axis titles left and below, the
 * title above, the height scale and the legend right. */
#define LCAC_MAP_LEFT_PX 100
#define LCAC_MAP_BOTTOM_PX 70
#define LCAC_MAP_TOP_PX 90
#define LCAC_MAP_COLORBOX_PX 110
#define LCAC_MAP_KEY_PX 360

typedef struct lcac_map_frame {
    lcac_ne_box window;          /* the ground shown, ft */
    double ft_per_px;            /* both ways */
    int plot_w_px, plot_h_px;    /* the plot area */
    int canvas_w_px, canvas_h_px;
    double east_tic_ft, north_tic_ft;
    double scale_bar_ft;         /* a round length, at most a quarter of the window's width */
} lcac_map_frame;

/* The smallest of 1, 2, 5 times a power of ten that is >= x (x > 0). */
double lcac_map_nice_up(double x);
/* The largest of 1, 2, 5 times a power of ten that is <= x (x > 0). */
double lcac_map_nice_down(double x);

/* The frame showing box with margin_ft more on every side (box may be a
 * point or a line: the margin gives it width), widened on the narrow side
 * to LCAC_MAP_MAX_ASPECT; centred on box. */
void lcac_map_frame_around(const lcac_ne_box *box, double margin_ft, lcac_map_frame *m);

#endif
