/*
 * text_file.c - a whole file read into memory (lcac/text_file.h).
 */
#include "lcac/text_file.h"

#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Grow buf to hold at least cap + 1 more bytes by doubling (a pipe or a
 * /proc file has no size to ask for); NULL (buf freed) without memory. */
static char *grown(char *buf, size_t *cap)
{
    char *bigger = *cap <= SIZE_MAX / 2 ? realloc(buf, *cap * 2) : NULL;
    if (!bigger) {
        free(buf);
        return NULL;
    }
    *cap *= 2;
    return bigger;
}

char *lcac_text_file_read(const char *path, size_t max_bytes, size_t *len, char *err,
                          size_t err_size)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        if (err && err_size > 0)
            snprintf(err, err_size, "%s: cannot open: %s", path, strerror(errno));
        return NULL;
    }
    size_t cap = 1u << 16, used = 0;
    char *buf = malloc(cap);
    int too_large = 0;
    while (buf) {
        used += fread(buf + used, 1, cap - 1 - used, f); /* one byte kept for the NUL */
        if (max_bytes > 0 && used > max_bytes) {
            too_large = 1;
            break;
        }
        if (used < cap - 1 || ferror(f))
            break;
        buf = grown(buf, &cap);
    }
    const int bad = !buf || ferror(f) || too_large;
    const int read_errno = ferror(f) ? errno : 0;
    fclose(f);
    if (bad) {
        if (err && err_size > 0 && too_large)
            snprintf(err, err_size, "%s: file larger than %zu bytes", path, max_bytes);
        else if (err && err_size > 0)
            snprintf(err, err_size, "%s: cannot read: %s", path,
                     !buf ? "out of memory" : read_errno ? strerror(read_errno) : "read error");
        free(buf);
        return NULL;
    }
    buf[used] = '\0';
    *len = used;
    return buf;
}
