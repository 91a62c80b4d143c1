/*
 * fidelity.h - the runs and comparisons of the fidelity study,
 * shared by bench_fidelity (which prints them) and tests/core/test_reference
 * (which bounds them): a built-in scenario run by lcac_sim with one
 * pressure solver, its per-frame pressures, heave and pitch kept, and the
 * largest and RMS differences between two such runs.
 */
#ifndef LCAC_FIDELITY_H
#define LCAC_FIDELITY_H

#include <stddef.h>

#include "heave_fit.h"
#include "lcac/solver.h"

/* The quantities compared, in this order. */
enum fidelity_quantity {
    FID_P_FWD, FID_P_AFT_PORT, FID_P_AFT_STBD, FID_P_BAG, /* lb/ft^2, gauge */
    FID_ALT,   /* CG altitude (heave), ft */
    FID_PITCH, /* mrad (kept in milliradians so the tables read) */
    FID_ROLL,  /* mrad */
    FID_N
};

typedef struct fidelity_run {
    long frames;
    double *value[FID_N];  /* per frame, the CSV's row values at tick 5 i */
    double *step_us;       /* per frame: the overland step's cost (FID_TIMED), else NULL */
    /* per frame (FID_LOCAL), else NULL: the reference's pressures minus this
     * run's from the very same memory and input, one frame's difference with
     * no trajectory behind it; indices FID_P_FWD .. FID_P_BAG */
    double *local_diff[FID_P_BAG + 1];
    long iterations;       /* pressure iterations or CVODE steps, all frames */
    double wall_s;         /* the run's wall time, s */
} fidelity_run;

/* What fidelity_run_scenario measures besides the values, and how it
 * runs: FID_ALL25 with all 25 terrain points measured (lcac-sim --visual
 * all25), FID_COUPLED the coupled reference (lcac-sim --solver coupled;
 * the solver kind is then ignored, FID_TIMED and FID_LOCAL too). */
enum { FID_TIMED = 1, FID_LOCAL = 2, FID_ALL25 = 4, FID_COUPLED = 8 };

typedef struct fidelity_diff {
    long frames;
    double max[FID_N], rms[FID_N];
    long max_frame[FID_N]; /* where the largest difference is */
} fidelity_diff;

/*
 * Run the built-in scenario NAME (its whole duration) with the solver kind
 * and substeps.  flags FID_TIMED: replay each frame's overland step (same
 * input, same memory) three times, keep the fastest in step_us, and check
 * the replay gives the run's pressures bit for bit.  FID_LOCAL: also step
 * the reference from that memory and input, into local_diff.  Returns 0,
 * or -1 with a message.
 */
int fidelity_run_scenario(const char *name, enum lcac_solver_kind kind, int substeps, int flags,
                          fidelity_run *out, char *err, size_t err_size);

/* Largest and RMS of local_diff[q] (0 without FID_LOCAL). */
void fidelity_local_stats(const fidelity_run *r, int q, double *max, double *rms);
void fidelity_run_free(fidelity_run *r);

/* Differences b - a over the frames both have. */
void fidelity_compare(const fidelity_run *a, const fidelity_run *b, fidelity_diff *d);

/* The heave mode of a liftoff run: a damped sinusoid on a quadratic
 * trend (heave_fit.h) fitted to the altitude from its first overshoot
 * (the first local maximum once it has risen 80% of the way to its final
 * value) over the next 4 s.  Returns 0, or -1 when there is no such
 * window. */
int fidelity_heave_mode(const fidelity_run *r, heave_fit *out);

/* A mode of quantity q fitted over frames [start, start + n) (n <= 600),
 * angular frequency searched in [omega_lo, omega_hi] rad/s. */
int fidelity_mode_fit(const fidelity_run *r, enum fidelity_quantity q, long start, long n,
                      double omega_lo, double omega_hi, heave_fit *out);

/* Median of the run's step_us (0 when not timed). */
double fidelity_median_step_us(const fidelity_run *r);

/* Column name with its unit, e.g. "p_fwd (psf)". */
const char *fidelity_quantity_name(enum fidelity_quantity q);

#endif
