#!/usr/bin/env bash
# federation_lockstep_beach: a lockstep federation run of beach gives the
# CSV of lcac-sim byte for byte, and so does a second run with the
# federates started in reverse order.
#     bash tests/federation/test_federation.sh LCAC_FEDERATION LCAC_SIM
set -uo pipefail

if [ $# -ne 2 ]; then
  echo "usage: bash tests/federation/test_federation.sh LCAC_FEDERATION LCAC_SIM" >&2
  exit 2
fi
fed=$1 sim=$2
. "$(dirname "$0")/lib.sh"

# Each run gets its own domain and exercise.
base=$(( 120 + $$ % 100 ))


timed sim "$sim" --scenario beach --out "$work/A.csv" --quiet \
  && pass "lcac-sim beach" || fail "lcac-sim beach: $(tail -3 "$work/sim.out")"
timed forward "$fed" --scenario beach --mode lockstep --out "$work/D1" --timeout 280 \
    --domain $base --exercise "fedtest-$$-1" \
  && pass "federation run (forward order)" \
  || { fail "federation run (forward order)"; tail -20 "$work/forward.out"; cat "$work/D1/summary.txt" 2>/dev/null; }
timed reverse "$fed" --scenario beach --mode lockstep --out "$work/D2" --timeout 280 --reverse \
    --domain $((base + 1)) --exercise "fedtest-$$-2" \
  && pass "federation run (reverse order)" \
  || { fail "federation run (reverse order)"; tail -20 "$work/reverse.out"; cat "$work/D2/summary.txt" 2>/dev/null; }

if cmp "$work/A.csv" "$work/D1/trajectory.csv"; then
  pass "the federation's CSV equals lcac-sim's byte for byte ($(wc -l < "$work/A.csv") lines)"
else
  fail "the federation's CSV differs from lcac-sim's"
fi
if cmp "$work/D1/trajectory.csv" "$work/D2/trajectory.csv"; then
  pass "the reverse-order run's CSV equals the forward run's"
else
  fail "the reverse-order run's CSV differs from the forward run's"
fi
for d in D1 D2; do
  for f in summary.txt recording.sqlite; do
    [ -s "$work/$d/$f" ] && pass "$d/$f" || fail "$d/$f missing"
  done
done
if [ $failed -ne 0 ]; then
  for r in scenario weight visual media propulsion overland motion recorder; do
    echo "--- D1/logs/$r.log (tail)"; tail -5 "$work/D1/logs/$r.log" 2>/dev/null
  done
fi
lib_finish
