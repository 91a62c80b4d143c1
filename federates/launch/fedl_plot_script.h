/*
 * fedl_plot_script.h - lcac-federation's gnuplot script, OUT/plots.gp:
 * every plot of a run, each titled with the run (scenario, mode, date).
 *
 *   trajectory.png     the CG's track and the craft's footprints on the
 *                      terrain map (core/terrain_gen/picture_map.h)
 *   heave_gap.png      the CG's altitude and the terrain under it; the CG
 *                      above that terrain; the skirt's gap
 *   speed_heading.png  speed over the ground and forward, knots; heading
 *                      and course, deg
 *   forces.png         the body-axis forces, X, Y, Z, and the moments
 *   pressures.png      the bag's and the three compartments' pressures
 *   attitude.png       roll, pitch, yaw
 *
 * It reads the trajectory CSV and OUT/plot-data/ (fedl_plot_data.h, and
 * the map's files): "cd OUT && gnuplot plots.gp" draws them again.
 */
#ifndef LCAC_FEDL_PLOT_SCRIPT_H
#define LCAC_FEDL_PLOT_SCRIPT_H

#include <stddef.h>
#include <stdio.h>

#include "picture_map.h"

/* What the script draws from. */
typedef struct lcac_fedl_plot_inputs {
    char run[256];       /* "scenario NAME, MODE, YYYY-MM-DD HH:MM:SS UTC" */
    const char *csv;     /* the trajectory CSV, relative to OUT */
    const char *header;  /* its first line */
    size_t rows;         /* its rows (at least 1) */
    size_t moving_rows;  /* of them, those with a course over the ground */
    const char *track_dat, *footprints_dat, *footprint_labels_dat; /* relative to OUT */
    const char *database; /* what the ground is, for the map's subtitle */
    lcac_map_frame frame;
    lcac_map_layers layers;
    lcac_map_text text;
    const lcac_terrain_types *types;
    double footprint_spacing_ft;
    int footprints;
} lcac_fedl_plot_inputs;

/* The forces, the pressures and the attitude from the CSV's columns
 * (fedl_plot_csv.c), to gp. */
void lcac_fedl_plot_csv_panels(FILE *gp, const lcac_fedl_plot_inputs *in);

/* The parts every plot shares: "COMMAND 'WHAT: RUN'" (every plot names
 * its run), and a fresh start for a plot over time at w x h px. */
void lcac_fedl_gp_titled(FILE *gp, const char *command, const char *what, const char *run);
void lcac_fedl_gp_time_plot(FILE *gp, const char *png, int w, int h);

/* The script at path.  0, or -1 with err. */
int lcac_fedl_plot_script_write(const char *path, const lcac_fedl_plot_inputs *in, char *err,
                                size_t err_size);

#endif
