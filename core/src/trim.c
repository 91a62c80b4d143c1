/*
 * trim.c - starting states with KINSOL (see trim.h).
 *
 * Both trims solve F(u) = 0 with KINSOL's Newton iteration, a dense
 * finite-difference Jacobian and a line search.  The residuals are scaled
 * to order one: forces by the weight, moments by the weight times the half
 * length, flows by the fans' flow at design speed.
 */
#include <kinsol/kinsol.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <string.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "lcac/propulsion.h"
#include "lcac/trim.h"
#include "lcac/vec3.h"
#include "lcac/visual.h"
#include "stages.h"

enum { HOVER_N = 7, RESTING_N = 3 };

typedef struct trim_problem {
    const lcac_trim_request *req;
    int resting;
} trim_problem;

void lcac_trim_sample_terrain(const lcac_trim_request *req, const lcac_craft_state *s,
                              double terrain_alt_ft[25])
{
    lcac_visual_all_points(s, req->mass.gc_offset_body_ft, req->terrain_alt, req->terrain_ctx,
                           terrain_alt_ft);
}

static void state_from_unknowns(const lcac_trim_request *req, const double *u,
                                lcac_craft_state *s)
{
    memset(s, 0, sizeof *s);
    lcac_vec3_set(s->pos_ned_ft, req->north_ft, req->east_ft, u[0]);
    lcac_state_set_euler(s, u[2], u[1], req->heading_rad);
}

static void input_for_state(const lcac_trim_request *req, const lcac_craft_state *s,
                            lcac_cushion_input *in)
{
    memset(in, 0, sizeof *in);
    in->state = *s;
    lcac_trim_sample_terrain(req, s, in->terrain_alt_ft);
    in->features = req->features;
    in->n_features = req->n_features;
    in->mass = req->mass;
    in->dt_s = 1.0 / 30.0;
}

/* Force and moment balance, scaled: vertical NED force, roll and pitch moments. */
static void balance_residuals(const lcac_trim_request *req, const lcac_cushion_input *in,
                              const lcac_wrench *w, double *f)
{
    double f_ned[3];
    lcac_mat3_apply(f_ned, in->state.c_bn, w->force_body_lbf);
    const double weight = req->mass.gross_weight_lbf;
    f[0] = (f_ned[2] + weight) / weight;
    f[1] = w->moment_body_ftlbf[0] / (weight * 40.0);
    f[2] = w->moment_body_ftlbf[1] / (weight * 40.0);
}

static int residuals(N_Vector uv, N_Vector fv, void *user)
{
    const trim_problem *tp = user;
    const lcac_trim_request *req = tp->req;
    const lcac_craft_params *p = req->craft;
    const double *u = N_VGetArrayPointer(uv);
    double *f = N_VGetArrayPointer(fv);

    lcac_craft_state s;
    lcac_cushion_input in;
    state_from_unknowns(req, u, &s);
    input_for_state(req, &s, &in);

    double p_psf[3] = {0.0, 0.0, 0.0}, p_bag = 0.0;
    if (!tp->resting) {
        memcpy(p_psf, u + 3, sizeof p_psf);
        p_bag = u[6];
        lcac_fans_flow(p, req->fan_speed_rpm, p_bag, &in.fan);
    }
    lcac_cushion_output out;
    out.flows.fan_cfs = in.fan.q_cfs; /* the momentum drag's flow; at rest it adds nothing */
    lcac_cushion_geometry_compute(p, &in, &out.geom);
    lcac_cushion_forces(p, &in, &out.geom, p_psf, out.geom.deflection_ft, 0, &out);
    balance_residuals(req, &in, &out.total, f);
    if (tp->resting)
        return 0;

    /* steady continuity: memory equal to the unknowns makes compressibility zero */
    lcac_cushion_memory mem;
    lcac_cushion_memory_init(&mem, p_psf, p_bag);
    lcac_flow_terms evaluated;
    lcac_flow_terms_evaluate(p, &in, &out.geom, &mem, p_psf, p_bag, &evaluated);
    const double *qb = evaluated.between_cfs;
    const double between_out[3] = {qb[0] + qb[1], -qb[0] + qb[2], -qb[1] - qb[2]};
    const double q_scale = p->fan_count * p->fan_flow_scale_cfs;
    for (int c = 0; c < 3; c++)
        f[3 + c] = (evaluated.escape_cfs[c] + between_out[c] - evaluated.inflow_cfs[c]) / q_scale;
    f[6] = (evaluated.fan_cfs - evaluated.inflow_cfs[0] - evaluated.inflow_cfs[1] -
            evaluated.inflow_cfs[2]) /
           q_scale;
    return 0;
}

static void quiet_errors(int code, const char *module, const char *function, char *msg,
                         void *data)
{
    (void)code, (void)module, (void)function, (void)msg, (void)data;
}

/* Runs KINSOL on n unknowns from guess u0; fills u and the result's norm. */
static int kinsol_solve(trim_problem *tp, int n, double *u, lcac_trim_result *res)
{
    SUNContext ctx = NULL;
    if (SUNContext_Create(NULL, &ctx) != 0)
        return -1;
    int rc = -1;
    N_Vector uv = N_VNew_Serial(n, ctx), scale = N_VNew_Serial(n, ctx);
    SUNMatrix jac = SUNDenseMatrix(n, n, ctx);
    SUNLinearSolver ls = uv && jac ? SUNLinSol_Dense(uv, jac, ctx) : NULL;
    void *kin = KINCreate(ctx);
    if (!uv || !scale || !jac || !ls || !kin)
        goto done;
    memcpy(N_VGetArrayPointer(uv), u, (size_t)n * sizeof *u);
    N_VConst(1.0, scale);
    if (KINInit(kin, residuals, uv) != KIN_SUCCESS || KINSetUserData(kin, tp) != KIN_SUCCESS ||
        KINSetLinearSolver(kin, ls, jac) != KIN_SUCCESS ||
        KINSetErrHandlerFn(kin, quiet_errors, NULL) != KIN_SUCCESS ||
        KINSetFuncNormTol(kin, 1e-12) != KIN_SUCCESS ||
        KINSetScaledStepTol(kin, 1e-14) != KIN_SUCCESS ||
        KINSetNumMaxIters(kin, 200) != KIN_SUCCESS)
        goto done;
    const int flag = KINSol(kin, uv, KIN_LINESEARCH, scale, scale);
    if (flag < 0)
        goto done;
    memcpy(u, N_VGetArrayPointer(uv), (size_t)n * sizeof *u);
    KINGetFuncNorm(kin, &res->residual_norm);
    KINGetNumNonlinSolvIters(kin, &res->iterations);
    rc = res->residual_norm < 1e-9 ? 0 : -1;
done:
    KINFree(&kin);
    if (ls)
        SUNLinSolFree(ls);
    if (jac)
        SUNMatDestroy(jac);
    if (scale)
        N_VDestroy(scale);
    if (uv)
        N_VDestroy(uv);
    SUNContext_Free(&ctx);
    return rc;
}

/* Down of the CG with the GC at height_ft above the terrain under it. */
static double guess_down_ft(const lcac_trim_request *req, double height_ft)
{
    const double ground = req->terrain_alt(req->terrain_ctx, req->north_ft, req->east_ft);
    return -(ground + height_ft) - req->mass.gc_offset_body_ft[2];
}

/* Pitch and roll of the ground under the craft: the starting guess. */
static void guess_attitude(const lcac_trim_request *req, double *pitch_rad, double *roll_rad)
{
    const double d = 20.0, c = cos(req->heading_rad), s = sin(req->heading_rad);
    const double n = req->north_ft, e = req->east_ft;
    const void *t = req->terrain_ctx;
    const double fwd = req->terrain_alt(t, n + d * c, e + d * s) -
                       req->terrain_alt(t, n - d * c, e - d * s);
    const double stbd = req->terrain_alt(t, n - d * s, e + d * c) -
                        req->terrain_alt(t, n + d * s, e - d * c);
    *pitch_rad = atan(fwd / (2.0 * d));
    *roll_rad = -atan(stbd / (2.0 * d));
}

int lcac_trim_hover(const lcac_trim_request *req, lcac_trim_result *out)
{
    const lcac_craft_params *p = req->craft;
    const double pc = req->mass.gross_weight_lbf / LCAC_CUSHION_AREA_FT2;
    double u[HOVER_N] = {guess_down_ft(req, p->skirt_height_ft + 0.2), 0.0, 0.0, pc, pc, pc,
                         1.3 * pc};
    guess_attitude(req, &u[1], &u[2]);
    trim_problem tp = {req, 0};
    lcac_trim_result res = {0};
    if (kinsol_solve(&tp, HOVER_N, u, &res) != 0)
        return -1;
    state_from_unknowns(req, u, &res.state);
    memcpy(res.p_psf, u + 3, sizeof res.p_psf);
    res.p_bag_psf = u[6];
    *out = res;
    return 0;
}

int lcac_trim_resting(const lcac_trim_request *req, lcac_trim_result *out)
{
    const lcac_craft_params *p = req->craft;
    const double sink_ft = req->mass.gross_weight_lbf / p->hull_stiffness_lbfft;
    double u[RESTING_N] = {guess_down_ft(req, -sink_ft), 0.0, 0.0};
    guess_attitude(req, &u[1], &u[2]);
    trim_problem tp = {req, 1};
    lcac_trim_result res = {0};
    if (kinsol_solve(&tp, RESTING_N, u, &res) != 0)
        return -1;
    state_from_unknowns(req, u, &res.state);
    *out = res;
    return 0;
}
