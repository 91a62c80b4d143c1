/*
 * text_file.h - a whole file read into memory: every text format of the
 * project (the craft, terrain-type and scenario YAML, the terrain and
 * feature databases, the QoS profiles, a deploy manifest) is parsed from
 * text in memory, so that tests can parse strings and the loaders only add
 * this reading.
 */
#ifndef LCAC_TEXT_FILE_H
#define LCAC_TEXT_FILE_H

#include <stddef.h>

/* The file at path in a malloc'd buffer, NUL-terminated after its length
 * in *len, of at most max_bytes (0: no bound but memory): the buffer, or
 * NULL with "PATH: cannot open: REASON", "PATH: cannot read: REASON" or
 * "PATH: file larger than N bytes" in err. */
char *lcac_text_file_read(const char *path, size_t max_bytes, size_t *len, char *err,
                          size_t err_size);

#endif
