/*
 * scenario.h - one run: the terrain, the features on it, the terrain types,
 * the load, the initial state and a timeline of pilot controls.
 * Scenarios are files (deploy/scenarios/NAME.yaml, read by config.h).
 */
#ifndef LCAC_SCENARIO_H
#define LCAC_SCENARIO_H

#include <stddef.h>

#include "lcac/feature.h"
#include "lcac/collision.h"
#include "lcac/propulsion.h"
#include "lcac/terrain_analytic.h"

#define LCAC_MAX_TERRAIN_TYPES 16
#define LCAC_NAME_LEN 48

typedef struct lcac_terrain_type {
    char name[LCAC_NAME_LEN];
    double friction_coef;   /* skirt and hull on this ground */
    int is_water;           /* the overland model does not apply here */
    double skirt_drag_coef; /* skirt drag on cushion at zero gap, share of the weight */
} lcac_terrain_type;

typedef struct lcac_terrain_types {
    lcac_terrain_type types[LCAC_MAX_TERRAIN_TYPES];
    int n_types;
} lcac_terrain_types;

/* Index of a type by name, or -1. */
int lcac_terrain_types_find(const lcac_terrain_types *t, const char *name);

enum lcac_start_mode {
    LCAC_START_TRIM = 0,     /* on cushion, at the KINSOL hover equilibrium */
    LCAC_START_RESTING = 1,  /* off cushion: fans stopped, hull resting on the ground */
};

/* Controls at a time; between keyframes they are interpolated linearly. */
typedef struct lcac_control_keyframe {
    double t_s;
    lcac_controls controls;
} lcac_control_keyframe;

/* The instructor's timeline (the federation applies it; lcac-sim, which
 * has no instructor, ignores it).  at_s is the run's logical time, which a
 * reset does not restart. */
enum lcac_instructor_command {
    LCAC_INSTRUCT_FREEZE = 0, /* hold the state; RUN again after hold_s of wall-clock time */
    LCAC_INSTRUCT_RESET = 1,  /* back to the initial conditions */
    LCAC_INSTRUCT_SAVE = 2,   /* every federate's state, as `name` */
    LCAC_INSTRUCT_RESTORE = 3, /* back to the save `name` */
    LCAC_INSTRUCT_REWIND = 4   /* back to the run as it was at to_s (the federation's snapshots) */
};

typedef struct lcac_instructor_event {
    double at_s;                          /* run time, s */
    enum lcac_instructor_command command;
    double hold_s;                        /* FREEZE: wall-clock seconds frozen */
    char name[LCAC_NAME_LEN];             /* SAVE, RESTORE: the save's name */
    double to_s;                          /* REWIND: the run time to go back to, s (< at_s) */
} lcac_instructor_event;

#define LCAC_DESCRIPTION_LEN 160

/* Where the terrain lies on the Earth when a scenario does not say: the
 * WGS84 point of its north 0, east 0, altitude 0, off the coast of Camp
 * Pendleton, California, home of the US Navy's West Coast LCACs. */
#define LCAC_ORIGIN_DEFAULT_LAT_DEG 33.3
#define LCAC_ORIGIN_DEFAULT_LON_DEG (-117.5)
#define LCAC_ORIGIN_DEFAULT_ALT_M 0.0
#define LCAC_PATH_LEN 256

typedef struct lcac_scenario {
    char name[LCAC_NAME_LEN];
    char description[LCAC_DESCRIPTION_LEN];
    double duration_s;
    /* The ground: a terrain database file (terrain.h) when database[0] is
     * set - a path, relative to the scenario file's folder, or a built-in
     * name such as "beach.ltdb" - else the analytic terrain below, laid on
     * the 41 ft triangle grid over extent_ft (south, north, west, east). */
    char database[LCAC_PATH_LEN];
    char features_file[LCAC_PATH_LEN]; /* the database's feature file (feature_db.h); "" none */
    char base_dir[LCAC_PATH_LEN];    /* folder of the scenario file ("" for built-ins) */
    double extent_ft[4];
    lcac_analytic_terrain terrain;
    lcac_terrain_types types;
    lcac_feature *features;          /* NED; owned, freed by lcac_scenario_destroy */
    size_t n_features;
    double gross_weight_lbf;
    double cg_shift_body_ft[3];
    enum lcac_start_mode start;
    double start_north_ft, start_east_ft, start_heading_rad;
    double start_speed_fps;          /* initial forward speed u, ft/s */
    lcac_control_keyframe *keyframes; /* ascending t_s; owned */
    size_t n_keyframes;
    int heading_hold;                /* the pilot holds heading_hold_rad (pilot.h) */
    double heading_hold_rad;
    int track_hold;                  /* and the line through the start along it */
    lcac_collision_volume *collisions; /* trees, buildings: events, never forces; owned */
    size_t n_collisions;
    lcac_instructor_event *instructor; /* ascending at_s; owned */
    size_t n_instructor;
    /* The WGS84 geodetic point of the terrain's north 0, east 0, altitude 0;
     * the terrain's north, east and down are the local tangent plane there. */
    double origin_lat_deg, origin_lon_deg, origin_alt_m;
    int origin_given; /* the file's own `origin:`; else the default, or the database's */
} lcac_scenario;

/* Controls at time t_s: held before the first and after the last keyframe. */
void lcac_scenario_controls_at(const lcac_scenario *s, double t_s, lcac_controls *out);

void lcac_scenario_destroy(lcac_scenario *s);

#endif
