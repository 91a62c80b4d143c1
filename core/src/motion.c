/*
 * motion.c - the equations of motion: a 6-DOF rigid body about its CG,
 * integrated over one frame with SUNDIALS CVODE.
 *
 * Place in the federation: the motion federate (30 Hz) receives the overland
 * forces and moments and the propulsion forces at frame T, integrates the
 * craft from state(T) to state(T + dt) with that wrench held, and publishes
 * the state (position, attitude, body velocities and rates, body-to-NED
 * matrix) the overland model uses next frame (paper: "The overland forces and
 * moments are sent to equations of motion system. The craft state ... and
 * transformation matrices are used by the overland dynamics model").
 *
 * The ODE, y[13] = pos_ned_ft[3], quat_bn[4] (w, x, y, z), vel_body_fps[3],
 * rate_body_rps[3]:
 *     pos_dot = C_bn v
 *     q_dot   = 0.5 q (x) (0, w)                    quaternion product
 *     v_dot   = F / m + C_bn^T (0, 0, g) - w x v
 *     I w_dot = M - w x (I w),   I = [[Ixx, 0, -Ixz], [0, Iyy, 0], [-Ixz, 0, Izz]]
 * F and M (body axes, M about the CG) exclude gravity, which enters in NED.
 *
 * Integrator choice: Adams-Moulton with CVODE's fixed-point (functional)
 * iteration, no linear solver.  With the wrench held over the frame this ODE
 * is not stiff: its only time scales are the body rates (well under 1 rad/s
 * for the craft, against steps of a few ms), so the fixed-point iteration
 * contracts by about h |w| per iteration and converges in one or two.
 * Newton with a dense Jacobian would buy nothing but a 13x13 factorisation
 * per setup.  The stiffness of the cushion-motion loop lives in the overland
 * model, which is solved separately each frame.
 *
 * Determinism: CVodeReInit and CVodeSetStopTime at the start of every frame
 * reset the step-size and order history, so a frame's result depends only on
 * its inputs (start state, wrench, mass properties, dt).  Integrating to a
 * stop time at dt makes CVODE land on dt exactly instead of interpolating
 * back from a step past the frame.
 */
#include "lcac/motion.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "lcac/vec3.h"
#include "cvode_shared.h"

/* Offsets into the 13-number state vector. */
enum { Y_POS = 0, Y_QUAT = 3, Y_VEL = 7, Y_RATE = 10, Y_LEN = 13 };

/* Tolerances: relative, and absolute per component group (units of each).
 * The drift of a conserved quantity over many frames grows in proportion to
 * the relative tolerance: for a tumbling body over 10 s of 30 Hz frames the
 * angular momentum in NED drifts 1.0e-9 (relative) at 1e-11 and 1.2e-10 at
 * 1e-12.  The absolute tolerances only matter for components near zero; they
 * are set small so that the control stays relative (a position near the NED
 * origin is still integrated to 1e-12 ft).  At these settings a hovering
 * frame costs a few microseconds. */
#define MOTION_RELTOL 1e-12
#define MOTION_ABSTOL_POS_FT 1e-12
#define MOTION_ABSTOL_QUAT 1e-14
#define MOTION_ABSTOL_VEL_FPS 1e-12
#define MOTION_ABSTOL_RATE_RPS 1e-14

/* Internal steps allowed in one frame: a runaway input fails the frame
 * (negative return) instead of stalling the 30 Hz loop. */
#define MOTION_MAX_STEPS 5000L

/* Return codes of lcac_motion_step. */
#define MOTION_ERR_INPUT (-1)
#define MOTION_ERR_SOLVER (-2)

/* The frame's constants, prepared once per step; CVODE's user data. */
typedef struct motion_frame {
    double mass_slug;
    double inertia_slugft2[3]; /* Ixx, Iyy, Izz */
    double ixz_slugft2;
    double det_xz_slugft2_sq;  /* Ixx Izz - Ixz^2, > 0 */
    double force_body_lbf[3];
    double moment_body_ftlbf[3];
} motion_frame;

struct lcac_motion {
    SUNContext ctx;
    N_Vector y;       /* the state, in and out of CVODE */
    N_Vector abstol;  /* per-component absolute tolerances */
    SUNNonlinearSolver nls;
    void *cvode;
    motion_frame frame;
};

/* ------------------------------------------------------------------ */
/* The right-hand side                                                 */
/* ------------------------------------------------------------------ */

/*
 * Copy mass properties and wrench into *f, caching the 2x2 determinant of
 * the roll-yaw inertia block.  Returns 0, or -1 when a number is not finite,
 * the mass or a principal inertia is not positive, or the inertia matrix is
 * not positive definite (Ixx Izz <= Ixz^2).
 */
static int frame_prepare(motion_frame *f, const lcac_mass_props *mass, const lcac_wrench *applied)
{
    if (!isfinite(mass->mass_slug) || mass->mass_slug <= 0.0)
        return -1;
    for (int i = 0; i < 3; i++)
        if (!isfinite(mass->inertia_slugft2[i]) || mass->inertia_slugft2[i] <= 0.0)
            return -1;
    if (!isfinite(mass->ixz_slugft2) || !lcac_all_finite(applied->force_body_lbf, 3)
        || !lcac_all_finite(applied->moment_body_ftlbf, 3))
        return -1;

    const double ixx = mass->inertia_slugft2[0], izz = mass->inertia_slugft2[2];
    const double det = ixx * izz - mass->ixz_slugft2 * mass->ixz_slugft2;
    if (!(det > 0.0))
        return -1;

    f->mass_slug = mass->mass_slug;
    lcac_vec3_copy(f->inertia_slugft2, mass->inertia_slugft2);
    f->ixz_slugft2 = mass->ixz_slugft2;
    f->det_xz_slugft2_sq = det;
    lcac_vec3_copy(f->force_body_lbf, applied->force_body_lbf);
    lcac_vec3_copy(f->moment_body_ftlbf, applied->moment_body_ftlbf);
    return 0;
}

/* C_bn of a (possibly not quite unit) quaternion, through the one
 * definition in state.c, which normalises first. */
static void attitude_matrix(const double q[4], double c_bn[3][3])
{
    lcac_craft_state tmp;

    memcpy(tmp.quat_bn, q, sizeof tmp.quat_bn);
    lcac_state_update_matrix(&tmp);
    memcpy(c_bn, tmp.c_bn, sizeof tmp.c_bn);
}

/* q_dot = 0.5 q (x) (0, w), w in body axes (rad/s). */
static void quat_rate(const double q[4], const double w[3], double q_dot[4])
{
    q_dot[0] = 0.5 * (-q[1] * w[0] - q[2] * w[1] - q[3] * w[2]);
    q_dot[1] = 0.5 * (q[0] * w[0] + q[2] * w[2] - q[3] * w[1]);
    q_dot[2] = 0.5 * (q[0] * w[1] + q[3] * w[0] - q[1] * w[2]);
    q_dot[3] = 0.5 * (q[0] * w[2] + q[1] * w[1] - q[2] * w[0]);
}

/* v_dot = F/m + C_bn^T (0, 0, g) - w x v  (ft/s^2, body axes).  down_body
 * is NED Down seen in body axes, the bottom row of C_bn. */
static void vel_rate(const motion_frame *f, const double down_body[3], const double v[3],
                     const double w[3], double v_dot[3])
{
    double w_x_v[3];

    lcac_vec3_cross(w_x_v, w, v);
    for (int i = 0; i < 3; i++)
        v_dot[i] = f->force_body_lbf[i] / f->mass_slug + LCAC_GRAVITY_FPS2 * down_body[i] - w_x_v[i];
}

/* Euler's equations, w_dot = I^-1 (M - w x I w)  (rad/s^2), with Ixz. */
static void body_rate_rate(const motion_frame *f, const double w[3], double w_dot[3])
{
    const double ixx = f->inertia_slugft2[0], iyy = f->inertia_slugft2[1];
    const double izz = f->inertia_slugft2[2], ixz = f->ixz_slugft2;
    const double h[3] = {ixx * w[0] - ixz * w[2], iyy * w[1], izz * w[2] - ixz * w[0]};
    double w_x_h[3], a[3];

    lcac_vec3_cross(w_x_h, w, h);
    for (int i = 0; i < 3; i++)
        a[i] = f->moment_body_ftlbf[i] - w_x_h[i];
    w_dot[0] = (izz * a[0] + ixz * a[2]) / f->det_xz_slugft2_sq;
    w_dot[1] = a[1] / iyy;
    w_dot[2] = (ixz * a[0] + ixx * a[2]) / f->det_xz_slugft2_sq;
}

/* The 13-number derivative for a prepared frame. */
static void frame_derivative(const motion_frame *f, const double y[Y_LEN], double ydot[Y_LEN])
{
    const double *q = y + Y_QUAT, *v = y + Y_VEL, *w = y + Y_RATE;
    double c_bn[3][3];

    attitude_matrix(q, c_bn);
    lcac_mat3_apply(ydot + Y_POS, c_bn, v);
    quat_rate(q, w, ydot + Y_QUAT);
    vel_rate(f, c_bn[2], v, w, ydot + Y_VEL);
    body_rate_rate(f, w, ydot + Y_RATE);
}

/* CVODE's right-hand side; user_data is the struct's motion_frame. */
static int motion_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *user_data)
{
    (void)t;
    frame_derivative(user_data, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
    return 0;
}

/*
 * The state derivative (ydot[13]) at y[13] with the wrench and mass
 * properties given: the function the integrator uses, exposed for tests and
 * for the reference solver.  If the mass properties or wrench are unusable
 * (see frame_prepare) every element of ydot is NaN.
 */
void lcac_motion_derivative(const lcac_mass_props *mass, const lcac_wrench *applied,
                            const double y[13], double ydot[13])
{
    motion_frame f;

    if (frame_prepare(&f, mass, applied) != 0) {
        for (int i = 0; i < Y_LEN; i++)
            ydot[i] = NAN;
        return;
    }
    frame_derivative(&f, y, ydot);
}

/* ------------------------------------------------------------------ */
/* Lifetime                                                            */
/* ------------------------------------------------------------------ */

/* Put the craft at rest, level, at the NED origin, into y (CVodeInit needs
 * some initial value; every step re-initialises from its own start). */
static void state_vector_rest(N_Vector y)
{
    double *v = N_VGetArrayPointer(y);

    for (int i = 0; i < Y_LEN; i++)
        v[i] = 0.0;
    v[Y_QUAT] = 1.0;
}

static void abstol_fill(N_Vector abstol)
{
    double *a = N_VGetArrayPointer(abstol);

    for (int i = 0; i < Y_LEN; i++) {
        if (i < Y_QUAT)
            a[i] = MOTION_ABSTOL_POS_FT;
        else if (i < Y_VEL)
            a[i] = MOTION_ABSTOL_QUAT;
        else if (i < Y_RATE)
            a[i] = MOTION_ABSTOL_VEL_FPS;
        else
            a[i] = MOTION_ABSTOL_RATE_RPS;
    }
}

/* Create and configure the CVODE memory for m's vectors.  Returns 0 or -1. */
static int motion_cvode_setup(lcac_motion *m)
{
    m->cvode = CVodeCreate(CV_ADAMS, m->ctx);
    if (m->cvode == NULL)
        return -1;
    if (CVodeSetErrHandlerFn(m->cvode, lcac_cvode_silent_errors, NULL) != CV_SUCCESS)
        return -1;
    if (CVodeInit(m->cvode, motion_rhs, 0.0, m->y) != CV_SUCCESS)
        return -1;
    if (CVodeSVtolerances(m->cvode, MOTION_RELTOL, m->abstol) != CV_SUCCESS)
        return -1;
    m->nls = SUNNonlinSol_FixedPoint(m->y, 0, m->ctx);
    if (m->nls == NULL)
        return -1;
    if (CVodeSetNonlinearSolver(m->cvode, m->nls) != CV_SUCCESS)
        return -1;
    if (CVodeSetUserData(m->cvode, &m->frame) != CV_SUCCESS)
        return -1;
    if (CVodeSetMaxNumSteps(m->cvode, MOTION_MAX_STEPS) != CV_SUCCESS)
        return -1;
    return 0;
}

/*
 * Allocate the integrator: SUNContext, state and tolerance vectors, CVODE
 * memory (Adams) and its fixed-point nonlinear solver.  Everything the step
 * needs is allocated here.  Returns NULL on any failure (nothing leaks).
 */
lcac_motion *lcac_motion_new(void)
{
    lcac_motion *m = calloc(1, sizeof *m);

    if (m == NULL)
        return NULL;
    if (SUNContext_Create(NULL, &m->ctx) != 0)
        goto fail;
    m->y = N_VNew_Serial(Y_LEN, m->ctx);
    m->abstol = N_VNew_Serial(Y_LEN, m->ctx);
    if (m->y == NULL || m->abstol == NULL)
        goto fail;
    state_vector_rest(m->y);
    abstol_fill(m->abstol);
    if (motion_cvode_setup(m) != 0)
        goto fail;
    return m;

fail:
    lcac_motion_free(m);
    return NULL;
}

/* Free everything lcac_motion_new allocated.  NULL is accepted. */
void lcac_motion_free(lcac_motion *m)
{
    if (m == NULL)
        return;
    lcac_cvode_release(&(lcac_cvode_objects){.cvode = &m->cvode, .nls = &m->nls,
                                             .vectors = {&m->abstol, &m->y}, .ctx = &m->ctx});
    free(m);
}

/* ------------------------------------------------------------------ */
/* One frame                                                           */
/* ------------------------------------------------------------------ */

/* Copy the start state into y (13 numbers), with the quaternion
 * normalised.  Returns -1 when a number is not finite or the quaternion is
 * zero.  c_bn of the start state is derived data and is not read. */
static int state_pack(const lcac_craft_state *s, double y[Y_LEN])
{
    if (!lcac_all_finite(s->pos_ned_ft, 3) || !lcac_all_finite(s->quat_bn, 4)
        || !lcac_all_finite(s->vel_body_fps, 3) || !lcac_all_finite(s->rate_body_rps, 3))
        return -1;

    const double *q = s->quat_bn;
    const double n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!isfinite(n) || n <= 0.0)
        return -1;

    memcpy(y + Y_POS, s->pos_ned_ft, 3 * sizeof(double));
    for (int i = 0; i < 4; i++)
        y[Y_QUAT + i] = q[i] / n;
    memcpy(y + Y_VEL, s->vel_body_fps, 3 * sizeof(double));
    memcpy(y + Y_RATE, s->rate_body_rps, 3 * sizeof(double));
    return 0;
}

/* The state held in y, quaternion normalised and c_bn filled.  Returns -1
 * when the result is not a valid state (a number overflowed). */
static int state_unpack(const double y[Y_LEN], lcac_craft_state *s)
{
    memcpy(s->pos_ned_ft, y + Y_POS, 3 * sizeof(double));
    memcpy(s->quat_bn, y + Y_QUAT, 4 * sizeof(double));
    memcpy(s->vel_body_fps, y + Y_VEL, 3 * sizeof(double));
    memcpy(s->rate_body_rps, y + Y_RATE, 3 * sizeof(double));
    lcac_state_update_matrix(s);
    return lcac_state_is_valid(s) ? 0 : -1;
}

/* Re-initialise CVODE at t = 0 from m->y and integrate to t = dt_s, leaving
 * the result in m->y.  Returns 0, or -1 on any CVODE failure. */
static int integrate_frame(lcac_motion *m, double dt_s)
{
    sunrealtype t_s = 0.0;

    if (CVodeReInit(m->cvode, 0.0, m->y) != CV_SUCCESS)
        return -1;
    if (CVodeSetStopTime(m->cvode, dt_s) != CV_SUCCESS)
        return -1;
    const int rc = CVode(m->cvode, dt_s, m->y, &t_s, CV_NORMAL);
    if (rc != CV_SUCCESS && rc != CV_TSTOP_RETURN)
        return -1;
    return t_s == dt_s ? 0 : -1;
}

/*
 * Integrate *start over dt_s (s, finite, > 0) with *applied (body axes,
 * about the CG, gravity excluded) held and the mass properties *mass.
 * Writes the end state (quaternion normalised, c_bn updated) to *end and
 * returns 0.  Returns MOTION_ERR_INPUT (-1) for a NULL pointer, a
 * non-finite or non-positive dt, a non-finite number in the start state,
 * wrench or mass properties, a non-positive mass or inertia, or an inertia
 * that is not positive definite; MOTION_ERR_SOLVER (-2) when CVODE fails
 * (too much work, error test failures) or the result is not finite.  On
 * any failure *end is untouched.  start and end may be the same object.
 * No allocation.
 */
int lcac_motion_step(lcac_motion *m, const lcac_mass_props *mass, const lcac_wrench *applied,
                     double dt_s, const lcac_craft_state *start, lcac_craft_state *end)
{
    lcac_craft_state out;

    if (m == NULL || mass == NULL || applied == NULL || start == NULL || end == NULL)
        return MOTION_ERR_INPUT;
    if (!isfinite(dt_s) || dt_s <= 0.0)
        return MOTION_ERR_INPUT;
    if (frame_prepare(&m->frame, mass, applied) != 0)
        return MOTION_ERR_INPUT;
    if (state_pack(start, N_VGetArrayPointer(m->y)) != 0)
        return MOTION_ERR_INPUT;
    if (integrate_frame(m, dt_s) != 0)
        return MOTION_ERR_SOLVER;
    if (state_unpack(N_VGetArrayPointer(m->y), &out) != 0)
        return MOTION_ERR_SOLVER;
    *end = out;
    return 0;
}
