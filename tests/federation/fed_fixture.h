/*
 * fed_fixture.h - a federate of the runtime tests, joined on loopback in a
 * domain and exercise of the test's own, with the project's QoS file and
 * the log quiet unless TEST_VERBOSE is set; a failed join fails the test.
 */
#ifndef LCAC_FED_FIXTURE_H
#define LCAC_FED_FIXTURE_H

#include "fed.h"

/* Joined as name in role, for the craft first .. first + count - 1 (its
 * lockstep timeout 5 s). */
lcac_fed *fed_fixture_join(const char *name, const char *role, const char *exercise, int domain,
                           int first, int count);

#endif
