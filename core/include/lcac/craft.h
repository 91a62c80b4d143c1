/*
 * craft.h - the craft's parameters: everything the models need that is a
 * property of the LCAC rather than of the run.
 *
 * The values live in a parameter file (deploy/craft/lcac.yaml, read by
 * config.h); nothing here has a default in code, so the file is the single
 * place where the craft is described, as JSBSim keeps an aircraft in data.
 * Field names carry their units.
 */
#ifndef LCAC_CRAFT_H
#define LCAC_CRAFT_H

/* The largest terrain friction coefficient any terrain type may have: the
 * friction speed band is checked against it (lcac_craft_params_check) so a
 * 30 Hz frame of friction never reverses the craft's velocity. */
#define LCAC_FRICTION_COEF_MAX 0.8

/* The rudders' travel either way, deg: the range of the rudder control
 * (propulsion.h) and the end of the lift curve's post-stall line. */
#define LCAC_RUDDER_MAX_DEG 30.0
/* The largest skirt drag coefficient on cushion (a share of the weight). */
#define LCAC_SKIRT_DRAG_COEF_MAX 0.5

typedef struct lcac_craft_params {
    /* air */
    double air_density_slugft3;     /* rho_a */
    double p_atm_psf;               /* ambient pressure, absolute */
    double gamma;                   /* ratio of specific heats */
    double discharge_coef;          /* C_OD, every orifice */

    /* cushion and skirt */
    double skirt_height_ft;         /* hull plane to peripheral skirt edge (5 ft) */
    double seal_lift_ft;            /* stability-seal edge above the skirt edge */
    double deform_loss_factor;      /* escape area lost per unit deflected area on a segment */
    double skirt_leak_area_ft2;     /* open however hard the skirt presses: fingers do not seal */
    double min_depth_ft;            /* floor on a cell's effective depth, keeps V > 0 */
    double bag_volume_ft3;          /* constant inflated bag volume */
    double feed_area_ft2;           /* total bag-to-cushion feed area, split by compartment area */

    /* skirt contact friction */
    double skirt_friction_weight_fraction; /* share of W pressing on a fully deflected skirt */
    double skirt_full_deflection_ft;       /* mean deflection at which the skirt load saturates */
    double skirt_deflection_rate_s;        /* weight of the deflection rate, s (load ~ d + t*d') */
    double friction_speed_band_fps;        /* friction ramps in over this speed, no chatter */

    /* hull contact when off cushion (25 hull points, totals over all points) */
    double hull_stiffness_lbfft;    /* lbf per ft of penetration, all points together */
    double hull_damping_lbfsft;     /* lbf per ft/s, all points together */

    /* the pressure solution (core/src/pressure.c): 0 solves the four
     * continuity equations simultaneously (the default); N > 0 runs N of the
     * paper's one-cushion-at-a-time sweeps, made convergent by a common
     * change of all four pressures first (pressure.c), then the bag */
    int pressure_sweeps;

    /* lift fans (four, one bag) */
    int fan_count;
    double fan_shutoff_pressure_psf; /* P0 of P = P0 ((N/Nd)^2 - (Q/Q0)^2) */
    double fan_flow_scale_cfs;       /* Q0 of the fan curve */
    double fan_design_speed_rpm;     /* Nd */
    double fan_lag_s;                /* first-order lag of fan speed behind its command */
    double fan_min_slope_flow_cfs;   /* flow below which the slope dQ/dP is held finite */

    /* propellers (two, aft, ducted: momentum theory, propeller.c) and bow thrusters (two, forward) */
    double prop_shaft_power_hp;      /* each, at full pitch (550 ft lbf/s per hp) */
    double prop_disc_diameter_ft;    /* duct exit = disc, so the slipstream leaves at disc speed */
    double prop_efficiency;          /* ideal (momentum) power / shaft power, (0, 1] */
    double prop_position_body_ft[3]; /* starboard propeller from the GC; port is mirrored in Y */
    double bow_thruster_max_lbf;     /* each */
    double bow_thruster_position_body_ft[3]; /* starboard thruster from the GC; port mirrored */

    /* rudders (one in each propeller's slipstream, rudder.c) */
    double rudder_area_ft2;          /* each: the blades behind one propeller */
    double rudder_lift_slope_per_rad; /* dC_L/d(deflection) below the stall */
    double rudder_stall_deg;         /* C_L peaks here, then falls toward full travel */
    double rudder_post_stall_lift_fraction; /* C_L at full travel / C_L at the stall */
    double rudder_position_body_ft[3]; /* starboard rudder's centre of pressure from the GC */

    /* resistance on cushion (resistance.c): profile drag and skirt drag */
    double aero_cda_x_ft2;           /* drag area C_d A fore and aft (hull, superstructure, skirt) */
    double aero_cda_y_ft2;           /* drag area C_d A sideways */
    double aero_centre_body_ft[3];   /* centre of pressure of the profile drag from the GC */
    double skirt_drag_gap_scale_ft;  /* skirt drag ~ exp(-mean gap / this scale) */
    double skirt_drag_speed_band_fps; /* skirt drag ramps in over this speed (air film at low speed) */

    /* body: inertia from gross weight through radii of gyration */
    double gyration_radius_ft[3];    /* kx, ky, kz: I = m k^2 */
    double gc_height_below_cg_ft;    /* the cushion plane's GC below the CG (body +Z) */
} lcac_craft_params;

/*
 * Check ranges and the relations between values (for instance that the
 * friction speed band is wide enough for a 30 Hz frame).  Returns 0, or -1
 * with a message naming the offending key written to err.
 */
int lcac_craft_params_check(const lcac_craft_params *p, char *err, int err_size);

#endif
