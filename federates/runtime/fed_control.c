/*
 * fed_control.c - the federation's control topic: commands queued in
 * serial order, requests in arrival order, each admitted from its owner
 * only and checked alike by every federate (fed.h).
 */
#include "fed_private.h"

#include <errno.h>
#include <inttypes.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fom_checks.h"

/* ---- control -------------------------------------------------------------- */

/* Insert c into the pending queue, sorted by serial, unless it was returned
 * already or is pending (a repeat, e.g. from durability). */
static void request_queue(lcac_fed *f, const lcac_fom_FederationControl *c)
{
    for (size_t i = 0; i < f->nseen_request && i < FED_CONTROL_QUEUE; i++)
        if (f->seen_request[i] == c->serial)
            return; /* a repeat (durability, a second take) */
    f->seen_request[f->nseen_request++ % FED_CONTROL_QUEUE] = c->serial;
    if (f->nrequest == FED_CONTROL_QUEUE) {
        lcac_fed_log_at(f, LCAC_LOG_WARNING,
                        "request queue full (%d): request serial %d dropped", FED_CONTROL_QUEUE,
                        (int)c->serial);
        return;
    }
    f->request[f->nrequest] = *c;
    f->request[f->nrequest].argument[sizeof c->argument - 1] = '\0';
    f->nrequest++;
}

/* A control sample is data like any other: it passes the same check the
 * recorder applies (lcac_fed_validate_control: the field ranges, a command
 * on the command grid, a request without a tick), or it is refused and
 * counted. */
static int control_ok(lcac_fed *f, const lcac_fom_FederationControl *c)
{
    char why[200];
    if (lcac_fed_validate_control(c, why, sizeof why) == 0)
        return 1;
    fed_control_refuse(f, c, why);
    return 0;
}

static void control_queue(lcac_fed *f, const lcac_fom_FederationControl *c)
{
    if (!control_ok(f, c))
        return;
    if (c->serial < 0 || c->tick < 0) {
        request_queue(f, c);
        return;
    }
    if (f->have_serial && c->serial <= f->last_serial)
        return;
    size_t at = 0;
    while (at < f->ncontrol && f->control[at].serial < c->serial)
        at++;
    if (at < f->ncontrol && f->control[at].serial == c->serial)
        return;
    if (c->command != lcac_fom_STOP && f->have_command_tick && c->tick < f->last_command_tick) {
        if (f->control_rejected++ < 10)
            lcac_fed_log_at(f, LCAC_LOG_WARNING,
                            "%s: sample refused: a command's tick %lld before the previous "
                            "command's %lld (serial %d)", LCAC_TOPIC_FEDERATION_CONTROL,
                            (long long)c->tick, f->last_command_tick, (int)c->serial);
        return;
    }
    if (f->ncontrol == FED_CONTROL_QUEUE) {
        lcac_fed_log_at(f, LCAC_LOG_WARNING,
                        "control queue full (%d): command serial %d dropped", FED_CONTROL_QUEUE,
                        (int)f->control[FED_CONTROL_QUEUE - 1].serial);
        f->ncontrol--;
        if (at > f->ncontrol)
            return;
    }
    memmove(&f->control[at + 1], &f->control[at], (f->ncontrol - at) * sizeof f->control[0]);
    f->control[at] = *c;
    f->control[at].argument[sizeof f->control[at].argument - 1] = '\0';
    f->ncontrol++;
    if (c->command != lcac_fom_STOP && (!f->have_command_tick || c->tick > f->last_command_tick)) {
        f->have_command_tick = 1;
        f->last_command_tick = c->tick;
    }
    if (c->command == lcac_fom_STOP)
        f->stop = 1;
}

/* Commands come from the instructor (the scenario federate, or a replay), requests
 * (serial < 0) from the instructor's console: anyone else's are refused
 * and counted, so every federate applies the same commands.  A sample
 * from a participant whose status has not come yet (a console writes its
 * request just after it joins) is held, as lcac_fed_participant_verdict
 * says, up to its grace. */
static enum lcac_fed_verdict control_verdict(lcac_fed *f, const lcac_fom_FederationControl *c,
                                             const dds_guid_t *who, int64_t since_ns,
                                             const char **why)
{
    const enum lcac_fed_verdict v = lcac_fed_participant_verdict(
        f, who, LCAC_TOPIC_FEDERATION_CONTROL, (double)(lcac_fed_monotonic_ns() - since_ns) / 1e9, why);
    if (v != LCAC_FED_ADMITTED)
        return v;
    const int self = lcac_fed_guid_equal(who, &f->self_guid);
    if (fed_writer_publishes(f, who, self, LCAC_TOPIC_FEDERATION_CONTROL,
                             c->serial < 0 ? "instructor-console" : "scenario"))
        return LCAC_FED_ADMITTED;
    /* a replay's exercise has no scenario federate: the replay is its
     * instructor (fed_roles.h) */
    if (c->serial > 0 &&
        fed_writer_publishes(f, who, self, LCAC_TOPIC_FEDERATION_CONTROL, LCAC_FED_ROLE_REPLAY))
        return LCAC_FED_ADMITTED;
    *why = c->serial < 0 ? "a request not from the instructor's console"
                         : "a command not from the instructor (scenario, or a replay)";
    return LCAC_FED_REFUSED;
}

void fed_control_refuse(lcac_fed *f, const lcac_fom_FederationControl *c, const char *why)
{
    if (f->control_rejected++ < 10)
        lcac_fed_log_at(f, LCAC_LOG_WARNING,
                        "%s: sample refused: %s (serial %d, command %d, tick %lld)",
                        LCAC_TOPIC_FEDERATION_CONTROL, why, (int)c->serial, (int)c->command,
                        (long long)c->tick);
}

/* Decide a sample from participant who: queued, refused, or held. */
static void control_take_one(lcac_fed *f, const lcac_fom_FederationControl *c,
                             const dds_guid_t *who, int64_t since_ns)
{
    const char *why = NULL;
    const enum lcac_fed_verdict v = control_verdict(f, c, who, since_ns, &why);
    if (v == LCAC_FED_ADMITTED)
        control_queue(f, c);
    else if (v == LCAC_FED_REFUSED)
        fed_control_refuse(f, c, why);
    else if (f->nheld == FED_CONTROL_QUEUE)
        fed_control_refuse(f, c, "from a participant not admitted to the exercise (too many held)");
    else
        f->held[f->nheld++] = (fed_held_control){*c, *who, since_ns};
}

/* The held samples again, now that more statuses may have come. */
static void control_take_held(lcac_fed *f)
{
    const size_t n = f->nheld;
    fed_held_control held[FED_CONTROL_QUEUE];
    memcpy(held, f->held, n * sizeof held[0]);
    f->nheld = 0;
    for (size_t i = 0; i < n; i++)
        control_take_one(f, &held[i].c, &held[i].who, held[i].since_ns);
}

static void take_control(lcac_fed *f)
{
    if (f->nheld > 0) {
        fed_take_status(f);
        control_take_held(f);
    }
    for (size_t i = 0; i < FED_TAKE_BATCH; i++)
        f->control_ptrs[i] = &f->control_buf[i];
    for (int round = 0; round < FED_TAKE_ROUNDS; round++) {
        dds_return_t n = dds_take(f->control_reader, f->control_ptrs, f->control_infos,
                                  FED_TAKE_BATCH, FED_TAKE_BATCH);
        if (n < 0) {
            lcac_fed_log_at(f, LCAC_LOG_ERROR, "dds_take (control): %s", dds_strretcode(n));
            return;
        }
        if (n > 0)
            fed_take_status(f); /* the writers' statuses, before their samples */
        for (dds_return_t i = 0; i < n; i++) {
            dds_guid_t who;
            if (!f->control_infos[i].valid_data)
                continue;
            if (lcac_fed_writer_participant(&f->writers, f->control_reader,
                                            f->control_infos[i].publication_handle, &who) != 0)
                fed_control_refuse(f, &f->control_buf[i], "its writer is not known to DDS");
            else
                control_take_one(f, &f->control_buf[i], &who, lcac_fed_monotonic_ns());
        }
        if (n < FED_TAKE_BATCH)
            return;
    }
}

int lcac_fed_next_control(lcac_fed *f, lcac_fom_FederationControl *cmd)
{
    if (!f)
        return 0;
    take_control(f);
    if (f->ncontrol == 0)
        return 0;
    if (cmd)
        *cmd = f->control[0];
    f->have_serial = 1;
    f->last_serial = f->control[0].serial;
    f->ncontrol--;
    memmove(&f->control[0], &f->control[1], f->ncontrol * sizeof f->control[0]);
    return 1;
}

int lcac_fed_next_request(lcac_fed *f, lcac_fom_FederationControl *req)
{
    if (!f)
        return 0;
    take_control(f);
    if (f->nrequest == 0)
        return 0;
    if (req)
        *req = f->request[0];
    f->nrequest--;
    memmove(&f->request[0], &f->request[1], f->nrequest * sizeof f->request[0]);
    return 1;
}

int lcac_fed_publish_control(lcac_fed *f, const lcac_fom_FederationControl *c, double ack_timeout_s,
                             char *err, size_t err_size)
{
    if (!f || !c) {
        lcac_fed_fail(err, err_size, "lcac_fed_publish_control: no federate or command");
        return -1;
    }
    if (lcac_fed_open_control_writer(f, err, err_size) < 0)
        return -1;
    dds_return_t rc = dds_write(f->control_writer, c);
    if (rc != DDS_RETCODE_OK) {
        lcac_fed_fail(err, err_size, "writing %s (command %d, serial %d): %s",
                 LCAC_TOPIC_FEDERATION_CONTROL, (int)c->command, (int)c->serial, dds_strretcode(rc));
        return -1;
    }
    if (ack_timeout_s > 0.0) {
        rc = dds_wait_for_acks(f->control_writer, (dds_duration_t)(ack_timeout_s * 1e9));
        if (rc != DDS_RETCODE_OK) {
            lcac_fed_fail(err, err_size, "%s (command %d, serial %d): not every reader acknowledged "
                     "within %.1f s: %s", LCAC_TOPIC_FEDERATION_CONTROL, (int)c->command,
                     (int)c->serial, ack_timeout_s, dds_strretcode(rc));
            return -1;
        }
    }
    return 0;
}

dds_entity_t lcac_fed_open_control_writer(lcac_fed *f, char *err, size_t err_size)
{
    if (f->control_writer <= 0) {
        f->control_writer = fed_create_endpoint(f, f->control_topic, "lcac::control", LCAC_QOS_WRITER,
                                            err, err_size);
        if (f->control_writer < 0)
            f->control_writer = 0;
    }
    return f->control_writer > 0 ? f->control_writer : -1;
}

dds_entity_t lcac_fed_control_writer(const lcac_fed *f)
{
    return f ? f->control_writer : 0;
}

void lcac_fed_drain_controls(lcac_fed *f)
{
    lcac_fom_FederationControl cmd;
    while (lcac_fed_next_control(f, &cmd))
        if (cmd.command != lcac_fom_STOP)
            lcac_fed_log(f, "control %d at tick %lld (serial %d) not handled yet", (int)cmd.command,
                         (long long)cmd.tick, (int)cmd.serial);
}

