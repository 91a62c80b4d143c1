#!/usr/bin/env bash
# federation_foreign_writer: a participant outside the federation
# (foreign_writer.c: no status of its own) writes on every topic of a
# running lockstep hover every case a shared training network can bring -
# NaN, infinities and 1e308 in every double, bad ticks and craft ids,
# valid-looking duplicates of the ticks to come, a flood of far-future
# ticks, a newcomer of another object model, second claimants of held
# roles, a flood of 100 status names, a role the federation does not
# have, control commands and requests from nobody's console, and samples
# of another build's types that DDS cannot deserialise (an enum out of
# range, a string over its bound) - while a stale status stays RUNNING to
# the end.  Checked: every federate keeps
# running and exits 0 in good time (nothing waits for the forged
# statuses), the CSV equals lcac-sim's byte for byte, and the refusals
# are counted: rejected > 0 for the readers of the data, the recorder's
# refused samples in summary.txt, each federate's log naming the newcomer
# refused with both hashes and the undecodable samples by topic, the
# recording's refused table holding those three.  Domain 117, loopback only, its own partition
# (lib.sh's Cyclone configuration: fifteen participants, eight federates,
# the launcher and the foreign writer's six, need more than Cyclone's
# default nine participant indices).
#     bash tests/federation/test_foreign_writer.sh LCAC_FEDERATION LCAC_SIM FOREIGN_WRITER
set -uo pipefail

if [ $# -ne 3 ]; then
  echo "usage: bash tests/federation/test_foreign_writer.sh LCAC_FEDERATION LCAC_SIM FOREIGN_WRITER" >&2
  exit 2
fi
fed=$1 sim=$2 foreign=$3
source "$(dirname "$0")/lib.sh"
foreign_pid="" fed_pid=""
trap 'for p in $foreign_pid $fed_pid; do kill "$p" 2>/dev/null; done; rm -rf "$work"' EXIT

domain=117
exercise="foreign-$$"
dir="$work/D"
"$sim" --scenario hover --out "$work/A.csv" --quiet > "$work/sim.out" 2>&1 \
  && pass "lcac-sim hover" || fail "lcac-sim hover: $(tail -3 "$work/sim.out")"

"$foreign" --domain $domain --exercise "$exercise" --timeout 150 \
  > "$work/foreign.out" 2> "$work/foreign.err" &
foreign_pid=$!
t0=$(date +%s)
"$fed" --scenario hover --mode lockstep --out "$dir" --timeout 60 \
  --domain $domain --exercise "$exercise" > "$work/fed.out" 2>&1 &
fed_pid=$!

fed_rc="" foreign_rc=""
for ((i = 0; i < 1800; i++)); do # 180 s at most; the launcher stops at 60 s a stalled input
  if [ -z "$fed_rc" ] && ! kill -0 $fed_pid 2>/dev/null; then
    wait $fed_pid; fed_rc=$?; fed_pid=""
  fi
  if [ -z "$foreign_rc" ] && ! kill -0 $foreign_pid 2>/dev/null; then
    wait $foreign_pid; foreign_rc=$?; foreign_pid=""
  fi
  [ -n "$fed_rc" ] && [ -n "$foreign_rc" ] && break
  sleep 0.1
done
for p in $fed_pid $foreign_pid; do kill "$p" 2>/dev/null; done
wall=$(( $(date +%s) - t0 ))
echo "time: ${wall} s (federation exit ${fed_rc:-killed}, foreign writer exit ${foreign_rc:-killed})"

[ "${fed_rc:-x}" = 0 ] && pass "the federation completed (exit 0) beside the foreign writer" \
  || { fail "the federation: exit ${fed_rc:-killed}"; tail -5 "$work/fed.out"; }
[ "${foreign_rc:-x}" = 0 ] && pass "the foreign writer wrote every case" \
  || { fail "the foreign writer: exit ${foreign_rc:-killed}"; tail -5 "$work/foreign.err"; }
for c in values ticks duplicate flood statuses control malformed; do
  n=$(awk -v c=$c '$1 == "case" && $2 == c {print $3}' "$work/foreign.out")
  [ "${n:-0}" -gt 0 ] && pass "case $c: $n samples written" || fail "case $c: nothing written"
done
# a hover of 600 frames runs in a few seconds: no federate waited for a
# forged status until its --timeout (60 s)
[ "$wall" -lt 45 ] && pass "no federate waited for a forged status (${wall} s)" \
  || fail "the run took ${wall} s: something waited for a forged status"
if cmp -s "$work/A.csv" "$dir/trajectory.csv"; then
  pass "the CSV equals lcac-sim's byte for byte ($(wc -l < "$work/A.csv") lines)"
else
  fail "the CSV differs from lcac-sim's"
fi

# summary.txt: "  ROLE  exit 0  last tick ..., rejected N"
for r in propulsion overland motion recorder; do
  line=$(grep -E "^  $r " "$dir/summary.txt" 2>/dev/null)
  n=$(sed -n 's/.*rejected \([0-9]*\).*/\1/p' <<< "$line")
  [ "${n:-0}" -gt 0 ] && pass "summary.txt: $r rejected $n samples" \
    || fail "summary.txt: $r rejected ${n:-nothing} ($line)"
done
bad_exit=$(sed -n '/^federates:/,$p' "$dir/summary.txt" 2>/dev/null | grep -vE '^federates:|exit 0 ')
[ -z "$bad_exit" ] && [ -s "$dir/summary.txt" ] && pass "summary.txt: every federate exit 0" \
  || fail "summary.txt: a federate did not exit 0: $bad_exit"
grep -q "^recorder refused: .*lcac_FanFlow [1-9]" "$dir/summary.txt" \
  && pass "summary.txt: $(grep '^recorder refused' "$dir/summary.txt" | cut -c1-120)" \
  || fail "summary.txt: no recorder refusals ($(grep '^recorder refused' "$dir/summary.txt"))"

# every federate: the newcomer refused (both hashes), the claimants refused,
# and never a federate refusing itself
for r in scenario weight visual media propulsion overland motion recorder; do
  log="$dir/logs/$r.log"
  grep -q "'overland-stale' (overland) refused, ignored from now on: object model hash 0x[0-9a-f]* differs from ours 0x[0-9a-f]*" "$log" \
    && pass "$r: the newcomer of another object model refused, both hashes named" \
    || fail "$r: no refusal of the stale newcomer in its log"
  grep -q "'recorder2' (recorder) refused.*role 'recorder' is held by" "$log" \
    && grep -q "'pilot' (pilot) refused.*role 'pilot' is held by 'scenario.pilot'" "$log" \
    && grep -q "'media-099' (media) refused" "$log" \
    && grep -q "'visitor' (observer) refused.*not a role of the federation" "$log" \
    && pass "$r: the second recorder, the pilot, the 100 media and the visitor refused" \
    || fail "$r: a forged claimant not refused in its log"
  ! grep -qE "refused itself|federate '$r' refused" "$log" \
    && pass "$r: never refused itself" || fail "$r: refused itself"
done
# the samples DDS could not deserialise: counted by every federate (each
# reads both topics) and recorded, topic only, in the refused table
for r in scenario weight visual media propulsion overland motion recorder; do
  grep -q "lcac_FederateStatus: 1 sample failed to deserialise" "$dir/logs/$r.log" \
    && grep -q "lcac_FederationControl: [12] samples\? failed to deserialise" "$dir/logs/$r.log" \
    && pass "$r: the undecodable status and control samples counted" \
    || fail "$r: the undecodable samples not counted in its log"
done
undecodable=$(sqlite3 "$dir/recording.sqlite" \
  "SELECT topic, count(*) FROM refused WHERE tick IS NULL AND reason LIKE 'failed to deserialise%'
   GROUP BY topic ORDER BY topic" 2>&1 | tr '\n' ' ')
[ "$undecodable" = "lcac_FederateStatus|1 lcac_FederationControl|2 " ] \
  && pass "the recording's refused table: the three undecodable samples ($undecodable)" \
  || fail "the recording's refused table: undecodable samples '$undecodable', expected status 1, control 2"

# the control commands of nobody: refused by every federate that reads them
for r in scenario propulsion overland motion; do
  grep -q "lcac_FederationControl: sample refused: from a participant not admitted" "$dir/logs/$r.log" \
    && pass "$r: the foreign control commands refused" \
    || fail "$r: no refusal of the foreign control commands"
done

if [ $failed -ne 0 ]; then
  for r in propulsion overland motion recorder scenario weight; do
    echo "--- logs/$r.log (tail)"; tail -5 "$dir/logs/$r.log" 2>/dev/null
  done
  echo "--- foreign writer"; tail -5 "$work/foreign.err"
fi
lib_finish
