/*
 * state.h - the craft state and the mass properties every model shares.
 *
 * Axes (paper's convention): earth axes North-East-Down, body axes X forward,
 * Y starboard, Z down.  The state is that of the centre of gravity (CG); the
 * cushion's geometric centre (GC) sits at mass.gc_offset_body_ft from it.
 * The state carries the body-to-NED matrix derived from its quaternion, as
 * the paper's equations-of-motion interface does ("transformation matrices
 * are used by the overland dynamics model").
 */
#ifndef LCAC_STATE_H
#define LCAC_STATE_H

#define LCAC_GRAVITY_FPS2 32.174

typedef struct lcac_craft_state {
    double pos_ned_ft[3];      /* CG position, North, East, Down, ft */
    double quat_bn[4];         /* attitude quaternion body->NED, (w, x, y, z), unit norm */
    double vel_body_fps[3];    /* CG velocity in body axes u, v, w, ft/s */
    double rate_body_rps[3];   /* body angular rates p, q, r, rad/s */
    double c_bn[3][3];         /* body->NED direction cosines, from quat_bn */
} lcac_craft_state;

/* Weight and balance (the paper's weight-and-balance interface). */
typedef struct lcac_mass_props {
    double gross_weight_lbf;     /* W, lbf */
    double mass_slug;            /* W / g, slug */
    double inertia_slugft2[3];   /* Ixx, Iyy, Izz about the CG, body axes, slug ft^2 */
    double ixz_slugft2;          /* product of inertia Ixz, slug ft^2 */
    double gc_offset_body_ft[3]; /* GC (centre of the cushion's top plane) relative to CG, body axes, ft */
} lcac_mass_props;

/* A force and a moment on the craft, body axes, moment about the CG. */
typedef struct lcac_wrench {
    double force_body_lbf[3];
    double moment_body_ftlbf[3];
} lcac_wrench;

/* Fill c_bn from quat_bn (normalising the quaternion first). */
void lcac_state_update_matrix(lcac_craft_state *s);

/* Set the attitude from Euler angles (rad; yaw-pitch-roll, 3-2-1) and update c_bn. */
void lcac_state_set_euler(lcac_craft_state *s, double roll_rad, double pitch_rad, double yaw_rad);

/* Euler angles (rad; 3-2-1) of the state's attitude. */
void lcac_state_euler(const lcac_craft_state *s, double *roll_rad, double *pitch_rad, double *yaw_rad);

/* The state tau_s ahead with its body velocities and rates held: the CG
 * moved by C_bn v tau, the attitude by the first-order quaternion step
 * q + tau/2 q (x) (0, w), renormalised.  Velocities and rates unchanged. */
void lcac_state_predict(const lcac_craft_state *s, double tau_s, lcac_craft_state *out);

/* True when every number of the state is finite and the quaternion is near unit norm. */
int lcac_state_is_valid(const lcac_craft_state *s);

#endif
