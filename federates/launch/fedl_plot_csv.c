/*
 * fedl_plot_csv.c - the plots drawn straight from the trajectory CSV's
 * columns: forces, pressures, attitude (fedl_plot_script.h).  Columns are
 * found by name in the CSV's header, so a plot names what it draws.
 */
#include "fedl_plot_script.h"

#include "fedl_plot_track.h"
#include "gnuplot_run.h"

typedef struct series {
    const char *column, *title;
} series;

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

/* Body axes, about the CG; fx..mz are the overland model's totals
 * (cushion, skirt friction, jetting, hull contact, resistance), the
 * thrust and the rudders come from the propulsion model. */
static const series force_x[] = {
    {"fx_lbf", "overland total X"},         {"thrust_fx_lbf", "propeller thrust"},
    {"jet_fx_lbf", "jetting"},              {"friction_fx_lbf", "skirt and hull friction"},
    {"drag_momentum_fx_lbf", "momentum drag"}, {"drag_profile_fx_lbf", "profile drag"},
    {"drag_skirt_fx_lbf", "skirt drag"}};
static const series force_y[] = {
    {"fy_lbf", "overland total Y"},         {"rudder_fy_lbf", "rudders"},
    {"jet_fy_lbf", "jetting"},              {"friction_fy_lbf", "skirt and hull friction"},
    {"drag_momentum_fy_lbf", "momentum drag"}, {"drag_profile_fy_lbf", "profile drag"},
    {"drag_skirt_fy_lbf", "skirt drag"}};
static const series force_z[] = {{"fz_lbf", "overland total Z (down)"},
                                 {"cushion_fz_lbf", "cushion"},
                                 {"hull_fz_lbf", "hull contact"}};
static const series moments[] = {{"mx_ftlbf", "overland roll moment"},
                                 {"my_ftlbf", "overland pitch moment"},
                                 {"mz_ftlbf", "overland yaw moment"},
                                 {"thrust_mz_ftlbf", "propeller yaw moment"}};
static const series pressures[] = {{"p_bag_psf", "bag"},
                                   {"p_fwd_psf", "forward compartment"},
                                   {"p_aft_port_psf", "aft port compartment"},
                                   {"p_aft_stbd_psf", "aft starboard compartment"}};

/* One panel: its title (NULL: the one set before), and "plot" of each
 * series the CSV has against t, the values divided by divisor. */
static void panel(FILE *gp, const lcac_fedl_plot_inputs *in, const char *title,
                  const char *ylabel, const series *s, size_t n, double divisor)
{
    const int t = lcac_fedl_track_column_number(in->header, "t_s");
    if (title)
        fprintf(gp, "set title '%s'\n", title);
    fprintf(gp, "set ylabel '%s'\nplot ", ylabel);
    int drawn = 0;
    for (size_t k = 0; k < n; k++) {
        const int c = lcac_fedl_track_column_number(in->header, s[k].column);
        if (c == 0 || t == 0)
            continue;
        char title[128];
        snprintf(title, sizeof title, "%s (%s)", s[k].title, s[k].column);
        fprintf(gp, "%s'%s' using %d:($%d/%.9g) with lines lw %s title ", drawn ? ", \\\n  " : "",
                in->csv, t, c, divisor, drawn ? "1.3" : "2.2");
        lcac_gp_quoted(gp, title);
        drawn++;
    }
    fprintf(gp, "%s\n", drawn ? "" : "NaN notitle");
}

/* The CSV: commas, its first line the names. */
static void csv_data(FILE *gp)
{
    fprintf(gp, "set datafile separator ','\nset datafile columnheaders\n");
}

static void forces(FILE *gp, const lcac_fedl_plot_inputs *in)
{
    fprintf(gp, "\n## forces.png: the force components and the moments, body axes\n");
    lcac_fedl_gp_time_plot(gp, "forces.png", 1200, 1300);
    csv_data(gp);
    lcac_fedl_gp_titled(gp, "set multiplot layout 4,1 title", "Forces (body axes, about the CG)",
                        in->run);
    panel(gp, in, "X, forward", "force, 1000 lbf", force_x, COUNT(force_x), 1000.0);
    panel(gp, in, "Y, starboard", "force, 1000 lbf", force_y, COUNT(force_y), 1000.0);
    panel(gp, in, "Z, down", "force, 1000 lbf", force_z, COUNT(force_z), 1000.0);
    panel(gp, in, "Moments", "moment, 1000 ft lbf", moments, COUNT(moments), 1000.0);
    fprintf(gp, "unset multiplot\n");
}

void lcac_fedl_plot_csv_panels(FILE *gp, const lcac_fedl_plot_inputs *in)
{
    forces(gp, in);
    fprintf(gp, "\n## pressures.png: the bag and the compartments\n");
    lcac_fedl_gp_time_plot(gp, "pressures.png", 1100, 600);
    csv_data(gp);
    lcac_fedl_gp_titled(gp, "set title", "Pressures", in->run);
    panel(gp, in, NULL, "gauge pressure, lb/ft^2", pressures, COUNT(pressures), 1.0);
    fprintf(gp, "\n## attitude.png: roll, pitch, yaw\n");
    lcac_fedl_gp_time_plot(gp, "attitude.png", 1100, 600);
    csv_data(gp);
    static const series attitude[] = {
        {"roll_rad", "roll"}, {"pitch_rad", "pitch"}, {"yaw_rad", "yaw"}};
    /* rad to deg: divide by pi/180 */
    lcac_fedl_gp_titled(gp, "set title", "Attitude", in->run);
    panel(gp, in, NULL, "angle, deg", attitude, COUNT(attitude), 3.14159265358979 / 180.0);
}
