/*
 * fedl_plot_data.c - the derived series and the footprints of the plots
 * (fedl_plot_data.h).
 */
#include "fedl_plot_data.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lcac/geometry.h"
#include "lcac/vec3.h"

#define RAD_TO_DEG (180.0 / 3.14159265358979323846)
#define COURSE_MIN_KN 0.5    /* below it the direction of travel is noise */

/* Grid points of the hard structure's corners (geometry.h: k = 5 i + j,
 * i from the bow, j from port). */
enum { BOW_PORT = 0, BOW_STBD = 4, STERN_PORT = 20 };

double lcac_fedl_craft_length_ft(void)
{
    return lcac_grid_x_ft(BOW_PORT) - lcac_grid_x_ft(STERN_PORT);
}

double lcac_fedl_craft_beam_ft(void)
{
    return lcac_grid_y_ft(BOW_STBD) - lcac_grid_y_ft(BOW_PORT);
}

/* The craft's state (position, attitude, velocity) in one CSV row. */
static void state_of(const double *row, lcac_craft_state *s)
{
    memset(s, 0, sizeof *s);
    lcac_vec3_set(s->pos_ned_ft, row[LCAC_TRACK_NORTH_FT], row[LCAC_TRACK_EAST_FT],
                  -row[LCAC_TRACK_ALT_FT]);
    lcac_vec3_set(s->vel_body_fps, row[LCAC_TRACK_U_FPS], row[LCAC_TRACK_V_FPS],
                  row[LCAC_TRACK_W_FPS]);
    lcac_state_set_euler(s, row[LCAC_TRACK_ROLL_RAD], row[LCAC_TRACK_PITCH_RAD],
                         row[LCAC_TRACK_YAW_RAD]);
}

/* The skirt edge above the terrain at the grid points: least and mean, ft
 * (NaN off the terrain). */
static void skirt_gaps(const lcac_grid_pose *pose, const lcac_ground *g, double *least,
                       double *mean)
{
    double sum = 0.0;
    *least = INFINITY;
    for (int k = 0; k < LCAC_GRID_POINTS; k++) {
        const double gap = pose->skirt_edge_alt_ft[k] -
                           lcac_ground_alt_ft(g, pose->point_ned_ft[k][0], pose->point_ned_ft[k][1]);
        *least = fmin(*least, gap);
        sum += gap;
    }
    *mean = sum / LCAC_GRID_POINTS;
    if (!isfinite(*mean))
        *least = *mean = NAN;
}

/* The skirt's perimeter, ft: the length of its segments. */
static double skirt_perimeter_ft(void)
{
    double sum = 0.0;
    for (int k = 0; k < LCAC_SKIRT_SEGMENTS; k++)
        sum += lcac_skirt_segments()[k].length_ft;
    return sum;
}

/* A number, or "NaN" (which the script declares missing). */
static void put(FILE *f, double v, const char *sep)
{
    if (isfinite(v))
        fprintf(f, "%.6g%s", v, sep);
    else
        fprintf(f, "NaN%s", sep);
}

/* One row of track.dat; 1 when it has a course. */
static int series_row(FILE *f, const double *row, const lcac_ground *g,
                       const lcac_craft_params *craft, const lcac_mass_props *mass,
                       double perimeter_ft)
{
    lcac_craft_state s;
    state_of(row, &s);
    lcac_grid_pose pose;
    lcac_grid_pose_compute(&pose, &s, mass->gc_offset_body_ft, craft->skirt_height_ft,
                           craft->seal_lift_ft);
    const double ground = lcac_ground_alt_ft(g, row[LCAC_TRACK_NORTH_FT], row[LCAC_TRACK_EAST_FT]);
    double least, mean, v_ned[3];
    skirt_gaps(&pose, g, &least, &mean);
    lcac_mat3_apply(v_ned, s.c_bn, s.vel_body_fps);
    const double speed_kn = hypot(v_ned[0], v_ned[1]) / LCAC_FEDL_KNOT_FPS;
    const double course =
        speed_kn >= COURSE_MIN_KN ? atan2(v_ned[1], v_ned[0]) * RAD_TO_DEG : NAN;
    const double v[13] = {row[LCAC_TRACK_T_S], row[LCAC_TRACK_NORTH_FT], row[LCAC_TRACK_EAST_FT],
                          row[LCAC_TRACK_ALT_FT], ground, row[LCAC_TRACK_ALT_FT] - ground, least,
                          mean, row[LCAC_TRACK_ESCAPE_AREA_FT2] / perimeter_ft, speed_kn,
                          row[LCAC_TRACK_U_FPS] / LCAC_FEDL_KNOT_FPS,
                          row[LCAC_TRACK_YAW_RAD] * RAD_TO_DEG, course};
    for (int k = 0; k < 13; k++)
        put(f, v[k], k < 12 ? " " : "\n");
    return isfinite(course);
}

int lcac_fedl_series_write(const lcac_fedl_track *t, const lcac_ground *g,
                           const lcac_craft_params *craft, const lcac_mass_props *mass,
                           const char *path, size_t *moving_rows, char *err, size_t err_size)
{
    FILE *f = fopen(path, "w");
    if (!f) {
        snprintf(err, err_size, "%s: %s", path, strerror(errno));
        return -1;
    }
    fprintf(f, "# t_s north_ft east_ft cg_alt_ft ground_alt_ft cg_height_ft skirt_gap_min_ft "
               "skirt_gap_mean_ft escape_gap_ft speed_kn forward_speed_kn heading_deg "
               "course_deg\n");
    const double perimeter = skirt_perimeter_ft();
    *moving_rows = 0;
    for (size_t i = 0; i < t->n; i++)
        *moving_rows += (size_t)series_row(f, t->rows[i], g, craft, mass, perimeter);
    if (fclose(f) != 0) {
        snprintf(err, err_size, "%s: %s", path, strerror(errno));
        return -1;
    }
    return 0;
}
