/*
 * heave_fit.h - the frequency and damping ratio of a mode from a sampled
 * response, by least squares on
 *     x(t) = a + b t + c t^2 + exp(-sigma t) (A cos(omega t) + B sin(omega t))
 * (the quadratic takes a slowly moving equilibrium, such as the heave of a
 * craft whose fans are still spinning up).  For each (sigma, omega) the
 * five linear coefficients are a linear least-squares problem, so the
 * search is over the two nonlinear ones only (variable projection): a
 * coarse grid, then the grid shrunk about its best point.
 */
#ifndef LCAC_HEAVE_FIT_H
#define LCAC_HEAVE_FIT_H

typedef struct heave_fit {
    double sigma_per_s;   /* decay rate, 1/s */
    double omega_rps;     /* damped angular frequency, rad/s */
    double freq_hz;       /* omega / 2 pi */
    double zeta;          /* sigma / sqrt(sigma^2 + omega^2) */
    double amplitude;     /* sqrt(A^2 + B^2) at the window's start */
    double rms_residual;  /* of the fit, units of x */
} heave_fit;

/* Fit n samples x[i] at t[i] (s, ascending) with omega searched in
 * [omega_lo, omega_hi] rad/s and sigma in [0, sigma_hi] 1/s.  Returns 0,
 * or -1 when n < 8 or the problem is degenerate. */
int heave_fit_samples(const double *t_s, const double *x, int n, double omega_lo,
                      double omega_hi, double sigma_hi, heave_fit *out);

#endif
