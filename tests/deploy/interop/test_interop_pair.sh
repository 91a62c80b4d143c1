#!/usr/bin/env bash
# deploy_interop_pair: lcac-fastdds-pilot (Fast DDS 2.9) against a Cyclone
# DDS stand-in for motion (interop_standin: the project's runtime and QoS
# file), without the rest of the federation.
#     bash tests/deploy/interop/test_interop_pair.sh LCAC_FASTDDS_PILOT INTEROP_STANDIN
#
# The stand-in checks every PilotControls(T) on the wire (XCDR1: CDR_LE,
# 76 bytes) and decoded (every value exactly the commanded one, degrees
# converted as the pilot does); it answers with CraftState(T+5) carrying
# made-up values in every field, which the pilot writes back as CSV: the
# two CSVs must be equal byte for byte (every state read, every double
# exact).  Loopback only, domain 71, its own partition.
set -uo pipefail

if [ $# -ne 2 ]; then
  echo "usage: bash tests/deploy/interop/test_interop_pair.sh LCAC_FASTDDS_PILOT INTEROP_STANDIN" >&2
  exit 2
fi
pilot=$1 standin=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/lcac-interop-pair.XXXXXX")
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
frames=300

# --help and a bad command line: exit 0 / 2, the option named.
"$pilot" --help | grep -q -- "--exercise NAME" && pass "--help" || fail "--help"
"$pilot" --domain 71 --exercise x --prop-pitch 2,0 > /dev/null 2> "$work/bad.err"; rc=$?
[ $rc -eq 2 ] && grep -q -- "--prop-pitch" "$work/bad.err" && pass "a bad value: exit 2, option named" \
  || fail "bad value: exit $rc, '$(cat "$work/bad.err")'"

"$pilot" --domain 71 --exercise "pair-$$" --lift-throttle 0.9 --prop-pitch 0.3,-0.7 \
  --bow-thrust 0.25,0.5 --bow-azimuth-deg 90,-45 --rudder-deg -12.5 --states "$work/pilot.csv" --timeout 120 \
  > "$work/pilot.out" 2> "$work/pilot.err" &
pilot_pid=$!
t0=$(date +%s.%N)
"$standin" 71 "pair-$$" $frames "$work/standin.csv" 0.9 0.3 -0.7 0.25 0.5 90 -45 -12.5 \
  > "$work/standin.out" 2> "$work/standin.err"
s_rc=$?
t1=$(date +%s.%N)
wait "$pilot_pid"; p_rc=$?; pilot_pid=
printf 'time %d frames, Fast DDS pilot <-> Cyclone stand-in: %.2f s (%.2f ms a frame)\n' $frames \
  "$(echo "$t1 - $t0" | bc)" "$(echo "($t1 - $t0) * 1000 / $frames" | bc -l)"
cat "$work/standin.out"
[ $s_rc -eq 0 ] && pass "Cyclone read every PilotControls: XCDR1 on the wire, values as commanded" \
  || { fail "the Cyclone stand-in (exit $s_rc)"; grep -v multicast "$work/standin.err" | tail -5; }
[ $p_rc -eq 0 ] && pass "lcac-fastdds-pilot exit 0 ($(tail -1 "$work/pilot.err"))" \
  || { fail "lcac-fastdds-pilot exit $p_rc"; tail -5 "$work/pilot.err"; }
rows=$(($(wc -l < "$work/pilot.csv") - 1))
if [ $rows -eq $((frames + 1)) ] && cmp -s "$work/standin.csv" "$work/pilot.csv"; then
  pass "Fast DDS read every CraftState Cyclone wrote, bit for bit ($rows states)"
else
  fail "the states read differ from those written ($rows rows, want $((frames + 1))): $(cmp "$work/standin.csv" "$work/pilot.csv" 2>&1)"
fi
echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
