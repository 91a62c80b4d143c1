/*
 * dis_federate.c - the DIS gateway federate (dis_federate.h): a frame
 * federate on the runtime's frame loop (fed_frames.h).  Its inputs are
 * CraftState and OverlandForces (whether the craft is on its cushion, the
 * appearance's bit); per craft and frame it turns the state into
 * geocentric quantities (dis_entity.h), asks the dead reckoning whether a
 * PDU is due (dis_reckon.h; a change of appearance is due at once) and
 * sends it (dis_pdu.h, dis_udp.h).
 */
#include "dis_federate.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fed_world.h"
#include "dis_entity.h"
#include "dis_reckon.h"
#include "dis_udp.h"
#include "fed_fom.h"
#include "fed_frames.h"
#include "fed_input.h"
#include "fed_run.h"
#include "world.h"

typedef struct dis_craft {
    lcac_dis_entity_state sent; /* the last PDU sent */
    long long sent_tick;        /* its tick */
    int has_sent;
    double velocity_mps[3];     /* the last frame's, for the acceleration */
    int has_velocity;
} dis_craft;

typedef struct dis_fed {
    const lcac_fed_options *o;
    const lcac_dis_options *d;
    lcac_fed *f;
    lcac_world world;
    lcac_geodesy *geo;
    lcac_fed_input state, forces;
    int have_state, have_forces;
    lcac_fed_run run;
    dis_craft *crafts;
    int ncraft;
    lcac_dis_udp udp;
    long long pdus, frames_seen, frames_reported;
} dis_fed;

#define DIS_STATUS_FRAMES 8

static int send_pdu(dis_fed *g, const lcac_dis_entity_state *e, long long T, char *err,
                    size_t err_size)
{
    uint8_t pdu[LCAC_DIS_ESPDU_BYTES];
    if (lcac_dis_udp_send(&g->udp, pdu, lcac_dis_espdu_encode(e, pdu)) != 0) {
        snprintf(err, err_size, "tick %lld: sending to %s:%s failed", T, g->d->host, g->d->port);
        return -1;
    }
    g->pdus++;
    return 0;
}

/* Craft k's frame T: its state, its PDU when one is due. */
static int dis_craft_frame(void *ctx, int k, long long T, double budget_end_s, char *err,
                           size_t err_size)
{
    dis_fed *g = ctx;
    dis_craft *c = &g->crafts[k];
    const lcac_fom_CraftState *m = lcac_fed_input_frame_k(&g->state, k, T, g->o->mode,
                                                          budget_end_s, g->o->timeout_s, err,
                                                          err_size);
    const lcac_fom_OverlandForces *fo =
        m ? lcac_fed_input_frame_k(&g->forces, k, T, g->o->mode, budget_end_s, g->o->timeout_s,
                                   err, err_size)
          : NULL;
    if (!fo)
        return -1;
    const uint32_t appearance = lcac_dis_on_cushion(fo->hull_fz_lbf, fo->cushion_fz_lbf)
                                    ? LCAC_DIS_APPEARANCE_ON_CUSHION
                                    : 0;
    lcac_craft_state s;
    lcac_fed_state_from_fom(m, &s);
    double location_m[3], velocity_mps[3], r_ecef_body[3][3], accel_mps2[3] = {0, 0, 0};
    if (lcac_dis_kinematics(g->geo, &s, location_m, velocity_mps, r_ecef_body) != 0) {
        snprintf(err, err_size, "tick %lld: PROJ could not place the craft", T);
        return -1;
    }
    const double dt_s = (double)LCAC_FRAME_TICKS / LCAC_FED_TICKS_PER_S;
    for (int i = 0; c->has_velocity && i < 3; i++)
        accel_mps2[i] = (velocity_mps[i] - c->velocity_mps[i]) / dt_s;
    memcpy(c->velocity_mps, velocity_mps, sizeof c->velocity_mps);
    c->has_velocity = 1;
    g->frames_seen++;
    /* the time since the last PDU from whole ticks: the heartbeat falls on its frame */
    const double since_s = (double)(T - c->sent_tick) / LCAC_FED_TICKS_PER_S;
    if (c->has_sent && !g->d->every_frame && appearance == c->sent.appearance &&
        !lcac_dis_due(&c->sent, since_s, location_m, (const double(*)[3])r_ecef_body))
        return 0;
    lcac_dis_entity_identity(g->d, g->o->craft_id + k, T, &c->sent);
    lcac_dis_entity_motion(&s, location_m, velocity_mps, (const double(*)[3])r_ecef_body,
                           accel_mps2, &c->sent);
    c->sent.appearance = appearance;
    c->sent_tick = T;
    c->has_sent = 1;
    return send_pdu(g, &c->sent, T, err, err_size);
}

/* RESET: the craft start again, so every one sends at once. */
static void dis_reset(void *ctx, long long T)
{
    dis_fed *g = ctx;
    (void)T;
    memset(g->crafts, 0, (size_t)g->ncraft * sizeof *g->crafts);
}

/* Every frame's counters; every DIS_STATUS_FRAMES frames the status too,
 * for a lockstep scenario that holds the run for a lagging reader
 * (scenario.c). */
static void dis_report(void *ctx, int last)
{
    dis_fed *g = ctx;
    if (++g->frames_reported % DIS_STATUS_FRAMES == 0)
        lcac_fed_flush_status(g->f);
    lcac_fed_input *in[2] = {&g->state, &g->forces};
    lcac_fed_inputs_report(g->f, in, 2, last);
    if (last)
        lcac_fed_log(g->f, "sent %lld Entity State PDUs for %lld craft frames to %s:%s", g->pdus,
                     g->frames_seen, g->d->host, g->d->port);
}

static int dis_open(dis_fed *g, char *err, size_t err_size)
{
    const lcac_scenario *sc = &g->world.scenario;
    const lcac_dis_origin origin = {sc->origin_lat_deg, sc->origin_lon_deg, sc->origin_alt_m};
    g->geo = lcac_geodesy_new(&origin, err, err_size);
    g->ncraft = g->o->craft_count > 0 ? g->o->craft_count : 1;
    g->crafts = calloc((size_t)g->ncraft, sizeof *g->crafts);
    if (!g->geo || !g->crafts ||
        lcac_dis_udp_open(&g->udp, g->d->host, g->d->port, err, err_size) != 0)
        return -1;
    g->f = lcac_fed_join(g->o, err, err_size);
    if (!g->f || lcac_fed_input_open(&g->state, g->f, &lcac_fom_CraftState_desc,
                                     g->o->craft_id, err, err_size) != 0)
        return -1;
    g->have_state = 1;
    if (lcac_fed_input_open(&g->forces, g->f, &lcac_fom_OverlandForces_desc, g->o->craft_id, err,
                            err_size) != 0)
        return -1;
    g->have_forces = 1;
    lcac_fed_set_state(g->f, lcac_fom_READY, 0);
    return lcac_fed_wait_all_joined(g->f, g->o->timeout_s, err, err_size) != 0 ||
                   lcac_fed_run_start(&g->run, g->f, g->world.frames * LCAC_FRAME_TICKS,
                                      g->o->timeout_s, err, err_size) != 0
               ? -1
               : 0;
}

static void dis_close(dis_fed *g)
{
    if (g->have_state)
        lcac_fed_input_destroy(&g->state);
    if (g->have_forces)
        lcac_fed_input_destroy(&g->forces);
    if (g->f)
        lcac_fed_resign(g->f);
    lcac_dis_udp_close(&g->udp);
    lcac_geodesy_free(g->geo);
    free(g->crafts);
    lcac_world_destroy(&g->world);
}

int lcac_dis_federate(const lcac_fed_options *o, const lcac_dis_options *d, char *err,
                      size_t err_size)
{
    dis_fed g = {.o = o, .d = d, .udp = {.sock = -1}};
    int rc = lcac_fed_world_load(&g.world, o, err, err_size) != 0 ||
                     dis_open(&g, err, err_size) != 0
                 ? -1
                 : 0;
    if (rc == 0) {
        lcac_fed_set_state(g.f, lcac_fom_RUNNING, 0);
        const lcac_fed_frames frames = {
            .fed = g.f, .run = &g.run, .first = 0, .period_ticks = LCAC_FRAME_TICKS,
            .budget = LCAC_FED_BUDGET_DIS, .ncraft = g.ncraft, .ctx = &g,
            .reset = dis_reset, .craft = dis_craft_frame, .report = dis_report};
        rc = lcac_fed_frames_run(&frames, err, err_size);
    }
    dis_close(&g);
    return rc;
}
