/*
 * gnuplot_run.c - finding and running gnuplot (gnuplot_run.h).
 */
#include "gnuplot_run.h"

#include <errno.h>
#include <spawn.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tg_error.h"

extern char **environ;

int lcac_gnuplot_on_path(void)
{
    const char *path = getenv("PATH");
    char candidate[4096];
    /* each step consumes one $PATH entry, so the loop ends with the string */
    while (path && *path) {
        const size_t len = strcspn(path, ":");
        snprintf(candidate, sizeof candidate, "%.*s/gnuplot", (int)len, path);
        if (len > 0 && access(candidate, X_OK) == 0)
            return 1;
        path += len + (path[len] == ':');
    }
    return 0;
}

int lcac_gnuplot_run(const char *script, char *err, size_t err_size)
{
    char *argv[] = {"gnuplot", (char *)script, NULL};
    pid_t pid;
    const int rc = posix_spawnp(&pid, "gnuplot", NULL, NULL, argv, environ);
    if (rc != 0)
        return lcac_tg_fail(err, err_size, "gnuplot %s: cannot start it: %s", script,
                            strerror(rc));
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR)
            return lcac_tg_fail(err, err_size, "gnuplot %s: %s", script, strerror(errno));
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        return lcac_tg_fail(err, err_size, "gnuplot %s: failed (status %d)", script, status);
    return 0;
}

void lcac_gp_quoted(FILE *f, const char *s)
{
    fputc('\'', f);
    for (; *s; s++) {
        if (*s == '\'')
            fputc('\'', f);
        fputc(*s, f);
    }
    fputc('\'', f);
}
