/*
 * fedl_plot_footprints.c - the craft's footprints along the track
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
#define FOOTPRINT_TURN_DEG 20.0
/* the usual spacing, in craft lengths: apart enough to tell them apart */
#define FOOTPRINT_SPACING_LENGTHS 1.5

/* The grid's corners in outline order and the bow's middle and the GC
 * (geometry.h: k = 5 i + j, i from the bow, j from port). */
static const int outline[5] = {0, 4, 24, 20, 0};
enum { BOW_MID = 2, GC = 12 };

/* The track's length over the ground, ft. */
static double track_length_ft(const lcac_fedl_track *t)
{
    double sum = 0.0;
    for (size_t i = 1; i < t->n; i++)
        sum += hypot(t->rows[i][LCAC_TRACK_NORTH_FT] - t->rows[i - 1][LCAC_TRACK_NORTH_FT],
                     t->rows[i][LCAC_TRACK_EAST_FT] - t->rows[i - 1][LCAC_TRACK_EAST_FT]);
    return sum;
}

/* One footprint: the outline, the bow line and the label. */
static void footprint(FILE *out, FILE *labels, const double *row, const lcac_mass_props *mass)
{
    lcac_craft_state s;
    memset(&s, 0, sizeof s);
    lcac_vec3_set(s.pos_ned_ft, row[LCAC_TRACK_NORTH_FT], row[LCAC_TRACK_EAST_FT],
                  -row[LCAC_TRACK_ALT_FT]);
    lcac_state_set_euler(&s, row[LCAC_TRACK_ROLL_RAD], row[LCAC_TRACK_PITCH_RAD],
                         row[LCAC_TRACK_YAW_RAD]);
    lcac_grid_pose pose;
    lcac_grid_pose_compute(&pose, &s, mass->gc_offset_body_ft, 0.0, 0.0);
    for (int k = 0; k < 5; k++)
        fprintf(out, "%.3f %.3f\n", pose.point_ned_ft[outline[k]][1],
                pose.point_ned_ft[outline[k]][0]);
    fprintf(out, "\n%.3f %.3f\n%.3f %.3f\n\n", pose.point_ned_ft[GC][1], pose.point_ned_ft[GC][0],
            pose.point_ned_ft[BOW_MID][1], pose.point_ned_ft[BOW_MID][0]);
    /* the label off the starboard bow corner, clear of the track */
    fprintf(labels, "%.3f %.3f \"%.0f s\"\n", pose.point_ned_ft[outline[1]][1],
            pose.point_ned_ft[outline[1]][0], row[LCAC_TRACK_T_S]);
}

/* 1 when row is far enough on from last, or turned enough, for another. */
static int due(const double *row, const double *last, double spacing_ft)
{
    const double moved = hypot(row[LCAC_TRACK_NORTH_FT] - last[LCAC_TRACK_NORTH_FT],
                               row[LCAC_TRACK_EAST_FT] - last[LCAC_TRACK_EAST_FT]);
    double turned = fabs(row[LCAC_TRACK_YAW_RAD] - last[LCAC_TRACK_YAW_RAD]) * RAD_TO_DEG;
    turned = turned > 180.0 ? 360.0 - turned : turned;
    return moved >= spacing_ft || (turned >= FOOTPRINT_TURN_DEG && moved >= 0.25 * spacing_ft);
}

int lcac_fedl_footprints_write(const lcac_fedl_track *t, const lcac_mass_props *mass,
                               const char *outline_path, const char *label_path,
                               double *spacing_ft, int *count, char *err, size_t err_size)
{
    FILE *out = fopen(outline_path, "w"), *labels = fopen(label_path, "w");
    if (!out || !labels) {
        snprintf(err, err_size, "%s: %s", !out ? outline_path : label_path, strerror(errno));
        if (out)
            fclose(out);
        if (labels)
            fclose(labels);
        return -1;
    }
    /* the spacing: 1.5 craft lengths, more on a long run; a turn counts
     * too, so every footprint but the last is at least a quarter apart */
    *spacing_ft = fmax(FOOTPRINT_SPACING_LENGTHS * lcac_fedl_craft_length_ft(),
                       track_length_ft(t) / (LCAC_FEDL_MAX_FOOTPRINTS - 6));
    const double *last = t->rows[0];
    footprint(out, labels, last, mass);
    *count = 1;
    for (size_t i = 1; i + 1 < t->n && *count < LCAC_FEDL_MAX_FOOTPRINTS - 1; i++)
        if (due(t->rows[i], last, *spacing_ft)) {
            last = t->rows[i];
            footprint(out, labels, last, mass);
            ++*count;
        }
    if (t->n > 1 && due(t->rows[t->n - 1], last, 0.25 * *spacing_ft)) {
        footprint(out, labels, t->rows[t->n - 1], mass);
        ++*count;
    }
    const int bad = fclose(out) != 0;
    if ((fclose(labels) != 0) | bad) {
        snprintf(err, err_size, "%s: %s", outline_path, strerror(errno));
        return -1;
    }
    return 0;
}
