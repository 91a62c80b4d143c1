/*
 * lcac-replay - a recording republished on DDS in an exercise of its own
 * (replay.h), and with --out recorded again by a recorder on a thread of
 * this process (replay_out.h).  Its own options are taken out of argv
 * here; the rest are the federate runtime's common options.
 *
 *   lcac-replay --recording FILE [--out DIR] [--pace realtime|lockstep|N] [--loop]
 *               [--wait-for ROLES] [common options]
 */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fed_admit.h"
#include "fed_args.h"
#include "lcac/exit_codes.h"
#include "replay.h"
#include "replay_out.h"
#include "replay_pace.h"
#include "replay_tape.h"

static const char extra_usage[] =
    "Replay options:\n"
    "  --recording FILE        the recording to replay (lcac-recorder's recording.sqlite);\n"
    "                          refused when damaged, not a recording, or of another\n"
    "                          object model (idl/lcac.idl)\n"
    "  --out DIR               record the replay too: a recorder in this process writes\n"
    "                          DIR/recording.sqlite and DIR/trajectory.csv\n"
    "  --pace P                realtime (the default: a frame every 1/30 s), N (N times\n"
    "                          real time, 0 < N <= 1000) or lockstep (as fast as the\n"
    "                          readers take it); --mode follows it: realtime for\n"
    "                          realtime, else lockstep\n"
    "  --loop                  from the start again after the end, until a stop request\n"
    "  --wait-for ROLES        roles to wait for before START and to hold frames for,\n"
    "                          comma separated (e.g. dis; recorder with --out)\n"
    "Requests (lcac-instructor, or any instructor's console of the exercise): freeze\n"
    "pauses, run resumes, SEEK TICK goes on from that tick, stop ends the replay.\n"
    "--scenario and --craft are not used: the recording gives its frames and craft.\n";

typedef struct replay_args {
    const char *recording, *out, *pace, *wait_for;
    int loop;
} replay_args;

/* The replay's own options out of argv: 0, or LCAC_EXIT_USAGE (reported). */
static int take_args(int *argc, char **argv, replay_args *a)
{
    static const char *const names[] = {"--recording", "--out", "--pace", "--wait-for"};
    const char **values[] = {&a->recording, &a->out, &a->pace, &a->wait_for};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (lcac_fed_take_option(argc, argv, names[i], values[i]) < 0)
            return lcac_usage_error(argv[0], "option '%s' needs a value", names[i]);
    a->loop = lcac_fed_take_flag(argc, argv, "--loop");
    return 0;
}

/* --wait-for's roles (and the recorder with --out) into ro: 0, or
 * LCAC_EXIT_USAGE (reported). */
static int take_readers(const char *argv0, const replay_args *a, lcac_replay_options *ro)
{
    static char roles[512];
    snprintf(roles, sizeof roles, "%s%s%s", a->wait_for ? a->wait_for : "",
             a->wait_for && a->out ? "," : "", a->out ? "recorder" : "");
    for (char *save = NULL, *role = strtok_r(roles, ",", &save); role;
         role = strtok_r(NULL, ",", &save)) {
        if (!lcac_fed_admit_role_known(role))
            return lcac_usage_error(argv0, "--wait-for: '%s' is no role of the federation", role);
        int seen = 0;
        for (size_t k = 0; k < ro->nreaders; k++)
            seen |= strcmp(ro->readers[k], role) == 0;
        if (seen)
            continue;
        if (ro->nreaders == LCAC_REPLAY_MAX_READERS)
            return lcac_usage_error(argv0, "--wait-for: at most %d roles",
                                    LCAC_REPLAY_MAX_READERS);
        ro->readers[ro->nreaders++] = role;
    }
    return 0;
}

/* The replay and, with --out, its recorder: the exit status. */
static int run(const lcac_fed_options *o, const lcac_replay_options *ro, const replay_tape *tape,
               const char *out_dir)
{
    char err[512];
    replay_out out;
    if (out_dir && replay_out_start(&out, o, tape, out_dir, err, sizeof err) != 0) {
        lcac_fed_log_options(o, LCAC_LOG_ERROR, "%s", err);
        return LCAC_EXIT_FAILED;
    }
    int rc = LCAC_EXIT_OK;
    if (lcac_replay_run(o, ro, tape, err, sizeof err) != 0) {
        lcac_fed_log_options(o, LCAC_LOG_ERROR, "%s", err);
        rc = LCAC_EXIT_FAILED;
        if (out_dir) /* its recorder waits for nothing more: the stop every federate heeds */
            raise(SIGTERM);
    }
    if (out_dir && replay_out_join(&out) != 0) {
        lcac_fed_log_options(&out.o, LCAC_LOG_ERROR, "%s", out.err);
        rc = LCAC_EXIT_FAILED;
    }
    return rc;
}

int main(int argc, char **argv)
{
    replay_args a = {0};
    if (take_args(&argc, argv, &a) != 0)
        return LCAC_EXIT_USAGE;
    lcac_fed_options o;
    const int args = lcac_fed_parse_args(argc, argv, LCAC_FED_ROLE_REPLAY, extra_usage, &o);
    if (args != 0)
        return args > 0 ? LCAC_EXIT_OK : LCAC_EXIT_USAGE;
    lcac_replay_options ro = {.loop = a.loop};
    if (!a.recording)
        return lcac_usage_error(argv[0], "--recording FILE is required");
    if (replay_pace_parse(a.pace ? a.pace : "realtime", &ro.speed) != 0)
        return lcac_usage_error(argv[0], "--pace: realtime, lockstep or a speed in (0, 1000], "
                                         "got '%s'", a.pace);
    if (take_readers(argv[0], &a, &ro) != 0)
        return LCAC_EXIT_USAGE;
    o.mode = ro.speed == 1.0 ? LCAC_FED_REALTIME : LCAC_FED_LOCKSTEP;
    replay_tape tape;
    char err[768];
    if (replay_tape_load(&tape, a.recording, err, sizeof err) != 0) {
        lcac_fed_log_options(&o, LCAC_LOG_ERROR, "%s", err);
        return LCAC_EXIT_INPUT;
    }
    lcac_fed_install_signals();
    const int rc = run(&o, &ro, &tape, a.out);
    replay_tape_free(&tape);
    return rc;
}
