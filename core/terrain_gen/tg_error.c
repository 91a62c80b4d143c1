/*
 * tg_error.c - the terrain generator's error messages (tg_error.h).
 */
#include "tg_error.h"

#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

int lcac_tg_fail(char *err, size_t err_size, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    if (err_size > 0)
        vsnprintf(err, err_size, fmt, ap);
    va_end(ap);
    for (size_t n = err_size > 0 ? strlen(err) : 0; n > 0 && isspace((unsigned char)err[n - 1]);
         n--)
        err[n - 1] = '\0';
    return -1;
}
