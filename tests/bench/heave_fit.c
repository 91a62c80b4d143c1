/*
 * heave_fit.c - a damped sinusoid on a quadratic trend, fitted by
 * variable projection (heave_fit.h).
 */
#include "heave_fit.h"

#include <math.h>

#define PI 3.14159265358979323846
enum { NB = 5 };

/* The five basis functions at t for (sigma, omega). */
static void basis(double t, double sigma, double omega, double phi[NB])
{
    const double e = exp(-sigma * t);
    phi[0] = 1.0;
    phi[1] = t;
    phi[2] = t * t;
    phi[3] = e * cos(omega * t);
    phi[4] = e * sin(omega * t);
}

/* Solves the NB x NB system m c = r by Gaussian elimination with partial
 * pivoting; -1 when singular. */
static int solve(double m[NB][NB], double r[NB], double c[NB])
{
    for (int col = 0; col < NB; col++) {
        int piv = col;
        for (int row = col + 1; row < NB; row++)
            if (fabs(m[row][col]) > fabs(m[piv][col]))
                piv = row;
        if (!(fabs(m[piv][col]) > 1e-300))
            return -1;
        for (int k = 0; k < NB; k++) {
            const double tmp = m[col][k];
            m[col][k] = m[piv][k];
            m[piv][k] = tmp;
        }
        const double tr = r[col];
        r[col] = r[piv];
        r[piv] = tr;
        for (int row = col + 1; row < NB; row++) {
            const double f = m[row][col] / m[col][col];
            for (int k = col; k < NB; k++)
                m[row][k] -= f * m[col][k];
            r[row] -= f * r[col];
        }
    }
    for (int row = NB - 1; row >= 0; row--) {
        double s = r[row];
        for (int k = row + 1; k < NB; k++)
            s -= m[row][k] * c[k];
        c[row] = s / m[row][row];
    }
    return 0;
}

/* Sum of squared residuals of the best linear coefficients for (sigma,
 * omega), the coefficients in c; HUGE_VAL when singular.  Times are taken
 * from the window's start, t0. */
static double residual(const double *t, const double *x, int n, double sigma, double omega,
                       double c[NB])
{
    double m[NB][NB] = {{0}}, r[NB] = {0}, phi[NB];
    for (int i = 0; i < n; i++) {
        basis(t[i] - t[0], sigma, omega, phi);
        for (int a = 0; a < NB; a++) {
            r[a] += phi[a] * x[i];
            for (int b = 0; b < NB; b++)
                m[a][b] += phi[a] * phi[b];
        }
    }
    if (solve(m, r, c) != 0)
        return HUGE_VAL;
    double ss = 0.0;
    for (int i = 0; i < n; i++) {
        basis(t[i] - t[0], sigma, omega, phi);
        double f = 0.0;
        for (int a = 0; a < NB; a++)
            f += c[a] * phi[a];
        ss += (x[i] - f) * (x[i] - f);
    }
    return ss;
}

int heave_fit_samples(const double *t_s, const double *x, int n, double omega_lo,
                      double omega_hi, double sigma_hi, heave_fit *out)
{
    if (n < 8 || !(omega_hi > omega_lo) || !(sigma_hi > 0.0))
        return -1;
    enum { GRID = 40, ROUNDS = 30 };
    double s_lo = 0.0, s_hi = sigma_hi, w_lo = omega_lo, w_hi = omega_hi;
    double best = HUGE_VAL, best_s = 0.0, best_w = omega_lo, c[NB];
    for (int round = 0; round < ROUNDS; round++) {
        for (int i = 0; i <= GRID; i++) {
            for (int j = 0; j <= GRID; j++) {
                const double s = s_lo + (s_hi - s_lo) * i / GRID;
                const double w = w_lo + (w_hi - w_lo) * j / GRID;
                const double r = residual(t_s, x, n, s, w, c);
                if (r < best) {
                    best = r;
                    best_s = s;
                    best_w = w;
                }
            }
        }
        /* shrink the window to four grid cells about the best point */
        const double ds = 2.0 * (s_hi - s_lo) / GRID, dw = 2.0 * (w_hi - w_lo) / GRID;
        s_lo = fmax(0.0, best_s - ds);
        s_hi = best_s + ds;
        w_lo = fmax(1e-6, best_w - dw);
        w_hi = best_w + dw;
    }
    if (!isfinite(best) || residual(t_s, x, n, best_s, best_w, c) == HUGE_VAL)
        return -1;
    out->sigma_per_s = best_s;
    out->omega_rps = best_w;
    out->freq_hz = best_w / (2.0 * PI);
    out->zeta = best_s / sqrt(best_s * best_s + best_w * best_w);
    out->amplitude = sqrt(c[3] * c[3] + c[4] * c[4]);
    out->rms_residual = sqrt(best / n);
    return 0;
}
