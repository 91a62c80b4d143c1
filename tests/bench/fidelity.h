/*
 * fidelity.h - the runs and comparisons of the fidelity study (issue 6),
 * shared by bench_fidelity (which prints them) and tests/core/test_reference
 * (which bounds them): a built-in scenario run by lcac_sim with one
 * pressure solver, its per-frame pressures, heave and pitch kept, and the
 * largest and RMS differences between two such runs.
 */
#ifndef LCAC_FIDELITY_H
#define LCAC_FIDELITY_H

#include <stddef.h>

#include "lcac/solver.h"

/* The quantities compared, in this order. */
enum fidelity_quantity {
    FID_P_FWD, FID_P_AFT_PORT, FID_P_AFT_STBD, FID_P_BAG, /* lb/ft^2, gauge */
    FID_ALT,   /* CG altitude (heave), ft */
    FID_PITCH, /* mrad (kept in milliradians so the tables read) */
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
} fidelity_run;

/* What fidelity_run_scenario measures besides the values. */
enum { FID_TIMED = 1, FID_LOCAL = 2 };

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

/* Median of the run's step_us (0 when not timed). */
double fidelity_median_step_us(const fidelity_run *r);

/* Column name with its unit, e.g. "p_fwd (psf)". */
const char *fidelity_quantity_name(enum fidelity_quantity q);

#endif
