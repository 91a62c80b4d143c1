/*
 * fedl_plots.c - lcac-federation's plots of a run (fedl_plots.h): the
 * scenario's ground and the craft loaded as the federates load them, the
 * trajectory read, the plots' data written into OUT/plot-data/, the script
 * into OUT/plots.gp, and gnuplot run on it in OUT.
 */
#include "fedl_plots.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "child.h"
#include "fedl_plot_data.h"
#include "fedl_plot_script.h"
#include "fedl_plot_track.h"
#include "gnuplot_run.h"
#include "ground.h"
#include "lcac/config.h"
#include "run_files.h"
#include "world.h"

#define DATA_DIR "plot-data"
/* the terrain raster under the map: at most this many pixels, which
 * gnuplot holds as points (about 60 bytes each), and at most 16 per cell */
#define RASTER_MAX_PX 1.0e6
#define RASTER_MAX_PX_PER_CELL 16
/* room around the track on the map: two craft lengths */
#define MARGIN_CRAFT_LENGTHS 2.0

/* Everything the plots are made from, loaded. */
typedef struct plot_run {
    lcac_run_files files;
    int have_files;
    lcac_ground ground;
    int have_ground;
    lcac_mass_props mass;
    lcac_fedl_track track;
    lcac_fedl_plot_inputs in;
} plot_run;

/* "scenario NAME, MODE, DATE UTC", the line every plot's title ends with. */
static void name_run(const lcac_fedl_options *o, const lcac_scenario *sc, char *run, size_t size)
{
    char date[32];
    const time_t now = time(NULL);
    struct tm utc;
    gmtime_r(&now, &utc);
    strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S UTC", &utc);
    snprintf(run, size, "scenario %s, %s, %s", sc->name, o->mode, date);
}

/* The scenario's files, its ground, the craft's mass and the trajectory. */
static int load(const lcac_fedl_options *o, const char *csv_path, plot_run *p, char *err,
                size_t err_size)
{
    if (lcac_run_files_load(o->scenario, NULL, NULL, &p->files, err, err_size) != 0)
        return -1;
    p->have_files = 1;
    const lcac_scenario *sc = &p->files.scenario;
    if (lcac_ground_build(sc, &p->ground, err, err_size) != 0)
        return -1;
    p->have_ground = 1;
    if (lcac_scenario_mass(&p->files.craft, sc, &p->mass, err, err_size) != 0)
        return -1;
    return lcac_fedl_track_read(csv_path, &p->track, err, err_size);
}

/* The raster picture of the ground, as lcac-terrain draws it without the
 * features (the map draws them at their true size). */
static int write_raster(const char *out, const lcac_terrain_db *db, int *width_px, char *err,
                        size_t err_size)
{
    char path[PATH_MAX];
    snprintf(path, sizeof path, "%s/" DATA_DIR "/terrain.png", out);
    const double cells = (double)(db->rows - 1) * (db->cols - 1);
    int scale = (int)floor(sqrt(RASTER_MAX_PX / cells));
    scale = scale < 1 ? 1 : scale > RASTER_MAX_PX_PER_CELL ? RASTER_MAX_PX_PER_CELL : scale;
    const lcac_picture_options po = {scale, LCAC_TERRAIN_MAX_SIDE * RASTER_MAX_PX_PER_CELL, NULL};
    return lcac_picture_raster_write(path, db, &po, width_px, NULL, err, err_size);
}

/* The map's frame, text and layers around the track. */
static int write_map_data(const lcac_fedl_options *o, plot_run *p, char *err, size_t err_size)
{
    const lcac_terrain_db *db = &p->ground.terrain;
    const lcac_scenario *sc = &p->files.scenario;
    int raster_w_px = 0;
    if (write_raster(o->out, db, &raster_w_px, err, err_size) != 0)
        return -1;
    lcac_map_frame_around(&p->track.box, MARGIN_CRAFT_LENGTHS * lcac_fedl_craft_length_ft(),
                          &p->in.frame);
    lcac_map_layers_init(&p->in.layers, o->out, DATA_DIR "/terrain", DATA_DIR "/terrain.png",
                         raster_w_px, db);
    p->in.text = (lcac_map_text){"", NULL, 1, sc->origin_lat_deg, sc->origin_lon_deg,
                                 sc->origin_alt_m};
    p->in.types = &db->types;
    return lcac_map_data_write(db, &p->ground.features, &p->in.frame, &p->in.layers, err,
                               err_size);
}

/* The derived series, the footprints, and the script's inputs. */
static int write_track_data(const lcac_fedl_options *o, const char *csv_name, plot_run *p,
                            char *err, size_t err_size)
{
    char series[PATH_MAX], outlines[PATH_MAX], labels[PATH_MAX];
    snprintf(series, sizeof series, "%s/" DATA_DIR "/track.dat", o->out);
    snprintf(outlines, sizeof outlines, "%s/" DATA_DIR "/footprints.dat", o->out);
    snprintf(labels, sizeof labels, "%s/" DATA_DIR "/footprint-labels.dat", o->out);
    lcac_fedl_plot_inputs *in = &p->in;
    in->csv = csv_name;
    in->header = p->track.header;
    in->rows = p->track.n;
    in->track_dat = DATA_DIR "/track.dat";
    in->footprints_dat = DATA_DIR "/footprints.dat";
    in->footprint_labels_dat = DATA_DIR "/footprint-labels.dat";
    if (lcac_fedl_series_write(&p->track, &p->ground, &p->files.craft, &p->mass, series,
                               &in->moving_rows, err, err_size) != 0)
        return -1;
    return lcac_fedl_footprints_write(&p->track, &p->mass, outlines, labels,
                                      &in->footprint_spacing_ft, &in->footprints, err,
                                      err_size);
}

/* Load, write the data and the script: 0, or -1 with err. */
static int prepare(const lcac_fedl_options *o, const char *csv_name, plot_run *p, char *err,
                   size_t err_size)
{
    char csv[PATH_MAX], dir[PATH_MAX], gp[PATH_MAX], title[320], subtitle[512];
    snprintf(csv, sizeof csv, "%s/%s", o->out, csv_name);
    snprintf(dir, sizeof dir, "%s/" DATA_DIR, o->out);
    if (mkdir(dir, 0755) != 0 && errno != EEXIST) {
        snprintf(err, err_size, "cannot make %.200s: %s", dir, strerror(errno));
        return -1;
    }
    if (load(o, csv, p, err, err_size) != 0 || write_map_data(o, p, err, err_size) != 0 ||
        write_track_data(o, csv_name, p, err, err_size) != 0)
        return -1;
    const lcac_scenario *sc = &p->files.scenario;
    name_run(o, sc, p->in.run, sizeof p->in.run);
    snprintf(title, sizeof title, "Trajectory over the terrain: %s", p->in.run);
    snprintf(subtitle, sizeof subtitle, "%s; ground: %s; frames %zu, footprints %d",
             sc->description, sc->database[0] ? sc->database : "the scenario's analytic terrain",
             p->track.n, p->in.footprints);
    p->in.text.title = title;
    p->in.text.subtitle = subtitle;
    snprintf(gp, sizeof gp, "%s/plots.gp", o->out);
    return lcac_fedl_plot_script_write(gp, &p->in, err, err_size);
}

static void release(plot_run *p)
{
    lcac_fedl_track_free(&p->track);
    if (p->have_ground)
        lcac_ground_destroy(&p->ground);
    if (p->have_files)
        lcac_run_files_destroy(&p->files);
}

void lcac_fedl_plots(const lcac_fedl_options *o)
{
    static plot_run p; /* large: not on the stack */
    memset(&p, 0, sizeof p);
    char err[LCAC_ERR_LEN] = "";
    /* many craft: the plots of craft 1 (every craft flies the same) */
    const char *csv_name = o->craft_count > 1 ? "trajectory-craft-1.csv" : "trajectory.csv";
    const int ready = prepare(o, csv_name, &p, err, sizeof err);
    release(&p);
    if (ready != 0) {
        fprintf(stderr, "lcac-federation: no plots: %s\n", err);
        return;
    }
    if (!lcac_gnuplot_on_path()) {
        fprintf(stderr, "lcac-federation: gnuplot is not on PATH: %s/plots.gp, no plots\n",
                o->out);
        return;
    }
    /* gnuplot reads its files from OUT: run it there through sh -c "cd" */
    char cmd[PATH_MAX + 64];
    snprintf(cmd, sizeof cmd, "cd '%s' && gnuplot plots.gp", o->out);
    char *argv[] = {"sh", "-c", cmd, NULL};
    if (lcac_child_run("sh", argv) != 0)
        fprintf(stderr, "lcac-federation: gnuplot failed on %s/plots.gp\n", o->out);
    else
        fprintf(stderr, "lcac-federation: plots: %s/{trajectory,heave_gap,speed_heading,forces,"
                        "pressures,attitude}.png\n",
                o->out);
}
