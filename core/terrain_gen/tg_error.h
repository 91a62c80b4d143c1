/*
 * tg_error.h - the terrain generator's error messages, private to
 * core/terrain_gen.
 */
#ifndef LCAC_TG_ERROR_H
#define LCAC_TG_ERROR_H

#include <stddef.h>

/* The message into err (one line: trailing white space, as GDAL's
 * messages end in a newline, is cut); returns -1, so that a failing
 * function can end with "return lcac_tg_fail(...)". */
int lcac_tg_fail(char *err, size_t err_size, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

#endif
