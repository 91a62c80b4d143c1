#!/usr/bin/env bash
# federation_reference_solver: the overland federate with the SUNDIALS
# reference solution (--solver reference) gives lcac-sim's
# reference run byte for byte, and not the real-time scheme's run (so the
# option reached the federate).
#     bash tests/federation/test_solver.sh LCAC_FEDERATION LCAC_SIM
set -uo pipefail
if [ $# -ne 2 ]; then
  echo "usage: bash tests/federation/test_solver.sh LCAC_FEDERATION LCAC_SIM" >&2
  exit 2
fi
fed=$1 sim=$2
. "$(dirname "$0")/lib.sh"
timed sim-ref "$sim" --scenario bump --solver reference --out "$work/ref.csv" --quiet || fail "lcac-sim --solver reference"
timed sim-rt "$sim" --scenario bump --out "$work/rt.csv" --quiet || fail "lcac-sim"
if timed federation "$fed" --scenario bump --solver reference --out "$work/fed" --timeout 120 \
     --domain 116 --exercise "solver-$$"; then
  pass "the federation ran bump with the reference solver"
else
  fail "the federation run failed"; tail -5 "$work/federation.out"
fi
check "its CSV equals lcac-sim --solver reference byte for byte" cmp -s "$work/ref.csv" "$work/fed/trajectory.csv"
check "and differs from the real-time scheme's run" bash -c "! cmp -s '$work/rt.csv' '$work/fed/trajectory.csv'"
lib_finish
