/*
 * fed_args.c - a program's own options out of argv (fed_args.h).
 */
#include "fed_args.h"

#include <string.h>

/* Take argv[i .. i + used) out of argv, the NULL that ends it kept. */
static void drop_args(int *argc, char **argv, int i, int used)
{
    memmove(&argv[i], &argv[i + used], (size_t)(*argc - i - used + 1) * sizeof *argv);
    *argc -= used;
}

int lcac_fed_take_option(int *argc, char **argv, const char *opt, const char **value)
{
    const size_t len = strlen(opt);
    for (int i = 1; i < *argc; i++) {
        int used;
        if (strcmp(argv[i], "--") == 0)
            return 0;
        if (strcmp(argv[i], opt) == 0) {
            if (i + 1 >= *argc)
                return -1;
            *value = argv[i + 1];
            used = 2;
        } else if (strncmp(argv[i], opt, len) == 0 && argv[i][len] == '=') {
            *value = argv[i] + len + 1;
            used = 1;
        } else {
            continue;
        }
        drop_args(argc, argv, i, used);
        return 1;
    }
    return 0;
}

int lcac_fed_take_flag(int *argc, char **argv, const char *opt)
{
    for (int i = 1; i < *argc; i++) {
        if (strcmp(argv[i], "--") == 0)
            return 0;
        if (strcmp(argv[i], opt) == 0) {
            drop_args(argc, argv, i, 1);
            return 1;
        }
    }
    return 0;
}
