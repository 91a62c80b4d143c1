#!/usr/bin/env bash
# federation_standby: hot standbys of the overland and motion federates
# (README.md, "Faults").  lcac-federation --standby overland,motion starts a
# second overland and a second motion ("overland-standby", "motion-standby",
# ownership strength 10 against the primary's 20, fed_standby.h) beside the
# eight.  In the middle of a lockstep beach run one primary is killed with
# SIGKILL (overland in one run, motion in another).  Oracles:
#   - the run completes, and its CSV equals lcac-sim's byte for byte (and so
#     the undisturbed run's): the standby's forces are the primary's, and
#     the frames whose forces the ownership had dropped were republished
#     (with its takeover writer, strength 30: fed_standby.h);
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

# ---- a primary killed ---------------------------------------------------------------
# kill_run ROLE N: run beach with standbys of overland and motion, SIGKILL
# the primary ROLE once the run is past tick 1500, check what follows
kill_run() {
  local role=$1 n=$2 ex="standby-$$-$2" dir="$work/kill-$1" primary="" k p
  "$fed" --scenario beach --standby overland,motion --out "$dir" --timeout 120 --domain $domain \
    --exercise "$ex" > "$work/kill-$role.out" 2>&1 &
  local run=$!
  for ((k = 0; k < 1000; k++)); do # the primary, once the run is past tick 1500
    if grep -qE "\(tick (1[5-9][0-9]{2}|[2-9][0-9]{3})\)" "$work/kill-$role.out" 2>/dev/null; then
      for p in $(pgrep -f "lcac-$role .*--exercise $ex( |$)"); do
        tr '\0' ' ' < /proc/$p/cmdline | grep -q -- "--standby" || primary=$p
      done
      break
    fi
    sleep 0.01
  done
  if [ -n "$primary" ]; then
    kill -KILL "$primary" && pass "$role: the primary (pid $primary) killed with SIGKILL mid-run"
  else
    fail "$role: no primary found mid-run"
  fi
  wait $run
  grep -qE "^  $role +killed by signal 9" "$dir/summary.txt" && pass "$role: the summary shows the primary killed by signal 9" \
    || fail "$role: the summary does not show the primary killed"
  local others
  others=$(grep -E "^  [a-z-]+ +exit [1-9]" "$dir/summary.txt")
  [ -z "$others" ] && pass "$role: every other federate, both standbys included, exit 0" || fail "$role: others failed: $others"
  local took
  took=$(grep -h "took over from '$role'" "$dir/logs/$role-standby.log")
  [ -n "$took" ] && pass "$role: the standby took over: ${took#*] }" || fail "$role: the standby did not say it took over"
  grep -q "'$role' ($role) lost liveliness" "$dir/logs/recorder.log" \
    && pass "$role: the recorder reported the primary's loss of liveliness" || fail "$role: the primary's loss not reported"
  check "$role: after the kill, the CSV equals lcac-sim's byte for byte" cmp -s "$work/beach.csv" "$dir/trajectory.csv"
}
kill_run overland 2
kill_run motion 3
lib_finish
