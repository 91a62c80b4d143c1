/*
 * child.h - the child processes of a launcher: starting them, reaping
 * them, and stopping them, SIGTERM first and SIGKILL after a grace.
 *
 * lcac-federation and lcac-deploy both start federate programs as child
 * processes and wait for them within a bound; this is the part they
 * share.  What a child is for (its role, its command line, what its exit
 * means for the run) stays with each program, which keeps an lcac_child
 * in its own record of the child.  Nothing here is process-wide: a
 * launcher's signal handling is its own.
 */
#ifndef LCAC_CHILD_H
#define LCAC_CHILD_H

#include <stddef.h>
#include <sys/types.h>

#include "fed_clock.h"

/* One child process: caller-owned, zeroed before lcac_child_spawn. */
typedef struct lcac_child {
    pid_t pid;        /* > 0 once started; 0: never started */
    int done;         /* 1 once reaped */
    int status;       /* its wait status (sys/wait.h), once done */
    double started_s; /* lcac_fed_monotonic_s() at the start */
    double ended_s;   /* and when it was reaped */
} lcac_child;

/*
 * Start program (a path, not searched on PATH) with argv (argv[0]
 * included, NULL-terminated) and envp (NULL: this process's environment).
 * Its stdin reads /dev/null, so that no child competes for the terminal;
 * with log non-NULL its stdout and stderr go to that file (truncated),
 * else they are this process's.  0, or -1 with "cannot start PROGRAM:
 * REASON" in err (c->pid stays 0).
 */
int lcac_child_spawn(lcac_child *c, const char *program, char *const argv[], char *const envp[],
                     const char *log, char *err, size_t err_size);

/* 1 while c has started and is not yet reaped. */
int lcac_child_running(const lcac_child *c);

/* 1 when c was reaped after exit(0). */
int lcac_child_succeeded(const lcac_child *c);

/* 1 when c was reaped after an exit other than 0 (not after a signal). */
int lcac_child_exited_nonzero(const lcac_child *c);

/* How c ended, in words ("exit 3", "killed by signal 9", "not started",
 * "still running (killed)"), in buf; returns buf. */
const char *lcac_child_exit_text(const lcac_child *c, char *buf, size_t size);

/*
 * This process's environment with the variable that assignment ("NAME=
 * value") names replaced by it: a malloc'd array of pointers into environ
 * and to assignment, for lcac_child_spawn's envp (the caller frees the
 * array, not the strings), or NULL when out of memory.
 */
char **lcac_child_environ_with(char *assignment);

/* The folder this program is in (from /proc/self/exe), where the build
 * puts the federate programs beside the launchers.  0, or -1. */
int lcac_child_exe_dir(char *dir, size_t size);

/*
 * Run file (searched on PATH) with argv, this process's stdio and
 * environment, and wait for it: its exit status, or -1 when it did not
 * start or ended by a signal.
 */
int lcac_child_run(const char *file, char *const argv[]);

/*
 * The children a launcher waits for, and the stop under way: SIGTERM
 * (or the signal passed on) to all, then SIGKILL to those still running
 * grace_s later, so that a child that ignores or hangs in its shutdown
 * cannot hold the launcher past its bound.
 */
typedef struct lcac_child_set {
    lcac_child *const *kids; /* n children, caller-owned */
    int n;
    double grace_s; /* from a stop to SIGKILL */
    double kill_at; /* lcac_fed_monotonic_s() when SIGKILL is due; < 0: no stop under way */
} lcac_child_set;

/* The n children kids[0..n) with a stop's grace of grace_s seconds. */
void lcac_child_set_init(lcac_child_set *s, lcac_child *const *kids, int n, double grace_s);

/* Reap every child that has exited (without blocking), recording its
 * status and end time; returns how many still run. */
int lcac_child_set_reap(lcac_child_set *s);

/* Send sig to every child still running. */
void lcac_child_set_signal(const lcac_child_set *s, int sig);

/* Send sig to every child still running and make SIGKILL due grace_s
 * after now (a later stop starts the grace again). */
void lcac_child_set_stop(lcac_child_set *s, int sig, double now);

/* 1 when a stop is under way (a SIGKILL is due). */
int lcac_child_set_stopping(const lcac_child_set *s);

/* When the SIGKILL is due at now: send it to every child still running
 * and return 1 (then again an hour later, not at every poll); else 0. */
int lcac_child_set_kill_due(lcac_child_set *s, double now);

/* The pause between two polls of the children, 20 ms: short beside a
 * federate's start, long enough to cost the host nothing. */
void lcac_child_poll_pause(void);

#endif
