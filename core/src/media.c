/*
 * media.c - the media model: the ground under each skirt segment, the
 * special features near the craft and the collision volumes it reaches.
 *
 * The paper: "The media simulation system provides the terrain type under
 * the craft and location and size of objects on the terrain plane"
 * ("Interfaces to Other Simulation Systems"); "The terrain type changes
 * discretely with the craft movement from one terrain basis set to
 * another.  A coefficient of friction is used in overland dynamics in
 * association with each particular terrain type" ("Surface Data"); "A data
 * file with information on all the special feature cylinders ... is used
 * to determine which features are within the craft influence region"
 * ("Objects on the Terrain"); trees and buildings are collision volumes.
 *
 * One step, for one craft state:
 *   1. the grid pose (geometry.h) gives each skirt segment's ends in NED;
 *      the terrain at the segment's midpoint gives its type and, through
 *      the type table, its friction (off the database or over water: no
 *      friction, and the segment is counted as over water);
 *   2. the feature index gives the features whose circle comes within
 *      LCAC_INFLUENCE_RADIUS_FT of the GC (a margin that keeps a list one
 *      frame old valid);
 *   3. the hull rectangle (88 x 47 ft about the GC, body XY) taken to NED
 *      gives the collision volumes it overlaps.
 * Nothing is allocated: the step runs every frame.
 */
#include "lcac/media.h"

#include <stdio.h>
#include <string.h>

#include "lcac/vec3.h"

/* Type and friction at (north, east): water or off the database gives
 * friction 0 and returns 1.  A type the table does not hold is reported
 * as -1 (off the database). */
static int ground_at(const lcac_terrain_db *terrain, double north, double east, int *type,
                     double *friction)
{
    lcac_ground_point g;
    g.type = -1;
    if (terrain)
        lcac_terrain_query(terrain, north, east, &g);
    *type = g.type;
    *friction = 0.0;
    if (!terrain || g.type < 0 || g.type >= terrain->types.n_types) {
        *type = -1;
        return 1;
    }
    const lcac_terrain_type *t = &terrain->types.types[g.type];
    if (t->is_water)
        return 1;
    *friction = t->friction_coef;
    return 0;
}

/* Step 1: the ground at each skirt segment's midpoint. */
static void sample_segments(const lcac_terrain_db *terrain, const lcac_grid_pose *pose,
                            lcac_media_sample *out)
{
    const lcac_segment *seg = lcac_skirt_segments();
    out->water_segments = 0;
    for (int i = 0; i < LCAC_SKIRT_SEGMENTS; i++) {
        const double *a = pose->point_ned_ft[seg[i].a], *b = pose->point_ned_ft[seg[i].b];
        out->water_segments += ground_at(terrain, 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]),
                                         &out->type[i], &out->friction_coef[i]);
    }
}

/* Step 3: the hull's corners in NED (horizontal), then the volumes they
 * enclose or whose circle an edge passes through. */
static void find_collisions(const lcac_feature_db *features, const lcac_craft_state *s,
                            const double gc_ned[3], lcac_media_sample *out)
{
    static const double corner_sign[4][2] = {{1, -1}, {1, 1}, {-1, 1}, {-1, -1}};
    double corners[4][2];
    for (int k = 0; k < 4; k++) {
        const double body[3] = {corner_sign[k][0] * 0.5 * LCAC_HULL_LENGTH_FT,
                                corner_sign[k][1] * 0.5 * LCAC_HULL_BEAM_FT, 0.0};
        double ned[3];
        lcac_mat3_apply(ned, s->c_bn, body);
        corners[k][0] = gc_ned[0] + ned[0];
        corners[k][1] = gc_ned[1] + ned[1];
    }
    const size_t n = lcac_feature_db_collisions(features, (const double(*)[2])corners, 4,
                                                out->collisions, LCAC_MAX_COLLISIONS);
    out->n_collisions = n < LCAC_MAX_COLLISIONS ? n : LCAC_MAX_COLLISIONS;
}

/* The edges of the database within LCAC_EDGE_MARGIN_FT of any of the 25
 * grid points (all of them without a database). */
static int footprint_edges(const lcac_terrain_db *t, const lcac_grid_pose *pose)
{
    if (!t || t->rows < 2 || t->cols < 2)
        return LCAC_EDGE_NORTH | LCAC_EDGE_SOUTH | LCAC_EDGE_EAST | LCAC_EDGE_WEST;
    const double south = t->origin_north_ft + LCAC_EDGE_MARGIN_FT;
    const double north = t->origin_north_ft + (t->rows - 1) * t->cell_ft - LCAC_EDGE_MARGIN_FT;
    const double west = t->origin_east_ft + LCAC_EDGE_MARGIN_FT;
    const double east = t->origin_east_ft + (t->cols - 1) * t->cell_ft - LCAC_EDGE_MARGIN_FT;
    int edges = 0;
    for (int k = 0; k < LCAC_GRID_POINTS; k++) {
        const double n = pose->point_ned_ft[k][0], e = pose->point_ned_ft[k][1];
        edges |= (n > north ? LCAC_EDGE_NORTH : 0) | (n < south ? LCAC_EDGE_SOUTH : 0) |
                 (e > east ? LCAC_EDGE_EAST : 0) | (e < west ? LCAC_EDGE_WEST : 0);
    }
    return edges;
}

const char *lcac_media_edges_name(int off_edges, char *buf, size_t buf_size)
{
    static const char *const names[4] = {"north", "south", "east", "west"};
    size_t used = 0;
    int n = 0;
    if (buf_size == 0)
        return buf;
    buf[0] = '\0';
    for (int i = 0; i < 4; i++) {
        if (!(off_edges & (1 << i)) || used >= buf_size)
            continue;
        const int w = snprintf(buf + used, buf_size - used, "%s%s", n ? " and " : "", names[i]);
        used += w > 0 ? (size_t)w : 0;
        n++;
    }
    return buf;
}

int lcac_media_stop_reason(const lcac_media_sample *m, long long tick,
                           const double pos_ned_ft[3], char *err, size_t err_size)
{
    if (m->off_edges != 0) {
        char edges[40];
        snprintf(err, err_size,
                 "tick %lld: the craft reached the %s edge of the terrain database at N %.1f "
                 "E %.1f ft: the run ends here, where the terrain ends",
                 tick, lcac_media_edges_name(m->off_edges, edges, sizeof edges), pos_ned_ft[0],
                 pos_ned_ft[1]);
        return LCAC_MEDIA_STOP_OFF_DATABASE;
    }
    if (m->water_segments > 0) {
        snprintf(err, err_size,
                 "tick %lld: %d skirt segments over water at N %.1f E %.1f ft; the overwater "
                 "model is outside this project, so the overland run stops here",
                 tick, m->water_segments, pos_ned_ft[0], pos_ned_ft[1]);
        return LCAC_MEDIA_STOP_WATER;
    }
    return 0;
}

/*
 * One media frame for state s (its c_bn must be current), the GC at
 * gc_offset_body_ft from the CG.  terrain may be NULL (every segment off
 * the database); features may be NULL (no features, no collision volumes).
 * Features are copied in NED as the database holds them.  At most
 * LCAC_MAX_COLLISIONS collision indices are kept (the rest are dropped:
 * one is already an event).  Returns 0, or -1 when the influence region
 * holds more than LCAC_MAX_FEATURES_PER_STEP features (the first that many
 * are kept, n_features_total says how many there were).
 */
int lcac_media_step(const lcac_terrain_db *terrain, const lcac_feature_db *features,
                    const lcac_craft_state *s, const double gc_offset_body_ft[3], long long tick,
                    lcac_media_sample *out)
{
    lcac_grid_pose pose;
    memset(out, 0, sizeof *out);
    out->tick = tick;
    lcac_grid_pose_compute(&pose, s, gc_offset_body_ft, 0.0, 0.0);
    sample_segments(terrain, &pose, out);
    out->off_edges = footprint_edges(terrain, &pose);
    out->n_features_total =
        lcac_feature_db_query(features, pose.gc_ned_ft[0], pose.gc_ned_ft[1],
                              LCAC_INFLUENCE_RADIUS_FT, out->features, LCAC_MAX_FEATURES_PER_STEP,
                              NULL);
    out->n_features = out->n_features_total < LCAC_MAX_FEATURES_PER_STEP
                          ? out->n_features_total
                          : LCAC_MAX_FEATURES_PER_STEP;
    find_collisions(features, s, pose.gc_ned_ft, out);
    return out->n_features_total > LCAC_MAX_FEATURES_PER_STEP ? -1 : 0;
}
