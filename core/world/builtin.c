/*
 * builtin.c - looking up the files compiled in from deploy/.
 */
#include "builtin.h"

#include <string.h>

const lcac_builtin_file *lcac_builtin_find(const char *name)
{
    for (const lcac_builtin_file *f = lcac_builtin_files; f->name; f++)
        if (strcmp(f->name, name) == 0)
            return f;
    return NULL;
}
