/*
 * fed_fom.h - the object model's samples and the craft's C structs, one
 * place for every federate: the conversions between lcac_fom_CraftState /
 * lcac_fom_WeightBalance and core's lcac_craft_state / lcac_mass_props,
 * the range checks a federate's inputs pass before fed_input files them
 * (lcac_fed_validate_fn), and the endpoint helpers each federate used to
 * copy (a writer opened with its message, waiting for matched readers).
 *
 * The conversions copy every number as it is (c_bn included, row-major,
 * never recomputed from the quaternion), so a state read back is the very
 * state lcac-sim holds: the lockstep federation stays equal to lcac-sim
 * bit for bit.  The checks are the strictest any federate used: one state
 * or weight that one federate refuses, every federate refuses.
 */
#ifndef LCAC_FED_FOM_HELPERS_H
#define LCAC_FED_FOM_HELPERS_H

#include <stddef.h>
#include <stdint.h>

#include <dds/dds.h>

#include "fed.h"
#include "lcac.h"
#include "lcac/state.h"

/* Ambient pressure of the standard atmosphere, lb/ft^2, rounded down: the
 * range check of every gauge pressure an input carries is
 * -0.9 .. 20 of these. */
#define LCAC_FED_P_ATM_PSF 2116.2
#define LCAC_FED_P_MIN_PSF (-0.9 * LCAC_FED_P_ATM_PSF)
#define LCAC_FED_P_MAX_PSF (20.0 * LCAC_FED_P_ATM_PSF)

/* A state's quaternion is accepted when | |q|^2 - 1 | <= this. */
#define LCAC_FED_QUAT_NORM2_TOL 1e-6
/* A direction cosine is accepted within [-1 - this, 1 + this]. */
#define LCAC_FED_DCM_TOL 1e-9
/* The GC of a WeightBalance is accepted within this of the CG, per axis, ft. */
#define LCAC_FED_MAX_GC_OFFSET_FT 50.0

/* ---- conversions ---------------------------------------------------------- */

/* 1 when every x[0..n) is finite, else 0 (1 for n = 0). */
int lcac_fed_all_finite(const double *x, size_t n);

/* 1 when p_psf is a finite gauge pressure within
 * [LCAC_FED_P_MIN_PSF, LCAC_FED_P_MAX_PSF], else 0. */
int lcac_fed_pressure_ok(double p_psf);

/* The craft state a CraftState sample carries: position, quaternion,
 * velocities and c_bn copied as they are (c_bn row-major).  The sample's
 * craft_id and tick are not part of lcac_craft_state. */
void lcac_fed_state_from_fom(const lcac_fom_CraftState *m, lcac_craft_state *s);

/* The CraftState sample of state s for craft craft_id at tick: zeroed,
 * then every number copied as it is (the inverse of
 * lcac_fed_state_from_fom). */
void lcac_fed_state_to_fom(const lcac_craft_state *s, int craft_id, long long tick,
                           lcac_fom_CraftState *m);

/* The mass properties a WeightBalance sample carries (weight lbf, mass
 * slug, inertia slug ft^2, the GC offset ft), copied as they are. */
void lcac_fed_mass_from_fom(const lcac_fom_WeightBalance *w, lcac_mass_props *m);

/* The WeightBalance sample of mass properties m for craft craft_id at tick:
 * zeroed, then every number copied (the inverse of lcac_fed_mass_from_fom). */
void lcac_fed_mass_to_fom(const lcac_mass_props *m, int craft_id, long long tick,
                          lcac_fom_WeightBalance *w);

/* ---- range checks (lcac_fed_validate_fn and their parts) ------------------ */

/*
 * A CraftState: every number finite, the quaternion of unit norm
 * (| |q|^2 - 1 | <= LCAC_FED_QUAT_NORM2_TOL), every direction cosine within
 * 1 + LCAC_FED_DCM_TOL of 0, the tick a frame tick (a multiple of
 * LCAC_FRAME_TICKS).  0, or -1 with the first failure (and the sample's
 * tick) in why.
 */
int lcac_fed_check_state(const lcac_fom_CraftState *m, char *why, size_t why_size);

/* lcac_fed_check_state as an lcac_fed_validate_fn (sample: a CraftState). */
int lcac_fed_validate_state(const void *sample, char *why, size_t why_size);

/*
 * A WeightBalance (sample): weight, mass and the three inertias finite and
 * positive, Ixz and the GC offset finite, the GC within
 * LCAC_FED_MAX_GC_OFFSET_FT of the CG on each axis.  0, or -1 with the
 * numbers that failed in why.
 */
int lcac_fed_validate_weight(const void *sample, char *why, size_t why_size);

/*
 * An InitialConditions (sample): its state passes lcac_fed_check_state at
 * tick 0, the three cushion pressures and the bag pressure pass
 * lcac_fed_pressure_ok, the fan speed is finite and not negative.  0, or
 * -1 with the failure in why.
 */
int lcac_fed_validate_initial(const void *sample, char *why, size_t why_size);

/* ---- endpoints ------------------------------------------------------------ */

/*
 * The topic (desc, name topic) and a writer on it with the QoS profile
 * named (lcac_fed_topic, lcac_fed_writer).  The writer, or a negative DDS
 * return code with "writer 'TOPIC' (profile PROFILE): REASON" in err.
 */
dds_entity_t lcac_fed_open_writer(lcac_fed *f, const dds_topic_descriptor_t *desc,
                                  const char *topic, const char *profile, char *err,
                                  size_t err_size);

/* The recorder reads every frame topic besides the steps that need it: a
 * writer counts it among the readers it waits for before its first sample
 * (the frame topics are volatile, and a frame the recorder misses holds
 * the run at the recorder's lag gate, fed_run.h). */
#define LCAC_FED_RECORDER_READERS 1

/*
 * A volatile topic's sample written before its reader is matched never
 * reaches it: wait until writer has at least n matched readers, polling the
 * peers meanwhile (their heartbeat and admission), at most timeout_s.  0;
 * or -1 with a message in err: the topic and how many readers matched, or
 * the stop when the federate is asked to stop first.
 */

int lcac_fed_wait_matched(lcac_fed *f, dds_entity_t writer, const char *topic, uint32_t n,
                          double timeout_s, char *err, size_t err_size);

#endif
