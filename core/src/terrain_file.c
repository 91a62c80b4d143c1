/*
 * terrain_file.c - the terrain database file (terrain.h): the triangle
 * grid of the paper's "TERRAIN" section ("Surface Data": isosceles right
 * triangles 41 ft on a side, each with a terrain type and its friction
 * coefficient) as text, written and read back bit-exactly.
 *
 * The format is documented in deploy/terrain/FORMAT.md:
 *
 *     lcac-terrain 1
 *     origin NORTH_FT EAST_FT
 *     cell CELL_FT
 *     size ROWS COLS
 *     types N
 *     type NAME FRICTION WATER          (N lines)
 *     altitudes
 *     ALT ALT ... (COLS)                (ROWS lines, south row first)
 *     triangles
 *     T T ... (2 (COLS - 1))            (ROWS - 1 lines, half 0 then 1)
 *     end
 *
 * Numbers are written with %.17g, so a write and a read give back the same
 * bits.  The reader goes line by line over text of known length (it may
 * hold any byte, NULs included, and need not end in a newline): each token
 * is copied into a small buffer before strtod/strtol sees it, so nothing
 * reads past len.  Every refusal is "FILE:LINE: message" naming what was
 * expected; on error everything is freed and *db left zeroed.  A header
 * whose grid could not fit in the bytes that follow it is read to its
 * error without allocating the grid, so a short hostile file cannot make
 * the reader reserve a gigabyte.
 */
#include "lcac/terrain.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "lcac/craft.h"
#include "lcac/text_file.h"

#define MAGIC "lcac-terrain"
#define NUMBER_MAX 64    /* longest number token read */
#define SHOW_MAX 24      /* longest token quoted in a message */

/* ---- the reader over the text ------------------------------------------ */

typedef struct reader {
    const char *name;      /* labels messages */
    const char *text;
    size_t len;
    size_t next;           /* start of the next line */
    long line;             /* number of the current line, 1-based */
    const char *cur, *end; /* the unread part of the current line */
    const char *tok;       /* the last number read, as written */
    size_t tok_len;
    char *err;
    size_t err_size;
} reader;

/* Writes "NAME:LINE: message" to the error buffer; returns -1. */
static int fail(reader *r, const char *fmt, ...)
{
    va_list ap;
    int n;

    if (!r->err || r->err_size == 0)
        return -1;
    n = snprintf(r->err, r->err_size, "%s:%ld: ", r->name, r->line);
    if (n >= 0 && (size_t)n < r->err_size) {
        va_start(ap, fmt);
        vsnprintf(r->err + n, r->err_size - (size_t)n, fmt, ap);
        va_end(ap);
    }
    return -1;
}

/* A token made printable for a message: at most SHOW_MAX bytes, other
 * than graphic ASCII shown as '?', "..." when cut. */
static const char *show(const char *t, size_t n, char buf[SHOW_MAX + 4])
{
    size_t i, m = n < SHOW_MAX ? n : SHOW_MAX;

    for (i = 0; i < m; i++) {
        const unsigned char ch = (unsigned char)t[i];
        buf[i] = (ch > 0x20 && ch < 0x7f) ? (char)ch : '?';
    }
    if (m < n) {
        memcpy(buf + m, "...", 3);
        m += 3;
    }
    buf[m] = '\0';
    return buf;
}

static int is_blank(char ch)
{
    return ch == ' ' || ch == '\t' || ch == '\r' || ch == '\v' || ch == '\f';
}

/* Makes the next raw line current; 0 at the end of the text (the line
 * number then names the line after the last). */
static int read_line(reader *r)
{
    r->line++;
    if (r->next >= r->len) {
        r->cur = r->end = r->text + r->len;
        return 0;
    }
    const char *start = r->text + r->next;
    const char *nl = memchr(start, '\n', r->len - r->next);
    r->cur = start;
    r->end = nl ? nl : r->text + r->len;
    r->next = (size_t)(r->end - r->text) + (nl ? 1u : 0u);
    return 1;
}

/* Next token of the current line, or 0 when the line has no more. */
static int token(reader *r, const char **t, size_t *n)
{
    while (r->cur < r->end && is_blank(*r->cur))
        r->cur++;
    if (r->cur == r->end)
        return 0;
    *t = r->cur;
    while (r->cur < r->end && !is_blank(*r->cur))
        r->cur++;
    *n = (size_t)(r->cur - *t);
    return 1;
}

/* 1 when the current line has nothing but blanks or is a '#' comment. */
static int line_is_empty(reader *r)
{
    const char *save = r->cur, *t;
    size_t n;
    const int empty = !token(r, &t, &n) || t[0] == '#';
    r->cur = save;
    return empty;
}

/* Makes the next line with content current, skipping blank lines and
 * comments; 0 at the end of the text. */
static int next_line(reader *r)
{
    while (read_line(r))
        if (!line_is_empty(r))
            return 1;
    return 0;
}

static int token_is(const char *t, size_t n, const char *word)
{
    return n == strlen(word) && memcmp(t, word, n) == 0;
}

/* Copies a number token into buf; -1 (with the message) if it is too long. */
static int number_text(reader *r, const char *what, const char *t, size_t n,
                       char buf[NUMBER_MAX + 1])
{
    char s[SHOW_MAX + 4];
    if (n > NUMBER_MAX)
        return fail(r, "expected %s (a number), got '%s' (too long)", what, show(t, n, s));
    memcpy(buf, t, n);
    buf[n] = '\0';
    return 0;
}

/* The next token of the current line, a number's text (number_text) into
 * buf; 0, or -1 with the message. */
static int number_token(reader *r, const char *what, const char **t, size_t *n, char *buf)
{
    if (!token(r, t, n))
        return fail(r, "expected %s, the line ends", what);
    r->tok = *t;
    r->tok_len = *n;
    return number_text(r, what, *t, *n, buf);
}

/* Reads one finite number from the current line. */
static int read_double(reader *r, const char *what, double *out)
{
    const char *t;
    size_t n;
    char buf[NUMBER_MAX + 1], s[SHOW_MAX + 4], *endp;

    if (number_token(r, what, &t, &n, buf) != 0)
        return -1;
    const double v = strtod(buf, &endp);
    if (endp != buf + n || n == 0)
        return fail(r, "expected %s (a number), got '%s'", what, show(t, n, s));
    if (!isfinite(v))
        return fail(r, "%s must be a finite number, got '%s'", what, show(t, n, s));
    *out = v;
    return 0;
}

/* Reads one integer in lo..hi from the current line. */
static int read_long(reader *r, const char *what, long lo, long hi, long *out)
{
    const char *t;
    size_t n;
    char buf[NUMBER_MAX + 1], s[SHOW_MAX + 4], *endp;

    if (number_token(r, what, &t, &n, buf) != 0)
        return -1;
    const long v = strtol(buf, &endp, 10);
    if (endp != buf + n || n == 0)
        return fail(r, "expected %s (an integer), got '%s'", what, show(t, n, s));
    if (v < lo || v > hi)
        return fail(r, "%s %s out of range %ld..%ld", what, show(t, n, s), lo, hi);
    *out = v;
    return 0;
}

/* Refuses anything left on the current line after what was read. */
static int expect_eol(reader *r, const char *after)
{
    const char *t;
    size_t n;
    char s[SHOW_MAX + 4];

    if (token(r, &t, &n))
        return fail(r, "extra data after %s: '%s'", after, show(t, n, s));
    return 0;
}

/* Makes the next content line current and requires it to start with
 * keyword; usage is the whole line as the format has it. */
static int expect_keyword(reader *r, const char *keyword, const char *usage)
{
    const char *t = "";
    size_t n = 0;
    char s[SHOW_MAX + 4];

    if (!next_line(r))
        return fail(r, "unexpected end of file, expected '%s'", usage);
    if (!token(r, &t, &n) || !token_is(t, n, keyword))
        return fail(r, "expected '%s', got '%s'", usage, show(t, n, s));
    return 0;
}

/* ---- the header ------------------------------------------------------ */

typedef struct header {
    double origin_north_ft, origin_east_ft, cell_ft;
    int has_geodetic;
    double geodetic[3]; /* lat deg, lon deg, alt m */
    int rows, cols;
    lcac_terrain_types types;
} header;

static int read_magic(reader *r)
{
    const char *t = "";
    size_t n = 0;
    long version;
    char s[SHOW_MAX + 4];

    if (!read_line(r))
        return fail(r, "unexpected end of file, expected '" MAGIC " %d'",
                    LCAC_TERRAIN_FORMAT_VERSION);
    if (!token(r, &t, &n) || !token_is(t, n, MAGIC))
        return fail(r, "not a terrain file: expected '" MAGIC " %d' on the first line, got '%s'",
                    LCAC_TERRAIN_FORMAT_VERSION, show(t, n, s));
    if (read_long(r, "format version", LONG_MIN, LONG_MAX, &version) != 0)
        return -1;
    if (version != LCAC_TERRAIN_FORMAT_VERSION)
        return fail(r, "unsupported format version %ld, expected %d", version,
                    LCAC_TERRAIN_FORMAT_VERSION);
    return expect_eol(r, "the format version");
}

static int read_origin(reader *r, header *h)
{
    if (expect_keyword(r, "origin", "origin NORTH_FT EAST_FT") != 0 ||
        read_double(r, "origin north (ft)", &h->origin_north_ft) != 0 ||
        read_double(r, "origin east (ft)", &h->origin_east_ft) != 0)
        return -1;
    if (fabs(h->origin_north_ft) > LCAC_TERRAIN_MAX_ABS_ORIGIN_FT ||
        fabs(h->origin_east_ft) > LCAC_TERRAIN_MAX_ABS_ORIGIN_FT)
        return fail(r, "origin (%g, %g) out of range: |origin| <= %g ft", h->origin_north_ft,
                    h->origin_east_ft, LCAC_TERRAIN_MAX_ABS_ORIGIN_FT);
    return expect_eol(r, "the origin");
}

/* The optional `geodetic LAT_DEG LON_DEG ALT_M` line after the origin. */
static int read_geodetic(reader *r, header *h)
{
    static const char *const what[3] = {"geodetic latitude (deg)", "geodetic longitude (deg)",
                                        "geodetic altitude (m)"};
    static const double limit[3] = {90.0, 180.0, 10000.0};
    for (int i = 0; i < 3; i++) {
        if (read_double(r, what[i], &h->geodetic[i]) != 0)
            return -1;
        if (!(fabs(h->geodetic[i]) <= limit[i]))
            return fail(r, "%s %g out of range [-%g, %g]", what[i], h->geodetic[i], limit[i],
                        limit[i]);
    }
    h->has_geodetic = 1;
    return expect_eol(r, "the geodetic point");
}

static int read_cell(reader *r, header *h)
{
    const char *t = "";
    size_t n = 0;
    char s[SHOW_MAX + 4];
    if (!next_line(r))
        return fail(r, "unexpected end of file, expected 'cell CELL_FT'");
    if (token(r, &t, &n) && token_is(t, n, "geodetic")) {
        if (read_geodetic(r, h) != 0)
            return -1;
        if (!next_line(r))
            return fail(r, "unexpected end of file, expected 'cell CELL_FT'");
        t = "", n = 0;
        (void)token(r, &t, &n);
    }
    if (!token_is(t, n, "cell"))
        return fail(r, "expected 'cell CELL_FT', got '%s'", show(t, n, s));
    if (read_double(r, "cell size (ft)", &h->cell_ft) != 0)
        return -1;
    if (!(h->cell_ft > 0.0 && h->cell_ft <= LCAC_TERRAIN_MAX_CELL_FT))
        return fail(r, "cell size %s ft out of range (0, %g] (the paper's is %g)",
                    show(r->tok, r->tok_len, s), LCAC_TERRAIN_MAX_CELL_FT, LCAC_TERRAIN_CELL_FT);
    return expect_eol(r, "the cell size");
}

static int read_size(reader *r, header *h)
{
    long rows, cols;

    if (expect_keyword(r, "size", "size ROWS COLS") != 0 ||
        read_long(r, "vertex rows", LCAC_TERRAIN_MIN_SIDE, LCAC_TERRAIN_MAX_SIDE, &rows) != 0 ||
        read_long(r, "vertex columns", LCAC_TERRAIN_MIN_SIDE, LCAC_TERRAIN_MAX_SIDE, &cols) != 0)
        return -1;
    h->rows = (int)rows;
    h->cols = (int)cols;
    return expect_eol(r, "the vertex columns");
}

/* A type name: 1..LCAC_NAME_LEN-1 bytes of graphic ASCII. */
static int read_type_name(reader *r, int i, lcac_terrain_type *ty)
{
    const char *t;
    size_t n, k;
    char s[SHOW_MAX + 4];

    if (!token(r, &t, &n))
        return fail(r, "expected the name of type %d, the line ends", i);
    if (n >= sizeof ty->name)
        return fail(r, "type name '%s' too long: at most %d characters", show(t, n, s),
                    LCAC_NAME_LEN - 1);
    for (k = 0; k < n; k++)
        if (!((unsigned char)t[k] > 0x20 && (unsigned char)t[k] < 0x7f))
            return fail(r, "type name '%s' may hold only printable ASCII", show(t, n, s));
    memcpy(ty->name, t, n);
    ty->name[n] = '\0';
    return 0;
}

static int read_type(reader *r, int i, lcac_terrain_types *types)
{
    lcac_terrain_type *ty = &types->types[i];
    long water;
    char s[SHOW_MAX + 4];

    if (expect_keyword(r, "type", "type NAME FRICTION WATER") != 0 ||
        read_type_name(r, i, ty) != 0)
        return -1;
    for (int j = 0; j < i; j++)
        if (strcmp(types->types[j].name, ty->name) == 0)
            return fail(r, "duplicate type name '%s' (first as type %d)", ty->name, j);
    if (read_double(r, "friction coefficient", &ty->friction_coef) != 0)
        return -1;
    if (!(ty->friction_coef >= 0.0 && ty->friction_coef <= LCAC_FRICTION_COEF_MAX))
        return fail(r, "friction coefficient %s out of range [0, %g]", show(r->tok, r->tok_len, s),
                    LCAC_FRICTION_COEF_MAX);
    if (read_long(r, "water flag (0 land, 1 water)", 0, 1, &water) != 0)
        return -1;
    ty->is_water = (int)water;
    return expect_eol(r, "the water flag");
}

static int read_types(reader *r, lcac_terrain_types *types)
{
    long n;

    if (expect_keyword(r, "types", "types N") != 0 ||
        read_long(r, "number of types", 1, LCAC_MAX_TERRAIN_TYPES, &n) != 0 ||
        expect_eol(r, "the number of types") != 0)
        return -1;
    for (int i = 0; i < (int)n; i++) {
        if (read_type(r, i, types) != 0)
            return -1;
        types->n_types = i + 1;
    }
    return 0;
}

static int read_header(reader *r, header *h)
{
    if (read_magic(r) != 0 || read_origin(r, h) != 0 || read_cell(r, h) != 0 ||
        read_size(r, h) != 0 || read_types(r, &h->types) != 0)
        return -1;
    return 0;
}

/* ---- the grid -------------------------------------------------------- */

/* Number of tokens left on the current line (consumes them). */
static long count_rest(reader *r)
{
    const char *t;
    size_t n;
    long k = 0;
    while (token(r, &t, &n))
        k++;
    return k;
}

/* 1 when the token reads whole as a number (inf and nan included). */
static int is_number(const char *t, size_t n)
{
    char buf[NUMBER_MAX + 1], *endp;
    if (n > NUMBER_MAX)
        return 0;
    memcpy(buf, t, n);
    buf[n] = '\0';
    (void)strtod(buf, &endp);
    return n > 0 && endp == buf + n;
}

/* Makes the next content line current as data row `row` of `n_rows` of a
 * block called what; a line that starts with a word is the next keyword,
 * met too early. */
static int next_row(reader *r, const char *what, int row, int n_rows)
{
    const char *t;
    size_t n;
    char s[SHOW_MAX + 4];

    if (!next_line(r))
        return fail(r, "unexpected end of file, expected %s row %d of %d", what, row, n_rows);
    const char *save = r->cur;
    if (token(r, &t, &n) && isalpha((unsigned char)t[0]) && !is_number(t, n))
        return fail(r, "expected %s row %d of %d, got '%s'", what, row, n_rows, show(t, n, s));
    r->cur = save;
    return 0;
}

/* Refuses a row with other than `want` values, `got` of them read. */
static int row_count(reader *r, const char *what, int row, long got, long want)
{
    if (got < want)
        return fail(r, "%s row %d has %ld values, expected %ld", what, row, got, want);
    const long extra = count_rest(r);
    if (extra > 0)
        return fail(r, "%s row %d has %ld values, expected %ld (extra data)", what, row,
                    want + extra, want);
    return 0;
}

/* One altitude row into dst (NULL: check only). */
static int read_alt_row(reader *r, const header *h, int row, double *dst)
{
    const char *save;
    const char *t;
    size_t n;
    char s[SHOW_MAX + 4];

    if (next_row(r, "altitude", row, h->rows) != 0)
        return -1;
    for (int c = 0; c < h->cols; c++) {
        double v;
        save = r->cur;
        if (!token(r, &t, &n))
            return row_count(r, "altitude", row, c, h->cols);
        r->cur = save;
        if (read_double(r, "altitude (ft)", &v) != 0)
            return -1;
        if (fabs(v) > LCAC_TERRAIN_MAX_ABS_ALT_FT)
            return fail(r, "altitude %s ft (row %d, column %d) out of range: |alt| <= %g ft",
                        show(r->tok, r->tok_len, s), row, c, LCAC_TERRAIN_MAX_ABS_ALT_FT);
        if (dst)
            dst[c] = v;
    }
    return row_count(r, "altitude", row, h->cols, h->cols);
}

static int read_altitudes(reader *r, const header *h, double *alt_ft)
{
    if (expect_keyword(r, "altitudes", "altitudes") != 0 || expect_eol(r, "'altitudes'") != 0)
        return -1;
    for (int row = 0; row < h->rows; row++)
        if (read_alt_row(r, h, row, alt_ft ? alt_ft + (size_t)row * (size_t)h->cols : NULL) != 0)
            return -1;
    return 0;
}

/* One row of triangle types (2 per cell) into dst (NULL: check only). */
static int read_tri_row(reader *r, const header *h, int row, uint8_t *dst)
{
    const long want = 2L * (h->cols - 1);
    const char *save;
    const char *t;
    size_t n;

    if (next_row(r, "triangle type", row, h->rows - 1) != 0)
        return -1;
    for (long k = 0; k < want; k++) {
        long v;
        save = r->cur;
        if (!token(r, &t, &n))
            return row_count(r, "triangle type", row, k, want);
        r->cur = save;
        if (read_long(r, "triangle type", 0, h->types.n_types - 1, &v) != 0)
            return -1;
        if (dst)
            dst[k] = (uint8_t)v;
    }
    return row_count(r, "triangle type", row, want, want);
}

static int read_triangles(reader *r, const header *h, uint8_t *tri_type)
{
    const size_t per_row = 2u * (size_t)(h->cols - 1);

    if (expect_keyword(r, "triangles", "triangles") != 0 || expect_eol(r, "'triangles'") != 0)
        return -1;
    for (int row = 0; row < h->rows - 1; row++)
        if (read_tri_row(r, h, row, tri_type ? tri_type + (size_t)row * per_row : NULL) != 0)
            return -1;
    return 0;
}

/* The 'end' line, then nothing but white space. */
static int read_end(reader *r)
{
    if (expect_keyword(r, "end", "end") != 0 || expect_eol(r, "'end'") != 0)
        return -1;
    while (read_line(r)) {
        const char *t;
        size_t n;
        char s[SHOW_MAX + 4];
        if (token(r, &t, &n))
            return fail(r, "unexpected data after 'end': '%s'", show(t, n, s));
    }
    return 0;
}

/* Allocates the grid when the rest of the text could hold it (one byte
 * per altitude at the least); otherwise leaves it NULL, and the reading
 * that follows must fail at the line where the text runs short. */
static int allocate_if_fits(reader *r, const header *h, lcac_terrain_db *db)
{
    const size_t need = (size_t)h->rows * (size_t)h->cols;

    memset(db, 0, sizeof *db);
    if (r->len - r->next < need)
        return 0;
    if (lcac_terrain_alloc(db, h->rows, h->cols, h->cell_ft, h->origin_north_ft,
                           h->origin_east_ft) != 0)
        return fail(r, "out of memory for %d x %d vertices", h->rows, h->cols);
    db->types = h->types;
    db->has_geodetic = h->has_geodetic;
    db->geodetic_lat_deg = h->geodetic[0];
    db->geodetic_lon_deg = h->geodetic[1];
    db->geodetic_alt_m = h->geodetic[2];
    return 0;
}

/*
 * Contract (terrain.h): reads the text of a terrain file (len bytes, any
 * bytes, no NUL terminator needed) into *db, planes built.  name labels
 * the messages.  Returns 0, or -1 with "NAME:LINE: message" in err (when
 * err is not NULL) and *db zeroed.  *db's previous contents are not freed.
 */
int lcac_terrain_parse(const char *name, const char *text, size_t len, lcac_terrain_db *db,
                       char *err, size_t err_size)
{
    reader r = {name ? name : "(terrain)", text ? text : "", text ? len : 0, 0, 0, NULL, NULL,
                NULL, 0, err, err_size};
    header h;
    lcac_terrain_db tmp;
    int rc;

    memset(db, 0, sizeof *db);
    memset(&h, 0, sizeof h);
    memset(&tmp, 0, sizeof tmp);
    if (err && err_size > 0)
        err[0] = '\0';
    rc = read_header(&r, &h);
    if (rc == 0)
        rc = allocate_if_fits(&r, &h, &tmp);
    if (rc == 0)
        rc = read_altitudes(&r, &h, tmp.alt_ft);
    if (rc == 0)
        rc = read_triangles(&r, &h, tmp.tri_type);
    if (rc == 0)
        rc = read_end(&r);
    if (rc == 0 && !tmp.alt_ft) /* cannot happen: the text was too short */
        rc = fail(&r, "unexpected end of file");
    if (rc != 0) {
        lcac_terrain_destroy(&tmp);
        return -1;
    }
    lcac_terrain_build_planes(&tmp);
    *db = tmp;
    return 0;
}

/* ---- load ------------------------------------------------------------ */

/* Contract (terrain.h): reads the file at path (lcac_terrain_parse, path
 * naming the messages).  A file that cannot be opened gives "PATH: cannot
 * open: REASON".  Returns 0, or -1 with *db zeroed. */
int lcac_terrain_load(const char *path, lcac_terrain_db *db, char *err, size_t err_size)
{
    char *text;
    size_t len;

    memset(db, 0, sizeof *db);
    if (!(text = lcac_text_file_read(path, 0, &len, err, err_size)))
        return -1;
    const int rc = lcac_terrain_parse(path, text, len, db, err, err_size);
    free(text);
    return rc;
}

/* ---- write ----------------------------------------------------------- */

static int name_ok(const char name[LCAC_NAME_LEN])
{
    size_t n = 0;
    while (n < LCAC_NAME_LEN && name[n] != '\0') {
        if (!((unsigned char)name[n] > 0x20 && (unsigned char)name[n] < 0x7f))
            return 0;
        n++;
    }
    return n > 0 && n < LCAC_NAME_LEN;
}

static int types_ok(const lcac_terrain_types *t)
{
    if (t->n_types < 1 || t->n_types > LCAC_MAX_TERRAIN_TYPES)
        return 0;
    for (int i = 0; i < t->n_types; i++) {
        const lcac_terrain_type *ty = &t->types[i];
        if (!name_ok(ty->name) || !(ty->friction_coef >= 0.0) ||
            !(ty->friction_coef <= LCAC_FRICTION_COEF_MAX) || (ty->is_water != 0 && ty->is_water != 1))
            return 0;
        for (int j = 0; j < i; j++)
            if (strcmp(t->types[j].name, ty->name) == 0)
                return 0;
    }
    return 1;
}

/* 1 when the reader would take db back as it is. */
static int db_writable(const lcac_terrain_db *db)
{
    if (!db || !db->alt_ft || !db->tri_type || db->rows < LCAC_TERRAIN_MIN_SIDE ||
        db->rows > LCAC_TERRAIN_MAX_SIDE || db->cols < LCAC_TERRAIN_MIN_SIDE ||
        db->cols > LCAC_TERRAIN_MAX_SIDE || !(db->cell_ft > 0.0) ||
        !(db->cell_ft <= LCAC_TERRAIN_MAX_CELL_FT) ||
        !(fabs(db->origin_north_ft) <= LCAC_TERRAIN_MAX_ABS_ORIGIN_FT) ||
        !(fabs(db->origin_east_ft) <= LCAC_TERRAIN_MAX_ABS_ORIGIN_FT) || !types_ok(&db->types))
        return 0;
    const size_t n_vert = (size_t)db->rows * (size_t)db->cols;
    const size_t n_tri = (size_t)(db->rows - 1) * (size_t)(db->cols - 1) * 2u;
    for (size_t i = 0; i < n_vert; i++)
        if (!(fabs(db->alt_ft[i]) <= LCAC_TERRAIN_MAX_ABS_ALT_FT))
            return 0;
    for (size_t i = 0; i < n_tri; i++)
        if (db->tri_type[i] >= db->types.n_types)
            return 0;
    return 1;
}

static void write_header(const lcac_terrain_db *db, FILE *f)
{
    fprintf(f, MAGIC " %d\n", LCAC_TERRAIN_FORMAT_VERSION);
    fprintf(f, "origin %.17g %.17g\n", db->origin_north_ft, db->origin_east_ft);
    if (db->has_geodetic)
        fprintf(f, "geodetic %.17g %.17g %.17g\n", db->geodetic_lat_deg, db->geodetic_lon_deg,
                db->geodetic_alt_m);
    fprintf(f, "cell %.17g\n", db->cell_ft);
    fprintf(f, "size %d %d\n", db->rows, db->cols);
    fprintf(f, "types %d\n", db->types.n_types);
    for (int i = 0; i < db->types.n_types; i++) {
        const lcac_terrain_type *ty = &db->types.types[i];
        fprintf(f, "type %s %.17g %d\n", ty->name, ty->friction_coef, ty->is_water);
    }
}

static void write_grid(const lcac_terrain_db *db, FILE *f)
{
    const size_t per_row = 2u * (size_t)(db->cols - 1);

    fputs("altitudes\n", f);
    for (int r = 0; r < db->rows; r++) {
        const double *row = db->alt_ft + (size_t)r * (size_t)db->cols;
        for (int c = 0; c < db->cols; c++)
            fprintf(f, c ? " %.17g" : "%.17g", row[c]);
        fputc('\n', f);
    }
    fputs("triangles\n", f);
    for (int r = 0; r < db->rows - 1; r++) {
        const uint8_t *row = db->tri_type + (size_t)r * per_row;
        for (size_t k = 0; k < per_row; k++)
            fprintf(f, k ? " %d" : "%d", row[k]);
        fputc('\n', f);
    }
    fputs("end\n", f);
}

/*
 * Contract (terrain.h): writes db in the format of deploy/terrain/FORMAT.md
 * (numbers as %.17g: reading it back gives the same bits and hash).
 * Returns 0, or -1 without writing when db is something the reader would
 * refuse (sizes, cell, origin, an altitude beyond 30000 ft, a type table
 * of 0 or more than 16 types, a name that is not one printable word, a
 * duplicate name, a friction outside [0, LCAC_FRICTION_COEF_MAX], a
 * triangle type not in the table), or -1 when the stream reports an error.
 */
int lcac_terrain_write(const lcac_terrain_db *db, FILE *f)
{
    if (!f || !db_writable(db))
        return -1;
    write_header(db, f);
    write_grid(db, f);
    return ferror(f) ? -1 : 0;
}
