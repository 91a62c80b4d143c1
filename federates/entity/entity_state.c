/*
 * entity_state.c - a craft state as an EntityState (entity_state.h).
 *
 * One rotation R (geocentric <- the terrain's NED, dis_geodesy.h) takes
 * every vector of the terrain's axes to the geocentric axes, as for the
 * DIS gateway (dis_entity.c, whose lcac_dis_kinematics gives the
 * geocentric position, velocity and attitude used here): the velocity is
 * R C_bn v_body, the attitude R C_bn.
 */
#include "entity_state.h"

#include <stdio.h>
#include <string.h>

#include "dis_entity.h"
#include "fed_clock.h"
#include "lcac/vec3.h"

/* The gateway's identity of the craft (its PDU's fields) into e. */
static void fill_identity(const lcac_dis_options *d, int craft_id, long long tick,
                          lcac_fom_EntityState *e)
{
    lcac_dis_entity_state pdu;
    lcac_dis_entity_identity(d, craft_id, tick, &pdu);
    e->craft_id = craft_id;
    e->tick = tick;
    e->time_s = (double)tick / LCAC_FED_TICKS_PER_S;
    e->site_id = pdu.site;
    e->application_id = pdu.application;
    e->entity_number = pdu.entity;
    e->force_id = pdu.force_id;
    e->entity_kind = pdu.type.kind;
    e->entity_domain = pdu.type.domain;
    e->entity_country = pdu.type.country;
    e->entity_category = pdu.type.category;
    e->entity_subcategory = pdu.type.subcategory;
    e->entity_specific = pdu.type.specific;
    e->entity_extra = pdu.type.extra;
    snprintf(e->marking, sizeof e->marking, "%s", pdu.marking);
    e->dead_reckoning_algorithm = LCAC_DIS_DRM_RVW;
}

/* The motion in the terrain's axes, SI: heading, pitch, roll against the
 * terrain's NED, the NED velocity and the body rates. */
static void fill_local(const lcac_craft_state *s, lcac_fom_EntityState *e)
{
    double roll_rad, pitch_rad, yaw_rad, v_ned_fps[3];
    lcac_state_euler(s, &roll_rad, &pitch_rad, &yaw_rad);
    e->orientation_ned_rad[0] = yaw_rad;
    e->orientation_ned_rad[1] = pitch_rad;
    e->orientation_ned_rad[2] = roll_rad;
    lcac_mat3_apply(v_ned_fps, s->c_bn, s->vel_body_fps);
    for (int i = 0; i < 3; i++) {
        e->velocity_ned_mps[i] = v_ned_fps[i] * LCAC_DIS_M_PER_FT;
        e->angular_velocity_body_rps[i] = s->rate_body_rps[i];
    }
}

/* The acceleration over the ticks since mem's velocity (0 without one). */
static void acceleration(const lcac_entity_memory *mem, long long tick,
                         const double velocity_mps[3], double accel_mps2[3])
{
    const double dt_s = (double)(tick - mem->tick) / LCAC_FED_TICKS_PER_S;
    for (int i = 0; i < 3; i++)
        accel_mps2[i] = mem->has_velocity && dt_s > 0.0
                            ? (velocity_mps[i] - mem->velocity_ecef_mps[i]) / dt_s
                            : 0.0;
}

int lcac_entity_fill(lcac_geodesy *g, const lcac_dis_options *d, int craft_id, long long tick,
                     const lcac_craft_state *s, int on_cushion, lcac_entity_memory *mem,
                     lcac_fom_EntityState *e)
{
    double location_m[3], velocity_mps[3], r_ecef_body[3][3], lat_deg, lon_deg, h_m;
    if (lcac_dis_kinematics(g, s, location_m, velocity_mps, r_ecef_body) != 0 ||
        lcac_geodesy_ned_to_geodetic(g, s->pos_ned_ft, &lat_deg, &lon_deg, &h_m) != 0)
        return -1;
    memset(e, 0, sizeof *e);
    fill_identity(d, craft_id, tick, e);
    fill_local(s, e);
    lcac_dis_euler_from_matrix((const double(*)[3])r_ecef_body, e->orientation_ecef_rad);
    acceleration(mem, tick, velocity_mps, e->acceleration_ecef_mps2);
    for (int i = 0; i < 3; i++) {
        e->position_ecef_m[i] = location_m[i];
        e->velocity_ecef_mps[i] = velocity_mps[i];
        mem->velocity_ecef_mps[i] = velocity_mps[i];
    }
    mem->tick = tick;
    mem->has_velocity = 1;
    e->latitude_deg = lat_deg;
    e->longitude_deg = lon_deg;
    e->height_m = h_m;
    e->on_cushion = on_cushion != 0;
    e->appearance = on_cushion ? (int32_t)LCAC_DIS_APPEARANCE_ON_CUSHION : 0;
    return 0;
}
