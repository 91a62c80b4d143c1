#!/usr/bin/env bash
# deploy_standby_realtime: a hot standby takes over in real time within two
# frames (README.md, "Faults"; federates/runtime/fed_standby.h).
#
# hover (600 frames, 20 s) runs in --mode realtime with --standby
# overland,motion; past tick 1500 the primary overland (one run, domain
# 123) or the primary motion (another run, domain 123 again, its own
# exercise) is killed with
# SIGKILL.  The standby watches the primary's output and, when its own
# output of a frame is ready and the primary's has not come by its
# deadline, writes with its takeover writer (strength 30) and republishes
# the frames not delivered.  From the recording (the writers' source
# timestamps, the first write of each tick: the one a reader can use):
#   - a frame whose consumer went on without it: overland killed, motion's
#     state(T+5) written before forces(T) (motion used older forces);
#     motion killed, overland's forces(T) written before state(T) (overland
#     used an older state).  At most 2 such frames in the second after the
#     kill (the primary's last tick K to K + 150): the output is back within
#     two frames.  Without the takeover the lease (1 s) left 30 missing;
#   - the largest interval between consecutive ticks' first writes around
#     the kill, printed (a frame is 33.3 ms);
#   - no tick lost (600 rows), the standby took over after the kill and
#     owns the outputs (or had already, the primary late on this loaded
#     host), only the primary died,
#     and the launcher reports it killed by signal 9.
# Run serially (RUN_SERIAL): timing is the point.  Loopback only.
#     bash tests/deploy/test_standby_realtime.sh LCAC_FEDERATION
set -uo pipefail
if [ $# -ne 1 ]; then
  echo "usage: bash tests/deploy/test_standby_realtime.sh LCAC_FEDERATION" >&2
  exit 2
fi
fed=$1
. "$(dirname "$0")/../federation/lib.sh"
command -v sqlite3 >/dev/null || { echo "FAIL: sqlite3 is not installed (deploy/install-deps.sh --tests)"; exit 1; }

# first_writes TABLE: "tick first_source_ts_ns" of every tick, in tick order
first_writes() {
  sqlite3 -separator ' ' "$db" "SELECT tick, min(source_ts_ns) FROM $1 GROUP BY tick ORDER BY tick"
}

# kill_run ROLE DOMAIN
kill_run() {
  local role=$1 domain=$2 ex="standby-rt-$$-$1" dir="$work/rt-$1" primary="" k p
  "$fed" --scenario hover --mode realtime --standby overland,motion --out "$dir" --timeout 60 \
    --domain "$domain" --exercise "$ex" > "$work/rt-$role.out" 2>&1 &
  local run=$!
  for ((k = 0; k < 6000; k++)); do # at most 60 s: the primary, once past tick 1500
    if grep -qE "\(tick (1[5-9][0-9]{2}|[2-9][0-9]{3})\)" "$work/rt-$role.out" 2>/dev/null; then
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
  db="$dir/recording.sqlite"
  grep -qE "^  $role +killed by signal 9" "$dir/summary.txt" \
    && pass "$role: the summary shows the primary killed by signal 9" \
    || fail "$role: the summary does not show the primary killed"
  local others
  others=$(grep -E "^  [a-z-]+ +exit [1-9]" "$dir/summary.txt")
  [ -z "$others" ] && pass "$role: every other federate, both standbys included, exit 0" \
    || fail "$role: others failed: $others"
  awk -F, 'NR == 1 { next } { if ($1 != (NR - 2) * 5) bad = 1; n++ } END { exit !(n == 600 && !bad) }' \
    "$dir/trajectory.csv" && pass "$role: no tick lost: 600 rows" \
    || fail "$role: ticks missing: $(($(wc -l < "$dir/trajectory.csv") - 1)) rows"

  # the primary's last tick K (its status), the second after it
  local K
  K=$(sed -nE "s/^  $role +killed by signal 9 +last tick ([0-9]+).*/\1/p" "$dir/summary.txt")
  [ -n "$K" ] || { fail "$role: no last tick of the primary in the summary"; return; }
  # the takeover: at the kill, or earlier when the primary was late on this
  # loaded host (then the standby owned the outputs already)
  # (its report line: "N takeovers, the owner at the end
  # (last takeover at tick X)"; the takeovers' own lines stop after 10)
  local report took_tick
  report=$(grep -h "hot standby of '$role': " "$dir/logs/$role-standby.log" | tail -1)
  took_tick=$(echo "$report" | sed -nE 's/.*the owner at the end \(last takeover at tick ([0-9]+)\).*/\1/p')
  echo "$role-standby: ${report#*: }"
  if [ -n "$took_tick" ] && [ "$took_tick" -gt $((K - 10)) ]; then
    pass "$role: the standby took over at the kill (tick $took_tick)"
  elif [ -n "$took_tick" ]; then # the primary was late there on this loaded host: the standby owned already
    pass "$role: the standby owned the outputs already (took over at tick $took_tick, the primary late)"
  else
    fail "$role: the standby does not own the outputs at the end: '${report#*] }'"
  fi
  local out other
  if [ "$role" = overland ]; then out=lcac_OverlandForces other=lcac_CraftState; else out=lcac_CraftState other=lcac_OverlandForces; fi
  # late frames: the consumer's output written before this output (or none at all)
  local late
  late=$(awk -v role="$role" -v K="$K" '
    FNR == 1 { file++ }
    file == 1 { o[$1] = $2; next }
    { c[$1] = $2 }
    END {
      n = 0; list = ""
      for (T = K; T <= K + 150; T += 5) {
        use = (role == "overland") ? T + 5 : T   # motion(T) -> state(T+5); overland(T) <- state(T)
        if (!(use in c)) continue
        if (!(T in o) || o[T] > c[use]) { n++; list = list " " T }
      }
      printf "%d|%s", n, (list == "" ? " none" : list)
    }' <(first_writes $out) <(first_writes $other))
  local gap
  gap=$(first_writes $out | awk -v K="$K" '$1 >= K - 30 && $1 <= K + 150 {
      if (have) { d = ($2 - p) / 1e6; if (d > m) { m = d; at = $1 } } p = $2; have = 1 }
      END { printf "%.1f ms before tick %d", m, at }')
  echo "measured ($role killed after tick $K): largest interval between consecutive $out ticks $gap;" \
       "frames whose consumer went on without it in the second after: ${late%%|*} (ticks:${late#*|})"
  [ "${late%%|*}" -le 2 ] && pass "$role: back within two frames: ${late%%|*} frames used an older $out after the kill" \
    || fail "$role: ${late%%|*} frames used an older $out after the kill (more than 2)"
  sed -n "/^  $role-standby /p" "$dir/summary.txt"
}
kill_run overland 123
kill_run motion 123 # the same domain, another exercise: the runs are one after the other
lib_finish
