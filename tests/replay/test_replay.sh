#!/usr/bin/env bash
# test_replay.sh - lcac-replay on loopback.  A lockstep run of hover cut to
# 5 s (150 frames) with lcac-dis beside it, then its recording replayed:
#   lockstep, lcac-dis beside it: the replay's trajectory.csv is the live
#     run's byte for byte, its recording holds the live run's samples value
#     for value (every column but the writer's timestamp), and lcac-dis
#     (a PDU every frame) sent the same PDUs, byte for byte: the time stamp
#     is the run's logical time past the hour, so it is the same too;
#   real time: the replay's frames span 5 s +- 0.5 s of wall time (its
#     recording's CraftState timestamps), and --pace 4 a quarter of that;
#   a pause and a resume (requests, as lcac-instructor sends them): the
#     ticks stop while paused and go on, none skipped; a seek back: the
#     ticks go on from the tick asked; both trajectories still the live
#     run's.
# Domains 171 to 176, a partition per run, UDP ports 30921 and 30922.
#
#   bash tests/replay/test_replay.sh LCAC_FEDERATION LCAC_REPLAY REPLAY_REQUEST
if [ $# -ne 3 ]; then
  echo "usage: bash tests/replay/test_replay.sh LCAC_FEDERATION LCAC_REPLAY REPLAY_REQUEST" >&2
  exit 2
fi
fed=$1 replay=$2 request=$3
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../federation/lib.sh"
dis=$(dirname "$fed")/lcac-dis
command -v node >/dev/null || { echo "FAIL: node is missing (apt-get install nodejs)"; exit 1; }
command -v sqlite3 >/dev/null || { echo "FAIL: sqlite3 is missing"; exit 1; }
run_args=(--scenario hover --duration 5)

# capture_start LABEL PORT / capture_stop: the datagrams to PORT as hex lines
capture_start() {
  node "$here/udp_capture.js" "$2" 300000 > "$work/$1.hex" 2> "$work/$1.capture" &
  capture=$!
  for _ in $(seq 100); do grep -q listening "$work/$1.capture" && break; sleep 0.1; done
}
capture_stop() {
  sleep 1 # the last datagrams
  kill -TERM "$capture" 2>/dev/null
  wait "$capture"
}

# same_samples A B: every replayed table of recording B holds A's rows,
# column for column but source_ts_ns (the writer's timestamp), as many
same_samples() {
  local t cols diff
  for t in $(sqlite3 "$1" "SELECT name FROM sqlite_master WHERE type = 'table' AND name LIKE
      'lcac_%' AND name NOT IN ('lcac_FederateStatus', 'lcac_FederationControl')"); do
    cols=$(sqlite3 "$1" "SELECT group_concat(name, ', ') FROM pragma_table_info('$t')
      WHERE name <> 'source_ts_ns'")
    diff=$(sqlite3 "$2" "ATTACH '$1' AS a;
      SELECT (SELECT count(*) FROM $t) - (SELECT count(*) FROM a.$t)
        + (SELECT count(*) FROM (SELECT $cols FROM $t EXCEPT SELECT $cols FROM a.$t))
        + (SELECT count(*) FROM (SELECT $cols FROM a.$t EXCEPT SELECT $cols FROM $t))")
    [ "$diff" = 0 ] || { echo "  $t differs ($diff)"; return 1; }
  done
}

# span DB: seconds from the first CraftState to the last, by their writer
span() {
  sqlite3 "$1" "SELECT printf('%.3f', (max(source_ts_ns) - min(source_ts_ns)) / 1e9)
    FROM lcac_CraftState"
}

# the live run, lcac-dis beside it
capture_start live 30921
timed live timeout -k 5 300 "$fed" "${run_args[@]}" --mode lockstep --domain 171 \
  --exercise "replay-$$-live" --out "$work/live" --timeout 60 --dis 127.0.0.1:30921 \
  --dis-every-frame
rc=$?
capture_stop
check "the live lockstep run completed (exit $rc)" test "$rc" -eq 0
live_pdus=$(wc -l < "$work/live.hex")
check "the live run's gateway sent a PDU a frame ($live_pdus)" test "$live_pdus" -eq 150

# lockstep replay, with its own lcac-dis
capture_start lock 30922
timeout -k 5 300 "$dis" --dis 127.0.0.1:30922 --every-frame "${run_args[@]}" --mode lockstep \
  --domain 172 \
  --exercise "replay-$$-lock" --timeout 60 > "$work/lock.dis.log" 2>&1 &
gateway=$!
timed lock timeout -k 5 300 "$replay" --recording "$work/live/recording.sqlite" \
  --out "$work/lock" --pace lockstep --wait-for dis --domain 172 --exercise "replay-$$-lock" \
  --timeout 60
rc=$?
wait "$gateway"; dis_rc=$?
capture_stop
check "lockstep: the replay completed (exit $rc), and its gateway (exit $dis_rc)" \
  test "$rc" -eq 0 -a "$dis_rc" -eq 0
check "lockstep: the trajectory equals the live run's byte for byte" \
  cmp "$work/live/trajectory.csv" "$work/lock/trajectory.csv"
check "lockstep: the recording holds the live run's samples, value for value" \
  same_samples "$work/live/recording.sqlite" "$work/lock/recording.sqlite"
check "lockstep: the gateway sent as many PDUs ($(wc -l < "$work/lock.hex") vs $live_pdus)" \
  test "$(wc -l < "$work/lock.hex")" -eq "$live_pdus"
check "lockstep: the PDUs equal the live run's byte for byte" cmp "$work/live.hex" "$work/lock.hex"
grep -h "done in\|frames/s" "$work/live.out" "$work/lock.out" | sed 's/^/  /'

# real time, then four times real time
timed realtime timeout -k 5 120 "$replay" --recording "$work/live/recording.sqlite" \
  --out "$work/rt" --pace realtime --domain 173 --exercise "replay-$$-rt" --timeout 30
rc=$?
rt_span=$(span "$work/rt/recording.sqlite")
echo "  real time: the frames span $rt_span s"
check "realtime: completed (exit $rc), the trajectory the live run's" \
  cmp "$work/live/trajectory.csv" "$work/rt/trajectory.csv"
check "realtime: 150 frames in 5 s +- 0.5 s ($rt_span s)" \
  awk -v s="$rt_span" 'BEGIN { exit !(s >= 4.5 && s <= 5.5) }'
timed pace4 timeout -k 5 120 "$replay" --recording "$work/live/recording.sqlite" \
  --out "$work/p4" --pace 4 --domain 174 --exercise "replay-$$-p4" --timeout 30
rc=$?
p4_span=$(span "$work/p4/recording.sqlite")
echo "  --pace 4: the frames span $p4_span s"
check "--pace 4: completed (exit $rc), the trajectory the live run's" \
  cmp "$work/live/trajectory.csv" "$work/p4/trajectory.csv"
check "--pace 4: about a quarter of real time ($p4_span s of $rt_span s)" \
  awk -v s="$p4_span" -v r="$rt_span" 'BEGIN { exit !(s >= 0.2 * r && s <= 0.3 * r) }'

# wait_started LOG: until the replay has given START (20 s at most)
wait_started() {
  for _ in $(seq 200); do grep -q "START at tick 0" "$1" 2>/dev/null && return 0; sleep 0.1; done
  return 1
}

# pause and resume in real time: no tick while paused, none skipped
"$replay" --recording "$work/live/recording.sqlite" --out "$work/pause" --pace realtime \
  --domain 175 --exercise "replay-$$-pause" --timeout 30 > "$work/pause.out" 2>&1 &
player=$!
wait_started "$work/pause.out"
sleep 1.5
"$request" 175 "replay-$$-pause" freeze > "$work/freeze.out" 2>&1
sleep 2
"$request" 175 "replay-$$-pause" run > "$work/run.out" 2>&1
timeout 60 tail --pid="$player" -f /dev/null
wait "$player"; rc=$?
check "pause: the replay completed (exit $rc), the trajectory the live run's" \
  cmp "$work/live/trajectory.csv" "$work/pause/trajectory.csv"
check "pause: paused and resumed at one tick" \
  bash -c 'f=$(grep -o "paused at tick [0-9]*" "$1" | grep -o "[0-9]*$") &&
    grep -q "resumed at tick $f after" "$1"' _ "$work/pause.out"
gaps=$(sqlite3 "$work/pause/recording.sqlite" "SELECT
    sum(tick - prev_tick <> 5), sum(ts - prev_ts > 1.5e9) FROM (SELECT tick, source_ts_ns AS ts,
    lag(tick) OVER (ORDER BY rowid) AS prev_tick, lag(source_ts_ns) OVER (ORDER BY rowid) AS prev_ts
    FROM lcac_CraftState) WHERE prev_tick IS NOT NULL")
echo "  pause: ticks out of step, gaps over 1.5 s between states: $gaps"
check "pause: one gap of the pause between two states a frame apart, every tick once" \
  test "$gaps" = "0|1"

# a seek back, from about tick 450 to tick 150
"$replay" --recording "$work/live/recording.sqlite" --out "$work/seek" --pace realtime \
  --domain 176 --exercise "replay-$$-seek" --timeout 30 > "$work/seek.out" 2>&1 &
player=$!
wait_started "$work/seek.out"
sleep 3
"$request" 176 "replay-$$-seek" seek 152 > "$work/seekreq.out" 2>&1
timeout 60 tail --pid="$player" -f /dev/null
wait "$player"; rc=$?
check "seek: the replay completed (exit $rc), the trajectory the live run's" \
  cmp "$work/live/trajectory.csv" "$work/seek/trajectory.csv"
check "seek: the replay went on from tick 150 (152 rounded to its frame)" \
  grep -q "going on from tick 150" "$work/seek.out"
back=$(sqlite3 "$work/seek/recording.sqlite" "SELECT group_concat(tick) FROM (SELECT tick,
    lag(tick) OVER (ORDER BY rowid) AS prev FROM lcac_CraftState) WHERE tick < prev")
check "seek: the recorded states go back once, to tick 150 ($back)" test "$back" = 150

lib_finish
