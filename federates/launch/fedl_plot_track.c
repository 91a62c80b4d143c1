/*
 * fedl_plot_track.c - reading the trajectory CSV for the plots
 * (fedl_plot_track.h).
 */
#include "fedl_plot_track.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The CSV's names of enum lcac_fedl_track_column, in its order. */
static const char *const needed[LCAC_TRACK_COLUMNS] = {
    "t_s",     "north_ft", "east_ft", "alt_ft", "roll_rad",       "pitch_rad",
    "yaw_rad", "u_fps",    "v_fps",   "w_fps",  "escape_area_ft2"};

int lcac_fedl_track_column_number(const char *header, const char *name)
{
    const size_t len = strlen(name);
    int number = 1;
    /* each step passes one field, so the loop ends with the header */
    for (const char *p = header; *p; number++) {
        const size_t field = strcspn(p, ",\r\n");
        if (field == len && strncmp(p, name, len) == 0)
            return number;
        p += field;
        if (*p != ',')
            break;
        p++;
    }
    return 0;
}

/* One line's numbers into values (by column number); 0, or -1 when the
 * line has fewer than max_column fields. */
static int parse_row(char *line, const int *column, double *row, int max_column)
{
    double field[512];
    char *p = line;
    int n = 0;
    while (n < max_column && n < 512 && *p) {
        field[n++] = strtod(p, &p);
        p += strcspn(p, ",\n");
        if (*p == ',')
            p++;
        else
            break;
    }
    if (n < max_column)
        return -1;
    for (int k = 0; k < LCAC_TRACK_COLUMNS; k++)
        row[k] = field[column[k] - 1];
    return 0;
}

/* Room for one more row. */
static int grow(lcac_fedl_track *t, size_t *capacity)
{
    if (t->n < *capacity)
        return 0;
    const size_t more = *capacity ? 2 * *capacity : 4096;
    void *p = realloc(t->rows, more * sizeof *t->rows);
    if (!p)
        return -1;
    t->rows = p;
    *capacity = more;
    return 0;
}

/* The header's columns; -1 with err naming the first one missing. */
static int find_columns(const char *path, const char *header, int *column, int *max_column,
                        char *err, size_t err_size)
{
    *max_column = 0;
    for (int k = 0; k < LCAC_TRACK_COLUMNS; k++) {
        column[k] = lcac_fedl_track_column_number(header, needed[k]);
        if (column[k] == 0) {
            snprintf(err, err_size, "%s: no column %s", path, needed[k]);
            return -1;
        }
        *max_column = column[k] > *max_column ? column[k] : *max_column;
    }
    return 0;
}

int lcac_fedl_track_read(const char *path, lcac_fedl_track *t, char *err, size_t err_size)
{
    memset(t, 0, sizeof *t);
    FILE *f = fopen(path, "r");
    if (!f) {
        snprintf(err, err_size, "%s: %s", path, strerror(errno));
        return -1;
    }
    int column[LCAC_TRACK_COLUMNS], max_column;
    char line[16384];
    size_t capacity = 0;
    int rc = fgets(t->header, sizeof t->header, f) ? 0 : -1;
    if (rc != 0)
        snprintf(err, err_size, "%s: empty", path);
    else
        rc = find_columns(path, t->header, column, &max_column, err, err_size);
    t->box = (lcac_ne_box){INFINITY, -INFINITY, INFINITY, -INFINITY};
    while (rc == 0 && fgets(line, sizeof line, f)) {
        if ((rc = grow(t, &capacity)) != 0)
            snprintf(err, err_size, "%s: out of memory", path);
        else if (parse_row(line, column, t->rows[t->n], max_column) == 0) {
            const double *r = t->rows[t->n++];
            t->box.south_ft = fmin(t->box.south_ft, r[LCAC_TRACK_NORTH_FT]);
            t->box.north_ft = fmax(t->box.north_ft, r[LCAC_TRACK_NORTH_FT]);
            t->box.west_ft = fmin(t->box.west_ft, r[LCAC_TRACK_EAST_FT]);
            t->box.east_ft = fmax(t->box.east_ft, r[LCAC_TRACK_EAST_FT]);
        }
    }
    fclose(f);
    if (rc == 0 && t->n == 0) {
        snprintf(err, err_size, "%s: no row", path);
        rc = -1;
    }
    if (rc != 0)
        lcac_fedl_track_free(t);
    return rc;
}

void lcac_fedl_track_free(lcac_fedl_track *t)
{
    free(t->rows);
    t->rows = NULL;
    t->n = 0;
}
