/*
 * text_file.h - a whole file read into memory, private to core/src: the
 * terrain and feature databases are parsed from text in memory, so that
 * tests can parse strings and the loaders only add the reading.
 */
#ifndef LCAC_TEXT_FILE_H
#define LCAC_TEXT_FILE_H

#include <stddef.h>

/* The file at path in a malloc'd buffer (not NUL-terminated), its length
 * in *len: the buffer, or NULL with "PATH: cannot open: REASON" or "PATH:
 * cannot read: REASON" in err. */
char *lcac_text_file_read(const char *path, size_t *len, char *err, size_t err_size);

#endif
