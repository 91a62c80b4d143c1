/*
 * fed_roles.h - the federation's roles: the eight federates of a run
 * (federates/README.md), named once for the runtime, the launchers and a
 * deploy manifest's checks.  Plain C with no DDS, so that a program that
 * only reads a manifest links it alone (lcac_fed_roles).
 */
#ifndef LCAC_FED_ROLES_H
#define LCAC_FED_ROLES_H

#define LCAC_FED_N_ROLES 8

/* In the federation's start order: scenario, weight, visual, media,
 * propulsion, overland, motion, recorder. */
extern const char *const lcac_fed_roles[LCAC_FED_N_ROLES];

/* The replay (lcac-replay, federates/replay/): no federate of a run but
 * one that stands in for all of them in an exercise of its own, so it may
 * publish the recorded samples of every topic and give the instructor's
 * commands (fed_admit.c, fed_control.c). */
#define LCAC_FED_ROLE_REPLAY "replay"

/* The index of role in lcac_fed_roles, or -1 when it is none of them. */
int lcac_fed_role_index(const char *role);

#endif
