#!/usr/bin/env bash
# federation_fleet: many craft in one federation (README.md, "Many craft").
# Every craft flies the same scenario from the same initial conditions and
# the craft do not interact, so the oracle is exact: a lockstep run of beach
# with --craft-count 3 (one process per federate role, each running all
# three craft) gives, for every craft, lcac-sim's CSV byte for byte; and
# --craft-count 1 still gives trajectory.csv equal to it.  Bad counts are
# refused with a message naming the option.  Domain 127, loopback only,
# its own partitions; every run bounded by timeout(1) and --timeout.
#     bash tests/federation/test_fleet.sh LCAC_FEDERATION LCAC_SIM LCAC_MOTION
set -uo pipefail

if [ $# -ne 3 ]; then
  echo "usage: bash tests/federation/test_fleet.sh LCAC_FEDERATION LCAC_SIM LCAC_MOTION" >&2
  exit 2
fi
fed=$1 sim=$2 motion=$3
. "$(dirname "$0")/lib.sh"
domain=127
scenario=${LCAC_FLEET_SCENARIO:-beach}

timed sim timeout 120 "$sim" --scenario "$scenario" --out "$work/sim.csv" --quiet \
  && pass "lcac-sim $scenario" || fail "lcac-sim $scenario: $(tail -3 "$work/sim.out")"

timed fleet3 timeout 400 "$fed" --scenario "$scenario" --mode lockstep --craft-count 3 \
    --out "$work/C3" --timeout 380 --domain $domain --exercise "fleet-$$-3" \
  && pass "federation of 3 craft" \
  || { fail "federation of 3 craft"; tail -20 "$work/fleet3.out"; cat "$work/C3/summary.txt" 2>/dev/null; }
for k in 1 2 3; do
  if cmp "$work/sim.csv" "$work/C3/trajectory-craft-$k.csv"; then
    pass "craft $k of 3: its CSV equals lcac-sim's byte for byte ($(wc -l < "$work/sim.csv") lines)"
  else
    fail "craft $k of 3: its CSV differs from lcac-sim's"
  fi
done
check "no trajectory.csv beside the per-craft CSVs" test ! -e "$work/C3/trajectory.csv"
check "summary.txt: 3 craft, all with every frame" \
  grep -q "^craft: 3 (ids 1..3), trajectory-craft-ID.csv each: 3 with all" "$work/C3/summary.txt"
check "the recording holds 3 craft's states" \
  test "$(sqlite3 "$work/C3/recording.sqlite" \
          'SELECT count(DISTINCT craft_id) FROM lcac_CraftState' 2>/dev/null)" = 3

timed fleet1 timeout 400 "$fed" --scenario "$scenario" --mode lockstep --craft-count 1 \
    --out "$work/C1" --timeout 380 --domain $domain --exercise "fleet-$$-1" \
  && pass "federation of 1 craft (--craft-count 1)" \
  || { fail "federation of 1 craft"; tail -20 "$work/fleet1.out"; }
check "--craft-count 1: trajectory.csv equals lcac-sim's byte for byte" \
  cmp "$work/sim.csv" "$work/C1/trajectory.csv"

# bad counts: refused before anything starts, the option named
for bad in 0 -2 x 1001; do
  "$fed" --craft-count "$bad" --out "$work/bad" > "$work/bad.out" 2>&1
  rc=$?
  if [ $rc -ne 0 ] && grep -q -- "--craft-count" "$work/bad.out"; then
    pass "lcac-federation --craft-count $bad refused: $(head -1 "$work/bad.out")"
  else
    fail "lcac-federation --craft-count $bad not refused (exit $rc)"
  fi
  timeout 10 "$motion" --craft-count "$bad" > "$work/bad.out" 2>&1
  rc=$?
  if [ $rc -ne 0 ] && grep -q -- "--craft-count" "$work/bad.out"; then
    pass "lcac-motion --craft-count $bad refused"
  else
    fail "lcac-motion --craft-count $bad not refused (exit $rc)"
  fi
done
"$fed" --craft-count 2 --standby overland --out "$work/bad" > "$work/bad.out" 2>&1 \
  && fail "--standby with --craft-count 2 accepted" \
  || pass "--standby with --craft-count 2 refused: $(head -1 "$work/bad.out")"

if [ $failed -ne 0 ]; then
  for r in scenario weight visual media propulsion overland motion recorder; do
    echo "--- C3/logs/$r.log (tail)"; tail -5 "$work/C3/logs/$r.log" 2>/dev/null
  done
fi
lib_finish
