/*
 * entity_state.h - a craft state in the terrain's axes (feet, NED, body
 * axes X forward, Y starboard, Z down) as the object model's EntityState:
 * the RPR FOM's BaseEntity and PhysicalEntity attributes in SI units on
 * WGS84, for readers that know nothing of the federation's frames.
 *
 * The identity (site, application, entity number, force, entity type,
 * marking) is the DIS gateway's (dis_entity.h, dis_options.h), so a craft
 * is the same entity on DIS and on DDS.  The geodesy is the gateway's too
 * (dis_geodesy.h: the terrain's north, east, down the tangent plane at the
 * scenario's origin, converted with PROJ).  No DDS here: the federate is
 * entity.c.
 */
#ifndef LCAC_ENTITY_STATE_H
#define LCAC_ENTITY_STATE_H

#include "dis_entity.h"
#include "dis_geodesy.h"
#include "dis_options.h"
#include "lcac.h"
#include "lcac/state.h"

/* The appearance word and the on-cushion rule are the DIS gateway's
 * (dis_pdu.h: LCAC_DIS_APPEARANCE_ON_CUSHION, lcac_dis_on_cushion), so
 * the entity view and the PDUs say the same. */

/* The per-craft memory between frames: the last frame's geocentric
 * velocity and its tick, for the linear acceleration. */
typedef struct lcac_entity_memory {
    double velocity_ecef_mps[3];
    long long tick;
    int has_velocity; /* 0: the run's first frame, or after a RESET */
} lcac_entity_memory;


/*
 * e: craft craft_id's EntityState at tick, from its state s and whether it
 * is on cushion: the identity from d (the DIS gateway's options), the
 * position, orientation and velocity through g, the acceleration from the
 * velocity in mem (the difference over the ticks between them; 0 when mem
 * holds none), mem then updated to this frame.  0, or -1 when PROJ cannot
 * place the craft (e and mem then unchanged).  No allocation.
 */
int lcac_entity_fill(lcac_geodesy *g, const lcac_dis_options *d, int craft_id, long long tick,
                     const lcac_craft_state *s, int on_cushion, lcac_entity_memory *mem,
                     lcac_fom_EntityState *e);

#endif
