#!/usr/bin/env bash
# deploy_interop: a program built with another vendor's DDS (Fast DDS 2.9,
# types from Fast DDS-Gen on idl/lcac.idl alone: lcac-fastdds-pilot) flies
# the craft of a running federation (issue 5, "Another vendor's DDS").
#     bash tests/deploy/test_interop.sh LCAC_FEDERATION LCAC_SIM LCAC_FASTDDS_PILOT
#
# The federation runs a short hover scenario in lockstep with --pilot
# external (the scenario federate publishes no PilotControls); the Fast DDS
# pilot reads CraftState(T-5) and writes PilotControls(T) with full
# propeller pitch, where the scenario itself only hovers.  The oracle is
# lcac-sim on the same scenario with full pitch in its timeline: the
# federation's trajectory must equal it byte for byte (every frame took the
# foreign pilot's controls, exactly as commanded), must differ from the
# scenario's own hover, and the craft must go forward.  Every CraftState the
# Fast DDS program read must equal the recorder's row of that tick.
# Loopback only: Cyclone on lo, Fast DDS on 127.0.0.1 (unicast discovery).
# Domain 70, its own partition.
set -uo pipefail

if [ $# -ne 3 ]; then
  echo "usage: bash tests/deploy/test_interop.sh LCAC_FEDERATION LCAC_SIM LCAC_FASTDDS_PILOT" >&2
  exit 2
fi
fed=$1 sim=$2 pilot=$3
work=$(mktemp -d "${TMPDIR:-/tmp}/lcac-interop-test.XXXXXX")
pilot_pid=
cleanup() {
  [ -n "$pilot_pid" ] && kill "$pilot_pid" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
export CYCLONEDDS_URI='<General><Interfaces><NetworkInterface name="lo"/></Interfaces></General>'
passed=0 failed=0
pass() { echo "PASS: $1"; passed=$((passed + 1)); }
fail() { echo "FAIL: $1"; failed=$((failed + 1)); }
domain=70
exercise="interop-$$"
duration=6
frames=$((duration * 30))

# The scenario the federation runs (its own controls: hover), and the oracle:
# the same with the pilot's command, full pitch on both propellers, in its
# timeline.
scenario() { # name, controls line
  cat <<YAML
format: lcac-scenario 1
name: $1
description: "flat concrete, from the hover trim, $duration s"
duration_s: $duration
terrain:
  kind: flat
  type: concrete
weight:
  gross_weight_lbf: 300000
start:
  mode: trim
controls:
  - $2
YAML
}
scenario interop-hover '{t_s: 0, lift_throttle: 1.0}' > "$work/hover.yaml"
scenario interop-thrust '{t_s: 0, lift_throttle: 1.0, prop_pitch: [1, 1]}' > "$work/thrust.yaml"

"$sim" --scenario "$work/hover.yaml" --out "$work/hover.csv" --quiet > "$work/sim1.out" 2>&1 \
  && pass "lcac-sim: the scenario's own hover" || fail "lcac-sim hover: $(tail -3 "$work/sim1.out")"
"$sim" --scenario "$work/thrust.yaml" --out "$work/oracle.csv" --quiet > "$work/sim2.out" 2>&1 \
  && pass "lcac-sim: the oracle, full pitch in the timeline" || fail "lcac-sim oracle: $(tail -3 "$work/sim2.out")"

# The Fast DDS pilot first: its controls(0) wait for the federation
# (transient local), then it follows the schedule.
"$pilot" --domain $domain --exercise "$exercise" --prop-pitch 1,1 --lift-throttle 1 \
  --states "$work/pilot_states.csv" --timeout 200 > "$work/pilot.out" 2> "$work/pilot.err" &
pilot_pid=$!
t0=$(date +%s.%N)
"$fed" --scenario "$work/hover.yaml" --pilot external --mode lockstep --out "$work/D" \
  --domain $domain --exercise "$exercise" --timeout 180 > "$work/fed.out" 2>&1
fed_rc=$?
t1=$(date +%s.%N)
printf 'time federation with the Fast DDS pilot: %.2f s (exit %d)\n' "$(echo "$t1 - $t0" | bc)" "$fed_rc"
[ $fed_rc -eq 0 ] && pass "federation run with --pilot external" \
  || { fail "federation run (exit $fed_rc)"; tail -20 "$work/fed.out"; cat "$work/D/summary.txt" 2>/dev/null; }
# The pilot ends when motion resigns; bounded by its own --timeout.
wait "$pilot_pid"; pilot_rc=$?; pilot_pid=
[ $pilot_rc -eq 0 ] && pass "lcac-fastdds-pilot exit 0 ($(tail -1 "$work/pilot.err"))" \
  || { fail "lcac-fastdds-pilot exit $pilot_rc"; cat "$work/pilot.err" "$work/pilot.out"; }
cat "$work/pilot.out"

csv="$work/D/trajectory.csv"
# (a) every frame happened: ticks 0, 5, ..., 5 (frames - 1), once each.
if [ -s "$csv" ] && awk -F, -v n=$frames 'NR > 1 { if ($1 != 5 * (NR - 2)) bad = 1; rows++ }
     END { exit !(rows == n && !bad) }' "$csv"; then
  pass "trajectory.csv has every frame: $frames rows, ticks 0..$((5 * (frames - 1))) step 5"
else
  fail "trajectory.csv lacks frames ($(($(wc -l < "$csv" 2>/dev/null || echo 1) - 1)) rows, want $frames)"
fi

# The federation flew the foreign pilot's controls at every frame, exactly:
# its run equals lcac-sim's with the same controls in the timeline.
if cmp -s "$work/oracle.csv" "$csv"; then
  pass "the run equals lcac-sim with full pitch in the timeline, byte for byte"
else
  fail "the run differs from the oracle: $(cmp "$work/oracle.csv" "$csv" 2>&1 | head -1)"
fi
# (b) ... which is not the scenario's own run, and has the commanded sign and size.
cmp -s "$work/hover.csv" "$csv" && fail "the run equals the scenario's own hover: the controls had no effect" \
  || pass "the run differs from the scenario's own hover"
last() { tail -1 "$1" | cut -d, -f"$2"; }
n_own=$(last "$work/hover.csv" 3) n_run=$(last "$csv" 3) u_run=$(last "$csv" 9)
echo "after $duration s: north $n_run ft, u $u_run ft/s (the scenario's own hover: north $n_own ft)"
if awk -v n="$n_run" -v u="$u_run" -v n0="$n_own" 'BEGIN { exit !(u > 5 && n > 10 && (n0 < 0 ? -n0 : n0) < 0.01) }'; then
  pass "full pitch drove the craft forward (u > 5 ft/s, > 10 ft north; own hover within 0.01 ft)"
else
  fail "full pitch did not drive the craft forward as commanded"
fi

# The Fast DDS program read the federation's CraftState as Cyclone wrote it:
# every state it read equals the recorder's row of that tick (the same
# doubles, %.17g), and it read every frame's.
states="$work/pilot_states.csv"
if [ -s "$states" ] && awk -F, 'NR == FNR { if (FNR > 1) row[$1] = $3","$4","$5","$9","$10","$11","$12","$13","$14; next }
     FNR > 1 { n++; k = $2","$3","$4","$5","$6","$7","$8","$9","$10
               if (!($1 in row) || row[$1] != k) { print "tick " $1 ": pilot " k " recorder " row[$1]; bad++ }
               seen[$1] = 1 }
     END { for (t in row) if (!(t in seen)) missing++
           printf "%d states read, %d differ, %d frames not read\n", n, bad, missing
           exit !(n > 0 && bad == 0 && missing == 0) }' "$csv" "$states" > "$work/states_cmp.txt"; then
  pass "every CraftState Fast DDS read equals trajectory.csv ($(tail -1 "$work/states_cmp.txt"))"
else
  fail "CraftState read by Fast DDS vs trajectory.csv: $(head -3 "$work/states_cmp.txt" | tr '\n' ' ')"
fi
# ... and the last one it printed is the CSV's row of that tick.
line=$(grep '^last_state ' "$work/pilot.out")
tick=$(sed -n 's/.*tick=\([0-9]*\).*/\1/p' <<< "$line")
want=$(awk -F, -v t="$tick" 'NR > 1 && $1 == t { printf "last_state tick=%s north_ft=%s east_ft=%s alt_ft=%s u_fps=%s v_fps=%s w_fps=%s r_rps=%s", $1, $3, $4, $5, $9, $10, $11, $14 }' "$csv")
if [ -n "$line" ] && [ "$line" = "$want" ]; then
  pass "the pilot's last state (tick $tick) equals trajectory.csv's row"
else
  fail "the pilot's last state '$line' is not trajectory.csv's '$want'"
fi

# The Cyclone federates read the Fast DDS FederateStatus (string key, enum,
# the object model's hash) and accepted it.
if grep -q "'fastdds-pilot' (pilot) joined" "$work/D/logs/propulsion.log" 2>/dev/null \
   && ! grep -qi "refused" "$work/D/logs/"*.log; then
  pass "the federates saw the Fast DDS pilot join (its FOM hash accepted)"
else
  fail "the federates did not see the Fast DDS pilot's status, or refused it"
fi

if [ $failed -ne 0 ]; then
  for r in scenario propulsion motion recorder; do
    echo "--- D/logs/$r.log (tail)"; tail -5 "$work/D/logs/$r.log" 2>/dev/null
  done
  echo "--- pilot.err"; tail -5 "$work/pilot.err"
fi
echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
