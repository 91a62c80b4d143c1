/*
 * replay_request - a request to a replay (lcac-replay) as an instructor's
 * console sends it: FederationControl with serial < 0 and tick -1, from a
 * participant of role instructor-console, acknowledged by the replay's
 * control reader.  lcac-instructor waits for the scenario federate, which a
 * replay's exercise does not have, and has no seek; this tests the replay.
 *
 *   replay_request DOMAIN EXERCISE freeze|run|stop|seek [TICK]
 *
 * Exit 0 when a reader besides its own acknowledged the request, 1 else.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fed.h"
#include "fed_fom.h"
#include "fom.h"

static int command_of(const char *word)
{
    static const struct { const char *name; lcac_fom_ControlCommand c; } known[] = {
        {"freeze", lcac_fom_FREEZE}, {"run", lcac_fom_RUN}, {"stop", lcac_fom_STOP},
        {"seek", lcac_fom_SEEK}};
    for (size_t i = 0; i < sizeof known / sizeof known[0]; i++)
        if (strcmp(word, known[i].name) == 0)
            return (int)known[i].c;
    return -1;
}

int main(int argc, char **argv)
{
    const int command = argc >= 4 ? command_of(argv[3]) : -1;
    if (command < 0 || (command == lcac_fom_SEEK) != (argc == 5) || argc > 5) {
        fprintf(stderr, "usage: replay_request DOMAIN EXERCISE freeze|run|stop|seek [TICK]\n");
        return 2;
    }
    char *args[] = {argv[0], "--domain", argv[1], "--exercise", argv[2], "--name",
                    "replay-request", "--timeout", "10", NULL};
    lcac_fed_options o;
    if (lcac_fed_parse_args(9, args, "instructor-console", NULL, &o) != 0)
        return 2;
    char err[512];
    lcac_fed *f = lcac_fed_join(&o, err, sizeof err);
    if (!f) {
        fprintf(stderr, "replay_request: %s\n", err);
        return 1;
    }
    lcac_fom_FederationControl req;
    memset(&req, 0, sizeof req);
    req.serial = -(int32_t)(1 + (lcac_fed_wall_ns() / 1000000) % 2000000000);
    req.command = (lcac_fom_ControlCommand)command;
    req.tick = -1;
    if (argc == 5)
        snprintf(req.argument, sizeof req.argument, "%s", argv[4]);
    lcac_fed_set_state(f, lcac_fom_RUNNING, -1);
    int rc = 1;
    if (lcac_fed_open_control_writer(f, err, sizeof err) < 0 ||
        lcac_fed_wait_matched(f, lcac_fed_control_writer(f), LCAC_TOPIC_FEDERATION_CONTROL, 2,
                              o.timeout_s, err, sizeof err) != 0 ||
        lcac_fed_publish_control(f, &req, o.timeout_s, err, sizeof err) != 0)
        fprintf(stderr, "replay_request: %s\n", err);
    else
        rc = 0;
    /* as lcac-instructor lingers: the replay names a request's writer
     * from its status, so the console stays while the replay polls */
    for (int k = 0; k < 50; k++) {
        (void)lcac_fed_poll_peers(f, err, sizeof err);
        const struct timespec pause = {0, 10000000};
        nanosleep(&pause, NULL);
    }
    lcac_fed_resign(f);
    return rc;
}
