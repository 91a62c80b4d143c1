#!/usr/bin/env bash
# federation_bad_samples: a sample with NaN, an unknown craft id or an
# out-of-range tick is refused, counted and reported, and the federation
# keeps running.  A rogue federate
# (inject_bad.c, role "rogue") joins a lockstep hover federation and writes
# such samples on the topics without exclusive ownership: PilotControls
# (read by propulsion), FanFlow, TerrainMedia, TerrainPoints (overland),
# PropulsionForces (motion).  "rogue" is no role of the federation, so every
# federate refuses the rogue itself and then each of its samples as not
# its topic's owner's, whatever it holds (the field ranges are checked by
# test_fom_ranges.c, the owners by test_fed_input.c and
# test_foreign_writer.sh).  Checked: the federation exits 0 with
# lcac-sim's CSV byte for byte; summary.txt reports rejected > 0 for
# propulsion, overland and motion; each bad sample of the rogue's first
# round has its "TOPIC: sample refused: ..." line, naming its tick or
# craft, in its reader's log.
#     bash tests/federation/test_bad_samples.sh LCAC_FEDERATION LCAC_SIM INJECT_BAD
#
# The recorder checks every sample as the federates do and keeps a refused
# one out of its topic's table (in its table refused instead), so a NaN
# sample for craft 1 at a tick the federation has already passed
# (inject_bad --behind) never reaches trajectory.csv; summary.txt's line
# "recorder refused:" counts them per topic.
set -uo pipefail

if [ $# -ne 3 ]; then
  echo "usage: bash tests/federation/test_bad_samples.sh LCAC_FEDERATION LCAC_SIM INJECT_BAD" >&2
  exit 2
fi
fed=$1 sim=$2 rogue=$3
work=$(mktemp -d "${TMPDIR:-/tmp}/lcac-bad-samples-test.XXXXXX")
rogue_pid="" fed_pid=""
cleanup() {
  for p in $rogue_pid $fed_pid; do kill "$p" 2>/dev/null; done
  rm -rf "$work"
}
trap cleanup EXIT
# Ten participants in one domain (eight federates, the launcher, the
# rogue): Cyclone's default MaxAutoParticipantIndex (9) leaves no spare,
# and a participant of another run on this host would take the last one.
export CYCLONEDDS_URI=${CYCLONEDDS_URI:-'<General><Interfaces><NetworkInterface name="lo"/></Interfaces></General><Discovery><MaxAutoParticipantIndex>30</MaxAutoParticipantIndex></Discovery>'}
passed=0 failed=0
pass() { echo "PASS: $1"; passed=$((passed + 1)); }
fail() { echo "FAIL: $1"; failed=$((failed + 1)); }

# Domain 232 is this test's own (the launcher's default range is 120..230).
domain=232
exercise="badsamples-$$"
dir="$work/D"

t0=$(date +%s.%N)
"$sim" --scenario hover --out "$work/A.csv" --quiet > "$work/sim.out" 2>&1 \
  && pass "lcac-sim hover" || fail "lcac-sim hover: $(tail -3 "$work/sim.out")"

# The rogue first: it waits (at most its --timeout) until every topic it
# writes is matched by its federate and the recorder, so its first round
# is in their readers before the first frame.
"$rogue" --domain $domain --exercise "$exercise" --timeout 120 \
  > "$work/rogue.out" 2> "$work/rogue.err" &
rogue_pid=$!
for ((i = 0; i < 100; i++)); do
  grep -q "joined exercise" "$work/rogue.err" 2>/dev/null && break
  sleep 0.1
done
"$fed" --scenario hover --mode lockstep --out "$dir" --timeout 200 \
  --domain $domain --exercise "$exercise" > "$work/fed.out" 2>&1 &
fed_pid=$!

# Wait for both, bounded (the launcher stops its federates at 200 s, the
# rogue gives up at 120 s; 240 s here is a last resort).
fed_rc="" rogue_rc=""
for ((i = 0; i < 2400; i++)); do
  if [ -z "$fed_rc" ] && ! kill -0 $fed_pid 2>/dev/null; then
    wait $fed_pid; fed_rc=$?; fed_pid=""
  fi
  if [ -z "$rogue_rc" ] && ! kill -0 $rogue_pid 2>/dev/null; then
    wait $rogue_pid; rogue_rc=$?; rogue_pid=""
  fi
  [ -n "$fed_rc" ] && [ -n "$rogue_rc" ] && break
  sleep 0.1
done
for p in $fed_pid $rogue_pid; do kill "$p" 2>/dev/null; done
t1=$(date +%s.%N)
printf 'time %-10s %6.2f s (federation exit %s, rogue exit %s)\n' both \
  "$(echo "$t1 - $t0" | bc)" "${fed_rc:-killed}" "${rogue_rc:-killed}"

if [ "${fed_rc:-x}" = 0 ]; then
  pass "the federation completed (exit 0) with the rogue writing"
else
  fail "the federation: exit ${fed_rc:-killed}"; tail -5 "$work/fed.out"
fi
written=$(awk '$1 == "written" {print $2}' "$work/rogue.out")
if [ "${rogue_rc:-x}" = 0 ] && [ "${written:-0}" -gt 0 ]; then
  pass "the rogue wrote $written bad samples"
else
  fail "the rogue: exit ${rogue_rc:-killed}, ${written:-no} samples written"
  tail -5 "$work/rogue.err"
fi
if cmp -s "$work/A.csv" "$dir/trajectory.csv"; then
  pass "the CSV equals lcac-sim's byte for byte ($(wc -l < "$work/A.csv") lines): the bad samples changed nothing"
else
  fail "the CSV differs from lcac-sim's"
fi

# summary.txt: "  ROLE  exit 0  last tick ..., rejected N"
for r in propulsion overland motion; do
  line=$(grep -E "^  $r " "$dir/summary.txt" 2>/dev/null)
  n=$(sed -n 's/.*rejected \([0-9]*\).*/\1/p' <<< "$line")
  if [ "${n:-0}" -gt 0 ]; then
    pass "summary.txt: $r rejected $n samples"
  else
    fail "summary.txt: $r rejected ${n:-nothing} ($line)"
  fi
done
bad_exit=$(sed -n '/^federates:/,$p' "$dir/summary.txt" 2>/dev/null | grep -vE '^federates:|exit 0 ')
[ -z "$bad_exit" ] && [ -s "$dir/summary.txt" ] && pass "summary.txt: every federate exit 0" \
  || fail "summary.txt: a federate did not exit 0: $bad_exit"

# Each sample of the rogue's first round: "expect TOPIC READER NEEDLE".
expects=0
while read -r _ topic reader needle; do
  expects=$((expects + 1))
  if grep -qE "${topic}: sample refused: (.* )?${needle}([^0-9]|\$)" "$dir/logs/$reader.log" 2>/dev/null; then
    pass "$reader refused $topic ($needle): $(grep -E "${topic}: sample refused: (.* )?${needle}([^0-9]|\$)" "$dir/logs/$reader.log" | head -1 | sed 's/.*sample refused: //')"
  else
    fail "$reader's log has no refusal of $topic ($needle)"
  fi
done < <(grep '^expect ' "$work/rogue.out")
[ $expects -ge 25 ] && pass "the rogue's first round: $expects bad samples, each looked for" \
  || fail "the rogue's first round: $expects expectations (31 wanted)"

if [ $failed -ne 0 ]; then
  for r in propulsion overland motion recorder; do
    echo "--- logs/$r.log (tail)"; tail -5 "$dir/logs/$r.log" 2>/dev/null
  done
  echo "--- rogue"; tail -5 "$work/rogue.err"
fi
echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
