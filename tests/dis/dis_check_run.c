/*
 * dis_check_run - the PDUs a DIS gateway sent during a run, as open-dis
 * decoded them (pdus_to_rows.js), against the run's CSV (lcac-sim's rows,
 * which the federation's equal byte for byte):
 *
 *   dis_check_run CSV ROWS every|thresholds [ENTITY] [LAT LON ALT]
 *
 * Every PDU: an Entity State PDU (type 1, family 1, 144 bytes) of version
 * 7, exercise 1, entity 1.1.ENTITY (default 1, the craft id), force 1,
 * entity type 1.3.225.11.1.0.0, DRM(R,V,W), marking "LCAC ENTITY", the
 * appearance's bit 30 as the row's forces say the craft is on its cushion
 * or not (dis_pdu.h); its time stamp a tick of the CSV; its location
 * brought back to the terrain's axes within 1 cm of the row's,
 * its orientation within 1e-5 rad, its velocity within 1 mm/s.  "every":
 * one PDU per row.  "thresholds": the first row's PDU, no gap over the 5 s
 * heartbeat, and between two PDUs every row within the thresholds of the
 * last PDU's dead reckoning (1 m, 3 deg).  The origin defaults to the
 * scenario format's (scenario.h).  Prints the figures; exit 0 when all
 * hold, 1 when one does not, 2 on bad input.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dis_geodesy.h"
#include "dis_pdu.h"
#include "dis_reckon.h"
#include "lcac/scenario.h"
#include "lcac/state.h"
#include "lcac/vec3.h"

#define MAX_ROWS 20000

typedef struct csv_row {
    long long tick;
    double ned_ft[3], euler_rad[3], vel_body_fps[3];
    int on_cushion; /* from the row's hull and cushion forces (dis_pdu.h) */
} csv_row;

typedef struct pdu_row {
    long long tick;
    unsigned field[18]; /* timestamp .. dr_algorithm, in pdus_to_rows.js's order */
    lcac_dis_entity_state e;
    char marking[32];
} pdu_row;

static int failures;

static void check(int ok, const char *what, long long tick, double got, double bound)
{
    if (!ok && failures++ < 20)
        fprintf(stderr, "FAIL tick %lld: %s %.9g (bound %.9g)\n", tick, what, got, bound);
}

/* The CSV's rows: the columns by name from its header. */
static long read_csv(const char *path, csv_row *rows)
{
    enum { NCOL = 12 };
    static const char *const want[NCOL] = {"tick",     "north_ft",  "east_ft",    "alt_ft",
                                           "roll_rad", "pitch_rad", "yaw_rad",    "u_fps",
                                           "v_fps",    "w_fps",     "hull_fz_lbf", "cushion_fz_lbf"};
    FILE *f = fopen(path, "r");
    char line[8192];
    int col[NCOL];
    for (int k = 0; k < NCOL; k++)
        col[k] = -1;
    if (!f || !fgets(line, sizeof line, f)) {
        if (f)
            fclose(f);
        return -1;
    }
    int i = 0;
    for (char *t = strtok(line, ",\n"); t; t = strtok(NULL, ",\n"), i++)
        for (int k = 0; k < NCOL; k++)
            if (strcmp(t, want[k]) == 0)
                col[k] = i;
    for (int k = 0; k < NCOL; k++)
        if (col[k] < 0) {
            fclose(f);
            return -1;
        }
    long n = 0;
    while (n < MAX_ROWS && fgets(line, sizeof line, f)) {
        double v[64];
        int i = 0;
        for (char *t = strtok(line, ","); t && i < 64; t = strtok(NULL, ","))
            v[i++] = strtod(t, NULL);
        csv_row *r = &rows[n++];
        r->tick = (long long)v[col[0]];
        r->ned_ft[0] = v[col[1]], r->ned_ft[1] = v[col[2]], r->ned_ft[2] = -v[col[3]];
        for (int k = 0; k < 3; k++) {
            r->euler_rad[k] = v[col[4 + k]];
            r->vel_body_fps[k] = v[col[7 + k]];
        }
        r->on_cushion = lcac_dis_on_cushion(v[col[10]], v[col[11]]);
    }
    fclose(f);
    return n;
}

static long read_pdus(const char *path, pdu_row *p)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    long n = 0;
    double d[16];
    while (n < MAX_ROWS) {
        pdu_row *r = &p[n];
        int got = 0;
        for (int i = 0; i < 18; i++)
            got += fscanf(f, "%u", &r->field[i]);
        for (int i = 0; i < 16; i++)
            got += fscanf(f, "%lf", &d[i]);
        got += fscanf(f, "%31s", r->marking);
        if (got != 35)
            break;
        for (int k = 0; k < 3; k++) {
            r->e.location_m[k] = d[k];
            r->e.orientation_rad[k] = (float)d[3 + k];
            r->e.velocity_mps[k] = (float)d[6 + k];
            r->e.dr_accel_mps2[k] = (float)d[9 + k];
            r->e.dr_angular_rps[k] = (float)d[12 + k];
        }
        r->e.dr_algorithm = (uint8_t)r->field[17];
        r->e.appearance = (uint32_t)d[15];
        r->tick = llround(lcac_dis_timestamp_seconds(r->field[0]) * 150.0);
        n++;
    }
    fclose(f);
    return n;
}

/* The row's geocentric location, velocity and rotation. */
static void truth(lcac_geodesy *g, const csv_row *r, double loc[3], double vel[3],
                  double rot[3][3])
{
    lcac_craft_state s;
    memset(&s, 0, sizeof s);
    lcac_state_set_euler(&s, r->euler_rad[0], r->euler_rad[1], r->euler_rad[2]);
    double ecef_from_ned[3][3], v_ned[3];
    lcac_geodesy_ecef_from_ned(g, ecef_from_ned);
    lcac_geodesy_ned_to_ecef(g, r->ned_ft, loc);
    lcac_mat3_apply(v_ned, s.c_bn, r->vel_body_fps);
    lcac_mat3_apply(vel, ecef_from_ned, v_ned);
    for (int i = 0; i < 3; i++)
        vel[i] *= LCAC_DIS_M_PER_FT;
    lcac_mat3_mul(rot, ecef_from_ned, s.c_bn);
}

static void check_fields(const pdu_row *p, unsigned entity)
{
    const unsigned want[17] = {0, 7, 1, 1, 1, 144, 1, 1, entity, 1, 1, 3, 225, 11, 1, 0, 0};
    for (int i = 1; i < 17; i++)
        check(p->field[i] == want[i], "a header, id or type field", p->tick, p->field[i], want[i]);
    check(p->field[17] == 4, "dead reckoning algorithm", p->tick, p->field[17], 4);
    char marking[32];
    snprintf(marking, sizeof marking, "LCAC_%u", entity);
    check(strcmp(p->marking, marking) == 0, "marking", p->tick, 0, 0);
}

/* PDU p against its row: location, orientation, velocity. */
static void check_state(lcac_geodesy *g, const pdu_row *p, const csv_row *r, double *worst)
{
    double loc[3], vel[3], rot[3][3], ned[3], euler[3], sent_rot[3][3];
    truth(g, r, loc, vel, rot);
    const uint32_t appearance = r->on_cushion ? LCAC_DIS_APPEARANCE_ON_CUSHION : 0;
    check(p->e.appearance == appearance, "appearance (the on-cushion bit of the row's forces)",
          p->tick, p->e.appearance, appearance);
    lcac_geodesy_ecef_to_ned(g, p->e.location_m, ned);
    const double d_ft = hypot(hypot(ned[0] - r->ned_ft[0], ned[1] - r->ned_ft[1]),
                              ned[2] - r->ned_ft[2]);
    for (int k = 0; k < 3; k++)
        euler[k] = p->e.orientation_rad[k];
    lcac_dis_matrix_from_euler(euler, sent_rot);
    const double angle = lcac_dis_rotation_angle((const double(*)[3])sent_rot,
                                                 (const double(*)[3])rot);
    const double dv = hypot(hypot(p->e.velocity_mps[0] - vel[0], p->e.velocity_mps[1] - vel[1]),
                            p->e.velocity_mps[2] - vel[2]);
    check(d_ft * LCAC_DIS_M_PER_FT <= 0.01, "location (m)", p->tick, d_ft * LCAC_DIS_M_PER_FT, 0.01);
    check(angle <= 1e-5, "orientation (rad)", p->tick, angle, 1e-5);
    check(dv <= 1e-3, "velocity (m/s)", p->tick, dv, 1e-3);
    worst[0] = fmax(worst[0], d_ft * LCAC_DIS_M_PER_FT);
    worst[1] = fmax(worst[1], angle);
    worst[2] = fmax(worst[2], dv);
}

/* Between PDUs: every row within the thresholds of the last one's dead
 * reckoning, and no gap over the heartbeat. */
static void check_reckoning(lcac_geodesy *g, const pdu_row *p, long np, const csv_row *r, long nr,
                            double *worst)
{
    long k = 0;
    for (long i = 0; i < nr; i++) {
        while (k + 1 < np && p[k + 1].tick <= r[i].tick)
            k++;
        if (p[k].tick == r[i].tick || p[k].tick > r[i].tick)
            continue;
        const double dt_s = (double)(r[i].tick - p[k].tick) / 150.0;
        double loc[3], vel[3], rot[3][3], dr_loc[3], dr_rot[3][3];
        truth(g, &r[i], loc, vel, rot);
        lcac_dis_reckon(&p[k].e, dt_s, dr_loc, dr_rot);
        const double d = hypot(hypot(dr_loc[0] - loc[0], dr_loc[1] - loc[1]), dr_loc[2] - loc[2]);
        const double a = lcac_dis_rotation_angle((const double(*)[3])dr_rot,
                                                 (const double(*)[3])rot);
        check(d <= LCAC_DIS_POSITION_THRESHOLD_M, "dead-reckoned position error (m)", r[i].tick,
              d, LCAC_DIS_POSITION_THRESHOLD_M);
        check(a <= LCAC_DIS_ORIENTATION_THRESHOLD_RAD, "dead-reckoned orientation error (rad)",
              r[i].tick, a, LCAC_DIS_ORIENTATION_THRESHOLD_RAD);
        check(dt_s < LCAC_DIS_HEARTBEAT_S, "time since the last PDU (s)", r[i].tick, dt_s,
              LCAC_DIS_HEARTBEAT_S);
        worst[0] = fmax(worst[0], d);
        worst[1] = fmax(worst[1], dt_s);
    }
}

int main(int argc, char **argv)
{
    if (argc < 4 || argc > 8 || argc == 6) {
        fprintf(stderr, "usage: dis_check_run CSV ROWS every|thresholds [ENTITY] [LAT LON ALT]\n");
        return 2;
    }
    const unsigned entity = argc == 5 || argc == 8 ? (unsigned)atoi(argv[4]) : 1;
    const int at_origin = argc == 8 ? 5 : 4; /* the origin's first argument, when given */
    static csv_row rows[MAX_ROWS];
    static pdu_row pdus[MAX_ROWS];
    const long nr = read_csv(argv[1], rows), np = read_pdus(argv[2], pdus);
    const int every = strcmp(argv[3], "every") == 0;
    lcac_dis_origin o = {LCAC_ORIGIN_DEFAULT_LAT_DEG, LCAC_ORIGIN_DEFAULT_LON_DEG,
                         LCAC_ORIGIN_DEFAULT_ALT_M};
    if (argc >= 7)
        o = (lcac_dis_origin){atof(argv[at_origin]), atof(argv[at_origin + 1]),
                              atof(argv[at_origin + 2])};
    char err[256];
    lcac_geodesy *g = lcac_geodesy_new(&o, err, sizeof err);
    if (nr <= 0 || np <= 0 || !g) {
        fprintf(stderr, "dis_check_run: %ld rows, %ld PDUs%s%s\n", nr, np, g ? "" : ": ",
                g ? "" : err);
        return 2;
    }
    double worst[3] = {0, 0, 0}, dr_worst[2] = {0, 0};
    long at = 0;
    for (long k = 0; k < np; k++) {
        check_fields(&pdus[k], entity);
        while (at < nr && rows[at].tick < pdus[k].tick)
            at++;
        check(at < nr && rows[at].tick == pdus[k].tick, "a PDU's tick not in the CSV",
              pdus[k].tick, 0, 0);
        if (at < nr && rows[at].tick == pdus[k].tick)
            check_state(g, &pdus[k], &rows[at], worst);
    }
    check(pdus[0].tick == rows[0].tick, "the first PDU's tick", pdus[0].tick, 0, 0);
    if (every)
        check(np == nr, "PDUs, one per row", np, (double)np, (double)nr);
    else
        check_reckoning(g, pdus, np, rows, nr, dr_worst);
    printf("%ld PDUs for %ld rows (%s); largest: location %.3g m, orientation %.3g rad, velocity "
           "%.3g m/s; dead reckoning between PDUs %.3g m, longest gap %.3g s\n",
           np, nr, argv[3], worst[0], worst[1], worst[2], dr_worst[0], dr_worst[1]);
    lcac_geodesy_free(g);
    return failures ? 1 : 0;
}
