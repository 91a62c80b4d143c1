#!/usr/bin/env bash
# federation_valgrind: every federate of a lockstep hover runs under
# valgrind's memcheck (through LCAC_FEDERATES_DIR: a folder of wrappers the
# launcher starts instead of the programs), and none of the eight reports
# an error - no uninitialised byte (a struct's padding, a field not set)
# reaches dds_write, no invalid read or write, no use of an uninitialised
# value; and the CSV still equals lcac-sim's byte for byte.  The sanitizer
# build has AddressSanitizer instead (valgrind cannot run its programs), so
# the test is registered in the plain build only.  Domain 112, loopback.
#     bash tests/federation/test_valgrind.sh LCAC_FEDERATION LCAC_SIM FEDERATES_DIR
set -uo pipefail

if [ $# -ne 3 ]; then
  echo "usage: bash tests/federation/test_valgrind.sh LCAC_FEDERATION LCAC_SIM FEDERATES_DIR" >&2
  exit 2
fi
fed=$1 sim=$2 programs=$3
source "$(dirname "$0")/lib.sh"
command -v valgrind > /dev/null || { fail "valgrind is not installed (deploy/install-deps.sh --tests)"; lib_finish; exit 1; }
roles="scenario weight visual media propulsion overland motion recorder"
mkdir -p "$work/wrap"
for r in $roles; do
  printf '#!/bin/sh\nexec valgrind --error-exitcode=97 --track-origins=yes --log-file=%s/%s.%%p.vg %s/lcac-%s "$@"\n' \
    "$work" "$r" "$programs" "$r" > "$work/wrap/lcac-$r"
  chmod +x "$work/wrap/lcac-$r"
done
"$sim" --scenario hover --out "$work/A.csv" --quiet || fail "lcac-sim hover"
# 780 s: below ctest's 900, so that a hang still prints each federate's report
LCAC_FEDERATES_DIR="$work/wrap" timeout 780 "$fed" --scenario hover --mode lockstep \
  --out "$work/D" --domain 112 --exercise "valgrind-$$" --timeout 300 > "$work/fed.out" 2>&1 \
  && pass "the hover ran with every federate under valgrind (exit 0)" \
  || { fail "the federation under valgrind: $(tail -3 "$work/fed.out")"; }
for r in $roles; do
  log=$(ls "$work/$r".*.vg 2>/dev/null | head -1)
  if [ -z "$log" ]; then
    fail "$r: no valgrind log (not started under valgrind)"
  elif grep -q "ERROR SUMMARY: 0 errors from 0 contexts" "$log"; then
    pass "$r: valgrind $(grep -o 'ERROR SUMMARY: .*' "$log")"
  else
    fail "$r: valgrind $(grep -o 'ERROR SUMMARY: .*' "$log")"; grep -m 12 "==" "$log" | tail -10
  fi
done
cmp -s "$work/A.csv" "$work/D/trajectory.csv" \
  && pass "the CSV equals lcac-sim's byte for byte" || fail "the CSV differs from lcac-sim's"
lib_finish
