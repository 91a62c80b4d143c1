#!/usr/bin/env bash
# federation_stall: a federate that stops publishing, stalled but not dead
# (README.md, "Faults").  The motion federate is stopped with SIGSTOP in the
# middle of a lockstep beach run:
#   - for 3 s, then SIGCONT: the others report the missed deadline on
#     CraftState, say every 2 s that they wait for it from motion (with its
#     last state and tick), and the run then completes with lcac-sim's CSV
#     byte for byte: the federation waited, nothing was lost;
#   - for longer than the federates' input timeout (--input-timeout 8, the
#     run's bound 30 s): the federation gives up with a message naming the
#     topic, the tick and motion, and lcac-federation ends by itself, failed,
#     before its own bound (so the federates, not the launcher, gave up).
# And the recorder, nobody's input, stopped for 3 s: the writers keep only
# their last 64 samples per craft, so the lockstep scenario holds the frames
# until it catches up (scenario.c), says so, and nothing is lost.
#     bash tests/federation/test_stall.sh LCAC_FEDERATION LCAC_SIM
set -uo pipefail
if [ $# -ne 2 ]; then
  echo "usage: bash tests/federation/test_stall.sh LCAC_FEDERATION LCAC_SIM" >&2
  exit 2
fi
fed=$1 sim=$2
. "$(dirname "$0")/lib.sh"
domain=115
timed sim "$sim" --scenario beach --out "$work/beach.csv" --quiet || fail "lcac-sim beach"

# role_pid ROLE EXERCISE: the federate ROLE of that exercise, waited for up to 20 s
role_pid() {
  local k pid
  for ((k = 0; k < 200; k++)); do
    pid=$(pgrep -f "lcac-$1 .*--exercise $2( |$)" | head -1)
    [ -n "$pid" ] && { echo "$pid"; return 0; }
    sleep 0.1
  done
  return 1
}
# wait_frames OUT: until the launcher's progress shows a tick past 300 (the run is going)
wait_frames() {
  local k
  for ((k = 0; k < 600; k++)); do
    grep -qE "\(tick ([3-9][0-9]{2}|[0-9]{4,})\)" "$1" 2>/dev/null && return 0
    sleep 0.02
  done
  return 1
}

# stop_3s ROLE EXERCISE NAME: a lockstep beach run into $work/NAME, its ROLE
# federate stopped for 3 s once the run is going; the run's exit status
stop_3s() {
  local role=$1 ex=$2 name=$3 run pid
  mkdir -p "$work/$name"
  "$fed" --scenario beach --out "$work/$name" --timeout 120 --domain $domain --exercise "$ex" \
    > "$work/$name.out" 2>&1 &
  run=$!
  pid=$(role_pid "$role" "$ex") || fail "no $role federate"
  wait_frames "$work/$name.out" || fail "the run did not start"
  kill -STOP "$pid"; sleep 3; kill -CONT "$pid"
  wait $run || { tail -5 "$work/$name.out"; return 1; }
}

# ---- a 3 s stall --------------------------------------------------------------
dir="$work/short"
if stop_3s motion "stall-$$-1" short; then pass "3 s stall: the run completed after motion went on"; else fail "3 s stall: the run failed"; fi
grep -h "deadline missed" "$dir"/logs/*.log | grep -q "lcac_CraftState.*from motion" \
  && pass "3 s stall: a missed deadline on lcac_CraftState from motion was reported" \
  || fail "3 s stall: no missed deadline reported on lcac_CraftState"
grep -hE "waiting [0-9]+ s for lcac_CraftState tick [0-9]+ from motion \(RUNNING at tick [0-9]+" \
  "$dir"/logs/*.log | head -2 | sed 's/^/  /'
grep -qhE "waiting [0-9]+ s for lcac_CraftState tick [0-9]+ from motion" "$dir"/logs/*.log \
  && pass "3 s stall: the federates said they wait for motion's CraftState" \
  || fail "3 s stall: nobody said who it waits for"
check "3 s stall: the CSV equals lcac-sim's byte for byte" cmp -s "$work/beach.csv" "$dir/trajectory.csv"

# ---- a stall past the timeout --------------------------------------------------
ex="stall-$$-2" dir="$work/long"
mkdir -p "$dir"
t0=$(date +%s)
"$fed" --scenario beach --out "$dir" --timeout 30 --input-timeout 8 --domain $domain --exercise "$ex" \
  > "$work/long.out" 2>&1 &
run=$!
pid=$(role_pid motion "$ex") || fail "no motion federate"
wait_frames "$work/long.out" || fail "the run did not start"
kill -STOP "$pid"
wait $run; rc=$?
kill -CONT "$pid" 2>/dev/null; kill -KILL "$pid" 2>/dev/null
t1=$(date +%s)
[ $rc -ne 0 ] && pass "long stall: lcac-federation failed (exit $rc) after $((t1 - t0)) s, by itself" \
  || fail "long stall: lcac-federation reported success"
[ $((t1 - t0)) -le 40 ] && pass "long stall: ended within 40 s" || fail "long stall: took $((t1 - t0)) s"
! grep -q "timeout after" "$work/long.out" && pass "long stall: the federates gave up, not the launcher's bound" \
  || fail "long stall: the launcher's own 30 s bound ended it: $(grep "timeout after" "$work/long.out")"
msg=$(grep -hE "no lcac_CraftState for tick [0-9]+ within [0-9.]+ s: motion .* stalled or gone" "$dir"/logs/*.log | head -1)
[ -n "$msg" ] && pass "long stall: the message names the topic, the tick and motion: ${msg#*] }" \
  || fail "long stall: no message naming motion"
# ---- the recorder stopped for 3 s ------------------------------------------------
dir="$work/recorder"
if stop_3s recorder "stall-$$-3" recorder; then pass "recorder stopped 3 s: the run completed"; else fail "recorder stopped 3 s: the run failed"; fi
msg=$(grep -hE "waiting [0-9]+ s for a recorder at tick [0-9]+" "$dir"/logs/scenario.log | head -1)
[ -n "$msg" ] && pass "recorder stopped 3 s: the scenario held the frames: ${msg#*] }" \
  || fail "recorder stopped 3 s: the scenario did not wait for the recorder"
check "recorder stopped 3 s: the CSV equals lcac-sim's byte for byte" \
  cmp -s "$work/beach.csv" "$dir/trajectory.csv"
lib_finish
