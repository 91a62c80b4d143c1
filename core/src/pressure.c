/*
 * pressure.c - the frame's solution of the continuity equations.
 *
 * The equations are the paper's (flows.c), one per cushion and one for the
 * bag, with compressibility and terrain pumping as backward differences
 * over the frame: four equations in the four pressures of the frame's end.
 *
 * The default (pressure_sweeps = 0 in the craft file) solves them
 * simultaneously by Newton's method on their 4 x 4 Jacobian.  Each
 * equation is monotone in its own pressure (escape, seal and feed outflows
 * and compressibility grow with it, fan inflow shrinks) and the Jacobian
 * is diagonally dominant, so Newton from the previous frame's pressures
 * converges in a few steps; steps are halved while they do not reduce the
 * residual and kept inside the physical bracket (gauge pressure between
 * -0.9 P_atm and 20 P_atm).  Should Newton not converge, converged
 * Gauss-Seidel sweeps (bracketed scalar roots) finish the job.
 *
 * The paper solves the equations one at a time instead: "for a given
 * equation (not including the bag equation), the solution for the given
 * pressure while holding the intercushion flows constant is reasonably
 * close to the true simultaneous solution", then the bag.
 * pressure_sweeps = N runs N such sweeps.  Holding the seal flows as
 * numbers works while the seals pass little air; this craft's do not (seal
 * edges 0.5 ft above the skirt's: at hover 16 ft^2 open under each lateral
 * seal and 32 under the keel seal, more than a compartment's escape area).
 * Linearised, with G_o a cushion's own conductance (escape, feed and
 * compressibility, d(outflow)/dP) and G_s a seal's: a held seal flow is
 * exact for the common mode, the cushions moving together, whose seal
 * flows do not change; but it multiplies a difference between cushions by
 * about -2 G_s / G_o per sweep, and near equal pressures the square root
 * makes G_s / G_o 30 to 60.  The sweep diverged: in the hover at 30 Hz the
 * pressures swung between -16 and 192 lb/ft^2 with one sweep, about -80
 * and 210 with 2, 4 or 20, and the craft sank.
 * Holding the neighbours' pressures instead (Gauss-Seidel) damps the
 * differences but pins each cushion to the others' old values, so the
 * common mode moves by only G_o / (G_o + sum G_s) of its error per sweep,
 * and the heave lags.
 *
 * So a sweep here (sweep) holds pressures, not flows, and takes the common
 * mode from the equations in which the seals do not appear:
 *   1. the common change (common_change): the three cushions' equations
 *      summed, in which the seal flows cancel, and the bag's, linearised
 *      at the sweep's starting pressures and solved together for one
 *      change of the three cushions and one of the bag (the craft's air
 *      balance, which held seal flows keep exactly); the cushions and the
 *      bag are moved by it;
 *   2. each cushion solved for its own pressure, its seals orifices to
 *      its neighbours' pressures and its feed holes to the bag's, held:
 *      the forward cushion, then the aft pair in both orders (port then
 *      starboard, starboard then port) averaged, so that the sweep keeps
 *      the craft's mirror symmetry;
 *   3. the common change again, from the new pressures; then the bag
 *      solved for its own pressure.
 * In the linear model of the three cushions and the bag (the conductances
 * of the hover), step 1 leaves no common or bag error, a difference
 * between the forward and the aft cushions leaves 0.002-0.015 of itself
 * after one sweep and one between the aft cushions about 0.1, with seal
 * conductances from those at equal pressures to those at 4 lb/ft^2
 * apart.  The seals' square root is kept whole in step 2's scalar roots.
 * A frame's pressures therefore converge to Newton's as N grows: with
 * N = 20 within 1e-6 lb/ft^2 on all but a few frames of the built-in
 * scenarios, most at Newton's own tolerance (1e-9).  The
 * exception is a cushion tied to the bag more than to the other cushions
 * (the bow over a ditch, nearly sealed: its feed conductance 15 times its
 * own), a mode step 1 does not contain.  It converges at about 0.85 per
 * sweep, and the ditch scenario's worst frame is still 0.1 lb/ft^2 from
 * Newton's after 20 sweeps.
 */
#include <math.h>
#include <string.h>

#include "stages.h"

/* One volume's continuity equation in its own pressure x: the net outflow
 * as a sum of orifice terms, fixed flows, compressibility and (bag) fan. */
typedef struct scalar_eq {
    double escape_k;       /* Cd A sqrt(2/rho) on the unknown's own gauge pressure */
    double feed_k[3];      /* Cd A sqrt(2/rho) of the feeds to up to three other pressures */
    double feed_p[3];      /* those other pressures */
    int n_feeds;
    double fixed_cfs;      /* flows that do not depend on the unknown */
    double comp_k;         /* V / (gamma dt) */
    double p_atm_psf, p_prev_psf;
    double fan_q, fan_slope, fan_pref; /* bag only: fan inflow (counted negative) */
    int has_fan;
} scalar_eq;

/* Net outflow of the volume at pressure x; increasing in x. */
static double eq_eval(const scalar_eq *e, double x, double *dfdx)
{
    double d, f = e->fixed_cfs, df = 0.0;
    f += e->escape_k * lcac_orifice_root(x, &d);
    df += e->escape_k * d;
    for (int i = 0; i < e->n_feeds; i++) {
        /* the feed flow from x to feed_p leaves the volume */
        f += e->feed_k[i] * lcac_orifice_root(x - e->feed_p[i], &d);
        df += e->feed_k[i] * d;
    }
    const double pa = e->p_atm_psf + x;
    f += e->comp_k * (x - e->p_prev_psf) / pa;
    df += e->comp_k * (e->p_atm_psf + e->p_prev_psf) / (pa * pa);
    if (e->has_fan) {
        const double q = e->fan_q + e->fan_slope * (x - e->fan_pref);
        if (q > 0.0) {
            f -= q;
            df -= e->fan_slope;
        }
    }
    *dfdx = df;
    return f;
}

/* Root of an increasing eq_eval in [lo, hi], from x0 (Numerical Recipes'
 * rtsafe pattern: Newton inside the bracket, bisection otherwise). */
static double eq_solve(const scalar_eq *e, double x0, double lo, double hi, int *iterations)
{
    double d;
    const double f_lo = eq_eval(e, lo, &d), f_hi = eq_eval(e, hi, &d);
    if (f_lo >= 0.0)
        return lo;
    if (f_hi <= 0.0)
        return hi;
    double x = (x0 > lo && x0 < hi) ? x0 : 0.5 * (lo + hi);
    double step_old = hi - lo, step = step_old;
    for (int it = 0; it < 200; it++) {
        ++*iterations;
        const double f = eq_eval(e, x, &d);
        if (f == 0.0)
            return x;
        if (f < 0.0)
            lo = x;
        else
            hi = x;
        const double newton = x - f / d;
        if (d <= 0.0 || newton <= lo || newton >= hi || fabs(2.0 * f) > fabs(step_old * d)) {
            step_old = step;
            step = 0.5 * (hi - lo);
            x = lo + step;
        } else {
            step_old = step;
            step = f / d;
            x = newton;
        }
        if (fabs(step) <= 1e-11 * (1.0 + fabs(x)) || hi - lo <= 1e-11 * (1.0 + fabs(x)))
            return x;
    }
    return x;
}

/* The seals joining cushion c to its neighbours: seal index and neighbour. */
static int cushion_seals(int c, int seal[2], int other[2])
{
    static const int pairs[3][2] = {{LCAC_FWD, LCAC_AFT_PORT},
                                    {LCAC_FWD, LCAC_AFT_STBD},
                                    {LCAC_AFT_PORT, LCAC_AFT_STBD}};
    int n = 0;
    for (int s = 0; s < 3; s++) {
        if (pairs[s][0] == c || pairs[s][1] == c) {
            seal[n] = s;
            other[n] = pairs[s][0] == c ? pairs[s][1] : pairs[s][0];
            n++;
        }
    }
    return n;
}

/* Cushion c's equation in its own pressure, the bag held at p_bag_psf.
 * with_seals: the seals are orifices to the neighbours' pressures in
 * p_psf, held; otherwise the equation leaves its seals out. */
static void cushion_equation(const lcac_craft_params *p, const lcac_cushion_input *in,
                             const lcac_cushion_geometry *g, const lcac_cushion_memory *mem,
                             int c, const double p_psf[LCAC_COMPARTMENTS], double q_pump_cfs,
                             double p_bag_psf, int with_seals, scalar_eq *e)
{
    const double k = p->discharge_coef * sqrt(2.0 / p->air_density_slugft3);
    *e = (scalar_eq){0};
    e->escape_k = k * g->compartment_escape_ft2[c];
    e->feed_k[0] = k * g->feed_area_ft2[c];
    e->feed_p[0] = p_bag_psf;
    e->n_feeds = 1;
    int seal[2], other[2];
    const int n = with_seals ? cushion_seals(c, seal, other) : 0;
    for (int i = 0; i < n; i++) {
        e->feed_k[e->n_feeds] = k * g->seal_pair_area_ft2[seal[i]];
        e->feed_p[e->n_feeds] = p_psf[other[i]];
        e->n_feeds++;
    }
    e->fixed_cfs = q_pump_cfs;
    e->comp_k = g->volume_ft3[c] / (p->gamma * in->dt_s);
    e->p_atm_psf = p->p_atm_psf;
    e->p_prev_psf = mem->p_psf[c];
}

static void bag_equation(const lcac_craft_params *p, const lcac_cushion_input *in,
                         const lcac_cushion_geometry *g, const lcac_cushion_memory *mem,
                         const double p_psf[LCAC_COMPARTMENTS], scalar_eq *e)
{
    const double k = p->discharge_coef * sqrt(2.0 / p->air_density_slugft3);
    *e = (scalar_eq){0};
    for (int c = 0; c < LCAC_COMPARTMENTS; c++) {
        e->feed_k[c] = k * g->feed_area_ft2[c];
        e->feed_p[c] = p_psf[c];
    }
    e->n_feeds = LCAC_COMPARTMENTS;
    e->comp_k = p->bag_volume_ft3 / (p->gamma * in->dt_s);
    e->p_atm_psf = p->p_atm_psf;
    e->p_prev_psf = mem->p_bag_psf;
    e->has_fan = 1;
    e->fan_q = in->fan.q_cfs;
    e->fan_slope = in->fan.dq_dp_cfs_per_psf;
    e->fan_pref = in->fan.p_ref_psf;
}

/* The common change of one sweep: the three cushions' equations summed
 * (the seal flows cancel in the sum) and the bag's, linearised at the
 * sweep's starting pressures p_psf and p_bag_psf and solved together for
 * a change *d_cushion_psf shared by the cushions and the bag's
 * *d_bag_psf:
 *
 *   sum_c R_c + G dP_c - F dP_bag = 0,   R_bag - F dP_c + B dP_bag = 0
 *
 * R_c the net outflow of cushion c without its seals (escape, feed,
 * pumping, compressibility), G = sum_c dR_c/dP_c, R_bag and B = dR_bag /
 * dP_bag the bag's, F the feed holes' conductance.  G > F and B > F (the
 * compressibility terms), so the system is never singular; both changes
 * are 0 should it be. */
static void common_change(const lcac_craft_params *p, const lcac_cushion_input *in,
                          const lcac_cushion_geometry *g, const lcac_cushion_memory *mem,
                          const double q_pump_cfs[LCAC_COMPARTMENTS],
                          const double p_psf[LCAC_COMPARTMENTS], double p_bag_psf,
                          double *d_cushion_psf, double *d_bag_psf)
{
    const double k = p->discharge_coef * sqrt(2.0 / p->air_density_slugft3);
    double r_sum = 0.0, g_sum = 0.0, feed_g = 0.0;
    for (int c = 0; c < LCAC_COMPARTMENTS; c++) {
        scalar_eq e;
        double g_c, d;
        cushion_equation(p, in, g, mem, c, p_psf, q_pump_cfs[c], p_bag_psf, 0, &e);
        r_sum += eq_eval(&e, p_psf[c], &g_c);
        g_sum += g_c;
        lcac_orifice_root(p_bag_psf - p_psf[c], &d);
        feed_g += k * g->feed_area_ft2[c] * d;
    }
    scalar_eq bag;
    double g_bag;
    bag_equation(p, in, g, mem, p_psf, &bag);
    const double r_bag = eq_eval(&bag, p_bag_psf, &g_bag);
    const double det = g_sum * g_bag - feed_g * feed_g;
    *d_cushion_psf = *d_bag_psf = 0.0;
    if (det > 0.0 && isfinite(det)) {
        *d_cushion_psf = -(g_bag * r_sum + feed_g * r_bag) / det;
        *d_bag_psf = -(g_sum * r_bag + feed_g * r_sum) / det;
    }
}

static double clamp(double x, double lo, double hi)
{
    return x < lo ? lo : (x > hi ? hi : x);
}

/* Cushion c's pressure from its own equation, the other cushions at
 * p_psf and the bag at p_bag_psf held; p_psf[c] is the starting estimate. */
static double cushion_root(const lcac_craft_params *p, const lcac_cushion_input *in,
                           const lcac_cushion_geometry *g, const lcac_cushion_memory *mem, int c,
                           const double p_psf[LCAC_COMPARTMENTS], double q_pump_cfs,
                           double p_bag_psf, int *iterations)
{
    scalar_eq e;
    cushion_equation(p, in, g, mem, c, p_psf, q_pump_cfs, p_bag_psf, 1, &e);
    return eq_solve(&e, p_psf[c], -0.9 * p->p_atm_psf, 20.0 * p->p_atm_psf, iterations);
}

/* The two aft cushions one after the other, from the held pressures
 * p_psf: port then starboard, and starboard then port, averaged, so that
 * the sweep is as symmetric as the craft. */
static void aft_pair(const lcac_craft_params *p, const lcac_cushion_input *in,
                     const lcac_cushion_geometry *g, const lcac_cushion_memory *mem,
                     const double q_pump_cfs[LCAC_COMPARTMENTS], double p_psf[LCAC_COMPARTMENTS],
                     double p_bag_psf, int *iterations)
{
    const int port = LCAC_AFT_PORT, stbd = LCAC_AFT_STBD;
    double a[LCAC_COMPARTMENTS], b[LCAC_COMPARTMENTS];
    memcpy(a, p_psf, sizeof a);
    memcpy(b, p_psf, sizeof b);
    a[port] = cushion_root(p, in, g, mem, port, a, q_pump_cfs[port], p_bag_psf, iterations);
    a[stbd] = cushion_root(p, in, g, mem, stbd, a, q_pump_cfs[stbd], p_bag_psf, iterations);
    b[stbd] = cushion_root(p, in, g, mem, stbd, b, q_pump_cfs[stbd], p_bag_psf, iterations);
    b[port] = cushion_root(p, in, g, mem, port, b, q_pump_cfs[port], p_bag_psf, iterations);
    p_psf[port] = 0.5 * (a[port] + b[port]);
    p_psf[stbd] = 0.5 * (a[stbd] + b[stbd]);
}

/* The common change (common_change) at p_psf and *p_bag_psf, applied. */
static void apply_common_change(const lcac_craft_params *p, const lcac_cushion_input *in,
                                const lcac_cushion_geometry *g, const lcac_cushion_memory *mem,
                                const double q_pump_cfs[LCAC_COMPARTMENTS],
                                double p_psf[LCAC_COMPARTMENTS], double *p_bag_psf)
{
    const double lo = -0.9 * p->p_atm_psf, hi = 20.0 * p->p_atm_psf;
    double d_cushion, d_bag;
    common_change(p, in, g, mem, q_pump_cfs, p_psf, *p_bag_psf, &d_cushion, &d_bag);
    for (int c = 0; c < LCAC_COMPARTMENTS; c++)
        p_psf[c] = clamp(p_psf[c] + d_cushion, lo, hi);
    *p_bag_psf = clamp(*p_bag_psf + d_bag, lo, hi);
}

/* One sweep: each cushion alone, its neighbours' pressures and the bag's
 * held, then the bag.  predict_common: the paper's sweep as this model
 * runs it (see the header): the common change, the forward cushion, the
 * aft pair, the common change again, then the bag; otherwise
 * Gauss-Seidel, each cushion with the latest pressures as they are. */
static void sweep(const lcac_craft_params *p, const lcac_cushion_input *in,
                  const lcac_cushion_geometry *g, const lcac_cushion_memory *mem,
                  const double q_pump_cfs[LCAC_COMPARTMENTS], int predict_common,
                  double p_psf[LCAC_COMPARTMENTS], double *p_bag_psf, int *iterations)
{
    const double lo = -0.9 * p->p_atm_psf, hi = 20.0 * p->p_atm_psf;
    if (predict_common) {
        apply_common_change(p, in, g, mem, q_pump_cfs, p_psf, p_bag_psf);
        p_psf[LCAC_FWD] = cushion_root(p, in, g, mem, LCAC_FWD, p_psf, q_pump_cfs[LCAC_FWD],
                                       *p_bag_psf, iterations);
        aft_pair(p, in, g, mem, q_pump_cfs, p_psf, *p_bag_psf, iterations);
        apply_common_change(p, in, g, mem, q_pump_cfs, p_psf, p_bag_psf);
    } else {
        for (int c = 0; c < LCAC_COMPARTMENTS; c++)
            p_psf[c] = cushion_root(p, in, g, mem, c, p_psf, q_pump_cfs[c], *p_bag_psf,
                                    iterations);
    }
    scalar_eq bag;
    bag_equation(p, in, g, mem, p_psf, &bag);
    *p_bag_psf = eq_solve(&bag, *p_bag_psf, lo, hi, iterations);
}

/* The frame's equations as a network of orifices between four volumes
 * (0-2 the cushions, 3 the bag) and the atmosphere, for Newton. */
typedef struct network {
    double escape_k[3], feed_k[3], seal_k[3]; /* Cd A sqrt(2/rho) of each orifice */
    int seal_from[3], seal_to[3];
    double comp_k[4], p_prev[4];                /* V / (gamma dt); previous pressures */
    double q_fixed[3];                          /* pumping */
    double p_atm, fan_q, fan_slope, fan_pref;
} network;

static void network_build(const lcac_craft_params *p, const lcac_cushion_input *in,
                          const lcac_cushion_geometry *g, const lcac_cushion_memory *mem,
                          const double q_pump_cfs[LCAC_COMPARTMENTS], network *n)
{
    static const int from[3] = {LCAC_FWD, LCAC_FWD, LCAC_AFT_PORT};
    static const int to[3] = {LCAC_AFT_PORT, LCAC_AFT_STBD, LCAC_AFT_STBD};
    const double k = p->discharge_coef * sqrt(2.0 / p->air_density_slugft3);
    for (int c = 0; c < 3; c++) {
        n->escape_k[c] = k * g->compartment_escape_ft2[c];
        n->feed_k[c] = k * g->feed_area_ft2[c];
        n->seal_k[c] = k * g->seal_pair_area_ft2[c];
        n->seal_from[c] = from[c];
        n->seal_to[c] = to[c];
        n->comp_k[c] = g->volume_ft3[c] / (p->gamma * in->dt_s);
        n->p_prev[c] = mem->p_psf[c];
        n->q_fixed[c] = q_pump_cfs[c];
    }
    n->comp_k[3] = p->bag_volume_ft3 / (p->gamma * in->dt_s);
    n->p_prev[3] = mem->p_bag_psf;
    n->p_atm = p->p_atm_psf;
    n->fan_q = in->fan.q_cfs;
    n->fan_slope = in->fan.dq_dp_cfs_per_psf;
    n->fan_pref = in->fan.p_ref_psf;
}

/* An orifice from volume a to b (b < 0: the atmosphere) carrying k root(dp). */
static void link(double r[4], double jac[4][4], const double x[4], int a, int b, double k)
{
    double d;
    const double q = k * lcac_orifice_root(b >= 0 ? x[a] - x[b] : x[a], &d);
    r[a] += q;
    jac[a][a] += k * d;
    if (b >= 0) {
        r[b] -= q;
        jac[a][b] -= k * d;
        jac[b][b] += k * d;
        jac[b][a] -= k * d;
    }
}

/* The four residuals (net outflow of each volume, ft^3/s) and the Jacobian at x. */
static void residuals(const network *n, const double x[4], double r[4], double jac[4][4])
{
    memset(jac, 0, 16 * sizeof(double));
    for (int v = 0; v < 4; v++) {
        const double pa = n->p_atm + x[v];
        r[v] = n->comp_k[v] * (x[v] - n->p_prev[v]) / pa + (v < 3 ? n->q_fixed[v] : 0.0);
        jac[v][v] = n->comp_k[v] * (n->p_atm + n->p_prev[v]) / (pa * pa);
    }
    for (int c = 0; c < 3; c++) {
        link(r, jac, x, c, -1, n->escape_k[c]);
        link(r, jac, x, c, 3, n->feed_k[c]);
        link(r, jac, x, n->seal_from[c], n->seal_to[c], n->seal_k[c]);
    }
    const double fan = n->fan_q + n->fan_slope * (x[3] - n->fan_pref);
    if (fan > 0.0) {
        r[3] -= fan;
        jac[3][3] -= n->fan_slope;
    }
}

/* Solves jac * dx = r in place (Gaussian elimination, partial pivoting).
 * Returns -1 if singular. */
static int solve4(double jac[4][4], double r[4], double dx[4])
{
    int perm[4] = {0, 1, 2, 3};
    for (int col = 0; col < 4; col++) {
        int piv = col;
        for (int row = col + 1; row < 4; row++)
            if (fabs(jac[perm[row]][col]) > fabs(jac[perm[piv]][col]))
                piv = row;
        const int t = perm[col];
        perm[col] = perm[piv];
        perm[piv] = t;
        const double pv = jac[perm[col]][col];
        if (pv == 0.0 || !isfinite(pv))
            return -1;
        for (int row = col + 1; row < 4; row++) {
            const double f = jac[perm[row]][col] / pv;
            for (int k = col; k < 4; k++)
                jac[perm[row]][k] -= f * jac[perm[col]][k];
            r[perm[row]] -= f * r[perm[col]];
        }
    }
    for (int col = 3; col >= 0; col--) {
        double s = r[perm[col]];
        for (int k = col + 1; k < 4; k++)
            s -= jac[perm[col]][k] * dx[k];
        dx[col] = s / jac[perm[col]][col];
    }
    return 0;
}

static double norm2(const double r[4])
{
    return r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3];
}

/* Newton on the four equations from x; returns 0 when converged. */
static int newton(const network *n, double x[4], int *iterations)
{
    const double lo = -0.9 * n->p_atm, hi = 20.0 * n->p_atm;
    double r[4], jac[4][4], dx[4], trial[4], r_trial[4], jac_trial[4][4];
    residuals(n, x, r, jac);
    for (int it = 0; it < 40; it++) {
        ++*iterations;
        double rhs[4] = {r[0], r[1], r[2], r[3]};
        if (solve4(jac, rhs, dx) != 0)
            return -1;
        double lambda = 1.0, step = 0.0;
        for (int halving = 0; halving < 30; halving++, lambda *= 0.5) {
            step = 0.0;
            for (int i = 0; i < 4; i++) {
                trial[i] = x[i] - lambda * dx[i];
                trial[i] = trial[i] < lo ? lo : (trial[i] > hi ? hi : trial[i]);
                step = fmax(step, fabs(trial[i] - x[i]) / (1.0 + fabs(x[i])));
            }
            residuals(n, trial, r_trial, jac_trial);
            if (norm2(r_trial) < norm2(r) || step < 1e-13)
                break;
        }
        memcpy(x, trial, sizeof trial);
        memcpy(r, r_trial, sizeof r_trial);
        memcpy(jac, jac_trial, sizeof jac_trial);
        if (step < 1e-12)
            return 0;
    }
    return -1;
}

/*
 * Solve the frame's pressures.  p_psf and *p_bag_psf enter as the starting
 * estimates (the previous frame's) and leave as the solution.  sweeps = 0:
 * simultaneous (Newton); sweeps > 0: that many of the paper's sweeps, each
 * cushion alone, then the bag (see the header).  Returns the number of
 * iterations (Newton steps and scalar root-finder iterations).
 */
int lcac_pressures_solve(const lcac_craft_params *p, const lcac_cushion_input *in,
                         const lcac_cushion_geometry *g, const lcac_cushion_memory *mem,
                         int sweeps, double p_psf[LCAC_COMPARTMENTS], double *p_bag_psf)
{
    double q_craft[LCAC_COMPARTMENTS], q_terrain[LCAC_COMPARTMENTS], q_pump[LCAC_COMPARTMENTS];
    lcac_pumping_flows(in, g, mem, q_craft, q_terrain);
    for (int c = 0; c < LCAC_COMPARTMENTS; c++)
        q_pump[c] = q_craft[c] + q_terrain[c];
    int iterations = 0;
    if (sweeps > 0) {
        for (int s = 0; s < sweeps; s++)
            sweep(p, in, g, mem, q_pump, 1, p_psf, p_bag_psf, &iterations);
        return iterations;
    }
    double x[4] = {p_psf[0], p_psf[1], p_psf[2], *p_bag_psf};
    network net;
    network_build(p, in, g, mem, q_pump, &net);
    if (newton(&net, x, &iterations) != 0) {
        /* converged Gauss-Seidel: slow but sure */
        for (int s = 0; s < 500; s++) {
            const double before[4] = {p_psf[0], p_psf[1], p_psf[2], *p_bag_psf};
            sweep(p, in, g, mem, q_pump, 0, p_psf, p_bag_psf, &iterations);
            double change = fabs(*p_bag_psf - before[3]);
            for (int c = 0; c < 3; c++)
                change = fmax(change, fabs(p_psf[c] - before[c]));
            if (change < 1e-10)
                break;
        }
        return iterations;
    }
    memcpy(p_psf, x, 3 * sizeof *x);
    *p_bag_psf = x[3];
    return iterations;
}
