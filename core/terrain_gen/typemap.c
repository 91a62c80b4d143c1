/*
 * typemap.c - terrain types for the triangles (terrain_gen.h).
 *
 * "The terrain type changes discretely with the craft movement from one
 * terrain basis set to another" (the paper, "Surface Data"): every
 * triangle carries one type, an index into the type table.  The height
 * builders give each a first type; a type map overrides them, in one of
 * two forms:
 *
 *   an image   any raster GDAL reads; band 1 holds type indices; it is
 *              stretched over the ground it covers (the DEM's, or the
 *              database's) and each triangle takes the pixel under its
 *              centroid.  Painting types is what GIS tools do well.
 *   a rule list, text starting with the word "bands": bands of North or
 *              East, boxes, and altitude thresholds, applied in order.
 *              Small, reviewable, good for procedural ground and for
 *              marking low ground as water.
 */
#include "terrain_gen.h"
#include "tg_error.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cpl_error.h>
#include <gdal.h>

#define TYPEMAP_MAX_TEXT (16L * 1024 * 1024)
#define TYPEMAP_MAX_PIXELS (256L * 1024 * 1024)
#define TYPEMAP_MAX_TOKENS 8

/* ------------------------------------------------------ shared helpers */

lcac_ne_box lcac_gen_db_box(const lcac_terrain_db *db)
{
    return (lcac_ne_box){db->origin_north_ft, db->origin_north_ft + (db->rows - 1) * db->cell_ft,
                         db->origin_east_ft, db->origin_east_ft + (db->cols - 1) * db->cell_ft};
}

/* The triangle's corners as (row, column) offsets from the cell's
 * south-west corner. */
static const int tri_corner[2][3][2] = {{{0, 0}, {0, 1}, {1, 1}}, {{0, 0}, {1, 1}, {1, 0}}};

void lcac_gen_tri_centroid(const lcac_terrain_db *db, int r, int c, int h, double *north_ft,
                           double *east_ft)
{
    double dr = 0.0, dc = 0.0;
    for (int k = 0; k < 3; k++) {
        dr += tri_corner[h][k][0];
        dc += tri_corner[h][k][1];
    }
    *north_ft = db->origin_north_ft + (r + dr / 3.0) * db->cell_ft;
    *east_ft = db->origin_east_ft + (c + dc / 3.0) * db->cell_ft;
}

void lcac_gen_tri_alts(const lcac_terrain_db *db, int r, int c, int h, double alt_ft[3])
{
    for (int k = 0; k < 3; k++)
        alt_ft[k] =
            db->alt_ft[(long)(r + tri_corner[h][k][0]) * db->cols + c + tri_corner[h][k][1]];
}

/* ----------------------------------------------------------- the rules */

enum rule_kind { RULE_DEFAULT, RULE_NORTH, RULE_EAST, RULE_BOX, RULE_BELOW, RULE_ABOVE };

typedef struct rule_spec {
    const char *word;
    enum rule_kind kind;
    int n_numbers;
    const char *usage;
} rule_spec;

static const rule_spec rule_specs[] = {
    {"default", RULE_DEFAULT, 0, "default TYPE"},
    {"north", RULE_NORTH, 2, "north FROM TO TYPE"},
    {"east", RULE_EAST, 2, "east FROM TO TYPE"},
    {"box", RULE_BOX, 4, "box SOUTH NORTH WEST EAST TYPE"},
    {"below", RULE_BELOW, 1, "below ALT TYPE"},
    {"above", RULE_ABOVE, 1, "above ALT TYPE"},
};
#define N_RULE_SPECS (sizeof rule_specs / sizeof rule_specs[0])

typedef struct rule {
    enum rule_kind kind;
    double v[4];
    int type;
} rule;

typedef struct rule_list {
    rule *items;
    size_t n, cap;
} rule_list;

/* Does the rule take the triangle with this centroid and these vertex
 * altitudes? */
static int rule_matches(const rule *u, double n, double e, const double alt[3])
{
    switch (u->kind) {
    case RULE_DEFAULT: return 1;
    case RULE_NORTH: return n >= u->v[0] && n < u->v[1];
    case RULE_EAST: return e >= u->v[0] && e < u->v[1];
    case RULE_BOX: return n >= u->v[0] && n < u->v[1] && e >= u->v[2] && e < u->v[3];
    case RULE_BELOW: return alt[0] <= u->v[0] && alt[1] <= u->v[0] && alt[2] <= u->v[0];
    case RULE_ABOVE: return alt[0] >= u->v[0] && alt[1] >= u->v[0] && alt[2] >= u->v[0];
    }
    return 0;
}

static void rules_apply(const rule_list *l, lcac_terrain_db *db)
{
    double n, e, alt[3];
    for (int r = 0; r + 1 < db->rows; r++)
        for (int c = 0; c + 1 < db->cols; c++)
            for (int h = 0; h < 2; h++) {
                lcac_gen_tri_centroid(db, r, c, h, &n, &e);
                lcac_gen_tri_alts(db, r, c, h, alt);
                uint8_t *t = &db->tri_type[lcac_terrain_tri_index(db, r, c, h)];
                for (size_t k = 0; k < l->n; k++)
                    if (rule_matches(&l->items[k], n, e, alt))
                        *t = (uint8_t)l->items[k].type;
            }
}

/* The names of the table, for messages: "concrete, sand, ...". */
static void type_names(const lcac_terrain_types *t, char *out, size_t size)
{
    size_t used = 0;
    out[0] = '\0';
    for (int i = 0; i < t->n_types && used < size; i++)
        used += (size_t)snprintf(out + used, size - used, "%s%s", i ? ", " : "", t->types[i].name);
}

/* One line's tokens, comments cut; returns how many (at most max + 1,
 * so that too many shows). */
static int tokenize(char *line, char **tok, int max)
{
    char *hash = strchr(line, '#');
    if (hash)
        *hash = '\0';
    int n = 0;
    for (char *s = strtok(line, " \t\r"); s && n <= max; s = strtok(NULL, " \t\r"))
        tok[n++] = s;
    return n;
}

typedef struct line_ctx {
    const char *name;
    int line;
    const lcac_terrain_types *types;
    char *err;
    size_t err_size;
} line_ctx;

static int parse_number(const line_ctx *x, const char *s, double *v)
{
    char *end;
    errno = 0;
    *v = strtod(s, &end);
    if (end == s || *end != '\0' || isnan(*v))
        return lcac_tg_fail(x->err, x->err_size,
                            "%s:%d: expected a number (ft, or -inf/inf), got '%s'", x->name,
                            x->line, s);
    return 0;
}

/* Bounds in pairs must be ordered: FROM <= TO, SOUTH <= NORTH, WEST <= EAST. */
static int check_ranges(const line_ctx *x, const rule_spec *sp, const rule *u)
{
    for (int k = 0; k + 1 < sp->n_numbers; k += 2)
        if (u->v[k] > u->v[k + 1])
            return lcac_tg_fail(x->err, x->err_size, "%s:%d: '%s': the range %g .. %g is empty",
                                x->name, x->line, sp->usage, u->v[k], u->v[k + 1]);
    return 0;
}

/* A rule line, tokens tok[0 .. n). */
static int parse_rule(const line_ctx *x, char **tok, int n, rule *u)
{
    const rule_spec *sp = NULL;
    for (size_t k = 0; k < N_RULE_SPECS; k++)
        if (strcmp(tok[0], rule_specs[k].word) == 0)
            sp = &rule_specs[k];
    if (!sp)
        return lcac_tg_fail(
            x->err, x->err_size,
            "%s:%d: unknown rule '%s' (rules: default, north, east, box, below, above)", x->name,
            x->line, tok[0]);
    if (n != sp->n_numbers + 2)
        return lcac_tg_fail(x->err, x->err_size, "%s:%d: expected '%s'", x->name, x->line,
                            sp->usage);
    u->kind = sp->kind;
    for (int k = 0; k < sp->n_numbers; k++)
        if (parse_number(x, tok[1 + k], &u->v[k]) != 0)
            return -1;
    u->type = lcac_terrain_types_find(x->types, tok[n - 1]);
    if (u->type < 0) {
        char names[512];
        type_names(x->types, names, sizeof names);
        return lcac_tg_fail(x->err, x->err_size, "%s:%d: no terrain type '%s' (the table has %s)",
                            x->name, x->line, tok[n - 1], names);
    }
    return check_ranges(x, sp, u);
}

static int rules_push(rule_list *l, const rule *u)
{
    if (l->n == l->cap) {
        const size_t cap = l->cap ? 2 * l->cap : 16;
        rule *p = realloc(l->items, cap * sizeof *p);
        if (!p)
            return -1;
        l->items = p;
        l->cap = cap;
    }
    l->items[l->n++] = *u;
    return 0;
}

/* One line of the file: the header, a rule, or nothing.  *seen_header
 * tracks the "bands" line. */
static int parse_line(line_ctx *x, char *line, int *seen_header, rule_list *l)
{
    char *tok[TYPEMAP_MAX_TOKENS + 1];
    const int n = tokenize(line, tok, TYPEMAP_MAX_TOKENS);
    if (n == 0)
        return 0;
    if (!*seen_header) {
        if (n != 1 || strcmp(tok[0], "bands") != 0)
            return lcac_tg_fail(x->err, x->err_size, "%s:%d: expected 'bands' as the first line",
                                x->name, x->line);
        *seen_header = 1;
        return 0;
    }
    rule u;
    memset(&u, 0, sizeof u);
    if (parse_rule(x, tok, n, &u) != 0)
        return -1;
    if (rules_push(l, &u) != 0)
        return lcac_tg_fail(x->err, x->err_size, "%s:%d: out of memory", x->name, x->line);
    return 0;
}

/* Split text into lines (a copy, since the tokenizer writes into it). */
static int parse_text(line_ctx *x, const char *text, size_t len, rule_list *l)
{
    char buf[1024];
    int seen_header = 0;
    size_t i = 0;
    for (x->line = 1; i < len; x->line++) {
        size_t j = i;
        while (j < len && text[j] != '\n')
            j++;
        if (j - i >= sizeof buf)
            return lcac_tg_fail(x->err, x->err_size, "%s:%d: line too long", x->name, x->line);
        memcpy(buf, text + i, j - i);
        buf[j - i] = '\0';
        if (memchr(buf, '\0', j - i))
            return lcac_tg_fail(x->err, x->err_size, "%s:%d: a NUL byte: not a text file", x->name,
                                x->line);
        if (parse_line(x, buf, &seen_header, l) != 0)
            return -1;
        i = j + 1;
    }
    if (!seen_header)
        return lcac_tg_fail(x->err, x->err_size, "%s: empty: expected 'bands' and rules", x->name);
    return 0;
}

/* Contract in terrain_gen.h. */
int lcac_typemap_parse_bands(const char *name, const char *text, size_t len, lcac_terrain_db *db,
                             char *err, size_t err_size)
{
    line_ctx x = {name, 0, &db->types, err, err_size};
    rule_list l = {NULL, 0, 0};
    const int rc = parse_text(&x, text, len, &l);
    if (rc == 0)
        rules_apply(&l, db);
    free(l.items);
    return rc;
}

/* ----------------------------------------------------------- the image */

/* The image's type indices, raster order, -1 where nodata. */
typedef struct type_image {
    int w, h;
    int16_t *px;
} type_image;

/* Check one pixel's value and store it. */
static int image_value(const char *path, const lcac_terrain_types *types, double v, int has_nd,
                       double nd, int i, int j, int16_t *out, char *err, size_t err_size)
{
    if (isnan(v) || (has_nd && v == nd)) {
        *out = -1;
        return 0;
    }
    if (!(v == floor(v) && v >= 0.0 && v < types->n_types)) {
        char names[512];
        type_names(types, names, sizeof names);
        return lcac_tg_fail(err, err_size,
                            "%s: pixel (%d, %d) holds %g: not a type index (0 .. %d: %s)", path, i,
                            j, v, types->n_types - 1, names);
    }
    *out = (int16_t)v;
    return 0;
}

static int image_lines(const char *path, GDALRasterBandH band, const lcac_terrain_types *types,
                       type_image *im, char *err, size_t err_size)
{
    int has_nd;
    const double nd = GDALGetRasterNoDataValue(band, &has_nd);
    double *line = malloc(sizeof(double) * (size_t)im->w);
    if (!line)
        return lcac_tg_fail(err, err_size, "%s: out of memory", path);
    int rc = 0;
    for (int j = 0; j < im->h && rc == 0; j++) {
        CPLErrorReset();
        if (GDALRasterIO(band, GF_Read, 0, j, im->w, 1, line, im->w, 1, GDT_Float64, 0, 0) !=
            CE_None) {
            const char *m = CPLGetLastErrorMsg();
            rc = lcac_tg_fail(err, err_size, "%s: reading raster line %d: %s", path, j,
                              m[0] ? m : "GDAL gave no reason");
        }
        for (int i = 0; i < im->w && rc == 0; i++)
            rc = image_value(path, types, line[i], has_nd, nd, i, j, &im->px[(size_t)j * im->w + i],
                             err, err_size);
    }
    free(line);
    return rc;
}

static int image_read(const char *path, const lcac_terrain_types *types, type_image *im, char *err,
                      size_t err_size)
{
    CPLErrorReset();
    GDALDatasetH ds = GDALOpenEx(path, GDAL_OF_RASTER | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR,
                                 NULL, NULL, NULL);
    if (!ds) {
        const char *m = CPLGetLastErrorMsg();
        return lcac_tg_fail(err, err_size,
                            "%s: neither a 'bands' rule list nor a raster GDAL reads: %s", path,
                            m[0] ? m : "GDAL gave no reason");
    }
    int rc = 0;
    im->w = GDALGetRasterXSize(ds);
    im->h = GDALGetRasterYSize(ds);
    if (GDALGetRasterCount(ds) < 1)
        rc = lcac_tg_fail(err, err_size, "%s: the raster has no band", path);
    else if ((long long)im->w * im->h > TYPEMAP_MAX_PIXELS)
        rc = lcac_tg_fail(err, err_size, "%s: %d x %d pixels: more than a type map may have (%ld)",
                          path, im->w, im->h, TYPEMAP_MAX_PIXELS);
    else if (!(im->px = malloc(sizeof(int16_t) * (size_t)im->w * (size_t)im->h)))
        rc = lcac_tg_fail(err, err_size, "%s: out of memory", path);
    else
        rc = image_lines(path, GDALGetRasterBand(ds, 1), types, im, err, err_size);
    GDALClose(ds);
    return rc;
}

/* Pixel index along an axis of n pixels for fraction f of the way
 * across, or -1 outside. */
static int pixel_at(double f, int n)
{
    if (!(f >= 0.0 && f <= 1.0))
        return -1;
    const int k = (int)floor(f * n);
    return k < n ? k : n - 1;
}

static void image_apply(const type_image *im, const lcac_ne_box *cover, lcac_terrain_db *db)
{
    double n, e;
    for (int r = 0; r + 1 < db->rows; r++)
        for (int c = 0; c + 1 < db->cols; c++)
            for (int h = 0; h < 2; h++) {
                lcac_gen_tri_centroid(db, r, c, h, &n, &e);
                const int i =
                    pixel_at((e - cover->west_ft) / (cover->east_ft - cover->west_ft), im->w);
                const int j =
                    pixel_at((cover->north_ft - n) / (cover->north_ft - cover->south_ft), im->h);
                if (i < 0 || j < 0 || im->px[(size_t)j * im->w + i] < 0)
                    continue;
                db->tri_type[lcac_terrain_tri_index(db, r, c, h)] =
                    (uint8_t)im->px[(size_t)j * im->w + i];
            }
}

static int apply_image(const char *path, const lcac_ne_box *cover, lcac_terrain_db *db, char *err,
                       size_t err_size)
{
    if (!(cover->north_ft > cover->south_ft && cover->east_ft > cover->west_ft))
        return lcac_tg_fail(err, err_size, "%s: the type map must cover a non-empty rectangle",
                            path);
    type_image im = {0, 0, NULL};
    GDALAllRegister();
    CPLPushErrorHandler(CPLQuietErrorHandler);
    const int rc = image_read(path, &db->types, &im, err, err_size);
    CPLPopErrorHandler();
    if (rc == 0)
        image_apply(&im, cover, db);
    free(im.px);
    return rc;
}

/* ------------------------------------------------------------ the entry */

/* Read at most max bytes of path; *text is NUL-terminated, to free. */
static int read_head(const char *path, size_t max, char **text, size_t *len, char *err,
                     size_t err_size)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return lcac_tg_fail(err, err_size, "%s: cannot read the type map: %s", path,
                            strerror(errno));
    char *buf = malloc(max + 1);
    const size_t n = buf ? fread(buf, 1, max, f) : 0;
    const int bad = ferror(f);
    const int more = buf && !bad && n == max && fgetc(f) != EOF;
    fclose(f);
    if (!buf || bad) {
        free(buf);
        return lcac_tg_fail(err, err_size, "%s: cannot read the type map%s", path,
                            buf ? "" : ": out of memory");
    }
    buf[n] = '\0';
    *text = buf;
    *len = more ? max + 1 : n; /* max + 1: there is more than max */
    return 0;
}

/* Does the text start (past blank and comment lines) with the word "bands"? */
static int is_rule_list(const char *text, size_t len)
{
    size_t i = 0;
    for (;;) {
        while (i < len && isspace((unsigned char)text[i]))
            i++;
        if (i < len && text[i] == '#') {
            while (i < len && text[i] != '\n')
                i++;
            continue;
        }
        break;
    }
    return len - i >= 5 && strncmp(text + i, "bands", 5) == 0 &&
           (len - i == 5 || isspace((unsigned char)text[i + 5]) || text[i + 5] == '#');
}

/* Contract in terrain_gen.h. */
int lcac_typemap_apply(const char *path, const lcac_ne_box *cover, lcac_terrain_db *db, char *err,
                       size_t err_size)
{
    char *text;
    size_t len;
    if (read_head(path, 4096, &text, &len, err, err_size) != 0)
        return -1;
    const int rules = is_rule_list(text, len > 4096 ? 4096 : len);
    free(text);
    if (!rules)
        return apply_image(path, cover, db, err, err_size);
    if (read_head(path, TYPEMAP_MAX_TEXT, &text, &len, err, err_size) != 0)
        return -1;
    int rc = len > TYPEMAP_MAX_TEXT
                 ? lcac_tg_fail(err, err_size, "%s: a rule list larger than %ld bytes", path,
                                TYPEMAP_MAX_TEXT)
                 : lcac_typemap_parse_bands(path, text, len, db, err, err_size);
    free(text);
    return rc;
}
