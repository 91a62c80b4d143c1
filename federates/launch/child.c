/*
 * child.c - the child processes of a launcher: started, reaped, stopped
 * (child.h).
 */
#include "child.h"

#include "lcac/data_dir.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

extern char **environ;

/* After the SIGKILL, how long until it is sent again to a child that is
 * still there (one stuck in the kernel): not at every poll. */
#define RESEND_KILL_S 3600.0
#define POLL_NS 20000000L

/* The redirections of lcac_child_spawn: stdin from /dev/null; stdout, and
 * stderr with it, to log when there is one.  0, or an errno value. */
static int redirect(posix_spawn_file_actions_t *fa, const char *log)
{
    int rc = posix_spawn_file_actions_addopen(fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    if (rc == 0 && log)
        rc = posix_spawn_file_actions_addopen(fa, STDOUT_FILENO, log,
                                              O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (rc == 0 && log)
        rc = posix_spawn_file_actions_adddup2(fa, STDOUT_FILENO, STDERR_FILENO);
    return rc;
}

int lcac_child_spawn(lcac_child *c, const char *program, char *const argv[], char *const envp[],
                     const char *log, char *err, size_t err_size)
{
    c->pid = 0;
    posix_spawn_file_actions_t fa;
    int rc = posix_spawn_file_actions_init(&fa);
    if (rc == 0) {
        pid_t pid = 0;
        rc = redirect(&fa, log);
        if (rc == 0)
            rc = posix_spawn(&pid, program, &fa, NULL, argv, envp ? envp : environ);
        posix_spawn_file_actions_destroy(&fa);
        if (rc == 0)
            c->pid = pid;
    }
    if (rc != 0) {
        snprintf(err, err_size, "cannot start %s: %s", program, strerror(rc));
        return -1;
    }
    c->done = 0;
    c->started_s = lcac_fed_monotonic_s();
    return 0;
}

int lcac_child_running(const lcac_child *c)
{
    return c->pid > 0 && !c->done;
}

int lcac_child_succeeded(const lcac_child *c)
{
    return c->done && WIFEXITED(c->status) && WEXITSTATUS(c->status) == 0;
}

int lcac_child_exited_nonzero(const lcac_child *c)
{
    return c->done && WIFEXITED(c->status) && WEXITSTATUS(c->status) != 0;
}

const char *lcac_child_exit_text(const lcac_child *c, char *buf, size_t size)
{
    if (c->pid <= 0)
        snprintf(buf, size, "not started");
    else if (!c->done)
        snprintf(buf, size, "still running (killed)");
    else if (WIFEXITED(c->status))
        snprintf(buf, size, "exit %d", WEXITSTATUS(c->status));
    else if (WIFSIGNALED(c->status))
        snprintf(buf, size, "killed by signal %d", WTERMSIG(c->status));
    else
        snprintf(buf, size, "status %d", c->status);
    return buf;
}

char **lcac_child_environ_with(char *assignment)
{
    const size_t name_len = strcspn(assignment, "=") + 1; /* "NAME=" */
    size_t n = 0;
    while (environ[n])
        n++;
    char **env = malloc((n + 2) * sizeof *env);
    if (!env)
        return NULL;
    size_t k = 0;
    for (size_t i = 0; i < n; i++)
        if (strncmp(environ[i], assignment, name_len) != 0)
            env[k++] = environ[i];
    env[k++] = assignment;
    env[k] = NULL;
    return env;
}

int lcac_child_exe_dir(char *dir, size_t size)
{
    return lcac_program_dir(dir, size);
}

int lcac_child_run(const char *file, char *const argv[])
{
    pid_t pid;
    int st;
    if (posix_spawnp(&pid, file, NULL, NULL, argv, environ) != 0 || waitpid(pid, &st, 0) != pid ||
        !WIFEXITED(st))
        return -1;
    return WEXITSTATUS(st);
}

void lcac_child_set_init(lcac_child_set *s, lcac_child *const *kids, int n, double grace_s)
{
    *s = (lcac_child_set){kids, n, grace_s, -1.0};
}

int lcac_child_set_reap(lcac_child_set *s)
{
    int running = 0;
    for (int i = 0; i < s->n; i++) {
        lcac_child *c = s->kids[i];
        if (!lcac_child_running(c))
            continue;
        int st;
        if (waitpid(c->pid, &st, WNOHANG) == c->pid) {
            c->done = 1;
            c->status = st;
            c->ended_s = lcac_fed_monotonic_s();
        } else {
            running++;
        }
    }
    return running;
}

void lcac_child_set_signal(const lcac_child_set *s, int sig)
{
    for (int i = 0; i < s->n; i++)
        if (lcac_child_running(s->kids[i]))
            kill(s->kids[i]->pid, sig);
}

void lcac_child_set_stop(lcac_child_set *s, int sig, double now)
{
    lcac_child_set_signal(s, sig);
    s->kill_at = now + s->grace_s;
}

int lcac_child_set_stopping(const lcac_child_set *s)
{
    return s->kill_at >= 0.0;
}

int lcac_child_set_kill_due(lcac_child_set *s, double now)
{
    if (s->kill_at < 0.0 || !(now > s->kill_at))
        return 0;
    lcac_child_set_signal(s, SIGKILL);
    s->kill_at = now + RESEND_KILL_S;
    return 1;
}

void lcac_child_poll_pause(void)
{
    const struct timespec pause = {0, POLL_NS};
    nanosleep(&pause, NULL);
}
