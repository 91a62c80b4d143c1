/*
 * fedl_plot_script.c - lcac-federation's gnuplot script (fedl_plot_script.h).
 */
#include "fedl_plot_script.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "fedl_plot_data.h"
#include "fedl_plot_track.h"
#include "gnuplot_run.h"

void lcac_fedl_gp_titled(FILE *gp, const char *command, const char *what, const char *run)
{
    char title[512];
    snprintf(title, sizeof title, "%s: %s", what, run);
    fprintf(gp, "%s ", command);
    lcac_gp_quoted(gp, title);
    fputc('\n', gp);
}

/* The trajectory on the terrain map: the map's layers, then the track
 * (cyan on a black edge, to show on every ground), the footprints and
 * their times, the start and the end. */
static void trajectory(FILE *gp, const lcac_fedl_plot_inputs *in)
{
    fprintf(gp, "\n## trajectory.png: the CG's track and the footprints on the terrain\n");
    lcac_map_gp_begin(gp, &in->frame, &in->layers, &in->text, "trajectory.png");
    lcac_map_gp_layers(gp, &in->layers, in->types);
    fprintf(gp, ", \\\n  '%s' using 3:2 with lines lw 5 lc rgb 'black' notitle", in->track_dat);
    fprintf(gp, ", \\\n  '%s' using 3:2 with lines lw 2.5 lc rgb '#00e5ff' title 'CG track'",
            in->track_dat);
    fprintf(gp, ", \\\n  '%s' using 1:2 with lines lw 1.2 lc rgb 'black' title "
                "'craft %.0f x %.0f ft, every %.0f ft'",
            in->footprints_dat, lcac_fedl_craft_length_ft(), lcac_fedl_craft_beam_ft(),
            in->footprint_spacing_ft);
    fprintf(gp, ", \\\n  '%s' using 1:2:3 with labels left offset 0.5,0.5 font ',8' notitle",
            in->footprint_labels_dat);
    fprintf(gp, ", \\\n  '%s' every ::0::0 using 3:2 with points pt 7 ps 1.6 lc rgb '#00a000' "
                "title 'start'",
            in->track_dat);
    fprintf(gp, ", \\\n  '%s' using 3:2 every ::%zu::%zu with points pt 5 ps 1.6 "
                "lc rgb '#e00000' title 'end'\n",
            in->track_dat, in->rows - 1, in->rows - 1);
}

void lcac_fedl_gp_time_plot(FILE *gp, const char *png, int w, int h)
{
    fprintf(gp, "\nreset\nset terminal pngcairo size %d,%d font 'sans,10' noenhanced\n"
                "set output '%s'\nset datafile separator whitespace\n"
                "set datafile missing 'NaN'\nset grid\nset key outside right top Left reverse\n"
                "set lmargin 12; set rmargin 52\nset xlabel 't, s'\n",
            w, h, png);
}

/* The heave: the CG's altitude over the terrain; the skirt's gap. */
static void heave_gap(FILE *gp, const lcac_fedl_plot_inputs *in)
{
    const char *d = in->track_dat;
    fprintf(gp, "\n## heave_gap.png: heave (the CG's height) and the skirt's gap\n");
    lcac_fedl_gp_time_plot(gp, "heave_gap.png", 1100, 950);
    lcac_fedl_gp_titled(gp, "set multiplot layout 3,1 title", "Heave and gap", in->run);
    fprintf(gp, "set title 'Heave: the CG altitude (-down) and the terrain under the CG'\n"
                "set ylabel 'altitude, ft'\n"
                "plot '%s' using 1:4 with lines lw 2 title 'CG altitude', "
                "'' using 1:5 with lines lw 1.5 dt 2 title 'terrain under the CG'\n",
            d);
    fprintf(gp, "set title 'Heave over the terrain: the CG above the terrain under it'\n"
                "set ylabel 'height, ft'\n"
                "plot '%s' using 1:6 with lines lw 2 title 'CG height above the terrain'\n", d);
    fprintf(gp, "set title 'Gap: the skirt edge above the terrain (negative: pressed in)'\n"
                "set ylabel 'gap, ft'\n"
                "plot '%s' using 1:7 with lines lw 1.5 title 'least of the 25 grid points', "
                "'' using 1:8 with lines lw 2 title 'mean of the 25 grid points', "
                "'' using 1:9 with lines lw 1.5 title 'escape area / skirt perimeter'\n"
                "unset multiplot\n",
            d);
}

/* Speed in knots; heading and course in degrees. */
static void speed_heading(FILE *gp, const lcac_fedl_plot_inputs *in)
{
    const char *d = in->track_dat;
    fprintf(gp, "\n## speed_heading.png: speed (knots) and heading (deg)\n");
    lcac_fedl_gp_time_plot(gp, "speed_heading.png", 1100, 750);
    lcac_fedl_gp_titled(gp, "set multiplot layout 2,1 title", "Speed and heading", in->run);
    fprintf(gp, "set title 'Speed'\nset ylabel 'speed, kn'\n"
                "plot '%s' using 1:10 with lines lw 2 title 'over the ground', "
                "'' using 1:11 with lines lw 1.5 dt 2 title 'forward (body u)'\n",
            d);
    fprintf(gp, "set title 'Heading (from north, -180..180)'\nset ylabel 'angle, deg'\n"
                "plot '%s' using 1:12 with lines lw 2 title 'heading'%s\nunset multiplot\n",
            d, in->moving_rows ? ", '' using 1:13 with lines lw 1.5 dt 2 title "
                                 "'course over the ground (above 0.5 kn)'"
                               : "");
}

int lcac_fedl_plot_script_write(const char *path, const lcac_fedl_plot_inputs *in, char *err,
                                size_t err_size)
{
    FILE *gp = fopen(path, "w");
    if (!gp) {
        snprintf(err, err_size, "%s: %s", path, strerror(errno));
        return -1;
    }
    fprintf(gp, "# lcac-federation's plots of %s\n# draw them again: cd OUT && gnuplot plots.gp\n"
                "# data: %s (lcac-sim's columns) and plot-data/ (fedl_plot_data.h)\n",
            in->run, in->csv);
    trajectory(gp, in);
    heave_gap(gp, in);
    speed_heading(gp, in);
    lcac_fedl_plot_csv_panels(gp, in);
    if (fclose(gp) != 0) {
        snprintf(err, err_size, "%s: %s", path, strerror(errno));
        return -1;
    }
    return 0;
}
