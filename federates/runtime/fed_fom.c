/*
 * fed_fom.c - the object model's samples and the craft's C structs
 * (fed_fom.h): the conversions, range checks and endpoint helpers every
 * federate shares, once, so that two federates cannot disagree on what a
 * valid state or weight is.
 */
#include "fed_fom.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "fom_ranges.h"
#include "world.h"

/* ---- conversions ---------------------------------------------------------- */

int lcac_fed_all_finite(const double *x, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(x[i]))
            return 0;
    return 1;
}

int lcac_fed_pressure_ok(double p_psf)
{
    return isfinite(p_psf) && p_psf >= LCAC_FED_P_MIN_PSF && p_psf <= LCAC_FED_P_MAX_PSF;
}

void lcac_fed_state_from_fom(const lcac_fom_CraftState *m, lcac_craft_state *s)
{
    memcpy(s->pos_ned_ft, m->pos_ned_ft, sizeof s->pos_ned_ft);
    memcpy(s->quat_bn, m->quat_bn, sizeof s->quat_bn);
    memcpy(s->vel_body_fps, m->vel_body_fps, sizeof s->vel_body_fps);
    memcpy(s->rate_body_rps, m->rate_body_rps, sizeof s->rate_body_rps);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            s->c_bn[i][j] = m->c_bn[3 * i + j];
}

void lcac_fed_state_to_fom(const lcac_craft_state *s, int craft_id, long long tick,
                           lcac_fom_CraftState *m)
{
    memset(m, 0, sizeof *m);
    m->craft_id = craft_id;
    m->tick = tick;
    memcpy(m->pos_ned_ft, s->pos_ned_ft, sizeof m->pos_ned_ft);
    memcpy(m->quat_bn, s->quat_bn, sizeof m->quat_bn);
    memcpy(m->vel_body_fps, s->vel_body_fps, sizeof m->vel_body_fps);
    memcpy(m->rate_body_rps, s->rate_body_rps, sizeof m->rate_body_rps);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            m->c_bn[3 * i + j] = s->c_bn[i][j];
}

void lcac_fed_mass_from_fom(const lcac_fom_WeightBalance *w, lcac_mass_props *m)
{
    m->gross_weight_lbf = w->gross_weight_lbf;
    m->mass_slug = w->mass_slug;
    memcpy(m->inertia_slugft2, w->inertia_slugft2, sizeof m->inertia_slugft2);
    m->ixz_slugft2 = w->ixz_slugft2;
    memcpy(m->gc_offset_body_ft, w->gc_offset_body_ft, sizeof m->gc_offset_body_ft);
}

void lcac_fed_mass_to_fom(const lcac_mass_props *m, int craft_id, long long tick,
                          lcac_fom_WeightBalance *w)
{
    memset(w, 0, sizeof *w);
    w->craft_id = craft_id;
    w->tick = tick;
    w->gross_weight_lbf = m->gross_weight_lbf;
    w->mass_slug = m->mass_slug;
    memcpy(w->inertia_slugft2, m->inertia_slugft2, sizeof w->inertia_slugft2);
    w->ixz_slugft2 = m->ixz_slugft2;
    memcpy(w->gc_offset_body_ft, m->gc_offset_body_ft, sizeof w->gc_offset_body_ft);
}

/* ---- range checks --------------------------------------------------------- */

int lcac_fed_check_state(const lcac_fom_CraftState *m, char *why, size_t why_size)
{
    if (lcac_fom_check(&lcac_fom_CraftState_desc, m, why, why_size) != 0)
        return -1;
    const long long tick = (long long)m->tick;
    if (!lcac_fed_all_finite(m->pos_ned_ft, 3) || !lcac_fed_all_finite(m->quat_bn, 4) ||
        !lcac_fed_all_finite(m->vel_body_fps, 3) || !lcac_fed_all_finite(m->rate_body_rps, 3) ||
        !lcac_fed_all_finite(m->c_bn, 9)) {
        snprintf(why, why_size, "tick %lld: a state number is not finite", tick);
        return -1;
    }
    const double *q = m->quat_bn;
    const double n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    if (fabs(n2 - 1.0) > LCAC_FED_QUAT_NORM2_TOL) {
        snprintf(why, why_size, "tick %lld: quaternion norm^2 %.9g, not 1", tick, n2);
        return -1;
    }
    for (int i = 0; i < 9; i++)
        if (fabs(m->c_bn[i]) > 1.0 + LCAC_FED_DCM_TOL) {
            snprintf(why, why_size, "tick %lld: direction cosine %d is %g", tick, i, m->c_bn[i]);
            return -1;
        }
    if (tick % LCAC_FRAME_TICKS != 0) {
        snprintf(why, why_size, "tick %lld is not a 30 Hz frame", tick);
        return -1;
    }
    return 0;
}

int lcac_fed_validate_state(const void *sample, char *why, size_t why_size)
{
    return lcac_fed_check_state(sample, why, why_size);
}

int lcac_fed_validate_weight(const void *sample, char *why, size_t why_size)
{
    const lcac_fom_WeightBalance *w = sample;
    if (lcac_fom_check(&lcac_fom_WeightBalance_desc, w, why, why_size) != 0)
        return -1;
    const double pos[] = {w->gross_weight_lbf, w->mass_slug, w->inertia_slugft2[0],
                          w->inertia_slugft2[1], w->inertia_slugft2[2]};
    for (size_t i = 0; i < sizeof pos / sizeof pos[0]; i++)
        if (!(isfinite(pos[i]) && pos[i] > 0.0)) {
            snprintf(why, why_size,
                     "tick %lld: weight %g lbf, mass %g slug or inertia (%g) not positive and "
                     "finite", (long long)w->tick, w->gross_weight_lbf, w->mass_slug, pos[i]);
            return -1;
        }
    if (!isfinite(w->ixz_slugft2) || !lcac_fed_all_finite(w->gc_offset_body_ft, 3)) {
        snprintf(why, why_size, "tick %lld: Ixz or the GC offset not finite", (long long)w->tick);
        return -1;
    }
    for (int i = 0; i < 3; i++)
        if (fabs(w->gc_offset_body_ft[i]) > LCAC_FED_MAX_GC_OFFSET_FT) {
            snprintf(why, why_size, "tick %lld: GC offset %g ft on axis %d, beyond %g ft",
                     (long long)w->tick, w->gc_offset_body_ft[i], i, LCAC_FED_MAX_GC_OFFSET_FT);
            return -1;
        }
    return 0;
}

int lcac_fed_validate_initial(const void *sample, char *why, size_t why_size)
{
    const lcac_fom_InitialConditions *ic = sample;
    if (lcac_fom_check(&lcac_fom_InitialConditions_desc, ic, why, why_size) != 0)
        return -1;
    if (lcac_fed_check_state(&ic->state, why, why_size) != 0)
        return -1;
    if (ic->state.tick != 0) {
        snprintf(why, why_size, "initial state at tick %lld, not 0", (long long)ic->state.tick);
        return -1;
    }
    for (int i = 0; i < 3; i++)
        if (!lcac_fed_pressure_ok(ic->p_cushion_psf[i])) {
            snprintf(why, why_size, "cushion pressure %d: %g lb/ft^2 outside %.0f..%.0f", i,
                     ic->p_cushion_psf[i], LCAC_FED_P_MIN_PSF, LCAC_FED_P_MAX_PSF);
            return -1;
        }
    if (!lcac_fed_pressure_ok(ic->p_bag_psf)) {
        snprintf(why, why_size, "bag pressure %g lb/ft^2 outside %.0f..%.0f", ic->p_bag_psf,
                 LCAC_FED_P_MIN_PSF, LCAC_FED_P_MAX_PSF);
        return -1;
    }
    if (!isfinite(ic->fan_speed_rpm) || ic->fan_speed_rpm < 0.0) {
        snprintf(why, why_size, "fan speed %g rpm out of range", ic->fan_speed_rpm);
        return -1;
    }
    return 0;
}

/* ---- endpoints ------------------------------------------------------------ */

dds_entity_t lcac_fed_open_writer(lcac_fed *f, const dds_topic_descriptor_t *desc,
                                  const char *topic, const char *profile, char *err,
                                  size_t err_size)
{
    const dds_entity_t t = lcac_fed_topic(f, desc, topic);
    const dds_entity_t w = t < 0 ? t : lcac_fed_writer(f, t, profile);
    if (w < 0)
        snprintf(err, err_size, "writer '%s' (profile %s): %s", topic, profile, dds_strretcode(w));
    return w;
}

int lcac_fed_wait_matched(lcac_fed *f, dds_entity_t writer, const char *topic, uint32_t n,
                          double timeout_s, char *err, size_t err_size)
{
    const double end = lcac_fed_monotonic_s() + timeout_s;
    const struct timespec pause = {0, 1000000}; /* 1 ms */
    dds_publication_matched_status_t st = {0};
    for (;;) {
        if (dds_get_publication_matched_status(writer, &st) == DDS_RETCODE_OK &&
            st.current_count >= n)
            return 0;
        if (lcac_fed_poll_peers(f, err, err_size) != 0)
            return -1;
        if (lcac_fed_should_stop(f)) {
            snprintf(err, err_size, "%s: stopped with %u of %u readers matched", topic,
                     (unsigned)st.current_count, (unsigned)n);
            return -1;
        }
        if (lcac_fed_monotonic_s() > end) {
            snprintf(err, err_size, "%s: %u of %u readers matched after %.1f s", topic,
                     (unsigned)st.current_count, (unsigned)n, timeout_s);
            return -1;
        }
        nanosleep(&pause, NULL);
    }
}
