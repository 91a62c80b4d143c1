#!/usr/bin/env bash
# federation_standby: hot standby of the overland federate (issue 5,
# "Faults").  lcac-federation --standby overland starts a second overland
# ("overland-standby", ownership strength 10 against the primary's 20,
# fed_standby.h) beside the eight.  In the middle of a lockstep beach run the
# primary is killed with SIGKILL.  Oracles:
#   - the run completes, and its CSV equals lcac-sim's byte for byte (and so
#     the undisturbed run's): the standby's forces are the primary's, and
#     the frames whose forces the ownership had dropped were republished;
#   - the standby says it took over, the others report the primary's loss
#     of liveliness, and only the primary died (by signal 9);
#   - without the kill, the run with a standby is lcac-sim's too.
#     bash tests/federation/test_standby.sh LCAC_FEDERATION LCAC_SIM
set -uo pipefail
if [ $# -ne 2 ]; then
  echo "usage: bash tests/federation/test_standby.sh LCAC_FEDERATION LCAC_SIM" >&2
  exit 2
fi
fed=$1 sim=$2
. "$(dirname "$0")/lib.sh"
domain=114
timed sim "$sim" --scenario beach --out "$work/beach.csv" --quiet || fail "lcac-sim beach"

# ---- undisturbed, with a standby ------------------------------------------------
if timed calm "$fed" --scenario beach --standby overland --out "$work/calm" --timeout 120 \
     --domain $domain --exercise "standby-$$-1"; then
  pass "undisturbed: the run with a standby completed, every federate exit 0"
else
  fail "undisturbed: the run failed"; tail -4 "$work/calm.out"
fi
check "undisturbed: the CSV equals lcac-sim's byte for byte" cmp -s "$work/beach.csv" "$work/calm/trajectory.csv"

# ---- the primary killed ----------------------------------------------------------
ex="standby-$$-2" dir="$work/kill"
"$fed" --scenario beach --standby overland --out "$dir" --timeout 120 --domain $domain \
  --exercise "$ex" > "$work/kill.out" 2>&1 &
run=$!
primary=""
for ((k = 0; k < 1000; k++)); do # the primary, once the run is past tick 1500
  if grep -qE "\(tick (1[5-9][0-9]{2}|[2-9][0-9]{3})\)" "$work/kill.out" 2>/dev/null; then
    for p in $(pgrep -f "lcac-overland .*--exercise $ex( |$)"); do
      tr '\0' ' ' < /proc/$p/cmdline | grep -q -- "--standby" || primary=$p
    done
    break
  fi
  sleep 0.01
done
if [ -n "$primary" ]; then
  kill -KILL "$primary" && pass "the primary overland (pid $primary) killed with SIGKILL mid-run"
else
  fail "no primary overland found mid-run"
fi
wait $run
grep -q "overland .*killed by signal 9" "$dir/summary.txt" && pass "the summary shows the primary killed by signal 9" \
  || fail "the summary does not show the primary killed"
others=$(grep -E "^  [a-z-]+ +exit [1-9]" "$dir/summary.txt")
[ -z "$others" ] && pass "every other federate, the standby included, exit 0" || fail "others failed: $others"
took=$(grep -h "took over from 'overland'" "$dir/logs/overland-standby.log")
[ -n "$took" ] && pass "the standby took over: ${took#*] }" || fail "the standby did not say it took over"
grep -q "'overland' (overland) lost liveliness" "$dir/logs/motion.log" \
  && pass "motion reported the primary's loss of liveliness" || fail "motion did not report the primary lost"
check "after the kill, the CSV equals lcac-sim's byte for byte" cmp -s "$work/beach.csv" "$dir/trajectory.csv"
lib_finish
