/*
 * data_dir.h - where the installed data is: the QoS profiles, the IDL, the
 * Cyclone DDS configurations, the craft, terrain and scenario files, the
 * manifests and the systemd units (share/lcac/).
 *
 * A program finds the folder from its own location, never from a path
 * compiled in on the build machine, so that an installed tree moved to
 * another prefix, or unpacked from the .deb anywhere, still runs:
 *   1. $LCAC_DATA_DIR, when set and not empty;
 *   2. PROGRAM_DIR/../share/lcac (an installed prefix's bin/, or the build
 *      tree's core/ and federates/, beside which CMake lays out share/lcac);
 *   3. PROGRAM_DIR/../../share/lcac (a test program two folders down the
 *      build tree).
 */
#ifndef LCAC_DATA_DIR_H
#define LCAC_DATA_DIR_H

#include <stddef.h>

/* The folder of the running program (/proc/self/exe's) into dir: 0, or
 * -1 when it is unknown or does not fit. */
int lcac_program_dir(char *dir, size_t size);

/* The data folder into dir: the first of the places above that is a
 * folder, 0; or, when none is, the first place looked at (so a message
 * can name it), -1.  -1 with dir empty when even that does not fit. */
int lcac_data_dir(char *dir, size_t size);

/* DATA_DIR/relative into path (relative such as "qos/lcac_qos.xml"): 0 when
 * the data folder was found and the path fits, else -1 (path still names
 * where the file was looked for, when it fits). */
int lcac_data_path(const char *relative, char *path, size_t size);

#endif
