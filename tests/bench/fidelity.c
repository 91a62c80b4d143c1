/*
 * fidelity.c - the fidelity study's runs (fidelity.h).
 *
 * A run is lcac_sim_frame frame after frame, exactly as lcac-sim runs it,
 * with the solver set before the first frame.  Timing: the overland step
 * is replayed outside the frame from a copy of its memory and its input
 * (lcac_sim_overland_input before the frame, the fan flow from the
 * frame's record), so the time is the step's alone, not the motion's or
 * the media's; the replay must give the frame's pressures bit for bit,
 * which also checks that a step depends only on its inputs (CVODE is
 * re-initialised each frame).
 */
#include "fidelity.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench_stats.h"
#include "load.h"
#include "sim.h"

const char *fidelity_quantity_name(enum fidelity_quantity q)
{
    static const char *names[FID_N] = {"p_fwd (psf)", "p_aft_port (psf)", "p_aft_stbd (psf)",
                                       "p_bag (psf)", "heave (ft)",       "pitch (mrad)",
                                       "roll (mrad)"};
    return q < FID_N ? names[q] : "?";
}

void fidelity_run_free(fidelity_run *r)
{
    for (int q = 0; q < FID_N; q++)
        free(r->value[q]);
    free(r->step_us);
    for (int q = 0; q <= FID_P_BAG; q++)
        free(r->local_diff[q]);
    memset(r, 0, sizeof *r);
}

static int run_alloc(fidelity_run *r, long frames, int flags)
{
    memset(r, 0, sizeof *r);
    for (int q = 0; q < FID_N; q++)
        if ((r->value[q] = calloc((size_t)frames, sizeof(double))) == NULL)
            return -1;
    if ((flags & FID_TIMED) && (r->step_us = calloc((size_t)frames, sizeof(double))) == NULL)
        return -1;
    for (int q = 0; q <= FID_P_BAG && (flags & FID_LOCAL); q++)
        if ((r->local_diff[q] = calloc((size_t)frames, sizeof(double))) == NULL)
            return -1;
    return 0;
}

static void keep(fidelity_run *r, long i, const lcac_frame_record *rec)
{
    double roll, pitch, yaw;
    lcac_state_euler(&rec->state, &roll, &pitch, &yaw);
    for (int c = 0; c < LCAC_COMPARTMENTS; c++)
        r->value[FID_P_FWD + c][i] = rec->overland.p_psf[c];
    r->value[FID_P_BAG][i] = rec->overland.p_bag_psf;
    r->value[FID_ALT][i] = -rec->state.pos_ned_ft[2];
    r->value[FID_PITCH][i] = pitch * 1e3;
    r->value[FID_ROLL][i] = roll * 1e3;
    r->iterations += rec->overland.pressure_iterations;
}

/* The overland step of the frame just run, replayed: fastest of three, us.
 * -1 when a replay does not reproduce the frame's pressures. */
static double replay_us(const lcac_sim *sim, const lcac_cushion_memory *mem,
                        const lcac_cushion_input *in, const lcac_frame_record *rec)
{
    double best = 1e30;
    for (int k = 0; k < 3; k++) {
        lcac_cushion_memory m = *mem;
        lcac_cushion_output out;
        const double t0 = (bench_now_s() * 1e6);
        const int rc = lcac_cushion_step_solver(sim->craft, &sim->solver, &m, in, &out);
        const double t = (bench_now_s() * 1e6) - t0;
        if (rc != LCAC_OK || memcmp(out.p_psf, rec->overland.p_psf, sizeof out.p_psf) != 0 ||
            out.p_bag_psf != rec->overland.p_bag_psf)
            return -1.0;
        best = t < best ? t : best;
    }
    return best;
}

/* The reference from the frame's own memory and input: its pressures
 * minus the frame's, into local_diff.  -1 when the reference fails. */
static int local_step(const lcac_sim *sim, const lcac_solver *reference,
                      const lcac_cushion_memory *mem, const lcac_cushion_input *in,
                      const lcac_frame_record *rec, fidelity_run *out, long i)
{
    lcac_cushion_memory m = *mem;
    lcac_cushion_output o;
    if (lcac_cushion_step_solver(sim->craft, reference, &m, in, &o) != LCAC_OK)
        return -1;
    for (int c = 0; c < LCAC_COMPARTMENTS; c++)
        out->local_diff[FID_P_FWD + c][i] = o.p_psf[c] - rec->overland.p_psf[c];
    out->local_diff[FID_P_BAG][i] = o.p_bag_psf - rec->overland.p_bag_psf;
    return 0;
}

static int run_frames(lcac_sim *sim, int flags, const lcac_solver *reference, fidelity_run *out,
                      char *err, size_t err_size)
{
    lcac_frame_record rec;
    lcac_media_sample media;
    lcac_cushion_memory mem;
    lcac_cushion_input in;
    const int replay = flags & (FID_TIMED | FID_LOCAL);
    for (long i = 0; i < out->frames; i++) {
        if (replay) {
            const lcac_fan_flow no_fan = {0.0, 0.0, 0.0};
            media = sim->media_prev;
            mem = sim->overland_mem;
            lcac_sim_overland_input(sim, &no_fan, &in);
            in.features = media.features; /* sim's own copy is replaced by the frame */
        }
        if (lcac_sim_frame(sim, &rec, err, err_size) != 0) {
            out->frames = i;
            return -1;
        }
        keep(out, i, &rec);
        if (replay)
            in.fan = rec.fan;
        if ((flags & FID_TIMED) && (out->step_us[i] = replay_us(sim, &mem, &in, &rec)) < 0.0) {
            snprintf(err, err_size, "tick %lld: the replayed overland step differs", rec.tick);
            out->frames = i;
            return -1;
        }
        if ((flags & FID_LOCAL) && local_step(sim, reference, &mem, &in, &rec, out, i) != 0) {
            snprintf(err, err_size, "tick %lld: the reference failed on the frame's input",
                     rec.tick);
            out->frames = i;
            return -1;
        }
    }
    return 0;
}

int fidelity_run_scenario(const char *name, enum lcac_solver_kind kind, int substeps, int flags,
                          fidelity_run *out, char *err, size_t err_size)
{
    lcac_terrain_types types;
    lcac_craft_params craft;
    lcac_scenario sc;
    memset(out, 0, sizeof *out);
    if (lcac_load_types(NULL, &types, err, err_size) != 0 ||
        lcac_load_craft(NULL, &craft, err, err_size) != 0 ||
        lcac_load_scenario(name, &types, &sc, err, err_size) != 0)
        return -1;
    lcac_sim *sim = malloc(sizeof *sim);
    const long frames = (long)lcac_sim_frame_count(&sc);
    int rc = -1;
    if (sim == NULL || run_alloc(out, frames, flags) != 0) {
        snprintf(err, err_size, "out of memory");
        free(sim);
        fidelity_run_free(out);
        lcac_scenario_destroy(&sc);
        return -1;
    }
    out->frames = frames;
    lcac_solver reference;
    const enum lcac_visual_mode visual = flags & FID_ALL25 ? LCAC_VISUAL_ALL25 : LCAC_VISUAL_FEEDBACK;
    if (flags & FID_COUPLED)
        flags &= ~(FID_TIMED | FID_LOCAL);
    const double t0_s = bench_now_s();
    if (lcac_solver_init(&reference, LCAC_SOLVER_REFERENCE, 1) != 0) {
        snprintf(err, err_size, "cannot create the reference solver");
    } else if (lcac_sim_init(sim, &craft, &sc, visual, err, err_size) == 0) {
        if (lcac_sim_set_solver(sim, kind, substeps, err, err_size) == 0 &&
            (!(flags & FID_COUPLED) || lcac_sim_set_coupled(sim, err, err_size) == 0))
            rc = run_frames(sim, flags, &reference, out, err, err_size);
        lcac_sim_destroy(sim);
    }
    out->wall_s = bench_now_s() - t0_s;
    lcac_solver_destroy(&reference);
    free(sim);
    lcac_scenario_destroy(&sc);
    return rc;
}

void fidelity_compare(const fidelity_run *a, const fidelity_run *b, fidelity_diff *d)
{
    memset(d, 0, sizeof *d);
    d->frames = a->frames < b->frames ? a->frames : b->frames;
    for (int q = 0; q < FID_N; q++) {
        double sum2 = 0.0;
        for (long i = 0; i < d->frames; i++) {
            const double e = b->value[q][i] - a->value[q][i];
            sum2 += e * e;
            if (fabs(e) > d->max[q]) {
                d->max[q] = fabs(e);
                d->max_frame[q] = i;
            }
        }
        d->rms[q] = d->frames > 0 ? sqrt(sum2 / d->frames) : 0.0;
    }
}

void fidelity_local_stats(const fidelity_run *r, int q, double *max, double *rms)
{
    double m = 0.0, sum2 = 0.0;
    for (long i = 0; i < r->frames && q >= 0 && q <= FID_P_BAG && r->local_diff[q]; i++) {
        m = fmax(m, fabs(r->local_diff[q][i]));
        sum2 += r->local_diff[q][i] * r->local_diff[q][i];
    }
    *max = m;
    *rms = r->frames > 0 ? sqrt(sum2 / r->frames) : 0.0;
}

int fidelity_heave_mode(const fidelity_run *r, heave_fit *out)
{
    enum { WINDOW = 120 }; /* 4 s of 30 Hz frames */
    const double *z = r->value[FID_ALT];
    const long n = r->frames;
    if (n < WINDOW + 2)
        return -1;
    double lo = z[0];
    for (long i = 0; i < n; i++)
        lo = fmin(lo, z[i]);
    const double rise = lo + 0.8 * (z[n - 1] - lo);
    long start = -1;
    for (long i = 1; i + 1 < n && start < 0; i++)
        if (z[i] > rise && z[i] >= z[i - 1] && z[i] >= z[i + 1])
            start = i;
    if (start < 0)
        return -1;
    /* a hovercraft's heave: 0.5 to 5 Hz */
    return fidelity_mode_fit(r, FID_ALT, start, WINDOW, 3.0, 31.0, out);
}

int fidelity_mode_fit(const fidelity_run *r, enum fidelity_quantity q, long start, long n,
                      double omega_lo, double omega_hi, heave_fit *out)
{
    enum { MAX_WINDOW = 600 };
    if (start < 0 || n < 8 || n > MAX_WINDOW || start + n > r->frames)
        return -1;
    double t_s[MAX_WINDOW];
    for (long i = 0; i < n; i++)
        t_s[i] = (double)(start + i) / 30.0;
    return heave_fit_samples(t_s, r->value[q] + start, (int)n, omega_lo, omega_hi, 30.0, out);
}

double fidelity_median_step_us(const fidelity_run *r)
{
    if (r->step_us == NULL || r->frames == 0)
        return 0.0;
    double *v = malloc((size_t)r->frames * sizeof *v);
    if (v == NULL)
        return 0.0;
    memcpy(v, r->step_us, (size_t)r->frames * sizeof *v);
    const double m = bench_median(v, (size_t)r->frames);
    free(v);
    return m;
}
