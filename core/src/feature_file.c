/*
 * feature_file.c - the special-feature file: reading with "FILE:LINE:
 * message" errors, and writing (format: deploy/terrain/FEATURES.md).
 *
 * The paper, "Objects on the Terrain": features are upright cylinders "with
 * the base on the terrain plane", of radius "less than 20 feet", and "an
 * object may be defined as a series of cylinders, as long as the cylinders
 * do not overlap"; trees and buildings are collision volumes, "not placed
 * within the special feature database".  So the file holds two kinds of
 * record, the reader drops each feature's base onto the terrain, and it
 * refuses overlapping cylinders, naming both lines.  The last record,
 * "end FEATURES COLLISIONS", counts the others: a file cut short anywhere
 * (a copy interrupted, a disk full) lacks it or contradicts it, and is
 * refused at its last line instead of being read as fewer features.
 *
 * The reader takes any bytes: it never reads past len, never needs a
 * terminating NUL, copies each field into a bounded buffer before
 * converting it, and has no line-length limit.  Overlaps are found among
 * the features sharing a square of a 64 ft grid, a square holding no more
 * than the media can send (else that is the error), so a file of 100,000
 * features loads in O(n log n) whatever its layout.
 */
#include "lcac/feature_db.h"
#include "lcac/media.h"
#include "lcac/text_file.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define HEADER_WORD "lcac-features"
#define BUCKET_FT 64.0              /* >= 2 x the largest radius: a feature sits in <= 4 buckets */
#define MAX_COORD_FT 1e7
#define MAX_COLLISION_RADIUS_FT 500.0
#define OVERLAP_TOL_FT 1e-9
#define MAX_FIELDS 8                /* more than any record has: the rest are only counted */
#define FIELD_BUF 128

typedef struct field {
    const char *p;
    size_t len;
} field;

typedef struct parser {
    const char *name;
    const char *text;
    size_t len, pos;
    size_t line;
    char *err;
    size_t err_size;
    const lcac_terrain_db *terrain;
    lcac_feature_db *db;
    size_t cap_features, cap_collisions;
    size_t *feature_line;           /* file line of each feature, for the overlap message */
    field f[MAX_FIELDS];
    size_t n_fields;
    size_t end_line;                /* line of the end record; 0 before it */
} parser;

/* "NAME:LINE: message" (line 0: "NAME: message"); returns -1. */
static int fail(parser *ps, size_t line, const char *fmt, ...)
{
    if (!ps->err || ps->err_size == 0)
        return -1;
    int n = line ? snprintf(ps->err, ps->err_size, "%s:%zu: ", ps->name, line)
                 : snprintf(ps->err, ps->err_size, "%s: ", ps->name);
    if (n < 0 || (size_t)n >= ps->err_size)
        return -1;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(ps->err + n, ps->err_size - (size_t)n, fmt, ap);
    va_end(ap);
    return -1;
}

/* A field made printable for a message: at most 40 bytes, others as '?'. */
static const char *shown(const field *fl, char buf[48])
{
    size_t k = 0;
    for (; k < fl->len && k < 40; k++) {
        const unsigned char c = (unsigned char)fl->p[k];
        buf[k] = (c >= 0x20 && c < 0x7f) ? (char)c : '?';
    }
    if (fl->len > 40)
        buf[k++] = '.', buf[k++] = '.', buf[k++] = '.';
    buf[k] = '\0';
    return buf;
}

static int is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

/* Split [p, end) into fields, a '#' ending the line; stores the first
 * MAX_FIELDS, counts them all. */
static void split_fields(parser *ps, const char *p, const char *end)
{
    ps->n_fields = 0;
    while (p < end) {
        while (p < end && is_space(*p))
            p++;
        if (p == end || *p == '#')
            return;
        const char *start = p;
        while (p < end && !is_space(*p) && *p != '#')
            p++;
        if (ps->n_fields < MAX_FIELDS)
            ps->f[ps->n_fields] = (field){start, (size_t)(p - start)};
        ps->n_fields++;
    }
}

/* Next line into the fields; 0 at the end of the text. */
static int next_line(parser *ps)
{
    if (ps->pos >= ps->len)
        return 0;
    const char *start = ps->text + ps->pos;
    const char *nl = memchr(start, '\n', ps->len - ps->pos);
    const char *end = nl ? nl : ps->text + ps->len;
    ps->pos = (size_t)(end - ps->text) + (nl ? 1 : 0);
    ps->line++;
    split_fields(ps, start, end);
    return 1;
}

static int field_is(const field *fl, const char *word)
{
    const size_t n = strlen(word);
    return fl->len == n && memcmp(fl->p, word, n) == 0;
}

/* Copy a field into buf, NUL-terminated; 0 if it does not fit. */
static int field_copy(const field *fl, char buf[FIELD_BUF])
{
    if (fl->len >= FIELD_BUF)
        return 0;
    memcpy(buf, fl->p, fl->len);
    buf[fl->len] = '\0';
    return 1;
}

/* Field k as a finite number. */
static int get_number(parser *ps, size_t k, const char *what, double *out)
{
    char buf[FIELD_BUF], show[48];
    char *end = NULL;
    if (!field_copy(&ps->f[k], buf))
        return fail(ps, ps->line, "%s: '%s' is not a number", what, shown(&ps->f[k], show));
    const double v = strtod(buf, &end);
    if (end == buf || (size_t)(end - buf) != ps->f[k].len)
        return fail(ps, ps->line, "%s: '%s' is not a number", what, shown(&ps->f[k], show));
    if (!isfinite(v))
        return fail(ps, ps->line, "%s: '%s' is not a finite number", what, shown(&ps->f[k], show));
    *out = v;
    return 0;
}

/* Field k as an integer in [0, INT_MAX]. */
static int get_index(parser *ps, size_t k, const char *what, int *out)
{
    char buf[FIELD_BUF], show[48];
    char *end = NULL;
    int ok = field_copy(&ps->f[k], buf) && buf[0] >= '0' && buf[0] <= '9';
    long v = 0;
    if (ok) {
        errno = 0;
        v = strtol(buf, &end, 10);
        ok = errno == 0 && (size_t)(end - buf) == ps->f[k].len && v <= INT_MAX;
    }
    if (!ok)
        return fail(ps, ps->line, "%s: '%s' is not a non-negative integer", what,
                    shown(&ps->f[k], show));
    *out = (int)v;
    return 0;
}

/* The header "lcac-features 1" on the first line that is not blank. */
static int parse_header(parser *ps)
{
    char show[48];
    int version = 0;
    while (next_line(ps))
        if (ps->n_fields > 0)
            break;
    if (ps->n_fields == 0)
        return fail(ps, ps->line ? ps->line : 1,
                    "empty file: expected the header '" HEADER_WORD " %d'",
                    LCAC_FEATURE_FORMAT_VERSION);
    if (!field_is(&ps->f[0], HEADER_WORD))
        return fail(ps, ps->line, "not a feature file: expected the header '" HEADER_WORD
                    " %d', found '%s'", LCAC_FEATURE_FORMAT_VERSION, shown(&ps->f[0], show));
    if (ps->n_fields != 2)
        return fail(ps, ps->line, "header needs 2 fields ('" HEADER_WORD " %d'), found %zu",
                    LCAC_FEATURE_FORMAT_VERSION, ps->n_fields);
    const int is_index = get_index(ps, 1, "format version", &version) == 0;
    if (is_index && version == 1)
        return fail(ps, ps->line, "format version 1 has no end record, so a truncated file "
                    "cannot be told: make the header '" HEADER_WORD " %d' and end the file with "
                    "'end FEATURES COLLISIONS' (the two counts)", LCAC_FEATURE_FORMAT_VERSION);
    if (!is_index || version != LCAC_FEATURE_FORMAT_VERSION)
        return fail(ps, ps->line, "unsupported format version '%s' (this reader reads version %d)",
                    shown(&ps->f[1], show), LCAC_FEATURE_FORMAT_VERSION);
    return 0;
}

/* NORTH EAST RADIUS HEIGHT, the four numbers both records start with. */
static int get_cylinder(parser *ps, double v[4])
{
    static const char *const names[4] = {"NORTH", "EAST", "RADIUS", "HEIGHT"};
    for (size_t k = 0; k < 4; k++)
        if (get_number(ps, k + 1, names[k], &v[k]) != 0)
            return -1;
    for (size_t k = 0; k < 2; k++)
        if (fabs(v[k]) > MAX_COORD_FT)
            return fail(ps, ps->line, "%s %g ft out of range (|%s| <= %g ft)", names[k], v[k],
                        names[k], MAX_COORD_FT);
    return 0;
}

/* Grow an array of elem-sized items to hold one more. */
static int grow(void **array, size_t *cap, size_t n, size_t elem)
{
    if (n < *cap)
        return 0;
    const size_t new_cap = *cap ? *cap * 2 : 64;
    if (new_cap < *cap || new_cap > SIZE_MAX / elem)
        return -1;
    void *p = realloc(*array, new_cap * elem);
    if (!p)
        return -1;
    *array = p;
    *cap = new_cap;
    return 0;
}

/* Base Down of a feature: minus the terrain altitude under its centre. */
static int base_down(parser *ps, double north, double east, double *down)
{
    *down = 0.0;
    if (!ps->terrain)
        return 0;
    lcac_ground_point g;
    lcac_terrain_query(ps->terrain, north, east, &g);
    if (g.type < 0 || !isfinite(g.alt_ft))
        return fail(ps, ps->line, "feature centre (%g, %g) is outside the terrain", north, east);
    const lcac_terrain_types *t = &ps->terrain->types;
    if (g.type < t->n_types && t->types[g.type].is_water)
        return fail(ps, ps->line, "feature centre (%g, %g) is over water (terrain type '%s')",
                    north, east, t->types[g.type].name);
    *down = -g.alt_ft;
    return 0;
}

static int parse_feature(parser *ps)
{
    double v[4];
    int type = 0;
    if (ps->n_fields != 6)
        return fail(ps, ps->line, "feature needs 5 fields (NORTH EAST RADIUS HEIGHT TYPE), found %zu",
                    ps->n_fields - 1);
    if (get_cylinder(ps, v) != 0 || get_index(ps, 5, "TYPE", &type) != 0)
        return -1;
    if (!(v[2] > 0.0 && v[2] < LCAC_FEATURE_MAX_RADIUS_FT))
        return fail(ps, ps->line, "feature RADIUS %g ft out of range (> 0 and < %g ft)", v[2],
                    LCAC_FEATURE_MAX_RADIUS_FT);
    if (v[3] == 0.0)
        return fail(ps, ps->line, "feature HEIGHT must not be zero (negative is a ditch)");
    double down;
    if (base_down(ps, v[0], v[1], &down) != 0)
        return -1;
    lcac_feature_db *db = ps->db;
    size_t cap_lines = ps->cap_features;
    if (grow((void **)&db->features, &ps->cap_features, db->n_features, sizeof *db->features) ||
        grow((void **)&ps->feature_line, &cap_lines, db->n_features, sizeof *ps->feature_line))
        return fail(ps, ps->line, "out of memory");
    db->features[db->n_features] = (lcac_feature){{v[0], v[1], down}, v[2], v[3], type};
    ps->feature_line[db->n_features++] = ps->line;
    return 0;
}

/* A collision volume's name: 1 to 31 printable bytes. */
static int get_name(parser *ps, size_t k, char name[LCAC_COLLISION_NAME_LEN])
{
    char show[48];
    const field *fl = &ps->f[k];
    if (fl->len >= LCAC_COLLISION_NAME_LEN)
        return fail(ps, ps->line, "collision NAME '%s' is too long (at most %d characters)",
                    shown(fl, show), LCAC_COLLISION_NAME_LEN - 1);
    for (size_t i = 0; i < fl->len; i++)
        if ((unsigned char)fl->p[i] <= 0x20 || (unsigned char)fl->p[i] >= 0x7f)
            return fail(ps, ps->line, "collision NAME '%s' must be printable ASCII",
                        shown(fl, show));
    memcpy(name, fl->p, fl->len);
    name[fl->len] = '\0';
    return 0;
}

static int parse_collision(parser *ps)
{
    double v[4];
    lcac_collision_volume c;
    memset(&c, 0, sizeof c);
    if (ps->n_fields != 6)
        return fail(ps, ps->line, "collision needs 5 fields (NORTH EAST RADIUS HEIGHT NAME), found %zu",
                    ps->n_fields - 1);
    if (get_cylinder(ps, v) != 0 || get_name(ps, 5, c.name) != 0)
        return -1;
    if (!(v[2] > 0.0 && v[2] <= MAX_COLLISION_RADIUS_FT))
        return fail(ps, ps->line, "collision RADIUS %g ft out of range (> 0 and <= %g ft)", v[2],
                    MAX_COLLISION_RADIUS_FT);
    if (!(v[3] > 0.0))
        return fail(ps, ps->line, "collision HEIGHT %g ft must be > 0", v[3]);
    c.north_ft = v[0];
    c.east_ft = v[1];
    c.radius_ft = v[2];
    c.height_ft = v[3];
    lcac_feature_db *db = ps->db;
    if (grow((void **)&db->collisions, &ps->cap_collisions, db->n_collisions, sizeof c))
        return fail(ps, ps->line, "out of memory");
    db->collisions[db->n_collisions++] = c;
    return 0;
}

/* "end FEATURES COLLISIONS": the counts of the records above it. */
static int parse_end(parser *ps)
{
    int n[2];
    if (ps->n_fields != 3)
        return fail(ps, ps->line, "end needs 2 fields (FEATURES COLLISIONS), found %zu",
                    ps->n_fields - 1);
    if (get_index(ps, 1, "FEATURES", &n[0]) != 0 || get_index(ps, 2, "COLLISIONS", &n[1]) != 0)
        return -1;
    if ((size_t)n[0] != ps->db->n_features || (size_t)n[1] != ps->db->n_collisions)
        return fail(ps, ps->line, "end record counts %d features and %d collision volumes, the "
                    "file has %zu and %zu (lines lost or added)", n[0], n[1],
                    ps->db->n_features, ps->db->n_collisions);
    ps->end_line = ps->line;
    return 0;
}

static int parse_records(parser *ps)
{
    char show[48];
    while (next_line(ps)) {
        if (ps->n_fields == 0)
            continue;
        int rc;
        if (ps->end_line)
            rc = fail(ps, ps->line, "record after the end record of line %zu", ps->end_line);
        else if (field_is(&ps->f[0], "end"))
            rc = parse_end(ps);
        else if (field_is(&ps->f[0], "feature"))
            rc = parse_feature(ps);
        else if (field_is(&ps->f[0], "collision"))
            rc = parse_collision(ps);
        else
            rc = fail(ps, ps->line, "unknown record '%s' (expected 'feature', 'collision' or 'end')",
                      shown(&ps->f[0], show));
        if (rc != 0)
            return -1;
    }
    return 0;
}

/* After every other check, as the error at the file's last line. */
static int check_end(parser *ps)
{
    if (ps->end_line)
        return 0;
    return fail(ps, ps->line ? ps->line : 1, "no end record: the file is truncated (it must end "
                "with 'end %zu %zu', the counts of its features and collision volumes)",
                ps->db->n_features, ps->db->n_collisions);
}

/*
 * The cylinder check: overlaps, and crowding.  Each feature is put in
 * every square of a fixed 64 ft grid (North and East from 0) that its box
 * touches, as (square, feature) pairs sorted by square then feature.
 * Overlapping cylinders have intersecting boxes, so they share a square.
 * Every feature listed in a square is within 60 ft (the influence radius)
 * of its centre: its centre is within sqrt(2) (32 + r) <= 60 + r of it for
 * r < 20 ft.  So a square listing more than LCAC_MAX_FEATURES_PER_STEP
 * features is a place where the media would have to refuse the craft: an
 * error at the feature that makes it one too many.  That bounds the pairs
 * tested per square, so the check is O(n log n) for any file.
 *
 * The error reported is the one a reader going down the file meets first:
 * the smallest line at which a feature overlaps an earlier one (naming the
 * earliest such) or is one too many in a square.
 */
#define CROWD_SQUARE_FT 64.0
#define CROWD_MAX LCAC_MAX_FEATURES_PER_STEP

typedef struct square_item {
    int row, col;
    size_t feature;
} square_item;

typedef struct cylinder_error {
    size_t at, other;   /* the feature found bad, and the earlier one it overlaps */
    int crowd;          /* 1: at is one too many in square (row, col) */
    int row, col;
} cylinder_error;

static int square_item_cmp(const void *pa, const void *pb)
{
    const square_item *a = pa, *b = pb;
    if (a->row != b->row)
        return a->row < b->row ? -1 : 1;
    if (a->col != b->col)
        return a->col < b->col ? -1 : 1;
    return a->feature < b->feature ? -1 : a->feature > b->feature;
}

static int cylinders_overlap(const lcac_feature *a, const lcac_feature *b)
{
    const double dn = a->base_ned_ft[0] - b->base_ned_ft[0];
    const double de = a->base_ned_ft[1] - b->base_ned_ft[1];
    return hypot(dn, de) < a->radius_ft + b->radius_ft - OVERLAP_TOL_FT;
}

/* The (square, feature) pairs, sorted; NULL when memory runs out.  Radii
 * below 20 ft and coordinates within 1e7 ft: at most 4 squares each, and
 * square indices fit an int. */
static square_item *square_items(const lcac_feature_db *db, size_t *n_items)
{
    square_item *items = db->n_features <= SIZE_MAX / (4 * sizeof *items)
                             ? malloc((db->n_features ? db->n_features : 1) * 4 * sizeof *items)
                             : NULL;
    size_t n = 0;
    for (size_t i = 0; items && i < db->n_features; i++) {
        const lcac_feature *f = &db->features[i];
        const int r0 = (int)floor((f->base_ned_ft[0] - f->radius_ft) / CROWD_SQUARE_FT);
        const int r1 = (int)floor((f->base_ned_ft[0] + f->radius_ft) / CROWD_SQUARE_FT);
        const int c0 = (int)floor((f->base_ned_ft[1] - f->radius_ft) / CROWD_SQUARE_FT);
        const int c1 = (int)floor((f->base_ned_ft[1] + f->radius_ft) / CROWD_SQUARE_FT);
        for (int r = r0; r <= r1; r++)
            for (int c = c0; c <= c1; c++)
                items[n++] = (square_item){r, c, i};
    }
    if (items)
        qsort(items, n, sizeof *items, square_item_cmp);
    *n_items = n;
    return items;
}

/* Improve *best with the first error among one square's k features
 * (ascending): the earliest feature overlapping an earlier one (naming
 * the earliest of those), or the one that makes the square one too many.
 * Only the first CROWD_MAX + 1 can matter, which bounds the pairs. */
static void check_square(const lcac_feature_db *db, const square_item *sq, size_t k,
                         cylinder_error *best)
{
    const size_t m = k > CROWD_MAX ? CROWD_MAX + 1 : k;
    for (size_t q = 1; q < m && sq[q].feature <= best->at; q++)
        for (size_t p = 0; p < q; p++) {
            const size_t at = sq[q].feature, other = sq[p].feature;
            if (!cylinders_overlap(&db->features[at], &db->features[other]))
                continue;
            if (at < best->at || best->crowd || other < best->other)
                *best = (cylinder_error){at, other, 0, 0, 0};
            return;
        }
    if (k > CROWD_MAX && sq[CROWD_MAX].feature < best->at)
        *best = (cylinder_error){sq[CROWD_MAX].feature, 0, 1, sq[0].row, sq[0].col};
}

static int report_cylinder_error(parser *ps, const cylinder_error *e)
{
    const lcac_feature *a = &ps->db->features[e->other], *c = &ps->db->features[e->at];
    if (e->crowd)
        return fail(ps, ps->feature_line[e->at],
                    "too many features: with this one %d lie within %g ft of (%g, %g), more "
                    "than the %d the media sends per step", CROWD_MAX + 1, LCAC_INFLUENCE_RADIUS_FT,
                    (e->row + 0.5) * CROWD_SQUARE_FT, (e->col + 0.5) * CROWD_SQUARE_FT, CROWD_MAX);
    return fail(ps, ps->feature_line[e->at],
                "feature overlaps the feature at line %zu (centres %g ft apart, radii %g + %g ft)",
                ps->feature_line[e->other],
                hypot(a->base_ned_ft[0] - c->base_ned_ft[0], a->base_ned_ft[1] - c->base_ned_ft[1]),
                a->radius_ft, c->radius_ft);
}

static int check_cylinders(parser *ps)
{
    size_t n = 0;
    square_item *items = square_items(ps->db, &n);
    if (!items)
        return fail(ps, 0, "out of memory checking the features");
    cylinder_error best = {SIZE_MAX, 0, 0, 0, 0};
    size_t lo = 0;
    while (lo < n) {
        size_t hi = lo + 1;
        while (hi < n && items[hi].row == items[lo].row && items[hi].col == items[lo].col)
            hi++;
        check_square(ps->db, items + lo, hi - lo, &best);
        lo = hi;
    }
    free(items);
    return best.at == SIZE_MAX ? 0 : report_cylinder_error(ps, &best);
}

/*
 * Read a feature file held in memory (text need not end in NUL; any bytes
 * are safe).  name stands for the file in messages.  Each feature's base
 * Down is minus the terrain altitude under its centre, or 0 when terrain
 * is NULL; with a terrain, a centre outside it or over water is an error.
 * Returns 0 with db filled and indexed, or -1 with "NAME:LINE: message" in
 * err and *db zeroed.
 */
int lcac_feature_db_parse(const char *name, const char *text, size_t len,
                          const lcac_terrain_db *terrain, lcac_feature_db *db, char *err,
                          size_t err_size)
{
    if (!db)
        return -1;
    memset(db, 0, sizeof *db);
    parser ps = {0};
    ps.name = name ? name : "<features>";
    ps.text = text ? text : "";
    ps.len = text ? len : 0;
    ps.err = err;
    ps.err_size = err_size;
    ps.terrain = terrain;
    ps.db = db;
    if (err && err_size)
        err[0] = '\0';
    int rc = parse_header(&ps) != 0 || parse_records(&ps) != 0 ? -1 : 0;
    if (rc == 0 && lcac_feature_db_index(db, BUCKET_FT) != 0)
        rc = fail(&ps, 0, "out of memory building the feature index");
    if (rc == 0)
        rc = check_cylinders(&ps);
    if (rc == 0)
        rc = check_end(&ps);
    free(ps.feature_line);
    if (rc != 0)
        lcac_feature_db_destroy(db);
    return rc;
}

/* Read the feature file at path: as lcac_feature_db_parse, the path
 * standing for the file in messages. */
int lcac_feature_db_load(const char *path, const lcac_terrain_db *terrain, lcac_feature_db *db,
                         char *err, size_t err_size)
{
    size_t len = 0;
    if (!db)
        return -1;
    memset(db, 0, sizeof *db);
    char *text = path ? lcac_text_file_read(path, 0, &len, err, err_size) : NULL;
    if (!text)
        return -1;
    const int rc = lcac_feature_db_parse(path, text, len, terrain, db, err, err_size);
    free(text);
    return rc;
}

/* Write db in the file format, every number with 17 significant digits so
 * that reading it back gives the same doubles (the base Down is not
 * written: the reader takes it from the terrain).  0, or -1 on an I/O
 * error. */
int lcac_feature_db_write(const lcac_feature_db *db, FILE *f)
{
    if (!db || !f)
        return -1;
    fprintf(f, HEADER_WORD " %d\n# %zu features, %zu collision volumes\n",
            LCAC_FEATURE_FORMAT_VERSION, db->n_features, db->n_collisions);
    for (size_t i = 0; i < db->n_features; i++) {
        const lcac_feature *ft = &db->features[i];
        fprintf(f, "feature %.17g %.17g %.17g %.17g %d\n", ft->base_ned_ft[0], ft->base_ned_ft[1],
                ft->radius_ft, ft->height_ft, ft->type);
    }
    for (size_t i = 0; i < db->n_collisions; i++) {
        const lcac_collision_volume *c = &db->collisions[i];
        fprintf(f, "collision %.17g %.17g %.17g %.17g %s\n", c->north_ft, c->east_ft, c->radius_ft,
                c->height_ft, c->name);
    }
    fprintf(f, "end %zu %zu\n", db->n_features, db->n_collisions);
    return ferror(f) || fflush(f) != 0 ? -1 : 0;
}
