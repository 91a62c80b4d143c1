/*
 * replay.c - the replay federate (replay.h).
 *
 * Data flow: the tape (every recorded sample, by tick) -> at each tick's
 * release (replay_pace.h), after the readers have caught up (a frame's
 * hold) and the requests are answered (replay_control.h) -> each sample
 * written on its topic's writer, unchanged.  The writers' timestamps are
 * the replay's own: a reader that orders by source timestamp must not
 * take a seek back for stale data.
 */
#include "replay.h"

#include <stdio.h>
#include <string.h>

#include "fed_fom.h"
#include "fed_run.h"
#include "rec_schema.h"
#include "replay_control.h"
#include "replay_pace.h"
#include "world.h" /* LCAC_FRAME_TICKS */

#define REPLAY_START_LEAD_S 0.5     /* real time: tick 0 this long after START, as the scenario's */
#define REPLAY_WAIT_NS 20000000     /* a wait for a tick's release sees requests this often */
#define REPLAY_ACK_S 5.0            /* the last samples acknowledged, at most */

typedef struct replay {
    const lcac_fed_options *o;
    const lcac_replay_options *ro;
    const replay_tape *tape;
    lcac_fed *f;
    dds_entity_t writers[T_COUNT];
    replay_control ctl;
    replay_pace pace;
    int given_up[LCAC_REPLAY_MAX_READERS]; /* a reader stuck for the timeout */
    long long samples, frames, last_tick;
    double started_s;
} replay;

static int open_writers(replay *r, char *err, size_t err_size)
{
    for (int i = 0; i < T_COUNT; i++) {
        if (!replay_tape_replays(i))
            continue;
        const lcac_fom_topic *t = rec_topics[i].fom;
        /* a profile holds both parts: the readers' name is the writers' */
        r->writers[i] = lcac_fed_open_writer(r->f, t->desc, t->name, t->reader_profile, err,
                                             err_size);
        if (r->writers[i] < 0)
            return -1;
    }
    return lcac_fed_open_control_writer(r->f, err, err_size) < 0 ? -1 : 0;
}

/* The readers waited for that read topic: the recorder reads every topic,
 * another reader (lcac-dis) the states. */
static uint32_t readers_of(const replay *r, int topic)
{
    uint32_t n = 0;
    for (size_t k = 0; k < r->ro->nreaders; k++)
        if (topic == T_STATE || strcmp(r->ro->readers[k], "recorder") == 0)
            n++;
    return n;
}

/* Every reader role READY, its readers matched with the writers (the frame
 * topics are volatile: a sample written before would be lost to it), and
 * its control reader with the control writer, so that it hears START. */
static int wait_readers(replay *r, char *err, size_t err_size)
{
    const double timeout_s = r->o->timeout_s;
    if (lcac_fed_wait_for_roles(r->f, r->ro->readers, r->ro->nreaders, timeout_s, err,
                                err_size) != 0)
        return -1;
    for (int i = 0; i < T_COUNT; i++)
        if (r->writers[i] > 0 &&
            lcac_fed_wait_matched(r->f, r->writers[i], rec_topics[i].fom->name, readers_of(r, i),
                                  timeout_s, err, err_size) != 0)
            return -1;
    return lcac_fed_wait_matched(r->f, lcac_fed_control_writer(r->f), LCAC_TOPIC_FEDERATION_CONTROL,
                                 (uint32_t)r->ro->nreaders + 1, timeout_s, err, err_size);
}

/* START, and the first tick's release with it. */
static int start(replay *r, char *err, size_t err_size)
{
    const int realtime = r->o->mode == LCAC_FED_REALTIME;
    const int64_t first_ns =
        lcac_fed_monotonic_ns() + (realtime ? (int64_t)(REPLAY_START_LEAD_S * 1e9) : 0);
    if (replay_control_issue(&r->ctl, lcac_fom_START, 0, REPLAY_START_LEAD_S, err, err_size) != 0)
        return -1;
    r->pace = (replay_pace){.speed = r->ro->speed};
    replay_pace_anchor(&r->pace, r->tape->n > 0 ? r->tape->s[0].tick : 0, first_ns);
    r->started_s = (double)first_ns / 1e9;
    lcac_fed_set_state(r->f, lcac_fom_RUNNING, 0);
    return 0;
}

/* Frame T waits until every reader role has taken T - the lag (replay.h);
 * one stuck for the timeout is logged and no longer waited for. */
static int hold_for_readers(replay *r, long long T, char *err, size_t err_size)
{
    for (size_t k = 0; k < r->ro->nreaders; k++) {
        long long at = -1;
        if (r->given_up[k])
            continue;
        const int rc = lcac_fed_wait_role_tick(r->f, r->ro->readers[k],
                                               T - LCAC_FED_RECORDER_LAG_TICKS, r->o->timeout_s,
                                               &at, err, err_size);
        if (rc < 0)
            return -1;
        if (rc == 1) {
            lcac_fed_log_at(r->f, LCAC_LOG_WARNING,
                            "a %s is still at tick %lld after %.0f s (tick %lld needs %lld): no "
                            "longer waited for", r->ro->readers[k], at, r->o->timeout_s, T,
                            T - LCAC_FED_RECORDER_LAG_TICKS);
            r->given_up[k] = 1;
        }
    }
    return 0;
}

/* Every sample of the tick at *i, written; *i past them. */
static int publish_tick(replay *r, size_t *i, char *err, size_t err_size)
{
    const replay_tape *t = r->tape;
    const long long tick = t->s[*i].tick;
    for (; *i < t->n && t->s[*i].tick == tick; (*i)++) {
        const replay_sample *s = &t->s[*i];
        const dds_return_t rc = dds_write(r->writers[s->topic], s->data);
        if (rc != DDS_RETCODE_OK)
            return lcac_fed_fail(err, err_size, "writing %s of tick %lld: %s",
                                 rec_topics[s->topic].fom->name, tick, dds_strretcode(rc));
        r->samples++;
    }
    r->last_tick = tick;
    if (tick % LCAC_FRAME_TICKS == 0) {
        r->frames++;
        lcac_fed_set_state(r->f, lcac_fom_RUNNING, tick);
        char ignored[256];
        (void)lcac_fed_poll_peers(r->f, ignored, sizeof ignored); /* joins, the heartbeat */
    }
    return 0;
}

/* The SEEK asked, from tick: *i at its first sample and the clock from
 * there.  A seek ahead leaves the readers' ticks behind for good (they
 * never see the ticks skipped), so they are no longer held for. */
static void seek(replay *r, size_t *i, long long tick)
{
    const long long to = r->ctl.seek_to;
    r->ctl.seek_to = -1;
    const size_t at = replay_tape_seek(r->tape, to);
    if (at == r->tape->n) {
        lcac_fed_log_at(r->f, LCAC_LOG_WARNING, "replay: SEEK to tick %lld ignored: the "
                        "recording ends at tick %lld", to, replay_tape_last_tick(r->tape));
        return;
    }
    *i = at;
    lcac_fed_log(r->f, "replay: SEEK at tick %lld: going on from tick %lld", tick,
                 r->tape->s[at].tick);
    if (r->tape->s[at].tick > tick)
        for (size_t k = 0; k < r->ro->nreaders; k++)
            r->given_up[k] = 1;
    replay_pace_anchor(&r->pace, r->tape->s[at].tick, lcac_fed_monotonic_ns());
}

/* The end of the tape: with --loop from its start again (1), else 0. */
static int loop_again(replay *r, size_t *i)
{
    if (!r->ro->loop)
        return 0;
    *i = 0;
    lcac_fed_log(r->f, "replay: the end of the recording: from tick %lld again (--loop)",
                 r->tape->s[0].tick);
    replay_pace_anchor(&r->pace, r->tape->s[0].tick, lcac_fed_monotonic_ns());
    return 1;
}

/* The ticks, one after another, to the end or a stop.  0, or -1. */
static int play(replay *r, char *err, size_t err_size)
{
    const replay_tape *t = r->tape;
    size_t i = 0;
    while (!lcac_fed_should_stop(r->f)) {
        if (i == t->n && !loop_again(r, &i))
            return 0;
        const long long tick = t->s[i].tick;
        if (replay_control_poll(&r->ctl, tick, err, err_size) != 0)
            return -1;
        if (r->ctl.stop_asked)
            return 0;
        if (r->ctl.seek_to >= 0) {
            seek(r, &i, tick);
            continue;
        }
        if (r->ctl.freeze_at >= 0 && tick >= r->ctl.freeze_at) {
            const long long frozen = r->ctl.freeze_at;
            int64_t resume_ns;
            const int rc = replay_control_hold(&r->ctl, frozen, &resume_ns, err, err_size);
            if (rc != 0)
                return rc < 0 ? -1 : 0;
            replay_pace_anchor(&r->pace, frozen, resume_ns);
            continue; /* a seek may have come while paused */
        }
        if (!replay_pace_wait(&r->pace, tick, REPLAY_WAIT_NS))
            continue;
        if ((tick % LCAC_FRAME_TICKS == 0 && hold_for_readers(r, tick, err, err_size) != 0) ||
            publish_tick(r, &i, err, err_size) != 0)
            return -1;
    }
    return 0;
}

/* The last samples acknowledged, the readers done with the last frame,
 * then STOP for every federate of the exercise. */
static int finish(replay *r, char *err, size_t err_size)
{
    const double ended_s = lcac_fed_monotonic_s();
    for (int i = 0; i < T_COUNT; i++)
        lcac_fed_wait_acked(r->f, r->writers[i], REPLAY_ACK_S);
    const long long last_frame = (r->tape->frames - 1) * LCAC_FRAME_TICKS;
    for (size_t k = 0; k < r->ro->nreaders && !r->ctl.stop_asked; k++) {
        long long at = -1;
        if (!r->given_up[k] &&
            lcac_fed_wait_role_tick(r->f, r->ro->readers[k], last_frame, r->o->timeout_s, &at,
                                    err, err_size) == 1)
            lcac_fed_log_at(r->f, LCAC_LOG_WARNING, "a %s is at tick %lld, not the last frame's "
                            "%lld, after %.0f s", r->ro->readers[k], at, last_frame,
                            r->o->timeout_s);
    }
    const double span_s = ended_s - r->started_s;
    lcac_fed_log(r->f, "replayed %lld samples, %lld frames to tick %lld in %.3f s (%.0f frames/s)",
                 r->samples, r->frames, r->last_tick, span_s,
                 span_s > 0.0 ? (double)r->frames / span_s : 0.0);
    return replay_control_issue(&r->ctl, lcac_fom_STOP, r->last_tick > 0 ? r->last_tick : 0, 0.0,
                                err, err_size);
}

int lcac_replay_run(const lcac_fed_options *o, const lcac_replay_options *ro,
                    const replay_tape *tape, char *err, size_t err_size)
{
    replay r;
    memset(&r, 0, sizeof r);
    r.o = o;
    r.ro = ro;
    r.tape = tape;
    r.last_tick = -1;
    r.f = lcac_fed_join(o, err, err_size);
    if (!r.f)
        return -1;
    replay_control_init(&r.ctl, r.f, o->timeout_s);
    int rc = open_writers(&r, err, err_size);
    if (rc == 0) {
        lcac_fed_set_state(r.f, lcac_fom_READY, 0);
        char pace[32];
        snprintf(pace, sizeof pace, ro->speed <= 0.0 ? "in lockstep" : "at %g x real time",
                 ro->speed);
        lcac_fed_log(r.f, "replaying %zu samples of %lld frames, craft %d .. %d, %s", tape->n,
                     tape->frames, tape->craft_first, tape->craft_first + tape->craft_count - 1,
                     pace);
        rc = wait_readers(&r, err, err_size);
    }
    if (rc == 0)
        rc = start(&r, err, err_size);
    if (rc == 0)
        rc = play(&r, err, err_size);
    if (rc == 0)
        rc = finish(&r, err, err_size);
    lcac_fed_resign(r.f);
    return rc;
}
