/*
 * coupled.c - the coupled reference (coupled.h): motion, pressures and fan
 * as one stiff ODE system, CVODE BDF with a dense Newton solver.
 *
 * Stiffness: the seals between cushions have time constants near 1 ms at
 * equal pressures, against heave periods of half a second, so an implicit
 * method is needed; the Jacobian (18 x 18) is CVODE's difference quotient,
 * since the geometry has no analytic derivative.  The right-hand side has
 * kinks where a grid point crosses a triangle edge or a feature's rim;
 * CVODE's error control shortens its steps there, which is what makes this
 * the reference and not a real-time scheme.
 */
#include "lcac/coupled.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "lcac/motion.h"
#include "lcac/overland_input.h"
#include "lcac/vec3.h"
#include "lcac/visual.h"
#include "stages.h"
#include "cvode_shared.h"

enum { Y_POS = 0, Y_QUAT = 3, Y_VEL = 7, Y_RATE = 10, Y_P = 13, Y_BAG = 16, Y_FAN = 17,
       Y_LEN = LCAC_COUPLED_STATES };

/* Relative tolerance, and absolute ones per unit; the pressures' matter
 * only near zero gauge pressure (liftoff). */
#define COUPLED_RELTOL 1e-9
#define COUPLED_MAX_STEPS 100000L

struct lcac_coupled {
    SUNContext ctx;
    N_Vector y, abstol;
    SUNMatrix jac;
    SUNLinearSolver ls;
    void *cvode;
    const lcac_coupled_frame *frame; /* the frame being integrated */
};

/* Everything one evaluation computes. */
typedef struct coupled_eval {
    lcac_cushion_input in;
    lcac_fan_flow fan;
    lcac_cushion_output out;
    lcac_wrench thrust;
    double dp_dt_psf_s[LCAC_COMPARTMENTS + 1]; /* the cushions', then the bag's */
} coupled_eval;

static void pack(const lcac_coupled_state *s, double y[Y_LEN])
{
    memcpy(y + Y_POS, s->craft.pos_ned_ft, 3 * sizeof(double));
    memcpy(y + Y_QUAT, s->craft.quat_bn, 4 * sizeof(double));
    memcpy(y + Y_VEL, s->craft.vel_body_fps, 3 * sizeof(double));
    memcpy(y + Y_RATE, s->craft.rate_body_rps, 3 * sizeof(double));
    memcpy(y + Y_P, s->p_psf, 3 * sizeof(double));
    y[Y_BAG] = s->p_bag_psf;
    y[Y_FAN] = s->fan_speed_rpm;
}

static void unpack(const double y[Y_LEN], lcac_coupled_state *s)
{
    memset(s, 0, sizeof *s);
    memcpy(s->craft.pos_ned_ft, y + Y_POS, 3 * sizeof(double));
    memcpy(s->craft.quat_bn, y + Y_QUAT, 4 * sizeof(double));
    memcpy(s->craft.vel_body_fps, y + Y_VEL, 3 * sizeof(double));
    memcpy(s->craft.rate_body_rps, y + Y_RATE, 3 * sizeof(double));
    lcac_state_update_matrix(&s->craft);
    memcpy(s->p_psf, y + Y_P, 3 * sizeof(double));
    s->p_bag_psf = y[Y_BAG];
    s->fan_speed_rpm = y[Y_FAN];
}

/* The overland step's input at craft state c: all 25 terrain heights from
 * the database, the fan line at the bag pressure of the moment. */
static int cushion_input(const lcac_coupled_frame *f, const lcac_craft_state *c,
                         const lcac_coupled_state *s, lcac_fan_flow *fan, lcac_cushion_input *in)
{
    double alt_ft[LCAC_GRID_POINTS];
    lcac_visual_all_points(c, f->mass.gc_offset_body_ft, f->ground, f->ground_ctx, alt_ft);
    lcac_fans_flow(f->craft, s->fan_speed_rpm, s->p_bag_psf, fan);
    lcac_overland_input(c, alt_ft, f->media, f->types, fan, &f->mass, 1.0 / 30.0, in);
    return lcac_cushion_validate(in);
}

/* The rates of the mean terrain under each compartment (ft/s) and of each
 * segment's deflection (ft/s) as the grid moves: central differences. */
static int geometry_rates(const lcac_coupled_frame *f, const lcac_coupled_state *s,
                          double terrain_fps[LCAC_COMPARTMENTS],
                          double deflection_fps[LCAC_SKIRT_SEGMENTS])
{
    const double d = LCAC_COUPLED_RATE_DT_S;
    lcac_cushion_geometry g[2];
    for (int side = 0; side < 2; side++) {
        lcac_craft_state c;
        lcac_cushion_input in;
        lcac_fan_flow fan;
        lcac_state_predict(&s->craft, side ? d : -d, &c);
        const int rc = cushion_input(f, &c, s, &fan, &in);
        if (rc != LCAC_OK)
            return rc;
        lcac_cushion_geometry_compute(f->craft, &in, &g[side]);
    }
    for (int k = 0; k < LCAC_COMPARTMENTS; k++)
        terrain_fps[k] = (g[1].terrain_mean_ft[k] - g[0].terrain_mean_ft[k]) / (2.0 * d);
    for (int i = 0; i < LCAC_SKIRT_SEGMENTS; i++)
        deflection_fps[i] = (g[1].deflection_ft[i] - g[0].deflection_ft[i]) / (2.0 * d);
    return LCAC_OK;
}

/* The flows at the state's pressures and the pressures' rates from the
 * continuity equations (coupled.h). */
static void continuity(const lcac_craft_params *p, const lcac_coupled_state *s,
                       const double terrain_fps[LCAC_COMPARTMENTS], coupled_eval *e)
{
    static const int from[3] = {LCAC_FWD, LCAC_FWD, LCAC_AFT_PORT};
    static const int to[3] = {LCAC_AFT_PORT, LCAC_AFT_STBD, LCAC_AFT_STBD};
    const lcac_cushion_geometry *g = &e->out.geom;
    const lcac_compartment_geom *comp = lcac_compartments();
    const double cd = p->discharge_coef, rho = p->air_density_slugft3;
    lcac_flow_terms *q = &e->out.flows;
    const lcac_cushion_memory none = {.has_history = 0};
    lcac_pumping_flows(&e->in, g, &none, q->craft_pump_cfs, q->terrain_pump_cfs);
    double net_cfs[LCAC_COMPARTMENTS + 1] = {0};
    for (int c = 0; c < LCAC_COMPARTMENTS; c++) {
        q->terrain_pump_cfs[c] = -comp[c].area_ft2 * terrain_fps[c];
        q->escape_cfs[c] = lcac_orifice_cfs(g->compartment_escape_ft2[c], cd, rho, s->p_psf[c]);
        q->inflow_cfs[c] = lcac_orifice_cfs(g->feed_area_ft2[c], cd, rho, s->p_bag_psf - s->p_psf[c]);
        net_cfs[c] += q->escape_cfs[c] + q->craft_pump_cfs[c] + q->terrain_pump_cfs[c] -
                      q->inflow_cfs[c];
        net_cfs[LCAC_COMPARTMENTS] += q->inflow_cfs[c];
    }
    for (int k = 0; k < 3; k++) {
        q->between_cfs[k] = lcac_orifice_cfs(g->seal_pair_area_ft2[k], cd, rho,
                                             s->p_psf[from[k]] - s->p_psf[to[k]]);
        net_cfs[from[k]] += q->between_cfs[k];
        net_cfs[to[k]] -= q->between_cfs[k];
    }
    q->fan_cfs = lcac_fan_inflow_cfs(&e->fan, s->p_bag_psf);
    net_cfs[LCAC_COMPARTMENTS] -= q->fan_cfs;
    for (int v = 0; v <= LCAC_COMPARTMENTS; v++) {
        const int bag = v == LCAC_COMPARTMENTS;
        const double pv = bag ? s->p_bag_psf : s->p_psf[v];
        const double vol = bag ? p->bag_volume_ft3 : g->volume_ft3[v];
        e->dp_dt_psf_s[v] = -p->gamma * (p->p_atm_psf + pv) / vol * net_cfs[v];
        if (bag)
            q->compress_bag_cfs = -net_cfs[v];
        else
            q->compress_cfs[v] = -net_cfs[v];
    }
}

static int evaluate(const lcac_coupled_frame *f, const lcac_coupled_state *s, coupled_eval *e)
{
    int rc = cushion_input(f, &s->craft, s, &e->fan, &e->in);
    if (rc != LCAC_OK)
        return rc;
    memset(&e->out, 0, sizeof e->out);
    lcac_cushion_geometry_compute(f->craft, &e->in, &e->out.geom);
    double terrain_fps[LCAC_COMPARTMENTS], deflection_fps[LCAC_SKIRT_SEGMENTS];
    rc = geometry_rates(f, s, terrain_fps, deflection_fps);
    if (rc != LCAC_OK)
        return rc;
    continuity(f->craft, s, terrain_fps, e);
    /* the forces' backward difference of the deflection gives this rate */
    double before_ft[LCAC_SKIRT_SEGMENTS];
    for (int i = 0; i < LCAC_SKIRT_SEGMENTS; i++)
        before_ft[i] = e->out.geom.deflection_ft[i] - deflection_fps[i] * e->in.dt_s;
    lcac_cushion_forces(f->craft, &e->in, &e->out.geom, s->p_psf, before_ft, 1, &e->out);
    memcpy(e->out.p_psf, s->p_psf, sizeof e->out.p_psf);
    e->out.p_bag_psf = s->p_bag_psf;
    lcac_thrust_wrench(f->craft, &f->controls, &s->craft, &f->mass, &e->thrust);
    return LCAC_OK;
}

int lcac_coupled_evaluate(const lcac_coupled_frame *f, const lcac_coupled_state *s,
                          lcac_cushion_output *out, lcac_wrench *thrust, lcac_fan_flow *fan)
{
    coupled_eval e;
    const int rc = evaluate(f, s, &e);
    if (rc != LCAC_OK)
        return rc;
    *out = e.out;
    *thrust = e.thrust;
    *fan = e.fan;
    return LCAC_OK;
}

/* The system's right-hand side at y (the layout of coupled.h). */
static int rates(const lcac_coupled_frame *f, const double y[Y_LEN], double ydot[Y_LEN])
{
    lcac_coupled_state s;
    unpack(y, &s);
    coupled_eval e;
    if (!lcac_state_is_valid(&s.craft) || evaluate(f, &s, &e) != LCAC_OK)
        return -1;
    lcac_wrench applied = e.out.total;
    lcac_vec3_accumulate(applied.force_body_lbf, e.thrust.force_body_lbf);
    lcac_vec3_accumulate(applied.moment_body_ftlbf, e.thrust.moment_body_ftlbf);
    lcac_motion_derivative(&f->mass, &applied, y, ydot);
    memcpy(ydot + Y_P, e.dp_dt_psf_s, 4 * sizeof(double));
    const double n_cmd = f->controls.lift_throttle * f->craft->fan_design_speed_rpm;
    ydot[Y_FAN] = f->craft->fan_lag_s > 0.0 ? (n_cmd - s.fan_speed_rpm) / f->craft->fan_lag_s : 0.0;
    return lcac_all_finite(ydot, Y_LEN) ? 0 : -1;
}

int lcac_coupled_derivative(const lcac_coupled_frame *f, const lcac_coupled_state *s,
                            double ydot[LCAC_COUPLED_STATES])
{
    double y[Y_LEN];
    pack(s, y);
    return rates(f, y, ydot);
}

static int coupled_rhs(sunrealtype t, N_Vector yv, N_Vector ydotv, void *user_data)
{
    (void)t;
    const lcac_coupled *c = user_data;
    return rates(c->frame, N_VGetArrayPointer(yv), N_VGetArrayPointer(ydotv));
}

static void set_abstol(N_Vector abstol)
{
    double *a = N_VGetArrayPointer(abstol);
    for (int i = 0; i < Y_LEN; i++)
        a[i] = i < Y_QUAT ? 1e-9 : i < Y_VEL ? 1e-12 : i < Y_RATE ? 1e-9 : i < Y_P ? 1e-12 : 1e-7;
}

static int coupled_setup(lcac_coupled *c)
{
    c->cvode = CVodeCreate(CV_BDF, c->ctx);
    if (c->cvode == NULL)
        return -1;
    set_abstol(c->abstol);
    c->jac = SUNDenseMatrix(Y_LEN, Y_LEN, c->ctx);
    c->ls = c->jac ? SUNLinSol_Dense(c->y, c->jac, c->ctx) : NULL;
    if (c->ls == NULL)
        return -1;
    if (CVodeSetErrHandlerFn(c->cvode, lcac_cvode_silent_errors, NULL) != CV_SUCCESS ||
        CVodeInit(c->cvode, coupled_rhs, 0.0, c->y) != CV_SUCCESS ||
        CVodeSVtolerances(c->cvode, COUPLED_RELTOL, c->abstol) != CV_SUCCESS ||
        CVodeSetLinearSolver(c->cvode, c->ls, c->jac) != CV_SUCCESS ||
        CVodeSetUserData(c->cvode, c) != CV_SUCCESS ||
        CVodeSetMaxNumSteps(c->cvode, COUPLED_MAX_STEPS) != CV_SUCCESS)
        return -1;
    return 0;
}

lcac_coupled *lcac_coupled_new(void)
{
    lcac_coupled *c = calloc(1, sizeof *c);
    if (c == NULL)
        return NULL;
    if (SUNContext_Create(NULL, &c->ctx) != 0)
        goto fail;
    c->y = N_VNew_Serial(Y_LEN, c->ctx);
    c->abstol = c->y ? N_VClone(c->y) : NULL;
    if (c->abstol == NULL)
        goto fail;
    N_VConst(0.0, c->y);
    if (coupled_setup(c) != 0)
        goto fail;
    return c;
fail:
    lcac_coupled_free(c);
    return NULL;
}

void lcac_coupled_free(lcac_coupled *c)
{
    if (c == NULL)
        return;
    lcac_cvode_release(&(lcac_cvode_objects){.cvode = &c->cvode, .ls = &c->ls, .jac = &c->jac,
                                             .vectors = {&c->abstol, &c->y}, .ctx = &c->ctx});
    free(c);
}

int lcac_coupled_step(lcac_coupled *c, const lcac_coupled_frame *f, double dt_s,
                      lcac_coupled_state *s, long *steps)
{
    lcac_coupled_state start = *s;
    if (!(f->craft->fan_lag_s > 0.0)) /* no lag: the fans at their command at once */
        start.fan_speed_rpm = f->controls.lift_throttle * f->craft->fan_design_speed_rpm;
    double *y = N_VGetArrayPointer(c->y);
    pack(&start, y);
    c->frame = f;
    sunrealtype t_s = 0.0;
    if (CVodeReInit(c->cvode, 0.0, c->y) != CV_SUCCESS ||
        CVodeSetStopTime(c->cvode, dt_s) != CV_SUCCESS)
        return -1;
    const int rc = CVode(c->cvode, dt_s, c->y, &t_s, CV_NORMAL);
    c->frame = NULL;
    if ((rc != CV_SUCCESS && rc != CV_TSTOP_RETURN) || t_s != dt_s || !lcac_all_finite(y, Y_LEN))
        return -1;
    lcac_coupled_state end;
    unpack(y, &end);
    if (!lcac_state_is_valid(&end.craft))
        return -1;
    long n = 0;
    CVodeGetNumSteps(c->cvode, &n);
    *steps = n;
    *s = end;
    return 0;
}
