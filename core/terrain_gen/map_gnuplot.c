/*
 * map_gnuplot.c - a terrain map's gnuplot settings and layers
 * (picture_map.h).
 */
#include "picture_map.h"

#include <math.h>

#include "gnuplot_run.h"
#include "picture_colour.h"

/* The height scale: dark violet (low) through magenta to orange (high),
 * hues the type colours do not use, so contours show on every ground. */
#define MAP_PALETTE "(0 '#2a0a5e', 0.5 '#c2185b', 1 '#ff9800')"

/* Where the plot sits on the canvas, as fractions of it (gnuplot's
 * "screen" coordinates): left, right, bottom, top. */
static void plot_area(const lcac_map_frame *m, double a[4])
{
    a[0] = (double)LCAC_MAP_LEFT_PX / m->canvas_w_px;
    a[1] = (double)(LCAC_MAP_LEFT_PX + m->plot_w_px) / m->canvas_w_px;
    a[2] = (double)LCAC_MAP_BOTTOM_PX / m->canvas_h_px;
    a[3] = (double)(LCAC_MAP_BOTTOM_PX + m->plot_h_px) / m->canvas_h_px;
}

/* gnuplot's contour lines of the altitude grid, into their file. */
static void gp_contours(FILE *gp, const lcac_map_layers *l)
{
    if (!(l->contour_ft > 0.0))
        return;
    const double first = ceil(l->alt_lo_ft / l->contour_ft) * l->contour_ft;
    fprintf(gp, "# altitude contours every %g ft, computed by gnuplot from the vertex grid\n"
                "set view map; set contour base; unset surface; set cntrparam linear\n"
                "set cntrparam levels incremental %.6g,%.6g,%.6g\n"
                "set table ",
            l->contour_ft, first, l->contour_ft, l->alt_hi_ft);
    lcac_gp_quoted(gp, l->contours_dat);
    fprintf(gp, "\nsplot ");
    lcac_gp_quoted(gp, l->alt_dat);
    fprintf(gp, " using 1:2:3 with lines notitle\nunset table\nunset contour; set surface\n");
}

/* The title, the window, the tics and the axis titles. */
static void gp_axes(FILE *gp, const lcac_map_frame *m, const lcac_map_text *t)
{
    const lcac_ne_box *w = &m->window;
    double a[4];
    plot_area(m, a);
    fprintf(gp, "set lmargin at screen %.6f; set rmargin at screen %.6f\n"
                "set bmargin at screen %.6f; set tmargin at screen %.6f\n",
            a[0], a[1], a[2], a[3]);
    fprintf(gp, "set xrange [%.4f:%.4f]\nset yrange [%.4f:%.4f]\n", w->west_ft, w->east_ft,
            w->south_ft, w->north_ft);
    fprintf(gp, "set xtics %g out nomirror; set ytics %g out nomirror\n"
                "set format x '%%.0f'; set format y '%%.0f'\n"
                "set grid xtics ytics front lc rgb '#404040' lw 0.5 dt 3\n"
                "set xlabel 'east, ft'; set ylabel 'north, ft'\n",
            m->east_tic_ft, m->north_tic_ft);
    fprintf(gp, "set title ");
    lcac_gp_quoted(gp, t->title);
    if (t->subtitle) {
        fprintf(gp, ".\"\\n\".");
        lcac_gp_quoted(gp, t->subtitle);
    }
    if (t->has_geodetic)
        fprintf(gp, ".\"\\ngeodetic origin (north 0, east 0, altitude 0): %.6f %s, %.6f %s, "
                    "%.1f m (WGS84)\"\n",
                fabs(t->origin_lat_deg), t->origin_lat_deg < 0.0 ? "S" : "N",
                fabs(t->origin_lon_deg), t->origin_lon_deg < 0.0 ? "W" : "E", t->origin_alt_m);
    else
        fprintf(gp, ".\"\\nno geodetic origin in the database: north and east ft only\"\n");
}

/* The height scale beside the plot, the legend beside it. */
static void gp_scale_and_key(FILE *gp, const lcac_map_frame *m, const lcac_map_layers *l)
{
    double a[4];
    plot_area(m, a);
    const double box_x = a[1] + 20.0 / m->canvas_w_px;
    const double key_x = (double)(LCAC_MAP_LEFT_PX + m->plot_w_px + LCAC_MAP_COLORBOX_PX) /
                         m->canvas_w_px;
    fprintf(gp, "set key at screen %.6f, screen %.6f left top Left reverse samplen 2 "
                "spacing 1.2 box opaque width 1\n",
            key_x, a[3]);
    if (!(l->contour_ft > 0.0)) {
        fprintf(gp, "unset colorbox\n");
        return;
    }
    fprintf(gp, "set palette defined %s\nset cbrange [%.4f:%.4f]\nset cbtics %g\n"
                "set cblabel 'terrain altitude, ft (contour every %g ft)'\n"
                "set colorbox vertical user origin screen %.6f, screen %.6f "
                "size screen %.6f, screen %.6f\n",
            MAP_PALETTE, l->alt_lo_ft, l->alt_hi_ft,
            lcac_map_nice_up((l->alt_hi_ft - l->alt_lo_ft) / 8.0), l->contour_ft, box_x, a[2],
            18.0 / m->canvas_w_px, a[3] - a[2]);
}

/* A scale bar in the lower left, on a white patch; a north arrow in the
 * upper right. */
static void gp_scale_bar_and_north(FILE *gp, const lcac_map_frame *m)
{
    const lcac_ne_box *w = &m->window;
    const double px = m->ft_per_px, x0 = w->west_ft + 20.0 * px, y0 = w->south_ft + 22.0 * px;
    const double len = m->scale_bar_ft;
    fprintf(gp, "# scale bar %g ft\n"
                "set object 1 rectangle from first %.4f, first %.4f to first %.4f, first %.4f "
                "front fc rgb 'white' fillstyle solid 0.85 noborder\n"
                "set arrow 1 from first %.4f, first %.4f to first %.4f, first %.4f nohead lw 4 "
                "lc rgb 'black' front\n"
                "set label 1 '%g ft' at first %.4f, first %.4f center front\n",
            len, x0 - 10.0 * px, y0 - 12.0 * px, x0 + len + 10.0 * px, y0 + 30.0 * px, x0, y0,
            x0 + len, y0, len, x0 + 0.5 * len, y0 + 16.0 * px);
    fprintf(gp, "# north arrow: north is up\n"
                "set object 2 rectangle at screen %.6f, screen %.6f size screen %.6f, "
                "screen %.6f front fc rgb 'white' fillstyle solid 0.85 noborder\n"
                "set arrow 2 from screen %.6f, screen %.6f rto screen 0, screen %.6f head "
                "filled size screen 0.012, 25 lw 3 lc rgb 'black' front\n"
                "set label 2 'N' at screen %.6f, screen %.6f center front font ',14'\n",
            (LCAC_MAP_LEFT_PX + m->plot_w_px - 25.0) / m->canvas_w_px,
            (LCAC_MAP_BOTTOM_PX + m->plot_h_px - 45.0) / m->canvas_h_px, 40.0 / m->canvas_w_px,
            80.0 / m->canvas_h_px, (LCAC_MAP_LEFT_PX + m->plot_w_px - 25.0) / m->canvas_w_px,
            (LCAC_MAP_BOTTOM_PX + m->plot_h_px - 80.0) / m->canvas_h_px,
            50.0 / m->canvas_h_px, (LCAC_MAP_LEFT_PX + m->plot_w_px - 25.0) / m->canvas_w_px,
            (LCAC_MAP_BOTTOM_PX + m->plot_h_px - 17.0) / m->canvas_h_px);
}

void lcac_map_gp_begin(FILE *gp, const lcac_map_frame *m, const lcac_map_layers *l,
                       const lcac_map_text *t, const char *png_out)
{
    const lcac_ne_box *w = &m->window;
    fprintf(gp, "# map: window north %.3f..%.3f east %.3f..%.3f ft, plot area %d x %d px, "
                "%.6f ft per px both ways\n",
            w->south_ft, w->north_ft, w->west_ft, w->east_ft, m->plot_w_px, m->plot_h_px,
            m->ft_per_px);
    fprintf(gp, "set terminal pngcairo size %d,%d font 'sans,10' noenhanced\nset output ",
            m->canvas_w_px, m->canvas_h_px);
    lcac_gp_quoted(gp, png_out);
    fprintf(gp, "\nset datafile separator whitespace\n");
    gp_contours(gp, l);
    gp_axes(gp, m, t);
    gp_scale_and_key(gp, m, l);
    gp_scale_bar_and_north(gp, m);
    if (!(l->contour_ft > 0.0) && isfinite(l->alt_lo_ft))
        fprintf(gp, "set label 3 'level ground at %.2f ft' at graph 0.5, graph 0.03 center "
                    "front\n",
                l->alt_lo_ft);
}

/* A legend entry of a filled box, colour c. */
static void key_box(FILE *gp, lcac_rgb c, const char *title)
{
    fprintf(gp, ", \\\n  keyentry with boxes fillstyle solid 1.0 border lc rgb 'black' "
                "fc rgb '#%02x%02x%02x' title ",
            (unsigned)c.r, (unsigned)c.g, (unsigned)c.b);
    lcac_gp_quoted(gp, title);
}

void lcac_map_gp_layers(FILE *gp, const lcac_map_layers *l, const lcac_terrain_types *types)
{
    fprintf(gp, "plot ");
    if (l->raster_png[0]) {
        const double f = l->raster_ft_per_px;
        lcac_gp_quoted(gp, l->raster_png);
        /* the origin is the centre of the south-west pixel */
        fprintf(gp, " binary filetype=png dx=%.6f dy=%.6f origin=(%.4f,%.4f) with rgbimage "
                    "notitle",
                f, f, l->raster_box.west_ft + 0.5 * f, l->raster_box.south_ft + 0.5 * f);
    } else {
        fprintf(gp, "NaN notitle");
    }
    if (l->contour_ft > 0.0) {
        fprintf(gp, ", \\\n  ");
        lcac_gp_quoted(gp, l->contours_dat);
        fprintf(gp, " using 1:2:3 with lines lc palette lw 1.3 title 'altitude contour'");
    }
    if (l->n_features > 0) {
        fprintf(gp, ", \\\n  ");
        lcac_gp_quoted(gp, l->features_dat);
        fprintf(gp, " using 1:2:3 with circles fillstyle transparent solid 0.45 border "
                    "lc rgb '#d01010' title 'special feature (cylinder)'");
    }
    if (l->n_collisions > 0) {
        fprintf(gp, ", \\\n  ");
        lcac_gp_quoted(gp, l->collisions_dat);
        fprintf(gp, " using 1:2:3 with circles fillstyle transparent solid 0.35 border "
                    "lc rgb '#1a1a1a' title 'collision volume (tree, building)'");
    }
    for (int k = 0; k < types->n_types && k < LCAC_MAX_TERRAIN_TYPES; k++) {
        if (!l->type_shown[k])
            continue;
        char title[LCAC_NAME_LEN + 48];
        snprintf(title, sizeof title, "%s (friction %.2f)", types->types[k].name,
                 types->types[k].friction_coef);
        key_box(gp, lcac_picture_type_colour(types, k), title);
    }
}
