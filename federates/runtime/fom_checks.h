/*
 * fom_checks.h - what a reader checks in a sample of each type: the range
 * table first (lcac_fom_check, fom_ranges.h), then the rules that tie
 * fields together or are stricter than any range, each the strictest one
 * a federate used.  One lcac_fed_validate_fn per type, shared by the
 * federates' inputs and by the recorder, so that a sample one refuses no
 * other takes.  The CraftState, WeightBalance and InitialConditions checks
 * are fed_fom.h's (lcac_fed_validate_state, _weight, _initial).
 */
#ifndef LCAC_FOM_CHECKS_H
#define LCAC_FOM_CHECKS_H

#include <stddef.h>

#include <dds/dds.h>

/* 0 when the sample may be used; else -1 and a reason in why. */
typedef int (*lcac_fed_validate_fn)(const void *sample, char *why, size_t why_size);

/* TerrainPoints: the ranges, and no point measured after the sample's tick. */
int lcac_fed_validate_points(const void *sample, char *why, size_t why_size);

/* TerrainMedia: the ranges, every feature's radius strictly between 0 and
 * LCAC_FEATURE_MAX_RADIUS_FT, and features_total >= the sequence's length. */
int lcac_fed_validate_media(const void *sample, char *why, size_t why_size);

/* FanFlow, BagPressure, PropulsionForces, OverlandForces, CollisionEvent:
 * the ranges say it all (flow >= 0, slope <= 0, overland's status <= 0). */
int lcac_fed_validate_fan(const void *sample, char *why, size_t why_size);
int lcac_fed_validate_bag(const void *sample, char *why, size_t why_size);
int lcac_fed_validate_thrust(const void *sample, char *why, size_t why_size);
int lcac_fed_validate_overland(const void *sample, char *why, size_t why_size);
int lcac_fed_validate_collision(const void *sample, char *why, size_t why_size);

/* PilotControls: the ranges, and the rudder within the model's
 * +-LCAC_RUDDER_MAX_DEG (the table allows +-90). */
int lcac_fed_validate_controls(const void *sample, char *why, size_t why_size);

/* FederateStatus: the ranges and lcac_fed_status_check (names not empty). */
int lcac_fed_validate_status(const void *sample, char *why, size_t why_size);

/* FederationControl: the ranges, and a serial that is a command (> 0) or
 * a request (< 0), never 0. */
int lcac_fed_validate_control(const void *sample, char *why, size_t why_size);

/* EntityState: the ranges say it all (it is no federate's input; the
 * recorder checks it). */
int lcac_fed_validate_entity(const void *sample, char *why, size_t why_size);

/* The check of a type (any of the object model's topic types), or NULL
 * for a type that is no topic's. */
lcac_fed_validate_fn lcac_fed_validator(const dds_topic_descriptor_t *desc);

#endif
