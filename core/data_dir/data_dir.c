/*
 * data_dir.c - the installed data's folder, found from the program's own
 * location (lcac/data_dir.h).  Linux: the program is /proc/self/exe.
 */
#include "lcac/data_dir.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#ifndef PATH_MAX
#define PATH_MAX 4096
#endif

static int is_folder(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

/* dir, a folder, without its "..": for messages a person reads.  0. */
static int found(char *dir, size_t size)
{
    char real[PATH_MAX];
    if (realpath(dir, real) && strlen(real) < size)
        memcpy(dir, real, strlen(real) + 1);
    return 0;
}

int lcac_program_dir(char *dir, size_t size)
{
    char exe[PATH_MAX];
    const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n <= 0)
        return -1;
    exe[n] = '\0';
    char *slash = strrchr(exe, '/');
    if (!slash)
        return -1;
    *slash = '\0';
    return snprintf(dir, size, "%s", exe) < (int)size ? 0 : -1;
}

/* PROGRAM_DIR + below into dir: 0 when it fits. */
static int below(char *dir, size_t size, const char *program, const char *below_program)
{
    if (snprintf(dir, size, "%s%s", program, below_program) < (int)size)
        return 0;
    dir[0] = '\0';
    return -1;
}

int lcac_data_dir(char *dir, size_t size)
{
    static const char *const below_program[] = {"/../share/lcac", "/../../share/lcac"};
    const char *env = getenv("LCAC_DATA_DIR");
    char program[PATH_MAX];

    if (size == 0)
        return -1;
    dir[0] = '\0';
    if (env && env[0]) {
        if (snprintf(dir, size, "%s", env) >= (int)size) {
            dir[0] = '\0';
            return -1;
        }
        return is_folder(dir) ? 0 : -1;
    }
    if (lcac_program_dir(program, sizeof program) != 0)
        return -1;
    for (size_t i = 0; i < sizeof below_program / sizeof below_program[0]; i++)
        if (below(dir, size, program, below_program[i]) == 0 && is_folder(dir))
            return found(dir, size);
    below(dir, size, program, below_program[0]); /* the miss names the first place */
    return -1;
}

int lcac_data_path(const char *relative, char *path, size_t size)
{
    char dir[PATH_MAX];
    const int found = lcac_data_dir(dir, sizeof dir);
    if (size == 0)
        return -1;
    if (!dir[0] || snprintf(path, size, "%s/%s", dir, relative) >= (int)size) {
        path[0] = '\0';
        return -1;
    }
    return found;
}
