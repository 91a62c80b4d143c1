/*
 * builtin.h - the files under deploy/ compiled into the programs: the
 * craft (craft/lcac.yaml), the terrain types (terrain/types.yaml) and the
 * built-in scenarios (scenarios/NAME.yaml).
 */
#ifndef LCAC_BUILTIN_H
#define LCAC_BUILTIN_H

#include <stddef.h>

typedef struct lcac_builtin_file {
    const char *name;   /* "scenarios/hover.yaml" */
    const char *text;   /* NUL-terminated */
    size_t len;         /* without the NUL */
} lcac_builtin_file;

/* Terminated by an entry whose name is NULL. */
extern const lcac_builtin_file lcac_builtin_files[];

/* The built-in file of that name, or NULL. */
const lcac_builtin_file *lcac_builtin_find(const char *name);

#endif
