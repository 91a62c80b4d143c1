/*
 * lcac-terrain - the terrain database generator (terrain_gen.h).
 *
 * Builds the 41 ft triangle database of the paper's "TERRAIN" section from
 * a DEM or a built-in procedural terrain, gives the triangles their types
 * (optionally from a type map), copies a feature file onto the new ground
 * (so every feature's base sits on it), writes the database, and draws a
 * picture of it.  Exit statuses (lcac/exit_codes.h): 0 done, 1 a write
 * failed, 2 a usage error (an unknown procedural terrain too), 3 bad
 * input (a file missing or malformed, named in the message).  The
 * resampling's progress is a '\r' line on a terminal only.
 */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gdal.h>

#include "lcac/config.h"
#include "lcac/exit_codes.h"
#include "lcac/feature_db.h"
#include "lcac/terrain.h"
#include "lcac/version.h"
#include "terrain_gen.h"

/* Progress is shown for DEMs at least this large (pixels). */
#define PROGRESS_MIN_PIXELS 1000000LL

/* Which procedural parameters were given (and which each terrain reads). */
enum { P_SIZE = 1, P_BASE = 2, P_GRADE = 4, P_AMPLITUDE = 8, P_WAVELENGTH = 16, P_HEADING = 32,
       P_TYPE = 64 };
static const struct {
    const char *name;
    unsigned reads;
} procedural_reads[] = {
    {"flat", P_SIZE | P_BASE | P_TYPE},
    {"slope", P_SIZE | P_BASE | P_TYPE | P_GRADE},
    {"undulation", P_SIZE | P_BASE | P_TYPE | P_AMPLITUDE | P_WAVELENGTH | P_HEADING},
    {"beach", 0},
};

typedef struct options {
    const char *out, *dem, *procedural, *types, *typemap, *features, *features_out, *picture;
    const char *demo_dem;
    lcac_dem_options dem_opt;
    int dem_opts_given, zunits_given;
    lcac_procedural_params proc;
    unsigned proc_given;
    lcac_picture_options pic;
    int quiet;
} options;

static void usage(FILE *f)
{
    fputs(
        "usage: lcac-terrain --out DB.ltdb --types TYPES.yaml\n"
        "                    (--dem FILE [DEM options] | --procedural NAME [parameters])\n"
        "                    [--typemap FILE] [--features FILE [--features-out FILE]]\n"
        "                    [--picture FILE.png [--picture-scale N] [--picture-max PX]]\n"
        "       lcac-terrain --make-demo-dem FILE.tif\n"
        "\n"
        "Builds the terrain database of the LCAC overland model: vertices 41 ft apart\n"
        "(rows north, columns east, NED feet, altitude up), two triangles a cell, each\n"
        "a plane with a terrain type from the type table.\n"
        "\n"
        "  --out FILE            the database to write (text; deploy/terrain/FORMAT.md)\n"
        "  --types FILE          the terrain-type table (e.g. deploy/terrain/types.yaml);\n"
        "                        a type's index there is its number in the database\n"
        "\n"
        "Heights from a DEM (any raster GDAL reads: GeoTIFF, ESRI ASCII grid, ...):\n"
        "  --dem FILE            band 1 holds the elevation; the geotransform gives the\n"
        "                        pixel size and corner (north-up, not rotated, projected:\n"
        "                        map x is East, y North).  Vertex (0, 0) is the DEM's\n"
        "                        south-west corner, the grid spans it in whole cells, and\n"
        "                        each vertex is the bilinear interpolation of the pixel\n"
        "                        centres around it.\n"
        "  --dem-units m|ft      units of the georeferencing and the heights (default m)\n"
        "  --dem-zunits m|ft     units of the heights, when they differ (default: as above)\n"
        "  --nodata-alt FT       altitude for vertices on nodata (default: nodata is an\n"
        "                        error); a type map rule 'below FT water' can mark them\n"
        "  --origin N E          NED position (ft) of the DEM's south-west corner (default 0 0)\n"
        "  --type NAME           the triangles' terrain type (default: the table's first)\n"
        "\n"
        "Heights from a built-in terrain (--procedural NAME):\n"
        "  flat                  alt = --base-alt\n"
        "  slope                 alt = --base-alt + grade_N * north + grade_E * east\n"
        "  undulation            alt = --base-alt + A sin(2 pi s / L), s the distance along\n"
        "                        --heading: crests perpendicular to it\n"
        "    these three span --size-ft, centred on (0, 0), one type (--type):\n"
        "  --size-ft N E         extent north and east, ft (default 2050 2050)\n"
        "  --base-alt FT         altitude at the origin (default 0)\n"
        "  --grade N E           slope, ft per ft, up to the north and to the east (default 0 0)\n"
        "  --amplitude FT        undulation: half the crest-to-trough height (default 1)\n"
        "  --wavelength FT       undulation: crest to crest (default 200)\n"
        "  --heading DEG         undulation: direction of the crests' normal from North (0)\n"
        "  --type NAME           their terrain type (default: the table's first)\n"
        "  beach                 a fixed layout, north -246 .. 1435, east -512.5 .. 512.5:\n"
        "                        sea (water) south of north 0, altitude 0 on the water\n"
        "                        line; wet sand 0 .. 150 ft rising 1:40; sand dunes\n"
        "                        150 .. 600 (3-6 ft, 205-250 ft apart); grass 600 .. 1100;\n"
        "                        marsh north of 1100; a concrete ramp 3 cells (123 ft)\n"
        "                        wide centred on east 0, rising 1:20 from 1000 to 1100 ft\n"
        "                        north, then flat to the north edge.  Needs the types\n"
        "                        concrete, sand, marsh, grass and water.\n"
        "\n"
        "Types, features, picture:\n"
        "  --typemap FILE        override the triangles' types: an image (any raster, band\n"
        "                        1 = type index, nodata keeps the type; stretched over the\n"
        "                        DEM's extent, or the database's for a procedural terrain;\n"
        "                        each triangle takes the pixel under its centroid), or a\n"
        "                        text rule list whose first line is 'bands', one rule a\n"
        "                        line, later rules winning ('#' comments; ft; -inf/inf):\n"
        "                          default TYPE | north FROM TO TYPE | east FROM TO TYPE |\n"
        "                          box S N W E TYPE | below ALT TYPE | above ALT TYPE\n"
        "  --features FILE       a special-feature file (deploy/terrain/FEATURES.md),\n"
        "                        checked and placed on the new terrain\n"
        "  --features-out FILE   write it back with each base on the terrain\n"
        "  --picture FILE.png    a picture: north up, types coloured, hillshaded, features\n"
        "                        red, collision volumes dark\n"
        "  --picture-scale N     pixels per 41 ft cell (default: the most, up to 8, that\n"
        "                        fits --picture-max)\n"
        "  --picture-max PX      the largest width or height (default 4096)\n"
        "\n"
        "  --make-demo-dem FILE  write the demo DEM (a synthetic coastal valley, GeoTIFF;\n"
        "                        deploy/terrain/dem/README.md) and exit\n"
        "  --quiet               no progress or summary on stderr\n"
        "  --help                this text\n"
        "  --version             the version and the git revision it was built from\n"
        "\n"
        LCAC_EXIT_CODES_HELP, f);
}

/* ------------------------------------------------------------ arguments */

static int usage_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* lcac_usage_error's one wording; -1, parse_args's answer. */
static int usage_error(const char *fmt, ...)
{
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    lcac_usage_error("lcac-terrain", "%s", msg);
    return -1;
}

static int parse_number(const char *opt, const char *s, double *v)
{
    char *end;
    errno = 0;
    *v = s ? strtod(s, &end) : 0.0;
    if (!s || end == s || *end != '\0' || !isfinite(*v))
        return usage_error("%s: expected a finite number, got '%s'", opt, s ? s : "nothing");
    return 0;
}

/* An option taking two numbers: optarg and the next argument. */
static int parse_pair(const char *opt, int argc, char **argv, double *a, double *b)
{
    const char *second = optind < argc ? argv[optind] : NULL;
    if (parse_number(opt, optarg, a) != 0 || parse_number(opt, second, b) != 0)
        return -1;
    optind++;
    return 0;
}

static int parse_units(const char *opt, const char *s, double *unit_ft)
{
    if (strcmp(s, "m") == 0)
        *unit_ft = LCAC_FT_PER_M;
    else if (strcmp(s, "ft") == 0)
        *unit_ft = 1.0;
    else
        return usage_error("%s: expected m or ft, got '%s'", opt, s);
    return 0;
}

static int parse_count(const char *opt, const char *s, int *v)
{
    double d;
    if (parse_number(opt, s, &d) != 0)
        return -1;
    if (!(d >= 1.0 && d <= 65536.0 && d == floor(d)))
        return usage_error("%s: expected a whole number from 1, got '%s'", opt, s);
    *v = (int)d;
    return 0;
}

enum {
    O_OUT = 256,
    O_DEM,
    O_DEM_UNITS,
    O_DEM_ZUNITS,
    O_NODATA,
    O_ORIGIN,
    O_PROC,
    O_SIZE,
    O_BASE,
    O_GRADE,
    O_AMPL,
    O_WAVE,
    O_HEAD,
    O_TYPE,
    O_TYPES,
    O_TYPEMAP,
    O_FEAT,
    O_FEAT_OUT,
    O_PIC,
    O_PIC_SCALE,
    O_PIC_MAX,
    O_DEMO,
    O_QUIET,
    O_HELP,
    O_VERSION,
};

static const struct option longopts[] = {
    {"out", required_argument, NULL, O_OUT},
    {"dem", required_argument, NULL, O_DEM},
    {"dem-units", required_argument, NULL, O_DEM_UNITS},
    {"dem-zunits", required_argument, NULL, O_DEM_ZUNITS},
    {"nodata-alt", required_argument, NULL, O_NODATA},
    {"origin", required_argument, NULL, O_ORIGIN},
    {"procedural", required_argument, NULL, O_PROC},
    {"size-ft", required_argument, NULL, O_SIZE},
    {"base-alt", required_argument, NULL, O_BASE},
    {"grade", required_argument, NULL, O_GRADE},
    {"amplitude", required_argument, NULL, O_AMPL},
    {"wavelength", required_argument, NULL, O_WAVE},
    {"heading", required_argument, NULL, O_HEAD},
    {"type", required_argument, NULL, O_TYPE},
    {"types", required_argument, NULL, O_TYPES},
    {"typemap", required_argument, NULL, O_TYPEMAP},
    {"features", required_argument, NULL, O_FEAT},
    {"features-out", required_argument, NULL, O_FEAT_OUT},
    {"picture", required_argument, NULL, O_PIC},
    {"picture-scale", required_argument, NULL, O_PIC_SCALE},
    {"picture-max", required_argument, NULL, O_PIC_MAX},
    {"make-demo-dem", required_argument, NULL, O_DEMO},
    {"quiet", no_argument, NULL, O_QUIET},
    {"help", no_argument, NULL, O_HELP},
    {"version", no_argument, NULL, O_VERSION},
    {NULL, 0, NULL, 0},
};

/* The DEM's options. */
static int parse_dem_option(int ch, int argc, char **argv, options *o)
{
    lcac_dem_options *d = &o->dem_opt;
    o->dem_opts_given = 1;
    switch (ch) {
    case O_DEM_UNITS:
        if (parse_units("--dem-units", optarg, &d->h_unit_ft) != 0)
            return -1;
        if (!o->zunits_given)
            d->v_unit_ft = d->h_unit_ft;
        return 0;
    case O_DEM_ZUNITS:
        o->zunits_given = 1;
        return parse_units("--dem-zunits", optarg, &d->v_unit_ft);
    case O_NODATA:
        d->fill_nodata = 1;
        if (parse_number("--nodata-alt", optarg, &d->nodata_alt_ft) != 0)
            return -1;
        return fabs(d->nodata_alt_ft) <= LCAC_TERRAIN_MAX_ABS_ALT_FT
                   ? 0
                   : usage_error("--nodata-alt: '%s' is beyond the database's +-%g ft", optarg,
                                 LCAC_TERRAIN_MAX_ABS_ALT_FT);
    default:
        if (parse_pair("--origin", argc, argv, &d->origin_north_ft, &d->origin_east_ft) != 0)
            return -1;
        return fabs(d->origin_north_ft) <= LCAC_TERRAIN_MAX_ABS_ORIGIN_FT &&
                       fabs(d->origin_east_ft) <= LCAC_TERRAIN_MAX_ABS_ORIGIN_FT
                   ? 0
                   : usage_error("--origin: beyond the database's +-%g ft",
                                 LCAC_TERRAIN_MAX_ABS_ORIGIN_FT);
    }
}

/* The procedural terrains' parameters. */
static int parse_proc_option(int ch, int argc, char **argv, options *o)
{
    lcac_procedural_params *p = &o->proc;
    switch (ch) {
    case O_SIZE:
        o->proc_given |= P_SIZE;
        return parse_pair("--size-ft", argc, argv, &p->size_north_ft, &p->size_east_ft);
    case O_BASE:
        o->proc_given |= P_BASE;
        return parse_number("--base-alt", optarg, &p->base_alt_ft);
    case O_GRADE:
        o->proc_given |= P_GRADE;
        return parse_pair("--grade", argc, argv, &p->grade_north, &p->grade_east);
    case O_AMPL:
        o->proc_given |= P_AMPLITUDE;
        return parse_number("--amplitude", optarg, &p->amplitude_ft);
    case O_WAVE:
        o->proc_given |= P_WAVELENGTH;
        return parse_number("--wavelength", optarg, &p->wavelength_ft);
    case O_HEAD:
        o->proc_given |= P_HEADING;
        return parse_number("--heading", optarg, &p->heading_deg);
    default:
        o->proc_given |= P_TYPE;
        p->type_name = optarg;
        return 0;
    }
}

static int parse_option(int ch, int argc, char **argv, options *o)
{
    switch (ch) {
    case O_OUT: o->out = optarg; return 0;
    case O_DEM: o->dem = optarg; return 0;
    case O_PROC: o->procedural = optarg; return 0;
    case O_TYPES: o->types = optarg; return 0;
    case O_TYPEMAP: o->typemap = optarg; return 0;
    case O_FEAT: o->features = optarg; return 0;
    case O_FEAT_OUT: o->features_out = optarg; return 0;
    case O_PIC: o->picture = optarg; return 0;
    case O_PIC_SCALE: return parse_count("--picture-scale", optarg, &o->pic.px_per_cell);
    case O_PIC_MAX: return parse_count("--picture-max", optarg, &o->pic.max_px);
    case O_DEMO: o->demo_dem = optarg; return 0;
    case O_QUIET: o->quiet = 1; return 0;
    case O_DEM_UNITS:
    case O_DEM_ZUNITS:
    case O_NODATA:
    case O_ORIGIN: return parse_dem_option(ch, argc, argv, o);
    case O_SIZE:
    case O_BASE:
    case O_GRADE:
    case O_AMPL:
    case O_WAVE:
    case O_HEAD:
    case O_TYPE: return parse_proc_option(ch, argc, argv, o);
    default: /* ':' or '?' */
        lcac_option_error("lcac-terrain", ch, argv[optind - 1], optopt);
        return -1;
    }
}

/* Does the procedural terrain exist, and does it read every parameter given? */
static int check_procedural(const options *o)
{
    for (size_t k = 0; k < sizeof procedural_reads / sizeof procedural_reads[0]; k++) {
        if (strcmp(o->procedural, procedural_reads[k].name) != 0)
            continue;
        if (o->proc_given & ~procedural_reads[k].reads)
            return usage_error("--procedural %s: it does not take the parameters given%s",
                               o->procedural,
                               procedural_reads[k].reads ? " (see --help)" : " (a fixed layout)");
        return 0;
    }
    return usage_error("--procedural: no terrain '%s' (there are flat, slope, undulation, beach)",
                       o->procedural);
}

/* Options that make sense together. */
static int check_options(const options *o)
{
    if (o->demo_dem)
        return (o->out || o->dem || o->procedural || o->typemap || o->features || o->picture)
                   ? usage_error("--make-demo-dem takes no other options")
                   : 0;
    if (!o->out)
        return usage_error("--out FILE is required");
    if (!o->types)
        return usage_error("--types FILE is required (the terrain-type table, e.g. %s)",
                           "deploy/terrain/types.yaml");
    if (!o->dem == !o->procedural)
        return usage_error("give exactly one of --dem FILE and --procedural NAME");
    if (o->dem && (o->proc_given & ~P_TYPE))
        return usage_error("--dem: the procedural parameters (but --type) do not apply");
    if (o->procedural && o->dem_opts_given)
        return usage_error("--procedural: the DEM options do not apply");
    if (o->features_out && !o->features)
        return usage_error("--features-out needs --features FILE");
    if ((o->pic.px_per_cell || o->pic.max_px) && !o->picture)
        return usage_error("--picture-scale and --picture-max need --picture FILE");
    return o->procedural ? check_procedural(o) : 0;
}

/* 0, 1 for --help, 2 for --version, -1 for a usage error. */
static int parse_args(int argc, char **argv, options *o)
{
    memset(o, 0, sizeof *o);
    lcac_dem_options_init(&o->dem_opt);
    lcac_procedural_params_init(&o->proc);
    int ch;
    opterr = 0; /* the messages in lcac_usage_error's wording */
    while ((ch = getopt_long(argc, argv, "+:", longopts, NULL)) != -1) {
        if (ch == O_HELP)
            return 1;
        if (ch == O_VERSION)
            return 2;
        if (parse_option(ch, argc, argv, o) != 0)
            return -1;
    }
    if (optind < argc)
        return usage_error("unexpected argument '%s'", argv[optind]);
    return check_options(o);
}

/* ------------------------------------------------------------ the work */

typedef struct progress_state {
    const char *path;
    int last_pct;
    int quiet;
    int tty; /* stderr is a terminal: a '\r' line has no place in a log file */
} progress_state;

static void show_progress(long long done, long long total, void *ctx)
{
    progress_state *p = ctx;
    if (p->quiet || !p->tty || total < PROGRESS_MIN_PIXELS)
        return;
    const int pct = (int)(100 * done / total);
    if (pct == p->last_pct)
        return;
    p->last_pct = pct;
    fprintf(stderr, "\rlcac-terrain: %s: resampling %3d%%%s", p->path, pct, pct == 100 ? "\n" : "");
    fflush(stderr);
}

/* A DEM's CRS with a unit other than the one given is worth a word. */
static void check_units(const options *o, const lcac_dem_info *info)
{
    const double given_m = o->dem_opt.h_unit_ft / LCAC_FT_PER_M; /* metres per map unit */
    if (o->quiet || info->crs_unit_m <= 0.0 || fabs(info->crs_unit_m / given_m - 1.0) < 0.01)
        return;
    fprintf(stderr,
            "lcac-terrain: warning: %s: its CRS's unit is %g m but --dem-units says %s; "
            "the units given are used\n",
            o->dem, info->crs_unit_m, o->dem_opt.h_unit_ft == 1.0 ? "ft" : "m");
}

static int build_heights(options *o, const lcac_terrain_types *types, lcac_terrain_db *db,
                         lcac_ne_box *cover, char *err, size_t err_size)
{
    if (o->procedural) {
        if (lcac_procedural_build(o->procedural, &o->proc, types, db, err, err_size) != 0)
            return -1;
        *cover = lcac_gen_db_box(db);
        return 0;
    }
    progress_state ps = {o->dem, -1, o->quiet, isatty(STDERR_FILENO)};
    lcac_dem_info info;
    o->dem_opt.type_name = o->proc.type_name;
    o->dem_opt.progress = show_progress;
    o->dem_opt.progress_ctx = &ps;
    const int rc = lcac_dem_build(o->dem, &o->dem_opt, types, db, &info, err, err_size);
    if (ps.last_pct >= 0 && ps.last_pct < 100)
        fputc('\n', stderr);
    if (rc != 0)
        return -1;
    check_units(o, &info);
    if (!o->quiet && info.nodata_filled > 0)
        fprintf(stderr, "lcac-terrain: %s: %ld vertices on nodata set to %g ft\n", o->dem,
                info.nodata_filled, o->dem_opt.nodata_alt_ft);
    *cover = info.box;
    return 0;
}

typedef int (*writer_fn)(const void *what, FILE *f);

static int write_terrain(const void *db, FILE *f)
{
    return lcac_terrain_write(db, f);
}
static int write_features(const void *fdb, FILE *f)
{
    return lcac_feature_db_write(fdb, f);
}

/* Write a file through writer; a partial file is removed. */
static int write_file(const char *path, writer_fn writer, const void *what)
{
    FILE *f = fopen(path, "w");
    if (!f) {
        fprintf(stderr, "lcac-terrain: %s: cannot write: %s\n", path, strerror(errno));
        return -1;
    }
    errno = 0;
    int rc = writer(what, f);
    const int bad = ferror(f);
    if (fclose(f) != 0 || bad || rc != 0) {
        fprintf(stderr, "lcac-terrain: %s: writing failed%s%s\n", path, errno ? ": " : "",
                errno ? strerror(errno) : "");
        remove(path);
        return -1;
    }
    return 0;
}

static void summary(const options *o, const lcac_terrain_db *db, const lcac_feature_db *fdb)
{
    if (o->quiet)
        return;
    const long n_tri = (long)(db->rows - 1) * (db->cols - 1) * 2,
               n_vert = (long)db->rows * db->cols;
    long count[LCAC_MAX_TERRAIN_TYPES] = {0};
    double lo = db->alt_ft[0], hi = db->alt_ft[0];
    for (long i = 0; i < n_tri; i++)
        if (db->tri_type[i] < LCAC_MAX_TERRAIN_TYPES)
            count[db->tri_type[i]]++;
    for (long i = 1; i < n_vert; i++) {
        lo = fmin(lo, db->alt_ft[i]);
        hi = fmax(hi, db->alt_ft[i]);
    }
    fprintf(stderr,
            "lcac-terrain: %s: %d x %d vertices (N x E), %.1f x %.1f ft from N %.1f E %.1f, "
            "altitude %.2f .. %.2f ft\n  types:",
            o->out, db->rows, db->cols, (db->rows - 1) * db->cell_ft, (db->cols - 1) * db->cell_ft,
            db->origin_north_ft, db->origin_east_ft, lo, hi);
    for (int t = 0; t < db->types.n_types; t++)
        if (count[t])
            fprintf(stderr, " %s %.1f%%", db->types.types[t].name, 100.0 * count[t] / n_tri);
    fputc('\n', stderr);
    if (fdb)
        fprintf(stderr, "  features: %zu special, %zu collision volumes\n", fdb->n_features,
                fdb->n_collisions);
}

/* Types, features, the database, the picture: after the heights.  0,
 * LCAC_EXIT_INPUT for a type map or feature file that does not load, or
 * LCAC_EXIT_FAILED for a write that failed. */
static int finish(options *o, lcac_terrain_db *db, const lcac_ne_box *cover, lcac_feature_db *fdb,
                  int *have_fdb, char *err, size_t err_size)
{
    if (o->typemap && lcac_typemap_apply(o->typemap, cover, db, err, err_size) != 0)
        return LCAC_EXIT_INPUT;
    if (o->features) {
        if (lcac_feature_db_load(o->features, db, fdb, err, err_size) != 0)
            return LCAC_EXIT_INPUT;
        *have_fdb = 1;
    }
    err[0] = '\0';
    if (write_file(o->out, write_terrain, db) != 0 ||
        (o->features_out && write_file(o->features_out, write_features, fdb) != 0))
        return LCAC_EXIT_FAILED;
    o->pic.features = *have_fdb ? fdb : NULL;
    if (o->picture && lcac_picture_write(o->picture, db, &o->pic, NULL, NULL, err, err_size) != 0)
        return LCAC_EXIT_FAILED;
    summary(o, db, o->pic.features);
    return 0;
}

static int generate(options *o)
{
    char err[LCAC_ERR_LEN] = "";
    lcac_terrain_types types;
    lcac_terrain_db db;
    lcac_feature_db fdb;
    lcac_ne_box cover;
    int have_fdb = 0;
    memset(&db, 0, sizeof db);
    memset(&fdb, 0, sizeof fdb);
    /* what it reads failing is bad input; finish tells its own from a write */
    int rc = lcac_config_load_types(o->types, &types, err, sizeof err) == 0 &&
                     build_heights(o, &types, &db, &cover, err, sizeof err) == 0
                 ? finish(o, &db, &cover, &fdb, &have_fdb, err, sizeof err)
                 : LCAC_EXIT_INPUT;
    if (rc != 0 && err[0])
        fprintf(stderr, "lcac-terrain: %s\n", err);
    if (have_fdb)
        lcac_feature_db_destroy(&fdb);
    if (db.alt_ft)
        lcac_terrain_destroy(&db);
    return rc;
}

static int make_demo(const options *o)
{
    char err[LCAC_ERR_LEN];
    if (lcac_dem_make_demo(o->demo_dem, err, sizeof err) != 0) {
        fprintf(stderr, "lcac-terrain: %s\n", err);
        return 1;
    }
    if (!o->quiet)
        fprintf(stderr, "lcac-terrain: %s: demo DEM, %d x %d px of %g m\n", o->demo_dem,
                LCAC_DEMO_DEM_WIDTH_PX, LCAC_DEMO_DEM_HEIGHT_PX, LCAC_DEMO_DEM_PIXEL_M);
    return 0;
}

int main(int argc, char **argv)
{
    options o;
    const int args = parse_args(argc, argv, &o);
    if (args != 0) {
        if (args == 2)
            lcac_print_version(stdout, "lcac-terrain");
        else if (args > 0)
            usage(stdout);
        return args > 0 ? LCAC_EXIT_OK : LCAC_EXIT_USAGE;
    }
    const int rc = o.demo_dem ? make_demo(&o) : generate(&o);
    GDALDestroyDriverManager();
    return rc;
}
