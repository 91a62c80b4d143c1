/*
 * media.h - the media model: what the ground under the craft is (the
 * paper's media simulation system "provides the terrain type under the
 * craft and location and size of objects on the terrain plane").
 *
 * From the craft state: the terrain type and friction coefficient under
 * each of the 16 skirt segments (at the segment's middle: the type changes
 * discretely as the craft crosses a triangle boundary), the features within
 * the influence region (in NED, with a margin so that a list a frame old
 * still covers the craft), whether any segment is over water, and the
 * collision volumes the craft's footprint reaches.  This is the
 * federation's region-based filtering: each craft receives what lies near it.
 */
#ifndef LCAC_MEDIA_H
#define LCAC_MEDIA_H

#include "lcac/feature_db.h"
#include "lcac/geometry.h"
#include "lcac/state.h"
#include "lcac/terrain.h"

/* Half-diagonal of the cushion (44.7 ft) plus a margin for a frame of
 * motion at 60 knots (3.4 ft) and the craft's overhang: the region whose
 * features a frame-old list must hold. */
#define LCAC_INFLUENCE_RADIUS_FT 60.0
#define LCAC_MAX_COLLISIONS 16

/* The craft's footprint for collision volumes: the 88 ft x 47 ft hull,
 * centred on the GC in the body XY plane. */
#define LCAC_HULL_LENGTH_FT 88.0
#define LCAC_HULL_BEAM_FT 47.0

/* The database's edges, as bits of lcac_media_sample.off_edges. */
enum lcac_edge {
    LCAC_EDGE_NORTH = 1,
    LCAC_EDGE_SOUTH = 2,
    LCAC_EDGE_EAST = 4,
    LCAC_EDGE_WEST = 8,
};

/* A grid point this close to an edge counts as leaving the database: the
 * visual measures up to a frame after the media's state (dead-reckoned 4
 * ticks, 2.7 ft at 100 ft/s), and those heights must still be terrain. */
#define LCAC_EDGE_MARGIN_FT 6.0

typedef struct lcac_media_sample {
    long long tick;
    int type[LCAC_SKIRT_SEGMENTS];             /* -1 off the database */
    double friction_coef[LCAC_SKIRT_SEGMENTS];
    int water_segments;                        /* over water or off the database */
    int off_edges;                             /* lcac_edge bits the footprint reaches; 0 inside */
    lcac_feature features[LCAC_MAX_FEATURES_PER_STEP];
    size_t n_features;
    size_t n_features_total;                   /* in the region; > n_features means some were dropped */
    size_t collisions[LCAC_MAX_COLLISIONS];    /* indices into the feature db's collision list */
    size_t n_collisions;
} lcac_media_sample;

/* One media frame for state s.  Returns 0, or -1 when the influence region
 * holds more features than LCAC_MAX_FEATURES_PER_STEP: the sample then
 * holds the first LCAC_MAX_FEATURES_PER_STEP found and n_features_total
 * says how many there were, for the caller to report. */
int lcac_media_step(const lcac_terrain_db *terrain, const lcac_feature_db *features,
                    const lcac_craft_state *s, const double gc_offset_body_ft[3], long long tick,
                    lcac_media_sample *out);

/* "north", "south and east", ...: the edges in off_edges, into buf. */
const char *lcac_media_edges_name(int off_edges, char *buf, size_t buf_size);

/* Why the overland run cannot go on over the ground of sample m, which
 * overland reads at frame tick with the CG at pos_ned_ft: the footprint at
 * an edge of the terrain database (LCAC_MEDIA_STOP_OFF_DATABASE) or skirt
 * segments over water (LCAC_MEDIA_STOP_WATER), the message in err; or 0
 * when it can. */
enum lcac_media_stop {
    LCAC_MEDIA_STOP_WATER = -10,
    LCAC_MEDIA_STOP_OFF_DATABASE = -11,
};
int lcac_media_stop_reason(const lcac_media_sample *m, long long tick,
                           const double pos_ned_ft[3], char *err, size_t err_size);

#endif
