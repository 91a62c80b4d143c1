/*
 * fed_rejoin.h - a federate killed mid-run and started again with --rejoin
 * finds its place in logical time and catches up (federates/README.md,
 * "Rejoin").
 *
 * In lockstep a dead federate stalls the federation: every reader of its
 * outputs waits (fed_input.h's stall reports name it) and reports its loss
 * of liveliness (fed.c).  The restarted federate:
 *
 *   START      is not waited for as a handshake: the control topic is
 *              transient local with a keep-all history, so START and every
 *              later command reach the new reader from the instructor's
 *              writer at once.  Commands of ticks already passed are
 *              replayed for their effect on the run's course only (a RESET
 *              or RESTORE moves the origin and the end; a FREEZE, RUN or
 *              SAVE of the past did its work in the previous incarnation).
 *   its place  from the status topic (transient local, keep last 1: each
 *              live peer's last status reaches the new reader).  A reader
 *              of this federate's outputs whose status tick is K (its last
 *              frame done) next needs a known tick of this federate's
 *              output (a function of K given per reader role); the rejoin
 *              tick S is the smallest of these.  Needs only grow,
 *              so a status read late gives an S too small, never too large:
 *              the outputs of S and after that a reader holds already are
 *              published again, bit for bit the same, and a reader files a
 *              repeat in the slot of its tick (no harm, and the recorder's
 *              CSV keeps one sample a tick).  In the stall the statuses are
 *              at rest, so S is normally exactly the first frame the
 *              previous incarnation did not deliver.
 *              The previous incarnation's own status does not help: a
 *              transient-local sample lives in its writer, which died with
 *              the process (Cyclone disposes the instance of a writer whose
 *              lease expired), so the new reader never sees it.
 *   its inputs from the writers' transient-local histories (the periodic
 *              topics keep the last 64 frames per craft, far more than the
 *              two frames a stalled lockstep federation runs ahead), and
 *              the static data (weight, initial conditions) from theirs.
 *
 * Which federates can: media, whose frame is a pure function of state(T)
 * and the terrain, and whose one piece of memory (the collision volumes
 * reached at the previous frame, for the change events) is rebuilt by
 * stepping state(S - 5) again; visual, whose memory (the 15 points and when
 * each was measured) is what its last three frames measured, each point
 * refreshed every third frame: rebuilt by running the frames S - 9, S - 6
 * and S - 3 again from their states (from the run's fresh start when that
 * is nearer).  The others are refused at the command line (fed_options.c)
 * with what they would lose.  Real time is
 * refused too: the others do not wait there, so the frames missed while
 * the federate was dead were replaced by older samples and no rejoin could
 * make the run the undisturbed one.
 */
#ifndef LCAC_FED_REJOIN_H
#define LCAC_FED_REJOIN_H

#include <stddef.h>

#include "fed.h"
#include "fed_run.h"

/* A reader of this federate's outputs, by role, and the tick of this
 * federate's output it needs next once it has done frame `done` (the tick
 * of its status; FROZEN's tick less a frame).  overland reads media(T - 5)
 * for its frame T: after frame K it needs media(K); the recorder's status
 * is the last frame whose CSV row it holds: it needs media(K + 5). */
typedef struct lcac_fed_rejoin_reader {
    const char *role;
    long long (*next_need)(long long done);
} lcac_fed_rejoin_reader;

/* Where the restarted federate is: tick, the first tick it computes (on its
 * own grid, at or after the run's origin); fresh, the tick of the last
 * RESET or RESTORE before it (0 when none), where the run's memory began
 * afresh, and fresh_is_restore 1 when that was a RESTORE (the memory then
 * came from a save). */
typedef struct lcac_fed_rejoin_place {
    long long tick;
    long long fresh;
    int fresh_is_restore;
} lcac_fed_rejoin_place;

/* How long the restarted federate takes controls after START before it
 * trusts that it holds the commands of the past (the burst of the control
 * writer's history arrives together; no DDS call of Cyclone 0.10 says when
 * a transient-local history is complete). */
#define LCAC_FED_REJOIN_SETTLE_S 0.5

/*
 * In place of lcac_fed_run_start for a federate started with --rejoin:
 * takes START and the commands of the past from the control topic's
 * history, waits (at most timeout_s) until a live peer of every role in
 * readers[0..n) is seen READY, RUNNING or FROZEN, and fills *place (commands
 * of earlier ticks applied to r's origin and end).
 * 0, or -1 with a message (no START, a reader role not seen, a stop).
 */
int lcac_fed_rejoin_start(lcac_fed_run *r, lcac_fed *f, long long run_ticks,
                          const lcac_fed_rejoin_reader *readers, size_t n, double timeout_s,
                          lcac_fed_rejoin_place *place, char *err, size_t err_size);

#endif
