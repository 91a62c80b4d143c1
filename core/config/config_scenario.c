/*
 * config_scenario.c - a scenario file (deploy/scenarios/NAME.yaml) into an
 * lcac_scenario: the analytic terrain and its type bands, the special
 * features standing on it, the load, the start and the pilot's timeline.
 *
 *     name: hover                          required, shorter than LCAC_NAME_LEN
 *     description: "..."                   optional
 *     duration_s: 20                       required, (0, 86400]: a day
 *     terrain: {kind, base_alt_ft, slope_north, slope_east, amplitude_ft,
 *               wavelength_ft, wave_heading_deg, type, type_bands}
 *     features: [{north_ft, east_ft, radius_ft, height_ft, type, count,
 *                 step_north_ft, step_east_ft}, ...]      optional
 *     weight: {gross_weight_lbf, cg_shift_body_ft}
 *     start: {mode, north_ft, east_ft, heading_deg, speed_fps}
 *     controls: [{t_s, lift_throttle, prop_pitch, bow_thrust, bow_azimuth_deg,
 *                 rudder_deg}, ...]
 *
 * Degrees in the file are radians in the struct, except rudder_deg, which
 * the controls keep in degrees.  A feature entry with a
 * count stands for that many cylinders (an object, "Objects on the
 * Terrain"), each shifted by the step from the one before; each stands on
 * the terrain, its base Down being minus the terrain's altitude at its
 * centre.  No two cylinders may overlap in plan (the paper's objects are
 * non-overlapping cylinders; the escape-area model counts each once).
 *
 * On any error the message names file, line and key, what was allocated is
 * freed and *out is left zeroed.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lcac/config.h"
#include "yaml_doc.h"

#define DEG_TO_RAD (3.14159265358979323846 / 180.0)

/* A training exercise in real time lasts hours: a day at most. */
#define SCENARIO_MAX_DURATION_S 86400.0
#define SCENARIO_MIN_WEIGHT_LBF 150000.0
#define SCENARIO_MAX_WEIGHT_LBF 450000.0
/* Limits that keep a typing error from asking for gigabytes. */
#define SCENARIO_MAX_COUNT    10000  /* cylinders in one feature entry */
#define SCENARIO_MAX_FEATURES 100000 /* cylinders in the whole scenario */
/* Two cylinders overlap when their centres are closer than r1 + r2 - this. */
#define SCENARIO_OVERLAP_TOL_FT 1e-9

/* Where each cylinder came from, for the overlap message. */
typedef struct cylinder_origin {
    size_t entry; /* index in the features sequence */
    int k;        /* cylinder within the entry, from 0 */
} cylinder_origin;

static int in_range(const lcac_ymap *m, const char *key, double v, double lo, double hi)
{
    if (v >= lo && v <= hi)
        return 0;
    return lcac_ymap_fail(m, key, "must be in [%g, %g], got %g", lo, hi, v);
}

/* A terrain-type name from key into its index; the message lists the known names. */
static int type_index(const lcac_ymap *m, const char *key, const lcac_terrain_types *types,
                      int *out)
{
    char name[LCAC_NAME_LEN], known[256] = "";
    size_t used = 0;
    int i;

    if (lcac_ymap_string(m, key, name, sizeof name) != 0)
        return -1;
    *out = lcac_terrain_types_find(types, name);
    if (*out >= 0)
        return 0;
    for (i = 0; i < types->n_types && used + 2 < sizeof known; i++) {
        int w = snprintf(known + used, sizeof known - used, "%s%s", i ? ", " : "",
                         types->types[i].name);
        if (w < 0)
            break;
        used += (size_t)w;
    }
    return lcac_ymap_fail(m, key, "unknown terrain type '%s' (the types are: %s)", name, known);
}

/* ---- name, description, duration ---------------------------------------- */

static int read_header(const lcac_ymap *root, lcac_scenario *s)
{
    if (lcac_ymap_string(root, "name", s->name, sizeof s->name) != 0 ||
        lcac_ymap_string_opt(root, "description", s->description, sizeof s->description) != 0 ||
        lcac_ymap_number(root, "duration_s", &s->duration_s) != 0)
        return -1;
    if (s->name[0] == '\0')
        return lcac_ymap_fail(root, "name", "a scenario needs a name");
    if (!(s->duration_s > 0.0 && s->duration_s <= SCENARIO_MAX_DURATION_S))
        return lcac_ymap_fail(root, "duration_s", "must be in (0, %g] s, got %g",
                              SCENARIO_MAX_DURATION_S, s->duration_s);
    return 0;
}

/* ---- terrain ------------------------------------------------------------ */

static int read_kind(const lcac_ymap *tm, lcac_analytic_terrain *t)
{
    char kind[32];

    if (lcac_ymap_string(tm, "kind", kind, sizeof kind) != 0)
        return -1;
    if (strcmp(kind, "flat") == 0)
        t->kind = LCAC_TERRAIN_FLAT;
    else if (strcmp(kind, "slope") == 0)
        t->kind = LCAC_TERRAIN_SLOPE;
    else if (strcmp(kind, "undulation") == 0)
        t->kind = LCAC_TERRAIN_UNDULATION;
    else
        return lcac_ymap_fail(tm, "kind",
                              "unknown terrain kind '%s' (flat, slope, undulation or database)",
                              kind);
    return 0;
}

/* Keys that belong to one kind only are an error with any other kind. */
static int only_for(const lcac_ymap *tm, const char *key, int is_kind, const char *kind)
{
    if (is_kind || !lcac_ymap_get(tm, key))
        return 0;
    return lcac_ymap_fail(tm, key, "given for a terrain that is not kind %s", kind);
}

static int read_shape(const lcac_ymap *tm, lcac_analytic_terrain *t)
{
    int slope = t->kind == LCAC_TERRAIN_SLOPE, wave = t->kind == LCAC_TERRAIN_UNDULATION;
    double heading_deg = 0.0;

    if (only_for(tm, "slope_north", slope, "slope") || only_for(tm, "slope_east", slope, "slope") ||
        only_for(tm, "amplitude_ft", wave, "undulation") ||
        only_for(tm, "wavelength_ft", wave, "undulation") ||
        only_for(tm, "wave_heading_deg", wave, "undulation"))
        return -1;
    if (lcac_ymap_number_opt(tm, "base_alt_ft", &t->base_alt_ft) != 0 ||
        lcac_ymap_number_opt(tm, "slope_north", &t->slope_north) != 0 ||
        lcac_ymap_number_opt(tm, "slope_east", &t->slope_east) != 0)
        return -1;
    if (!wave)
        return 0;
    if (lcac_ymap_number(tm, "amplitude_ft", &t->amplitude_ft) != 0 ||
        lcac_ymap_number(tm, "wavelength_ft", &t->wavelength_ft) != 0 ||
        lcac_ymap_number_opt(tm, "wave_heading_deg", &heading_deg) != 0)
        return -1;
    if (!(t->amplitude_ft >= 0.0))
        return lcac_ymap_fail(tm, "amplitude_ft", "must be >= 0, got %g", t->amplitude_ft);
    if (!(t->wavelength_ft > 0.0))
        return lcac_ymap_fail(tm, "wavelength_ft", "must be > 0, got %g", t->wavelength_ft);
    t->wave_heading_rad = heading_deg * DEG_TO_RAD;
    return 0;
}

static int read_bands(const lcac_ymap *tm, const lcac_terrain_types *types,
                      lcac_analytic_terrain *t)
{
    static const char *const keys[] = {"north_from_ft", "type", NULL};
    yaml_node_t *seq;
    size_t i, n;

    if (lcac_ymap_seq_opt(tm, "type_bands", &seq, &n) != 0)
        return -1;
    if (n > LCAC_MAX_TYPE_BANDS)
        return lcac_ymap_fail(tm, "type_bands", "%zu bands, at most %d", n, LCAC_MAX_TYPE_BANDS);
    for (i = 0; i < n; i++) {
        lcac_type_band *b = &t->bands[i];
        lcac_ymap bm;
        if (lcac_ymap_item(tm, "type_bands", seq, i, keys, &bm) != 0 ||
            lcac_ymap_number(&bm, "north_from_ft", &b->north_from_ft) != 0 ||
            type_index(&bm, "type", types, &b->type) != 0)
            return -1;
        if (i > 0 && !(b->north_from_ft > t->bands[i - 1].north_from_ft))
            return lcac_ymap_fail(&bm, "north_from_ft",
                                  "bands must be in ascending north_from_ft: %g follows %g",
                                  b->north_from_ft, t->bands[i - 1].north_from_ft);
        t->n_bands = (int)i + 1;
    }
    return 0;
}

/* kind: database - the ground is a terrain database file; no shape keys. */
static int read_database(const lcac_ymap *tm, lcac_scenario *s)
{
    static const char *const shape[] = {"base_alt_ft", "slope_north",  "slope_east",
                                        "amplitude_ft", "wavelength_ft", "wave_heading_deg",
                                        "type",        "type_bands",   "extent_ft", NULL};
    for (int i = 0; shape[i]; i++)
        if (only_for(tm, shape[i], 0, "flat, slope or undulation"))
            return -1;
    if (lcac_ymap_string(tm, "file", s->database, sizeof s->database) != 0 ||
        lcac_ymap_string_opt(tm, "features_file", s->features_file, sizeof s->features_file) != 0)
        return -1;
    if (s->database[0] == '\0')
        return lcac_ymap_fail(tm, "file", "must name a terrain database file");
    s->terrain.kind = LCAC_TERRAIN_FLAT;
    return 0;
}

/* The analytic terrain's extent on the triangle grid (default: a strip
 * 5,000 ft long and 2,000 ft wide from 1,000 ft south of the origin). */
static int read_extent(const lcac_ymap *tm, lcac_scenario *s)
{
    static const double defaults[4] = {-1000.0, 4000.0, -1000.0, 1000.0};
    double *x = s->extent_ft;
    for (int i = 0; i < 4; i++)
        x[i] = defaults[i];
    if (lcac_ymap_numbers_opt(tm, "extent_ft", 4, x) != 0)
        return -1;
    if (!(x[1] - x[0] >= 200.0 && x[3] - x[2] >= 200.0 && x[1] - x[0] <= 200000.0 &&
          x[3] - x[2] <= 200000.0))
        return lcac_ymap_fail(tm, "extent_ft",
                              "[south, north, west, east] must span 200 ft to 200,000 ft each way");
    return 0;
}

static int read_terrain(const lcac_ymap *root, const lcac_terrain_types *types, lcac_scenario *s)
{
    static const char *const keys[] = {
        "kind",          "base_alt_ft",      "slope_north", "slope_east", "amplitude_ft",
        "wavelength_ft", "wave_heading_deg", "type",        "type_bands", "extent_ft",
        "file",          "features_file",    NULL};
    lcac_analytic_terrain *t = &s->terrain;
    lcac_ymap tm;
    char kind[32];

    if (lcac_ymap_map(root, "terrain", keys, &tm) != 0 ||
        lcac_ymap_string(&tm, "kind", kind, sizeof kind) != 0)
        return -1;
    if (strcmp(kind, "database") == 0)
        return read_database(&tm, s);
    if (only_for(&tm, "file", 0, "database") || only_for(&tm, "features_file", 0, "database"))
        return -1;
    if (read_kind(&tm, t) != 0 || read_shape(&tm, t) != 0 || read_extent(&tm, s) != 0 ||
        type_index(&tm, "type", types, &t->default_type) != 0)
        return -1;
    return read_bands(&tm, types, t);
}

/* ---- features ----------------------------------------------------------- */

/* Room for more cylinders in s->features and origin (capacity *cap). */
static int grow_features(lcac_scenario *s, cylinder_origin **origin, size_t *cap, size_t more)
{
    size_t ncap = *cap ? *cap : 16;
    lcac_feature *nf;
    cylinder_origin *no;

    if (s->n_features + more <= *cap)
        return 0;
    while (ncap < s->n_features + more)
        ncap *= 2;
    nf = realloc(s->features, ncap * sizeof *nf);
    if (!nf)
        return -1;
    s->features = nf;
    no = realloc(*origin, ncap * sizeof *no);
    if (!no)
        return -1;
    *origin = no;
    *cap = ncap;
    return 0;
}

/* Append the entry's count cylinders to s->features, growing the arrays. */
static int read_feature(const lcac_ymap *root, yaml_node_t *seq, size_t i, lcac_scenario *s,
                        cylinder_origin **origin, size_t *cap)
{
    static const char *const keys[] = {"north_ft",      "east_ft",      "radius_ft",
                                       "height_ft",     "type",         "count",
                                       "step_north_ft", "step_east_ft", NULL};
    double north, east, radius, height, step_n = 0.0, step_e = 0.0;
    int type = 0, count = 1, k;
    lcac_ymap fm;

    if (lcac_ymap_item(root, "features", seq, i, keys, &fm) != 0 ||
        lcac_ymap_number(&fm, "north_ft", &north) != 0 ||
        lcac_ymap_number(&fm, "east_ft", &east) != 0 ||
        lcac_ymap_number(&fm, "radius_ft", &radius) != 0 ||
        lcac_ymap_number(&fm, "height_ft", &height) != 0 ||
        lcac_ymap_int_opt(&fm, "type", &type) != 0 ||
        lcac_ymap_int_opt(&fm, "count", &count) != 0 ||
        lcac_ymap_number_opt(&fm, "step_north_ft", &step_n) != 0 ||
        lcac_ymap_number_opt(&fm, "step_east_ft", &step_e) != 0)
        return -1;
    if (!(radius > 0.0 && radius < LCAC_FEATURE_MAX_RADIUS_FT))
        return lcac_ymap_fail(&fm, "radius_ft", "must be in (0, %g) ft, exclusive, got %g",
                              LCAC_FEATURE_MAX_RADIUS_FT, radius);
    if (height == 0.0)
        return lcac_ymap_fail(&fm, "height_ft",
                              "must not be zero (positive stands up, negative is a ditch)");
    if (type < 0)
        return lcac_ymap_fail(&fm, "type", "must be >= 0, got %d", type);
    if (count < 1 || count > SCENARIO_MAX_COUNT)
        return lcac_ymap_fail(&fm, "count", "must be from 1 to %d, got %d", SCENARIO_MAX_COUNT,
                              count);
    if (s->n_features + (size_t)count > SCENARIO_MAX_FEATURES)
        return lcac_ymap_fail(&fm, "count", "more than %d cylinders in the scenario",
                              SCENARIO_MAX_FEATURES);
    if (grow_features(s, origin, cap, (size_t)count) != 0)
        return lcac_ymap_fail(root, "features", "out of memory");
    for (k = 0; k < count; k++) {
        lcac_feature *f = &s->features[s->n_features];
        double n = north + k * step_n, e = east + k * step_e;
        if (!isfinite(n) || !isfinite(e))
            return lcac_ymap_fail(&fm, "count", "cylinder %d lies at a non-finite position", k);
        f->base_ned_ft[0] = n;
        f->base_ned_ft[1] = e;
        f->base_ned_ft[2] = -lcac_analytic_terrain_alt_ft(&s->terrain, n, e);
        f->radius_ft = radius;
        f->height_ft = height;
        f->type = type;
        (*origin)[s->n_features].entry = i;
        (*origin)[s->n_features].k = k;
        s->n_features++;
    }
    return 0;
}

static int overlaps(const lcac_feature *a, const lcac_feature *b, double *dist)
{
    *dist = hypot(a->base_ned_ft[0] - b->base_ned_ft[0], a->base_ned_ft[1] - b->base_ned_ft[1]);
    return *dist < a->radius_ft + b->radius_ft - SCENARIO_OVERLAP_TOL_FT;
}

static int overlap_fail(const lcac_ymap *root, yaml_node_t *seq, const lcac_scenario *s,
                        const cylinder_origin *origin, size_t first, size_t second, double dist)
{
    const cylinder_origin *a = &origin[first], *b = &origin[second];
    const lcac_feature *fa = &s->features[first], *fb = &s->features[second];
    char key[LCAC_YDOC_PATH_LEN], other[LCAC_YDOC_PATH_LEN + 32];
    yaml_document_t *doc = &root->d->doc;
    yaml_node_t *na = yaml_document_get_node(doc, seq->data.sequence.items.start[a->entry]);
    yaml_node_t *nb = yaml_document_get_node(doc, seq->data.sequence.items.start[b->entry]);

    snprintf(key, sizeof key, "features[%zu]", b->entry);
    if (a->entry == b->entry)
        snprintf(other, sizeof other, "cylinder %d of the same feature", a->k);
    else
        snprintf(other, sizeof other, "cylinder %d of features[%zu] (line %d)", a->k, a->entry,
                 lcac_ydoc_line(na));
    return lcac_ydoc_fail(root->d, lcac_ydoc_line(nb), key,
                          "cylinder %d overlaps %s: centres %.6g ft apart, radii %g + %g ft", b->k,
                          other, dist, fb->radius_ft, fa->radius_ft);
}

/*
 * The overlap check's spatial index: a hash of square cells as wide as two
 * maximum radii, so that two cylinders that overlap lie in the same or in
 * neighbouring cells.  Each bucket is a list of cylinder indices threaded
 * through next[]; cells that share a bucket only cost extra distance tests.
 */
#define GRID_CELL_FT (2.0 * LCAC_FEATURE_MAX_RADIUS_FT)

typedef struct overlap_grid {
    size_t *head; /* per bucket: 1 + the latest cylinder in it, 0 when empty */
    size_t *next; /* per cylinder: 1 + the one before it in its bucket, 0 at the end */
    size_t mask;  /* buckets - 1, a power of two minus one */
} overlap_grid;

static long long grid_cell(double x)
{
    double c = floor(x / GRID_CELL_FT);
    return c > 1e15 ? (long long)1e15 : c < -1e15 ? (long long)-1e15 : (long long)c;
}

static size_t grid_bucket(const overlap_grid *g, long long cn, long long ce)
{
    unsigned long long h = (unsigned long long)cn * 0x9E3779B97F4A7C15ull ^
                           (unsigned long long)ce * 0xC2B2AE3D27D4EB4Full;
    return (size_t)(h ^ (h >> 29)) & g->mask;
}

/* The earliest cylinder before j (in file order) that j overlaps, or (size_t)-1. */
static size_t grid_first_overlap(const overlap_grid *g, const lcac_scenario *s, size_t j,
                                 double *dist)
{
    const lcac_feature *f = &s->features[j];
    long long cn = grid_cell(f->base_ned_ft[0]), ce = grid_cell(f->base_ned_ft[1]);
    size_t first = (size_t)-1, k;
    double d;
    int dn, de;

    for (dn = -1; dn <= 1; dn++)
        for (de = -1; de <= 1; de++)
            for (k = g->head[grid_bucket(g, cn + dn, ce + de)]; k; k = g->next[k - 1])
                if (k - 1 < first && overlaps(&s->features[k - 1], f, &d)) {
                    first = k - 1;
                    *dist = d;
                }
    return first;
}

/*
 * No two cylinders may overlap.  The cylinders are taken in file order,
 * each tested against those before it in its neighbourhood of the grid, so
 * the first cylinder of the file that overlaps an earlier one is reported
 * (with the earliest it overlaps), whatever the geometry.
 */
static int check_overlaps(const lcac_ymap *root, yaml_node_t *seq, const lcac_scenario *s,
                          const cylinder_origin *origin)
{
    size_t n = s->n_features, buckets = 16, j, first = (size_t)-1;
    double dist = 0.0;
    overlap_grid g;

    if (n < 2)
        return 0;
    while (buckets < 2 * n)
        buckets *= 2;
    g.mask = buckets - 1;
    g.head = calloc(buckets, sizeof *g.head);
    g.next = calloc(n, sizeof *g.next);
    if (!g.head || !g.next) {
        free(g.head);
        free(g.next);
        return lcac_ymap_fail(root, "features", "out of memory");
    }
    for (j = 0; j < n; j++) {
        const double *c = s->features[j].base_ned_ft;
        size_t b = grid_bucket(&g, grid_cell(c[0]), grid_cell(c[1]));
        first = grid_first_overlap(&g, s, j, &dist);
        if (first != (size_t)-1)
            break;
        g.next[j] = g.head[b];
        g.head[b] = j + 1;
    }
    free(g.head);
    free(g.next);
    if (first == (size_t)-1)
        return 0;
    return overlap_fail(root, seq, s, origin, first, j, dist);
}

static int read_features(const lcac_ymap *root, lcac_scenario *s)
{
    cylinder_origin *origin = NULL;
    yaml_node_t *seq;
    size_t i, n, cap = 0;
    int rc;

    if (lcac_ymap_seq_opt(root, "features", &seq, &n) != 0)
        return -1;
    for (i = 0, rc = 0; rc == 0 && i < n; i++)
        rc = read_feature(root, seq, i, s, &origin, &cap);
    if (rc == 0)
        rc = check_overlaps(root, seq, s, origin);
    free(origin);
    return rc;
}

/* collisions: trees, buildings - upright cylinders the craft must not reach. */
static int read_collisions(const lcac_ymap *root, lcac_scenario *s)
{
    static const char *const keys[] = {"north_ft", "east_ft", "radius_ft", "height_ft", "name",
                                       NULL};
    yaml_node_t *seq;
    size_t n;
    if (lcac_ymap_seq_opt(root, "collisions", &seq, &n) != 0)
        return -1;
    if (n == 0)
        return 0;
    if (n > 10000)
        return lcac_ymap_fail(root, "collisions", "%zu collision volumes, at most 10000", n);
    s->collisions = calloc(n, sizeof *s->collisions);
    if (!s->collisions)
        return lcac_ymap_fail(root, "collisions", "out of memory");
    for (size_t i = 0; i < n; i++) {
        lcac_collision_volume *c = &s->collisions[i];
        lcac_ymap cm;
        if (lcac_ymap_item(root, "collisions", seq, i, keys, &cm) != 0 ||
            lcac_ymap_number(&cm, "north_ft", &c->north_ft) != 0 ||
            lcac_ymap_number(&cm, "east_ft", &c->east_ft) != 0 ||
            lcac_ymap_number(&cm, "radius_ft", &c->radius_ft) != 0 ||
            lcac_ymap_number(&cm, "height_ft", &c->height_ft) != 0 ||
            lcac_ymap_string(&cm, "name", c->name, sizeof c->name) != 0 ||
            in_range(&cm, "north_ft", c->north_ft, -1e7, 1e7) != 0 ||
            in_range(&cm, "east_ft", c->east_ft, -1e7, 1e7) != 0)
            return -1;
        if (!(c->radius_ft > 0.0 && c->radius_ft <= 500.0))
            return lcac_ymap_fail(&cm, "radius_ft", "must be in (0, 500] ft, got %g", c->radius_ft);
        if (!(c->height_ft > 0.0))
            return lcac_ymap_fail(&cm, "height_ft", "must be > 0, got %g", c->height_ft);
        s->n_collisions = i + 1;
    }
    return 0;
}

/* An event's command and the keys it takes: freeze with hold_s; reset;
 * save and restore with a name; rewind with to_s, before at_s. */
static int read_event_command(lcac_ymap *em, const char *command, lcac_instructor_event *e)
{
    static const struct { const char *word; enum lcac_instructor_command c; } known[] = {
        {"freeze", LCAC_INSTRUCT_FREEZE}, {"reset", LCAC_INSTRUCT_RESET},
        {"save", LCAC_INSTRUCT_SAVE},     {"restore", LCAC_INSTRUCT_RESTORE},
        {"rewind", LCAC_INSTRUCT_REWIND}};
    size_t k = 0;
    while (k < sizeof known / sizeof known[0] && strcmp(command, known[k].word) != 0)
        k++;
    if (k == sizeof known / sizeof known[0])
        return lcac_ymap_fail(em, "command",
                              "unknown command '%s' (freeze, reset, save, restore or rewind)",
                              command);
    e->command = known[k].c;
    if (e->command != LCAC_INSTRUCT_FREEZE && lcac_ymap_get(em, "hold_s"))
        return lcac_ymap_fail(em, "hold_s", "is for a freeze, not a %s", command);
    if (e->command != LCAC_INSTRUCT_REWIND && lcac_ymap_get(em, "to_s"))
        return lcac_ymap_fail(em, "to_s", "is for a rewind, not a %s", command);
    if (e->command == LCAC_INSTRUCT_FREEZE) {
        if (lcac_ymap_number(em, "hold_s", &e->hold_s) != 0)
            return -1;
        if (!(e->hold_s >= 0.0 && e->hold_s <= 3600.0))
            return lcac_ymap_fail(em, "hold_s", "must be in [0, 3600] s, got %g", e->hold_s);
    }
    if (e->command == LCAC_INSTRUCT_REWIND) {
        if (lcac_ymap_number(em, "to_s", &e->to_s) != 0)
            return -1;
        if (!(e->to_s >= 0.0 && e->to_s < e->at_s))
            return lcac_ymap_fail(em, "to_s", "a rewind goes back: in [0, at_s = %g) s, got %g",
                                  e->at_s, e->to_s);
    }
    return 0;
}

/* A save's or a restore's name: letters, digits, '-' and '_'; a restore's
 * made by an earlier event. */
static int read_event_name(lcac_ymap *em, const lcac_scenario *s, size_t i,
                           lcac_instructor_event *e, const char *command)
{
    const int named = e->command == LCAC_INSTRUCT_SAVE || e->command == LCAC_INSTRUCT_RESTORE;
    if (!named && lcac_ymap_get(em, "name"))
        return lcac_ymap_fail(em, "name", "is for a save or a restore, not a %s", command);
    if (!named)
        return 0;
    if (lcac_ymap_string(em, "name", e->name, sizeof e->name) != 0)
        return -1;
    if (!e->name[0])
        return lcac_ymap_fail(em, "name", "a save needs a name");
    for (const char *c = e->name; *c; c++)
        if (!((*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9') ||
              *c == '-' || *c == '_'))
            return lcac_ymap_fail(em, "name", "'%s': letters, digits, '-' and '_' only", e->name);
    if (e->command == LCAC_INSTRUCT_RESTORE) {
        int saved = 0;
        for (size_t k = 0; k < i; k++)
            saved |= s->instructor[k].command == LCAC_INSTRUCT_SAVE &&
                     strcmp(s->instructor[k].name, e->name) == 0;
        if (!saved)
            return lcac_ymap_fail(em, "name", "restores '%s', which no earlier event saves",
                                  e->name);
    }
    return 0;
}

/* instructor: [{at_s: T, command: freeze, hold_s: S}, {at_s: T, command: reset},
 *              {at_s: T, command: save, name: N}, {at_s: T, command: restore, name: N},
 *              {at_s: T, command: rewind, to_s: T0}]
 * - the instructor's timeline, in ascending at_s. */
static int read_instructor_event(const lcac_ymap *root, yaml_node_t *seq, size_t i,
                                 lcac_scenario *s)
{
    static const char *const keys[] = {"at_s", "command", "hold_s", "name", "to_s", NULL};
    lcac_instructor_event *e = &s->instructor[i];
    char command[16];
    lcac_ymap em;
    if (lcac_ymap_item(root, "instructor", seq, i, keys, &em) != 0 ||
        lcac_ymap_number(&em, "at_s", &e->at_s) != 0 ||
        lcac_ymap_string(&em, "command", command, sizeof command) != 0)
        return -1;
    if (!(e->at_s >= 0.1 && e->at_s <= 86400.0))
        return lcac_ymap_fail(&em, "at_s", "must be in [0.1, 86400] s, got %g", e->at_s);
    if (i > 0 && !(e->at_s > s->instructor[i - 1].at_s))
        return lcac_ymap_fail(&em, "at_s", "events must be in strictly ascending at_s: %g follows %g",
                              e->at_s, s->instructor[i - 1].at_s);
    if (read_event_command(&em, command, e) != 0)
        return -1;
    return read_event_name(&em, s, i, e, command);
}

static int read_instructor(const lcac_ymap *root, lcac_scenario *s)
{
    yaml_node_t *seq;
    size_t n;
    if (lcac_ymap_seq_opt(root, "instructor", &seq, &n) != 0)
        return -1;
    if (n == 0)
        return 0;
    if (n > 1000)
        return lcac_ymap_fail(root, "instructor", "%zu events, at most 1000", n);
    s->instructor = calloc(n, sizeof *s->instructor);
    if (!s->instructor)
        return lcac_ymap_fail(root, "instructor", "out of memory");
    for (size_t i = 0; i < n; i++) {
        if (read_instructor_event(root, seq, i, s) != 0)
            return -1;
        s->n_instructor = i + 1;
    }
    return 0;
}

/* ---- weight and start --------------------------------------------------- */

static int read_weight(const lcac_ymap *root, lcac_scenario *s)
{
    static const char *const keys[] = {"gross_weight_lbf", "cg_shift_body_ft", NULL};
    lcac_ymap wm;

    if (lcac_ymap_map(root, "weight", keys, &wm) != 0 ||
        lcac_ymap_number(&wm, "gross_weight_lbf", &s->gross_weight_lbf) != 0 ||
        lcac_ymap_numbers_opt(&wm, "cg_shift_body_ft", 3, s->cg_shift_body_ft) != 0)
        return -1;
    return in_range(&wm, "gross_weight_lbf", s->gross_weight_lbf, SCENARIO_MIN_WEIGHT_LBF,
                    SCENARIO_MAX_WEIGHT_LBF);
}

/* pilot: {heading_hold_deg: H, track_hold: true} - optional: the pilot
 * holds heading H and, with track_hold, the line through the start along it. */
static int read_pilot(const lcac_ymap *root, lcac_scenario *s)
{
    static const char *const keys[] = {"heading_hold_deg", "track_hold", NULL};
    lcac_ymap pm;
    int present = 0;
    double heading_deg = 0.0;
    if (lcac_ymap_map_opt(root, "pilot", keys, &pm, &present) != 0)
        return -1;
    if (!present)
        return 0;
    if (lcac_ymap_number(&pm, "heading_hold_deg", &heading_deg) != 0 ||
        in_range(&pm, "heading_hold_deg", heading_deg, -360.0, 360.0) != 0)
        return -1;
    if (lcac_ymap_bool_opt(&pm, "track_hold", &s->track_hold) != 0)
        return -1;
    s->heading_hold = 1;
    s->heading_hold_rad = heading_deg * DEG_TO_RAD;
    return 0;
}

/* origin: {lat_deg: LAT, lon_deg: LON, alt_m: ALT} - optional: where the
 * terrain lies on the Earth (scenario.h's default when absent; alt_m
 * defaults to 0). */
static int read_origin(const lcac_ymap *root, lcac_scenario *s)
{
    static const char *const keys[] = {"lat_deg", "lon_deg", "alt_m", NULL};
    lcac_ymap om;
    int present = 0;
    s->origin_lat_deg = LCAC_ORIGIN_DEFAULT_LAT_DEG;
    s->origin_lon_deg = LCAC_ORIGIN_DEFAULT_LON_DEG;
    s->origin_alt_m = LCAC_ORIGIN_DEFAULT_ALT_M;
    if (lcac_ymap_map_opt(root, "origin", keys, &om, &present) != 0)
        return -1;
    if (!present)
        return 0;
    s->origin_given = 1;
    s->origin_alt_m = 0.0;
    if (lcac_ymap_number(&om, "lat_deg", &s->origin_lat_deg) != 0 ||
        in_range(&om, "lat_deg", s->origin_lat_deg, -90.0, 90.0) != 0 ||
        lcac_ymap_number(&om, "lon_deg", &s->origin_lon_deg) != 0 ||
        in_range(&om, "lon_deg", s->origin_lon_deg, -180.0, 180.0) != 0 ||
        lcac_ymap_number_opt(&om, "alt_m", &s->origin_alt_m) != 0)
        return -1;
    return in_range(&om, "alt_m", s->origin_alt_m, -1000.0, 10000.0);
}

static int read_start(const lcac_ymap *root, lcac_scenario *s)
{
    static const char *const keys[] = {"mode",        "north_ft",  "east_ft",
                                       "heading_deg", "speed_fps", NULL};
    char mode[32];
    double heading_deg = 0.0;
    lcac_ymap sm;

    if (lcac_ymap_map(root, "start", keys, &sm) != 0 ||
        lcac_ymap_string(&sm, "mode", mode, sizeof mode) != 0)
        return -1;
    if (strcmp(mode, "trim") == 0)
        s->start = LCAC_START_TRIM;
    else if (strcmp(mode, "resting") == 0)
        s->start = LCAC_START_RESTING;
    else
        return lcac_ymap_fail(&sm, "mode", "unknown start mode '%s' (trim or resting)", mode);
    if (lcac_ymap_number_opt(&sm, "north_ft", &s->start_north_ft) != 0 ||
        lcac_ymap_number_opt(&sm, "east_ft", &s->start_east_ft) != 0 ||
        lcac_ymap_number_opt(&sm, "heading_deg", &heading_deg) != 0 ||
        lcac_ymap_number_opt(&sm, "speed_fps", &s->start_speed_fps) != 0)
        return -1;
    if (!(s->start_speed_fps >= 0.0))
        return lcac_ymap_fail(&sm, "speed_fps", "must be >= 0, got %g", s->start_speed_fps);
    s->start_heading_rad = heading_deg * DEG_TO_RAD;
    return 0;
}

/* ---- controls ----------------------------------------------------------- */

static int pair_in_range(const lcac_ymap *m, const char *key, const double v[2], double lo,
                         double hi)
{
    int i;

    for (i = 0; i < 2; i++)
        if (!(v[i] >= lo && v[i] <= hi))
            return lcac_ymap_fail(m, key, "element %d must be in [%g, %g], got %g", i, lo, hi,
                                  v[i]);
    return 0;
}

static int read_keyframe(const lcac_ymap *root, yaml_node_t *seq, size_t i, lcac_scenario *s)
{
    static const char *const keys[] = {"t_s",        "lift_throttle",   "prop_pitch",
                                       "bow_thrust", "bow_azimuth_deg", "rudder_deg",
                                       NULL};
    lcac_control_keyframe *kf = &s->keyframes[i];
    lcac_controls *c = &kf->controls;
    double azimuth_deg[2] = {0.0, 0.0};
    lcac_ymap km;

    if (lcac_ymap_item(root, "controls", seq, i, keys, &km) != 0 ||
        lcac_ymap_number(&km, "t_s", &kf->t_s) != 0 ||
        lcac_ymap_number_opt(&km, "lift_throttle", &c->lift_throttle) != 0 ||
        lcac_ymap_numbers_opt(&km, "prop_pitch", 2, c->prop_pitch) != 0 ||
        lcac_ymap_numbers_opt(&km, "bow_thrust", 2, c->bow_thrust) != 0 ||
        lcac_ymap_numbers_opt(&km, "bow_azimuth_deg", 2, azimuth_deg) != 0 ||
        lcac_ymap_number_opt(&km, "rudder_deg", &c->rudder_deg) != 0)
        return -1;
    if (i == 0 && !(kf->t_s >= 0.0))
        return lcac_ymap_fail(&km, "t_s", "the first keyframe must be at t_s >= 0, got %g",
                              kf->t_s);
    if (i > 0 && !(kf->t_s > s->keyframes[i - 1].t_s))
        return lcac_ymap_fail(&km, "t_s",
                              "keyframes must be in strictly ascending t_s: %g follows %g", kf->t_s,
                              s->keyframes[i - 1].t_s);
    if (in_range(&km, "lift_throttle", c->lift_throttle, 0.0, 1.0) != 0 ||
        pair_in_range(&km, "prop_pitch", c->prop_pitch, -1.0, 1.0) != 0 ||
        pair_in_range(&km, "bow_thrust", c->bow_thrust, 0.0, 1.0) != 0 ||
        in_range(&km, "rudder_deg", c->rudder_deg, -LCAC_RUDDER_MAX_DEG, LCAC_RUDDER_MAX_DEG) != 0)
        return -1;
    c->bow_azimuth_rad[0] = azimuth_deg[0] * DEG_TO_RAD;
    c->bow_azimuth_rad[1] = azimuth_deg[1] * DEG_TO_RAD;
    return 0;
}

static int read_controls(const lcac_ymap *root, lcac_scenario *s)
{
    yaml_node_t *seq;
    size_t i, n;

    if (lcac_ymap_seq(root, "controls", &seq, &n) != 0)
        return -1;
    if (n == 0)
        return lcac_ymap_fail(root, "controls", "at least one keyframe is needed");
    s->keyframes = calloc(n, sizeof *s->keyframes);
    if (!s->keyframes)
        return lcac_ymap_fail(root, "controls", "out of memory");
    for (i = 0; i < n; i++) {
        if (read_keyframe(root, seq, i, s) != 0)
            return -1;
        s->n_keyframes = i + 1;
    }
    return 0;
}

/* ---- the file ----------------------------------------------------------- */

static int read_scenario(lcac_ydoc *d, const lcac_terrain_types *types, lcac_scenario *s)
{
    static const char *const keys[] = {"name",   "description", "duration_s", "terrain",
                                       "features", "weight",    "start",      "controls",
                                       "pilot",  "collisions", "format", "instructor",
                                       "origin", NULL};
    lcac_ymap root;

    if (!types || types->n_types < 1 || types->n_types > LCAC_MAX_TERRAIN_TYPES)
        return lcac_ydoc_fail(d, 1, NULL, "no terrain-type table to name the terrain types from");
    s->types = *types;
    if (lcac_ydoc_root(d, keys, &root) != 0 ||
        lcac_ymap_format(&root, LCAC_SCENARIO_FORMAT) != 0 || read_header(&root, s) != 0 ||
        read_terrain(&root, types, s) != 0 || read_features(&root, s) != 0 ||
        read_weight(&root, s) != 0 || read_start(&root, s) != 0 || read_controls(&root, s) != 0 ||
        read_pilot(&root, s) != 0 || read_collisions(&root, s) != 0 ||
        read_instructor(&root, s) != 0 || read_origin(&root, s) != 0)
        return -1;
    return 0;
}

/*
 * Contract (config.h): types is the terrain-type table the names refer to
 * (copied into out->types).  On success *out owns its features and
 * keyframes (lcac_scenario_destroy); on error *out is zeroed and owns nothing.
 */
int lcac_config_parse_scenario(const char *name, const char *text, size_t len,
                               const lcac_terrain_types *types, lcac_scenario *out, char *err,
                               size_t err_size)
{
    lcac_scenario s;
    lcac_ydoc d;
    int rc;

    memset(out, 0, sizeof *out);
    memset(&s, 0, sizeof s);
    if (lcac_ydoc_parse(&d, name, text, len, err, err_size) != 0)
        return -1;
    rc = read_scenario(&d, types, &s);
    lcac_ydoc_destroy(&d);
    if (rc != 0) {
        lcac_scenario_destroy(&s);
        return -1;
    }
    *out = s;
    return 0;
}

/* Contract (config.h): the file's path labels messages; on error *out is zeroed. */
typedef struct scenario_load {
    const lcac_terrain_types *types;
    lcac_scenario *out;
} scenario_load;

static int parse_scenario(void *ctx, const char *path, const char *text, size_t len, char *err,
                          size_t err_size)
{
    const scenario_load *l = ctx;
    return lcac_config_parse_scenario(path, text, len, l->types, l->out, err, err_size);
}

int lcac_config_load_scenario(const char *path, const lcac_terrain_types *types, lcac_scenario *out,
                              char *err, size_t err_size)
{
    memset(out, 0, sizeof *out);
    scenario_load l = {types, out};
    return lcac_ydoc_load(path, parse_scenario, &l, err, err_size);
}
