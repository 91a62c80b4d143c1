/*
 * feature_db.c - the spatial index over the special features and the
 * collision-volume test (the paper, "Objects on the Terrain": "A data file
 * with information on all the special feature cylinders in the visual
 * database is generated and used to determine which features are within
 * the craft influence region").
 *
 * How it works.  The features' bounding boxes (centre +- radius, North and
 * East) are covered by a uniform grid of square buckets bucket_ft on a
 * side, bucket (row, col) spanning North [min_n + row b, min_n + (row+1) b)
 * and East likewise.  A feature is listed in every bucket its box touches;
 * the lists are stored compressed (CSR): bucket b's feature indices are
 * bucket_items[bucket_start[b] .. bucket_start[b + 1]).  Building is two
 * passes (count, then fill) and one prefix sum.
 *
 * A query for the features within R of a point visits only the buckets its
 * square [point - R, point + R] touches.  A feature listed in several of
 * them is counted once, without any "seen" set: only in the bucket that
 * holds the lower-left (south-west) corner of the intersection of its box
 * with the query square.  That corner lies inside both boxes, and the
 * point-to-bucket map is monotone, so its bucket is one the feature is
 * listed in and one the query visits: exactly one visit counts it.  The
 * survivors pass the exact test: distance between centres <= R + radius.
 *
 * Grid size.  A database spread very thinly (two features 1e7 ft apart)
 * would ask for billions of buckets; the bucket side is doubled until the
 * grid has at most 16 buckets per feature plus 4096, so memory stays linear
 * in the features and a query stays cheap where features are dense.
 *
 * Collision volumes (trees, buildings) are few and are scanned: a circle
 * overlaps the craft's footprint polygon when its centre is inside the
 * polygon or it comes closer than its radius to an edge.
 */
#include "lcac/feature_db.h"

#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define MAX_BUCKETS_PER_FEATURE 16.0
#define MIN_BUCKET_BUDGET 4096.0

static int feature_is_finite(const lcac_feature *f)
{
    return isfinite(f->base_ned_ft[0]) && isfinite(f->base_ned_ft[1]) && isfinite(f->radius_ft) &&
           f->radius_ft >= 0.0;
}

/* The features' extent: min and max of centre -+ radius. */
static void features_extent(const lcac_feature_db *db, double lo[2], double hi[2])
{
    lo[0] = lo[1] = INFINITY;
    hi[0] = hi[1] = -INFINITY;
    for (size_t i = 0; i < db->n_features; i++) {
        const lcac_feature *f = &db->features[i];
        for (int a = 0; a < 2; a++) {
            lo[a] = fmin(lo[a], f->base_ned_ft[a] - f->radius_ft);
            hi[a] = fmax(hi[a], f->base_ned_ft[a] + f->radius_ft);
        }
    }
}

/* Grid dimensions for side b over [lo, hi]; the side grows (doubling)
 * until the bucket count fits the budget.  0, or -1 if it cannot. */
static int choose_grid(lcac_feature_db *db, double b, const double lo[2], const double hi[2])
{
    const double budget = MAX_BUCKETS_PER_FEATURE * (double)db->n_features + MIN_BUCKET_BUDGET;
    for (int tries = 0; tries < 2100; tries++, b *= 2.0) {
        const double rows = floor((hi[0] - lo[0]) / b) + 1.0;
        const double cols = floor((hi[1] - lo[1]) / b) + 1.0;
        if (isfinite(b) && rows * cols <= budget && rows <= INT_MAX && cols <= INT_MAX) {
            db->bucket_ft = b;
            db->bucket_rows = (int)rows;
            db->bucket_cols = (int)cols;
            return 0;
        }
    }
    return -1;
}

/* The bucket rectangle [r0, r1] x [c0, c1] a box touches. */
typedef struct bucket_range {
    int r0, r1, c0, c1;
} bucket_range;

static bucket_range box_buckets(const lcac_feature_db *db, double n_lo, double n_hi, double e_lo,
                                double e_hi)
{
    bucket_range r;
    r.r0 = lcac_feature_db_bucket(db, 0, n_lo);
    r.r1 = lcac_feature_db_bucket(db, 0, n_hi);
    r.c0 = lcac_feature_db_bucket(db, 1, e_lo);
    r.c1 = lcac_feature_db_bucket(db, 1, e_hi);
    return r;
}

static bucket_range feature_buckets(const lcac_feature_db *db, const lcac_feature *f)
{
    return box_buckets(db, f->base_ned_ft[0] - f->radius_ft, f->base_ned_ft[0] + f->radius_ft,
                       f->base_ned_ft[1] - f->radius_ft, f->base_ned_ft[1] + f->radius_ft);
}

/* Pass 1 (fill == 0): bucket_start[b + 1] += count of b.  Pass 2: write
 * the items, using cursor[b] as the next free slot of bucket b. */
static void distribute(lcac_feature_db *db, size_t *cursor, int fill)
{
    for (size_t i = 0; i < db->n_features; i++) {
        const bucket_range r = feature_buckets(db, &db->features[i]);
        for (int row = r.r0; row <= r.r1; row++)
            for (int col = r.c0; col <= r.c1; col++) {
                const size_t b = (size_t)row * (size_t)db->bucket_cols + (size_t)col;
                if (fill)
                    db->bucket_items[cursor[b]++] = i;
                else
                    db->bucket_start[b + 1]++;
            }
    }
}

static void drop_index(lcac_feature_db *db)
{
    free(db->bucket_start);
    free(db->bucket_items);
    db->bucket_start = NULL;
    db->bucket_items = NULL;
    db->bucket_rows = db->bucket_cols = 0;
}

/* Allocate and fill the CSR arrays for the grid already chosen. */
static int build_buckets(lcac_feature_db *db)
{
    const size_t n_buckets = (size_t)db->bucket_rows * (size_t)db->bucket_cols;
    db->bucket_start = calloc(n_buckets + 1, sizeof *db->bucket_start);
    size_t *cursor = malloc(n_buckets * sizeof *cursor);
    if (!db->bucket_start || !cursor) {
        free(cursor);
        return -1;
    }
    distribute(db, NULL, 0);
    for (size_t b = 0; b < n_buckets; b++)
        db->bucket_start[b + 1] += db->bucket_start[b];
    const size_t n_items = db->bucket_start[n_buckets];
    db->bucket_items = malloc((n_items ? n_items : 1) * sizeof *db->bucket_items);
    if (!db->bucket_items) {
        free(cursor);
        return -1;
    }
    memcpy(cursor, db->bucket_start, n_buckets * sizeof *cursor);
    distribute(db, cursor, 1);
    free(cursor);
    return 0;
}

/*
 * Index db->features with buckets bucket_ft on a side (a minimum: it grows
 * for a thinly spread database, see the file comment; db->bucket_ft holds
 * the side used).  Replaces any previous index.  Returns 0, or -1 on a
 * bucket side that is not a positive finite number, a feature that is not
 * finite or has a negative radius, or memory exhausted (no index is left
 * then).  With no features the index is empty and every query finds 0.
 */
int lcac_feature_db_index(lcac_feature_db *db, double bucket_ft)
{
    drop_index(db);
    if (!(bucket_ft > 0.0) || !isfinite(bucket_ft) || (db->n_features > 0 && !db->features))
        return -1;
    for (size_t i = 0; i < db->n_features; i++)
        if (!feature_is_finite(&db->features[i]))
            return -1;
    db->bucket_ft = bucket_ft;
    db->min_north_ft = db->min_east_ft = 0.0;
    if (db->n_features == 0)
        return 0;
    double lo[2], hi[2];
    features_extent(db, lo, hi);
    db->min_north_ft = lo[0];
    db->min_east_ft = lo[1];
    if (choose_grid(db, bucket_ft, lo, hi) != 0 || build_buckets(db) != 0) {
        drop_index(db);
        return -1;
    }
    return 0;
}

/* Free everything the database owns and zero it (NULL is a no-op). */
void lcac_feature_db_destroy(lcac_feature_db *db)
{
    if (!db)
        return;
    free(db->features);
    free(db->collisions);
    free(db->bucket_start);
    free(db->bucket_items);
    memset(db, 0, sizeof *db);
}

/* A query: the point, the radius and its square. */
typedef struct query_box {
    double n, e, r;
    double n_lo, n_hi, e_lo, e_hi;
} query_box;

/* True when this visit of bucket (row, col) is the one that counts f:
 * the bucket holds the south-west corner of f's box clipped to the query. */
static int counts_here(const lcac_feature_db *db, const lcac_feature *f, const query_box *q,
                       int row, int col)
{
    const double n0 = fmax(f->base_ned_ft[0] - f->radius_ft, q->n_lo);
    const double e0 = fmax(f->base_ned_ft[1] - f->radius_ft, q->e_lo);
    return lcac_feature_db_bucket(db, 0, n0) == row && lcac_feature_db_bucket(db, 1, e0) == col;
}

static int within(const lcac_feature *f, const query_box *q)
{
    const double dn = f->base_ned_ft[0] - q->n, de = f->base_ned_ft[1] - q->e;
    const double reach = q->r + f->radius_ft;
    return dn * dn + de * de <= reach * reach;
}

/* The features of one bucket that this visit counts and that pass the
 * exact test, copied to out while there is room; returns how many. */
static size_t scan_bucket(const lcac_feature_db *db, const query_box *q, int row, int col,
                          size_t found, lcac_feature *out, size_t max, size_t *examined)
{
    const size_t b = (size_t)row * (size_t)db->bucket_cols + (size_t)col;
    size_t hits = 0;
    for (size_t k = db->bucket_start[b]; k < db->bucket_start[b + 1]; k++) {
        const lcac_feature *f = &db->features[db->bucket_items[k]];
        (*examined)++;
        if (!counts_here(db, f, q, row, col) || !within(f, q))
            continue;
        if (out && found + hits < max)
            out[found + hits] = *f;
        hits++;
    }
    return hits;
}

/* The query square, or 0 when it cannot meet any feature. */
static int make_query(const lcac_feature_db *db, double n, double e, double r, query_box *q)
{
    if (!db || db->n_features == 0 || !db->bucket_start || !isfinite(n) || !isfinite(e) ||
        !(r >= 0.0) || !isfinite(r))
        return 0;
    *q = (query_box){n, e, r, n - r, n + r, e - r, e + r};
    const double n_max = db->min_north_ft + db->bucket_ft * db->bucket_rows;
    const double e_max = db->min_east_ft + db->bucket_ft * db->bucket_cols;
    return q->n_hi >= db->min_north_ft && q->n_lo <= n_max && q->e_hi >= db->min_east_ft &&
           q->e_lo <= e_max;
}

/*
 * Features whose circle comes within radius_ft of (north, east): distance
 * between centres <= radius_ft + feature radius (touching counts).  Copies
 * the first max found to out (out may be NULL with max 0), in bucket order,
 * each once; returns how many there are.  *examined (may be NULL) is set to
 * the bucket entries looked at.  No allocation.  A non-finite point or a
 * negative or non-finite radius finds nothing.
 */
size_t lcac_feature_db_query(const lcac_feature_db *db, double north_ft, double east_ft,
                             double radius_ft, lcac_feature *out, size_t max, size_t *examined)
{
    size_t seen = 0, found = 0;
    query_box q;
    if (make_query(db, north_ft, east_ft, radius_ft, &q)) {
        const bucket_range r = box_buckets(db, q.n_lo, q.n_hi, q.e_lo, q.e_hi);
        for (int row = r.r0; row <= r.r1; row++)
            for (int col = r.c0; col <= r.c1; col++)
                found += scan_bucket(db, &q, row, col, found, out, max, &seen);
    }
    if (examined)
        *examined = seen;
    return found;
}

/* Crossing-number test: works for either orientation and non-convex. */
static int point_in_polygon(double n, double e, const double c[][2], int k)
{
    int inside = 0;
    for (int i = 0, j = k - 1; i < k; j = i++) {
        if ((c[i][1] > e) != (c[j][1] > e)) {
            const double n_cross = c[j][0] + (e - c[j][1]) * (c[i][0] - c[j][0]) / (c[i][1] - c[j][1]);
            if (n < n_cross)
                inside = !inside;
        }
    }
    return inside;
}

/* Squared distance from (n, e) to the segment a-b. */
static double segment_dist2(double n, double e, const double a[2], const double b[2])
{
    const double dn = b[0] - a[0], de = b[1] - a[1];
    const double len2 = dn * dn + de * de;
    double t = len2 > 0.0 ? ((n - a[0]) * dn + (e - a[1]) * de) / len2 : 0.0;
    t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    const double pn = a[0] + t * dn - n, pe = a[1] + t * de - e;
    return pn * pn + pe * pe;
}

static int circle_meets_polygon(const lcac_collision_volume *v, const double c[][2], int k)
{
    if (k >= 3 && point_in_polygon(v->north_ft, v->east_ft, c, k))
        return 1;
    const double r2 = v->radius_ft * v->radius_ft;
    for (int i = 0; i < k; i++)
        if (segment_dist2(v->north_ft, v->east_ft, c[i], c[(i + 1) % k]) < r2)
            return 1;
    return 0;
}

/*
 * Collision volumes whose circle overlaps the polygon corners_ne (North,
 * East, ft; n_corners >= 1, either orientation): the centre is inside, or
 * an edge passes closer than the radius (touching is not a collision).
 * Indices into db->collisions, ascending, the first max in out; returns
 * the count.  No allocation.
 */
size_t lcac_feature_db_collisions(const lcac_feature_db *db, const double corners_ne[][2],
                                  int n_corners, size_t *out, size_t max)
{
    size_t found = 0;
    if (!db || !corners_ne || n_corners < 1)
        return 0;
    for (size_t i = 0; i < db->n_collisions; i++) {
        if (!circle_meets_polygon(&db->collisions[i], corners_ne, n_corners))
            continue;
        if (out && found < max)
            out[found] = i;
        found++;
    }
    return found;
}
