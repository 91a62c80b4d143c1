/*
 * pressure_reference.c - the reference solution of the cushion and bag
 * equations: the four continuity equations of flows.c as one stiff ODE
 * system, integrated continuously over the frame by SUNDIALS CVODE: a
 * simultaneous solution, the reference that measures how close the
 * real-time scheme is.
 *
 * The continuity equation of a volume V at gauge pressure P, adiabatic
 * perfect gas (mass rho V, rho ~ (P_atm + P)^(1/gamma)), is
 *     Q_in - Q_out = dV/dt + V / (gamma (P_atm + P)) dP/dt
 * which is the paper's equation with Q_C the last term and dV/dt the
 * pumping, Q_CP + Q_TP.  Solved for the rates:
 *     cushion c:  dP_c/dt = -gamma (P_atm + P_c) / V_c(t)
 *                           (Q_AE,c + sum_m Q_c-m + Q_CP,c + Q_TP,c - Q_I,c)
 *     bag:        dP_B/dt = -gamma (P_atm + P_B) / V_B (sum_c Q_I,c - Q_F)
 * with the orifice flows and the fan line of flows.c (the same smoothed
 * square root, the same fan clamp at zero flow).  The real-time scheme is
 * one backward Euler step of exactly this system with V held at the
 * frame's value; here CVODE's BDF (orders 1-5, Newton with the analytic
 * 4 x 4 Jacobian, dense LU) integrates it to rtol 1e-10 over the frame.
 *
 * Frame inputs, as the real-time scheme gets them: escape, seal and feed
 * areas of the frame's geometry (held over the frame), Q_CP from the
 * state's rates, Q_TP from the terrain's backward difference, the fan
 * line.  The volumes move with the pumping: V_c(t) = V_c,frame - (dt - t)
 * (Q_CP,c + Q_TP,c), never below the floor of volume.c, so that the
 * compressibility sees the volume the pumping makes.  It is stiff: the
 * seals between cushions have time constants near 1 ms at equal pressures
 * against cushion time constants of tenths of seconds.
 *
 * The CVODE memory is made once (lcac_pressure_reference_new); each frame
 * re-initialises it at t = 0 with the previous pressures and integrates to
 * a stop time at dt, so a frame's result depends only on its inputs, and
 * the step allocates nothing.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "lcac/solver.h"
#include "stages.h"
#include "cvode_shared.h"

/* Tolerances: relative 1e-10; absolute 1e-8 lb/ft^2, which only governs
 * near zero gauge pressure (liftoff, fans stopped). */
#define REF_RELTOL 1e-10
#define REF_ABSTOL_PSF 1e-8
/* Internal steps in one frame: a runaway fails the frame, never stalls it. */
#define REF_MAX_STEPS 20000L

enum { N_P = 4, BAG = 3 };

/* The frame's coefficients; CVODE's user data. */
typedef struct ref_frame {
    double escape_k[3], feed_k[3], seal_k[3]; /* Cd A sqrt(2/rho), ft^3/s per sqrt(lb/ft^2) */
    int seal_from[3], seal_to[3];
    double q_pump_cfs[3];                     /* Q_CP + Q_TP = dV/dt */
    double v_end_ft3[3], v_floor_ft3[3], v_bag_ft3;
    double dt_s, gamma, p_atm_psf;
    double fan_q_cfs, fan_slope, fan_pref_psf;
} ref_frame;

struct lcac_pressure_reference {
    SUNContext ctx;
    N_Vector y;
    SUNMatrix jac;
    SUNLinearSolver ls;
    void *cvode;
    ref_frame frame;
};

double lcac_frame_volume_ft3(const lcac_craft_params *p, const lcac_cushion_geometry *g, int c,
                             double q_pump_cfs, double before_end_s)
{
    const double floor = lcac_compartments()[c].area_ft2 * p->min_depth_ft;
    const double v = g->volume_ft3[c] - before_end_s * q_pump_cfs;
    return v > floor ? v : floor;
}

static double frame_volume(const ref_frame *f, int v, double t_s)
{
    if (v == BAG)
        return f->v_bag_ft3;
    const double x = f->v_end_ft3[v] - (f->dt_s - t_s) * f->q_pump_cfs[v];
    return x > f->v_floor_ft3[v] ? x : f->v_floor_ft3[v];
}

/* An orifice from volume a to b (b < 0: the atmosphere) carrying k root(dp):
 * its flow out of a (into b) added to r, its slopes to dr. */
static void orifice(double r[N_P], double dr[N_P][N_P], const double x[N_P], int a, int b,
                    double k)
{
    double d;
    const double q = k * lcac_orifice_root(b >= 0 ? x[a] - x[b] : x[a], &d);
    r[a] += q;
    dr[a][a] += k * d;
    if (b >= 0) {
        r[b] -= q;
        dr[a][b] -= k * d;
        dr[b][b] += k * d;
        dr[b][a] -= k * d;
    }
}

/* Net outflow of each volume (ft^3/s, pumping included) and its slopes. */
static void net_outflow(const ref_frame *f, const double x[N_P], double r[N_P],
                        double dr[N_P][N_P])
{
    memset(r, 0, N_P * sizeof *r);
    memset(dr, 0, N_P * N_P * sizeof(double));
    for (int c = 0; c < 3; c++) {
        r[c] += f->q_pump_cfs[c];
        orifice(r, dr, x, c, -1, f->escape_k[c]);
        orifice(r, dr, x, c, BAG, f->feed_k[c]);
        orifice(r, dr, x, f->seal_from[c], f->seal_to[c], f->seal_k[c]);
    }
    const double fan = f->fan_q_cfs + f->fan_slope * (x[BAG] - f->fan_pref_psf);
    if (fan > 0.0) {
        r[BAG] -= fan;
        dr[BAG][BAG] -= f->fan_slope;
    }
}

static int ref_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *user_data)
{
    const ref_frame *f = user_data;
    const double *x = N_VGetArrayPointer(y);
    double *xd = N_VGetArrayPointer(ydot), r[N_P], dr[N_P][N_P];
    net_outflow(f, x, r, dr);
    for (int v = 0; v < N_P; v++)
        xd[v] = -f->gamma * (f->p_atm_psf + x[v]) / frame_volume(f, v, t) * r[v];
    return 0;
}

/* d(rate_v)/dP_w = -gamma / V_v (delta_vw r_v + (P_atm + P_v) dr_v/dP_w) */
static int ref_jac(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix jac, void *user_data,
                   N_Vector tmp1, N_Vector tmp2, N_Vector tmp3)
{
    (void)fy;
    (void)tmp1;
    (void)tmp2;
    (void)tmp3;
    const ref_frame *f = user_data;
    const double *x = N_VGetArrayPointer(y);
    double r[N_P], dr[N_P][N_P];
    net_outflow(f, x, r, dr);
    for (int v = 0; v < N_P; v++) {
        const double g = -f->gamma / frame_volume(f, v, t);
        for (int w = 0; w < N_P; w++)
            SM_ELEMENT_D(jac, v, w) = g * ((v == w ? r[v] : 0.0) + (f->p_atm_psf + x[v]) * dr[v][w]);
    }
    return 0;
}

static int ref_cvode_setup(lcac_pressure_reference *r)
{
    r->cvode = CVodeCreate(CV_BDF, r->ctx);
    if (r->cvode == NULL)
        return -1;
    if (CVodeSetErrHandlerFn(r->cvode, lcac_cvode_silent_errors, NULL) != CV_SUCCESS ||
        CVodeInit(r->cvode, ref_rhs, 0.0, r->y) != CV_SUCCESS ||
        CVodeSStolerances(r->cvode, REF_RELTOL, REF_ABSTOL_PSF) != CV_SUCCESS)
        return -1;
    r->jac = SUNDenseMatrix(N_P, N_P, r->ctx);
    if (r->jac == NULL)
        return -1;
    r->ls = SUNLinSol_Dense(r->y, r->jac, r->ctx);
    if (r->ls == NULL)
        return -1;
    if (CVodeSetLinearSolver(r->cvode, r->ls, r->jac) != CV_SUCCESS ||
        CVodeSetJacFn(r->cvode, ref_jac) != CV_SUCCESS ||
        CVodeSetUserData(r->cvode, &r->frame) != CV_SUCCESS ||
        CVodeSetMaxNumSteps(r->cvode, REF_MAX_STEPS) != CV_SUCCESS)
        return -1;
    return 0;
}

/* Everything the frames need, allocated here; NULL on failure, no leak. */
lcac_pressure_reference *lcac_pressure_reference_new(void)
{
    lcac_pressure_reference *r = calloc(1, sizeof *r);
    if (r == NULL)
        return NULL;
    if (SUNContext_Create(NULL, &r->ctx) != 0)
        goto fail;
    r->y = N_VNew_Serial(N_P, r->ctx);
    if (r->y == NULL)
        goto fail;
    N_VConst(0.0, r->y);
    if (ref_cvode_setup(r) != 0)
        goto fail;
    return r;
fail:
    lcac_pressure_reference_free(r);
    return NULL;
}

void lcac_pressure_reference_free(lcac_pressure_reference *r)
{
    if (r == NULL)
        return;
    lcac_cvode_release(&(lcac_cvode_objects){.cvode = &r->cvode, .ls = &r->ls, .jac = &r->jac,
                                             .vectors = {&r->y, NULL}, .ctx = &r->ctx});
    free(r);
}

static void frame_build(const lcac_craft_params *p, const lcac_cushion_input *in,
                        const lcac_cushion_geometry *g, const lcac_cushion_memory *mem,
                        ref_frame *f)
{
    static const int from[3] = {LCAC_FWD, LCAC_FWD, LCAC_AFT_PORT};
    static const int to[3] = {LCAC_AFT_PORT, LCAC_AFT_STBD, LCAC_AFT_STBD};
    const double k = p->discharge_coef * sqrt(2.0 / p->air_density_slugft3);
    double q_craft[LCAC_COMPARTMENTS], q_terrain[LCAC_COMPARTMENTS];
    lcac_pumping_flows(in, g, mem, q_craft, q_terrain);
    const lcac_compartment_geom *comp = lcac_compartments();
    for (int c = 0; c < 3; c++) {
        f->escape_k[c] = k * g->compartment_escape_ft2[c];
        f->feed_k[c] = k * g->feed_area_ft2[c];
        f->seal_k[c] = k * g->seal_pair_area_ft2[c];
        f->seal_from[c] = from[c];
        f->seal_to[c] = to[c];
        f->q_pump_cfs[c] = q_craft[c] + q_terrain[c];
        f->v_end_ft3[c] = g->volume_ft3[c];
        f->v_floor_ft3[c] = comp[c].area_ft2 * p->min_depth_ft;
    }
    f->v_bag_ft3 = p->bag_volume_ft3;
    f->dt_s = in->dt_s;
    f->gamma = p->gamma;
    f->p_atm_psf = p->p_atm_psf;
    f->fan_q_cfs = in->fan.q_cfs;
    f->fan_slope = in->fan.dq_dp_cfs_per_psf;
    f->fan_pref_psf = in->fan.p_ref_psf;
}

int lcac_pressure_reference_solve(lcac_pressure_reference *r, const lcac_craft_params *p,
                                  const lcac_cushion_input *in, const lcac_cushion_geometry *g,
                                  const lcac_cushion_memory *mem,
                                  double p_psf[LCAC_COMPARTMENTS], double *p_bag_psf,
                                  long *steps)
{
    frame_build(p, in, g, mem, &r->frame);
    double *y = N_VGetArrayPointer(r->y);
    for (int c = 0; c < 3; c++)
        y[c] = mem->p_psf[c];
    y[BAG] = mem->p_bag_psf;
    sunrealtype t_s = 0.0;
    if (CVodeReInit(r->cvode, 0.0, r->y) != CV_SUCCESS ||
        CVodeSetStopTime(r->cvode, in->dt_s) != CV_SUCCESS)
        return -1;
    const int rc = CVode(r->cvode, in->dt_s, r->y, &t_s, CV_NORMAL);
    if ((rc != CV_SUCCESS && rc != CV_TSTOP_RETURN) || t_s != in->dt_s)
        return -1;
    for (int v = 0; v < N_P; v++)
        if (!isfinite(y[v]))
            return -1;
    long n = 0;
    CVodeGetNumSteps(r->cvode, &n);
    for (int c = 0; c < 3; c++)
        p_psf[c] = y[c];
    *p_bag_psf = y[BAG];
    *steps = n;
    return 0;
}
