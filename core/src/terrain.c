/*
 * terrain.c - the terrain database in memory (terrain.h): a grid of
 * isosceles right triangles, each a plane, and the O(1) question "how high
 * is the ground here, how steep, and what is it made of".
 *
 * The paper ("TERRAIN", "Surface Data"): "The terrain planes that make up
 * the visual database's land are isosceles right triangles which are 41
 * feet on a side ... The terrain is a plane between the three vertices of
 * the triangle and is hinged from one terrain plane to the next on a given
 * side", and "The terrain type changes discretely with the craft movement".
 *
 * How it works.  Vertex (r, c) sits at north = n0 + r h, east = e0 + c h.
 * Cell (r, c) has the corners SW = (r, c), SE = (r, c+1), NW = (r+1, c),
 * NE = (r+1, c+1) and is cut by the SW-NE diagonal.  With dn, de the
 * offsets from the SW corner:
 *   half 0 (south-east, de >= dn): SW, SE, NE
 *       alt = z_SW + (z_NE - z_SE)/h dn + (z_SE - z_SW)/h de
 *   half 1 (north-west, dn > de):  SW, NW, NE
 *       alt = z_SW + (z_NW - z_SW)/h dn + (z_NE - z_NW)/h de
 * Both halves take z_SW + (z_NE - z_SW) t/h on the diagonal dn = de = t,
 * and a cell's edge plane equals its neighbour's (the same two vertices,
 * the same slope along the edge), so the surface is continuous to rounding.
 *
 * Ownership of boundaries (for the type and the triangle index): a point
 * on the diagonal belongs to half 0; a point on a cell edge belongs to the
 * cell north or east of it, except on the grid's north and east borders,
 * which belong to the last row and column of cells.  Outside the grid the
 * altitude and slopes are NaN and the type and triangle -1.
 *
 * The query locates the cell by floor division and the half by comparing
 * the offsets: O(1), no allocation, no globals.
 */
#include "lcac/terrain.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static int side_ok(int n)
{
    return n >= LCAC_TERRAIN_MIN_SIDE && n <= LCAC_TERRAIN_MAX_SIDE;
}

static int cell_ok(double cell_ft)
{
    return cell_ft > 0.0 && cell_ft <= LCAC_TERRAIN_MAX_CELL_FT; /* false for NaN */
}

static int origin_ok(double x)
{
    return fabs(x) <= LCAC_TERRAIN_MAX_ABS_ORIGIN_FT; /* false for NaN */
}

/*
 * Contract (terrain.h): *db is zeroed first (whatever it held is not
 * freed), then given rows x cols vertices at altitude 0, every triangle of
 * type 0 with its (zero) plane, and an empty type table for the caller to
 * fill.  Returns -1 (and leaves *db zeroed) when rows or cols is outside
 * 2..4096, cell_ft outside (0, 1000], an origin not finite or beyond
 * 1e9 ft, or memory runs out.
 */
int lcac_terrain_alloc(lcac_terrain_db *db, int rows, int cols, double cell_ft,
                       double origin_north_ft, double origin_east_ft)
{
    memset(db, 0, sizeof *db);
    if (!side_ok(rows) || !side_ok(cols) || !cell_ok(cell_ft) || !origin_ok(origin_north_ft) ||
        !origin_ok(origin_east_ft))
        return -1;
    if ((long)rows * cols > LCAC_TERRAIN_MAX_VERTICES)
        return -1;
    const size_t n_vert = (size_t)rows * (size_t)cols;
    const size_t n_tri = (size_t)(rows - 1) * (size_t)(cols - 1) * 2u;
    db->alt_ft = calloc(n_vert, sizeof *db->alt_ft);
    db->tri_type = calloc(n_tri, sizeof *db->tri_type);
    db->planes = calloc(n_tri, sizeof *db->planes);
    if (!db->alt_ft || !db->tri_type || !db->planes) {
        lcac_terrain_destroy(db);
        return -1;
    }
    db->rows = rows;
    db->cols = cols;
    db->cell_ft = cell_ft;
    db->origin_north_ft = origin_north_ft;
    db->origin_east_ft = origin_east_ft;
    return 0;
}

/* Contract (terrain.h): releases the arrays and zeroes *db; safe on a
 * zeroed database, so freeing twice is harmless.  NULL is ignored. */
void lcac_terrain_destroy(lcac_terrain_db *db)
{
    if (!db)
        return;
    free(db->alt_ft);
    free(db->tri_type);
    free(db->planes);
    memset(db, 0, sizeof *db);
}

/* The two planes of cell (r, c), relative to its south-west corner. */
static void cell_planes(const lcac_terrain_db *db, int r, int c, lcac_plane out[2])
{
    const double *south = db->alt_ft + (size_t)r * (size_t)db->cols + (size_t)c;
    const double *north = south + db->cols;
    const double z_sw = south[0], z_se = south[1], z_nw = north[0], z_ne = north[1];
    const double h = db->cell_ft;

    out[0].a = z_sw;
    out[0].b = (z_ne - z_se) / h;
    out[0].c = (z_se - z_sw) / h;
    out[1].a = z_sw;
    out[1].b = (z_nw - z_sw) / h;
    out[1].c = (z_ne - z_nw) / h;
}

/* Contract (terrain.h): recomputes every plane from alt_ft; call it after
 * changing altitudes (queries read the planes, never the vertices).  Does
 * nothing on a database that is not allocated. */
void lcac_terrain_build_planes(lcac_terrain_db *db)
{
    if (!db || !db->alt_ft || !db->planes || !side_ok(db->rows) || !side_ok(db->cols))
        return;
    for (int r = 0; r < db->rows - 1; r++)
        for (int c = 0; c < db->cols - 1; c++)
            cell_planes(db, r, c, db->planes + lcac_terrain_tri_index(db, r, c, 0));
}

/* Cell index and offset (ft) along one axis, or 0 when x is outside the
 * n_vertices - 1 cells that start at origin (or is NaN).  The far border
 * belongs to the last cell. */
static int locate_axis(double x, double origin, double cell, int n_vertices, int *index,
                       double *offset)
{
    const double u = x - origin;
    const double last = (double)(n_vertices - 2);

    if (!(u >= 0.0 && u <= (double)(n_vertices - 1) * cell))
        return 0;
    double k = floor(u / cell);
    if (k > last)
        k = last;
    *index = (int)k;
    *offset = u - k * cell;
    return 1;
}

static void set_outside(lcac_ground_point *out)
{
    out->alt_ft = (double)NAN;
    out->dalt_dnorth = (double)NAN;
    out->dalt_deast = (double)NAN;
    out->type = -1;
    out->triangle = -1;
}

/*
 * Contract (terrain.h): the ground at (north_ft, east_ft): altitude (ft,
 * up positive) on the plane of the triangle holding the point, its slopes
 * (ft/ft), the triangle's type and index.  Outside the grid, for a NaN
 * coordinate or a database that is not allocated: NaN altitude and slopes,
 * type and triangle -1.  O(1), allocates nothing.
 */
void lcac_terrain_query(const lcac_terrain_db *db, double north_ft, double east_ft,
                        lcac_ground_point *out)
{
    int r, c;
    double dn, de;

    if (!db || !db->planes || !db->tri_type || !side_ok(db->rows) || !side_ok(db->cols) ||
        !locate_axis(north_ft, db->origin_north_ft, db->cell_ft, db->rows, &r, &dn) ||
        !locate_axis(east_ft, db->origin_east_ft, db->cell_ft, db->cols, &c, &de)) {
        set_outside(out);
        return;
    }
    const long tri = lcac_terrain_tri_index(db, r, c, dn > de ? 1 : 0);
    const lcac_plane *p = db->planes + tri;
    out->alt_ft = p->a + p->b * dn + p->c * de;
    out->dalt_dnorth = p->b;
    out->dalt_deast = p->c;
    out->type = db->tri_type[tri];
    out->triangle = tri;
}

/* Contract (terrain.h): the altitude of lcac_terrain_query; NaN outside. */
double lcac_terrain_alt_ft(const lcac_terrain_db *db, double north_ft, double east_ft)
{
    lcac_ground_point g;
    lcac_terrain_query(db, north_ft, east_ft, &g);
    return g.alt_ft;
}

/* Contract (terrain.h): the type of lcac_terrain_query; -1 outside. */
int lcac_terrain_type_at(const lcac_terrain_db *db, double north_ft, double east_ft)
{
    lcac_ground_point g;
    lcac_terrain_query(db, north_ft, east_ft, &g);
    return g.type;
}

/* ---- hash ------------------------------------------------------------- */

#define FNV_OFFSET 0xcbf29ce484222325ull
#define FNV_PRIME 0x100000001b3ull

static uint64_t fnv_bytes(uint64_t h, const unsigned char *p, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        h ^= p[i];
        h *= FNV_PRIME;
    }
    return h;
}

/* A 64-bit value, least significant byte first whatever the host's order. */
static uint64_t fnv_u64(uint64_t h, uint64_t v)
{
    for (int i = 0; i < 8; i++) {
        h ^= (unsigned char)(v >> (8 * i));
        h *= FNV_PRIME;
    }
    return h;
}

static uint64_t fnv_double(uint64_t h, double x)
{
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    return fnv_u64(h, bits);
}

/* Length of a name in a fixed array that may lack its NUL (strnlen is POSIX). */
static size_t strnlen_bounded(const char *s, size_t cap)
{
    size_t n = 0;
    while (n < cap && s[n] != '\0')
        n++;
    return n;
}

static uint64_t hash_types(uint64_t h, const lcac_terrain_types *t)
{
    const int n = t->n_types < 0 ? 0
                : t->n_types > LCAC_MAX_TERRAIN_TYPES ? LCAC_MAX_TERRAIN_TYPES : t->n_types;
    h = fnv_u64(h, (uint64_t)n);
    for (int i = 0; i < n; i++) {
        const lcac_terrain_type *ty = &t->types[i];
        const size_t len = strnlen_bounded(ty->name, sizeof ty->name);
        h = fnv_u64(h, (uint64_t)len);
        h = fnv_bytes(h, (const unsigned char *)ty->name, len);
        h = fnv_double(h, ty->friction_coef);
        h = fnv_u64(h, (uint64_t)(ty->is_water != 0));
    }
    return h;
}

/*
 * Contract (terrain.h): FNV-1a 64 over, in this order, the origin (north,
 * east), the cell size and the row and column counts, every vertex
 * altitude's IEEE-754 bytes, every triangle type, and the type table
 * (count, then each name, friction coefficient and water flag).  Numbers
 * enter least significant byte first, so the hash is the same on every
 * host; two databases that read back from the same file hash the same,
 * and one altered bit of an altitude changes it.  The planes are derived
 * and do not enter.
 */
uint64_t lcac_terrain_hash(const lcac_terrain_db *db)
{
    uint64_t h = FNV_OFFSET;

    h = fnv_double(h, db->origin_north_ft);
    h = fnv_double(h, db->origin_east_ft);
    h = fnv_double(h, db->cell_ft);
    h = fnv_u64(h, (uint64_t)(int64_t)db->rows);
    h = fnv_u64(h, (uint64_t)(int64_t)db->cols);
    if (db->alt_ft && db->tri_type && side_ok(db->rows) && side_ok(db->cols)) {
        const size_t n_vert = (size_t)db->rows * (size_t)db->cols;
        const size_t n_tri = (size_t)(db->rows - 1) * (size_t)(db->cols - 1) * 2u;
        for (size_t i = 0; i < n_vert; i++)
            h = fnv_double(h, db->alt_ft[i]);
        h = fnv_bytes(h, db->tri_type, n_tri);
    }
    return hash_types(h, &db->types);
}
