/*
 * state.c - attitude bookkeeping for the craft state: the body-to-NED
 * direction cosines from the quaternion, Euler angles in and out, and the
 * validity check every federate applies to a state it receives.
 *
 * The paper's equations-of-motion interface hands the overland model "craft
 * pitch, roll, heading, height, speed, and transformation matrices"; this
 * file supplies the matrix (c_bn) and the angles from the attitude
 * quaternion the integrator carries.
 *
 * Conventions (standard aerospace): quat_bn = (w, x, y, z) rotates body
 * vectors into NED, v_ned = C_bn v_body, with
 *     C_bn = Rz(yaw) Ry(pitch) Rx(roll)       (3-2-1 sequence)
 * roll about body X, pitch about Y (nose up positive), yaw about Z
 * (clockwise seen from above, i.e. heading from North towards East).
 */
#include "lcac/state.h"

#include <math.h>

#include "lcac/vec3.h"

/* |q| may differ from 1 by this much (relative) in a valid state. */
#define LCAC_QUAT_NORM_TOL 1e-6

/* Fill c with the rotation of the unit quaternion (w, x, y, z). */
static void quat_unit_to_matrix(const double q[4], double c[3][3])
{
    const double w = q[0], x = q[1], y = q[2], z = q[3];

    c[0][0] = 1.0 - 2.0 * (y * y + z * z);
    c[0][1] = 2.0 * (x * y - w * z);
    c[0][2] = 2.0 * (x * z + w * y);
    c[1][0] = 2.0 * (x * y + w * z);
    c[1][1] = 1.0 - 2.0 * (x * x + z * z);
    c[1][2] = 2.0 * (y * z - w * x);
    c[2][0] = 2.0 * (x * z - w * y);
    c[2][1] = 2.0 * (y * z + w * x);
    c[2][2] = 1.0 - 2.0 * (x * x + y * y);
}

/* Scale q to unit norm in place.  Returns 0, or -1 (q untouched) when its
 * norm is zero or not finite, so that no direction can be recovered. */
static int quat_normalise(double q[4])
{
    const double n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);

    if (!isfinite(n) || n <= 0.0)
        return -1;
    for (int i = 0; i < 4; i++)
        q[i] /= n;
    return 0;
}

/*
 * Normalise s->quat_bn in place and fill s->c_bn from it.  A quaternion that
 * cannot be normalised (zero or non-finite norm) is left as it is and c_bn
 * is filled with NaN, so that lcac_state_is_valid reports the state bad
 * rather than a made-up attitude being used.
 */
void lcac_state_update_matrix(lcac_craft_state *s)
{
    if (quat_normalise(s->quat_bn) != 0) {
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                s->c_bn[i][j] = NAN;
        return;
    }
    quat_unit_to_matrix(s->quat_bn, s->c_bn);
}

/*
 * Set the attitude from 3-2-1 Euler angles (rad): q = qz(yaw) qy(pitch)
 * qx(roll), then c_bn.  Position, velocity and rates are not touched.
 */
void lcac_state_set_euler(lcac_craft_state *s, double roll_rad, double pitch_rad, double yaw_rad)
{
    const double cr = cos(0.5 * roll_rad), sr = sin(0.5 * roll_rad);
    const double cp = cos(0.5 * pitch_rad), sp = sin(0.5 * pitch_rad);
    const double cy = cos(0.5 * yaw_rad), sy = sin(0.5 * yaw_rad);

    s->quat_bn[0] = cr * cp * cy + sr * sp * sy;
    s->quat_bn[1] = sr * cp * cy - cr * sp * sy;
    s->quat_bn[2] = cr * sp * cy + sr * cp * sy;
    s->quat_bn[3] = cr * cp * sy - sr * sp * cy;
    lcac_state_update_matrix(s);
}

/*
 * The 3-2-1 Euler angles (rad) of the state's quaternion (not of c_bn, which
 * a caller may have left stale): roll and yaw in (-pi, pi], pitch in
 * [-pi/2, pi/2].  At pitch +-90 deg roll and yaw are not separable; the
 * split atan2 returns there is arbitrary but finite.  A quaternion that
 * cannot be normalised gives NaN angles.
 */
void lcac_state_euler(const lcac_craft_state *s, double *roll_rad, double *pitch_rad, double *yaw_rad)
{
    double q[4] = {s->quat_bn[0], s->quat_bn[1], s->quat_bn[2], s->quat_bn[3]};
    double c[3][3];

    if (quat_normalise(q) != 0) {
        *roll_rad = *pitch_rad = *yaw_rad = NAN;
        return;
    }
    quat_unit_to_matrix(q, c);
    /* c[2][0] = -sin(pitch); rounding can push it a hair past +-1. */
    const double s_pitch = fmax(-1.0, fmin(1.0, -c[2][0]));
    *roll_rad = atan2(c[2][1], c[2][2]);
    *pitch_rad = asin(s_pitch);
    *yaw_rad = atan2(c[1][0], c[0][0]);
}

/* True when |q| is within LCAC_QUAT_NORM_TOL of 1. */
static int quat_near_unit(const double q[4])
{
    const double n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);

    return fabs(n - 1.0) <= LCAC_QUAT_NORM_TOL;
}

/*
 * True (1) when every number of the state (position, quaternion, velocity,
 * rates and c_bn) is finite and |quat_bn| is within 1e-6 of 1; else 0.
 */
int lcac_state_is_valid(const lcac_craft_state *s)
{
    return lcac_all_finite(s->pos_ned_ft, 3) && lcac_all_finite(s->quat_bn, 4)
        && lcac_all_finite(s->vel_body_fps, 3) && lcac_all_finite(s->rate_body_rps, 3)
        && lcac_all_finite(&s->c_bn[0][0], 9) && quat_near_unit(s->quat_bn);
}

void lcac_state_predict(const lcac_craft_state *s, double tau_s, lcac_craft_state *out)
{
    *out = *s;
    double v_ned[3];
    lcac_mat3_apply(v_ned, s->c_bn, s->vel_body_fps);
    for (int i = 0; i < 3; i++)
        out->pos_ned_ft[i] += v_ned[i] * tau_s;
    const double *q = s->quat_bn, *w = s->rate_body_rps, h = 0.5 * tau_s;
    out->quat_bn[0] = q[0] - h * (q[1] * w[0] + q[2] * w[1] + q[3] * w[2]);
    out->quat_bn[1] = q[1] + h * (q[0] * w[0] + q[2] * w[2] - q[3] * w[1]);
    out->quat_bn[2] = q[2] + h * (q[0] * w[1] + q[3] * w[0] - q[1] * w[2]);
    out->quat_bn[3] = q[3] + h * (q[0] * w[2] + q[1] * w[1] - q[2] * w[0]);
    lcac_state_update_matrix(out);
}
