/*
 * text_file.c - a whole file read into memory (text_file.h).
 */
#include "text_file.h"

#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

char *lcac_text_file_read(const char *path, size_t *len, char *err, size_t err_size)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        if (err && err_size > 0)
            snprintf(err, err_size, "%s: cannot open: %s", path, strerror(errno));
        return NULL;
    }
    /* doubling, since a pipe or /proc file has no size to ask for */
    size_t cap = 1u << 16, used = 0;
    char *buf = malloc(cap);
    while (buf) {
        used += fread(buf + used, 1, cap - used, f);
        if (used < cap || ferror(f))
            break;
        char *bigger = cap <= SIZE_MAX / 2 ? realloc(buf, cap * 2) : NULL;
        if (!bigger) {
            free(buf);
            buf = NULL;
            break;
        }
        buf = bigger;
        cap *= 2;
    }
    const int bad = !buf || ferror(f);
    fclose(f);
    if (bad) {
        if (err && err_size > 0)
            snprintf(err, err_size, "%s: cannot read: %s", path,
                     buf ? "read error" : "out of memory");
        free(buf);
        return NULL;
    }
    *len = used;
    return buf;
}
