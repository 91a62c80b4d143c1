/*
 * ground.h - the ground a run happens on: a terrain database (terrain.h)
 * and its special features and collision volumes (feature_db.h).
 *
 * Every run uses a triangle database, so lcac-sim and the federation see
 * the same ground: a scenario names a database file, or its analytic
 * terrain (flat, slope, undulation) is laid on the 41 ft triangle grid over
 * the scenario's extent, each vertex on the analytic surface and each
 * triangle typed at its centroid.  The scenario's features are set on the
 * database's surface (their base Down recomputed from it).
 */
#ifndef LCAC_GROUND_H
#define LCAC_GROUND_H

#include <stddef.h>

#include "lcac/feature_db.h"
#include "lcac/scenario.h"
#include "lcac/terrain.h"

typedef struct lcac_ground {
    lcac_terrain_db terrain;
    lcac_feature_db features;
} lcac_ground;

/* Build the scenario's ground.  0, or -1 with a message in err. */
int lcac_ground_build(const lcac_scenario *sc, lcac_ground *g, char *err, size_t err_size);
void lcac_ground_destroy(lcac_ground *g);

/* A scenario with no `origin:` of its own whose terrain database knows its
 * place on the Earth (made from a georeferenced DEM) takes the database's
 * geodetic point as its origin.  0 (the origin unchanged when the file
 * gave one, the terrain is analytic or the database has none), or -1 with
 * a message when the database does not load. */
int lcac_ground_take_origin(lcac_scenario *sc, char *err, size_t err_size);

/* Terrain altitude for lcac_terrain_alt_fn users; ctx is the lcac_ground. */
double lcac_ground_alt_ft(const void *ctx, double north_ft, double east_ft);

#endif
