/*
 * entity_check - the EntityState samples a reader took (a CSV of rows
 * "craft_id,tick,time_s,x_m,y_m,z_m,lat_deg,lon_deg,h_m,heading_rad,
 * on_cushion,appearance,site,application,entity,force,K.D.C.C.S.S.E,drm,
 * marking", as entity_reader and lcac-fastdds-entity-reader write them)
 * against the run's trajectory CSV, lcac-sim's rows:
 *
 *   entity_check ROWS.csv CRAFT_COUNT RUN_DIR [LAT LON ALT]
 *
 * RUN_DIR/trajectory.csv for one craft, trajectory-craft-ID.csv for more.
 * Every sample: a tick of its craft's CSV, time_s its tick / 150; the
 * geocentric position brought back to the terrain's axes (PROJ,
 * dis_geodesy.h) within 1 cm of the row's CG; the geodetic position that
 * of the row's CG within 1e-7 deg and 1 cm; the heading the row's yaw
 * within 1e-9 rad; on_cushion and the appearance's bit as the row's hull
 * and cushion forces say (entity_state.h); the DIS gateway's identity,
 * "LCAC ID".  The origin defaults to the scenario format's.  Prints the
 * figures; exit 0 when all hold, 1 when one does not, 2 on bad input.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "entity_state.h"
#include "lcac/scenario.h"

#define MAX_FRAMES 200000
#define MAX_CRAFT 64
#define POSITION_TOL_M 0.01
#define ANGLE_TOL_DEG 1e-7
#define HEADING_TOL_RAD 1e-9

/* The columns of a trajectory row the check needs. */
enum { C_TICK, C_NORTH, C_EAST, C_ALT, C_YAW, C_CUSHION_FZ, C_HULL_FZ, N_COLS };
static const char *const COLUMN_NAMES[N_COLS] = {"tick",    "north_ft",       "east_ft",
                                                 "alt_ft",  "yaw_rad",        "cushion_fz_lbf",
                                                 "hull_fz_lbf"};

typedef struct frame_row {
    int present;
    double v[N_COLS];
} frame_row;

static int failures;

static void fail_at(int craft, long long tick, const char *what, double got, double bound)
{
    if (failures++ < 20)
        fprintf(stderr, "FAIL craft %d tick %lld: %s %.9g (bound %.9g)\n", craft, tick, what, got,
                bound);
}

/* The CSV's rows, indexed by frame (tick / 5); 0, or -1. */
static int read_trajectory(const char *path, frame_row *rows)
{
    FILE *f = fopen(path, "r");
    char line[16384];
    int col[N_COLS];
    if (!f || !fgets(line, sizeof line, f)) {
        if (f)
            fclose(f);
        return -1;
    }
    for (int k = 0; k < N_COLS; k++)
        col[k] = -1;
    int i = 0;
    for (char *t = strtok(line, ",\n"); t; t = strtok(NULL, ",\n"), i++)
        for (int k = 0; k < N_COLS; k++)
            if (strcmp(t, COLUMN_NAMES[k]) == 0)
                col[k] = i;
    for (int k = 0; k < N_COLS; k++)
        if (col[k] < 0) {
            fclose(f);
            return -1;
        }
    while (fgets(line, sizeof line, f)) {
        double v[128];
        int n = 0;
        for (char *t = strtok(line, ",\n"); t && n < 128; t = strtok(NULL, ",\n"))
            v[n++] = atof(t);
        const long long frame = (long long)v[col[C_TICK]] / 5;
        if (frame < 0 || frame >= MAX_FRAMES)
            continue;
        rows[frame].present = 1;
        for (int k = 0; k < N_COLS; k++)
            rows[frame].v[k] = v[col[k]];
    }
    fclose(f);
    return 0;
}

typedef struct sample {
    int craft, on_cushion, appearance, site, application, entity, force, drm;
    long long tick;
    double time_s, ecef_m[3], lat_deg, lon_deg, h_m, heading_rad;
    char type[40], marking[40];
} sample;

static int parse_sample(const char *line, sample *s)
{
    int used = 0;
    const int n = sscanf(line,
                         "%d,%lld,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%d,%d,%d,%d,%d,%d,%39[^,],%d,"
                         "%39[^\n]%n",
                         &s->craft, &s->tick, &s->time_s, &s->ecef_m[0], &s->ecef_m[1],
                         &s->ecef_m[2], &s->lat_deg, &s->lon_deg, &s->h_m, &s->heading_rad,
                         &s->on_cushion, &s->appearance, &s->site, &s->application, &s->entity,
                         &s->force, s->type, &s->drm, s->marking, &used);
    return n == 19 ? 0 : -1;
}

/* The identity and the flags, as the gateway and the row say. */
static void check_identity(const sample *s, const frame_row *r)
{
    char marking[40];
    snprintf(marking, sizeof marking, "LCAC %d", s->craft);
    if (s->site != 1 || s->application != 1 || s->entity != s->craft || s->force != 1 ||
        strcmp(s->type, "1.3.225.11.1.0.0") != 0 || s->drm != 4 || strcmp(s->marking, marking))
        fail_at(s->craft, s->tick, "identity (site, application, entity, force, type, DRM, "
                "marking) not the gateway's", 0, 0);
    const int on = lcac_dis_on_cushion(r->v[C_HULL_FZ], r->v[C_CUSHION_FZ]);
    if (s->on_cushion != on || s->appearance != (on ? (int)LCAC_DIS_APPEARANCE_ON_CUSHION : 0))
        fail_at(s->craft, s->tick, "on_cushion / appearance against the row's forces",
                s->on_cushion, on);
    if (fabs(s->time_s - (double)s->tick / 150.0) > 1e-12)
        fail_at(s->craft, s->tick, "time_s", s->time_s, (double)s->tick / 150.0);
}

/* The position against the row's CG; the largest error so far in *max_m. */
static void check_position(lcac_geodesy *g, const sample *s, const frame_row *r, double *max_m)
{
    const double row_ned_ft[3] = {r->v[C_NORTH], r->v[C_EAST], -r->v[C_ALT]};
    double back_ft[3], lat_deg, lon_deg, h_m;
    if (lcac_geodesy_ecef_to_ned(g, s->ecef_m, back_ft) != 0 ||
        lcac_geodesy_ned_to_geodetic(g, row_ned_ft, &lat_deg, &lon_deg, &h_m) != 0) {
        fail_at(s->craft, s->tick, "PROJ failed", 0, 0);
        return;
    }
    double d2 = 0.0;
    for (int i = 0; i < 3; i++)
        d2 += pow((back_ft[i] - row_ned_ft[i]) * LCAC_DIS_M_PER_FT, 2);
    const double d_m = sqrt(d2);
    *max_m = d_m > *max_m ? d_m : *max_m;
    if (!(d_m <= POSITION_TOL_M))
        fail_at(s->craft, s->tick, "geocentric position from the row's, m", d_m, POSITION_TOL_M);
    if (!(fabs(s->lat_deg - lat_deg) <= ANGLE_TOL_DEG && fabs(s->lon_deg - lon_deg) <= ANGLE_TOL_DEG))
        fail_at(s->craft, s->tick, "latitude/longitude from the row's, deg",
                fmax(fabs(s->lat_deg - lat_deg), fabs(s->lon_deg - lon_deg)), ANGLE_TOL_DEG);
    if (!(fabs(s->h_m - h_m) <= POSITION_TOL_M))
        fail_at(s->craft, s->tick, "height from the row's, m", fabs(s->h_m - h_m), POSITION_TOL_M);
    if (!(fabs(s->heading_rad - r->v[C_YAW]) <= HEADING_TOL_RAD))
        fail_at(s->craft, s->tick, "heading from the row's yaw, rad",
                fabs(s->heading_rad - r->v[C_YAW]), HEADING_TOL_RAD);
}

static frame_row *load_runs(const char *dir, int ncraft)
{
    frame_row *rows = calloc((size_t)ncraft * MAX_FRAMES, sizeof *rows);
    char path[4096];
    for (int k = 1; rows && k <= ncraft; k++) {
        if (ncraft == 1)
            snprintf(path, sizeof path, "%s/trajectory.csv", dir);
        else
            snprintf(path, sizeof path, "%s/trajectory-craft-%d.csv", dir, k);
        if (read_trajectory(path, rows + (size_t)(k - 1) * MAX_FRAMES) != 0) {
            fprintf(stderr, "entity_check: cannot read %s\n", path);
            free(rows);
            return NULL;
        }
    }
    return rows;
}

int main(int argc, char **argv)
{
    if (argc != 4 && argc != 7) {
        fprintf(stderr, "usage: entity_check ROWS.csv CRAFT_COUNT RUN_DIR [LAT LON ALT]\n");
        return 2;
    }
    const int ncraft = atoi(argv[2]);
    lcac_dis_origin o = {LCAC_ORIGIN_DEFAULT_LAT_DEG, LCAC_ORIGIN_DEFAULT_LON_DEG,
                         LCAC_ORIGIN_DEFAULT_ALT_M};
    if (argc == 7)
        o = (lcac_dis_origin){atof(argv[4]), atof(argv[5]), atof(argv[6])};
    char err[256];
    lcac_geodesy *g = lcac_geodesy_new(&o, err, sizeof err);
    FILE *in = fopen(argv[1], "r");
    frame_row *rows = ncraft >= 1 && ncraft <= MAX_CRAFT ? load_runs(argv[3], ncraft) : NULL;
    if (!g || !in || !rows) {
        fprintf(stderr, "entity_check: %s\n", !g ? err : !in ? "cannot read the samples" : "runs");
        return 2;
    }
    char line[1024];
    long checked = 0;
    double max_m = 0.0;
    while (fgets(line, sizeof line, in)) {
        sample s;
        if (parse_sample(line, &s) != 0 || s.craft < 1 || s.craft > ncraft || s.tick < 0 ||
            s.tick % 5 != 0 || s.tick / 5 >= MAX_FRAMES ||
            !rows[(size_t)(s.craft - 1) * MAX_FRAMES + (size_t)(s.tick / 5)].present) {
            fail_at(0, 0, "a sample of no craft's row", 0, 0);
            fprintf(stderr, "  %s", line);
            continue;
        }
        const frame_row *r = &rows[(size_t)(s.craft - 1) * MAX_FRAMES + (size_t)(s.tick / 5)];
        check_identity(&s, r);
        check_position(g, &s, r, &max_m);
        checked++;
    }
    printf("%ld samples checked against the run's rows, largest position error %.3g m, "
           "%d failures\n", checked, max_m, failures);
    fclose(in);
    free(rows);
    lcac_geodesy_free(g);
    return failures == 0 && checked > 0 ? 0 : 1;
}
