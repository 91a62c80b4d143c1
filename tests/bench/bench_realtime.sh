#!/usr/bin/env bash
# bench_realtime.sh - the federation in real time for 60 s: period error,
# missed deadlines and latencies (issue 6, "Benchmarks").
#
# Runs the scenario (beach: 60 s, 1800 frames) with --mode realtime REPEAT
# times and prints a table per run and the medians.  A benchmark, not a
# test: it prints figures and exits 0 unless a run could not be made at all.
#
# The figures:
#   release error  per federate, from summary.txt (its status): |release -
#                schedule| p50/p99/max of its frame releases, 30 Hz (scenario,
#                media, propulsion, overland, motion) and 50 Hz (visual);
#                with its late inputs and missed deadlines (the QoS deadline,
#                3 periods, counted by DDS).
#   period error from the recording's writer timestamps (CLOCK_REALTIME):
#                |ts(T+5) - ts(T) - 1/30 s| of CraftState (motion) and
#                |ts(t+3) - ts(t) - 1/50 s| of TerrainPoints (visual), p50/
#                p99/max: the jitter an outside subscriber sees.
#   state->forces  OverlandForces(T).ts - CraftState(T).ts over every T, p50/p99.
#                CraftState(T) is published by motion at the end of frame
#                T-5's chain, and overland computes forces(T) after frame T's
#                release, so this is about one period by the schedule's
#                design (federates/README.md), not a transport delay.
#   release->forces  OverlandForces(T).ts - schedule(T), schedule(T) = START's
#                wall time + T/150 s (the FederationControl START sample in the
#                recording): how long after its release frame T's forces are
#                out (scenario -> propulsion -> overland, 2 hops + 3 steps).
#   state->state  CraftState(T+5).ts - CraftState(T).ts, p50/p99: the whole
#                frame's chain from one state to the next (about one period
#                in real time); release->state = CraftState(T+5).ts -
#                schedule(T): the chain within frame T (scenario ->
#                propulsion -> overland -> motion, 3 hops + 4 steps).
# release-> figures are left out ("-") if the recording holds a command other
# than START (a FREEZE or RESET moves the schedule).
#
# Usage: bash tests/bench/bench_realtime.sh [--scenario S] [--repeat N]
#          [--hosting processes|threads] [--out DIR]
# The federation is $LCAC_BUILD/federates/lcac-federation (default build/).
# Each run is bounded by the launcher's --timeout (the scenario's length
# + 60 s) and by timeout(1); beach: about 65 s a run.
# Domains 96..99 (96+i), partitions bench-rt-PID-i, loopback only.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
. "$here/bench_lib.sh"

usage() { sed -n '/^# Usage:/,/^# Domains/p' "$0" | sed 's/^# \{0,1\}//'; }
scenario=beach repeat=3 out= hosting=processes
while [ $# -gt 0 ]; do
  case $1 in
    --scenario) scenario=${2:?--scenario needs a name}; shift 2 ;;
    --repeat) repeat=${2:?--repeat needs a count}; shift 2 ;;
    --hosting) hosting=${2:?--hosting needs processes or threads}; shift 2 ;;
    --out) out=${2:?--out needs a folder}; shift 2 ;;
    --help|-h) usage; exit 0 ;;
    *) echo "bench_realtime: unknown option '$1' (--help)" >&2; exit 2 ;;
  esac
done
case $repeat in ''|*[!0-9]*) echo "bench_realtime: --repeat '$repeat' is not a count" >&2; exit 2 ;; esac
[ "$repeat" -ge 1 ] && [ "$repeat" -le 3 ] || { echo "bench_realtime: --repeat must be 1..3 (domains 97..99)" >&2; exit 2; }
case $hosting in processes|threads) ;; *) echo "bench_realtime: --hosting '$hosting': processes or threads" >&2; exit 2 ;; esac
fed=$(bench_find_fed "$root") || exit 1
for tool in sqlite3 timeout; do
  command -v $tool >/dev/null || { echo "bench_realtime: $tool is not installed (deploy/install-deps.sh)" >&2; exit 1; }
done
out=${out:-$(mktemp -d /tmp/bench-realtime.XXXXXX)}
mkdir -p "$out" || exit 1
export CYCLONEDDS_URI="file://$root/deploy/cyclonedds/loopback.xml"
# the run's bound: the scenario's length (lcac-sim would say; beach is 60 s)
# plus start-up and the recorder's end, generously
bound=180

roles="scenario visual media propulsion overland motion"
# query DB SQL: the latencies in us, one a line, through bench_pct
q() { sqlite3 "$1" "$2" | bench_pct; }

: >"$out/fed.txt"; : >"$out/lat.txt"
echo "bench_realtime: $scenario in real time, $hosting, $repeat runs; $(nproc) cores; results in $out"
for i in $(seq 1 "$repeat"); do
  dir="$out/run-$i" load=$(bench_load)
  timeout $((bound + 30)) "$fed" --scenario "$scenario" --mode realtime --hosting "$hosting" --out "$dir" \
    --domain $((96 + i)) --exercise "bench-rt-$$-$i" --timeout $bound >"$out/run-$i.log" 2>&1
  rc=$?
  sum="$dir/summary.txt" db="$dir/recording.sqlite"
  if [ ! -s "$sum" ] || ! sqlite3 "$db" "SELECT 1 FROM lcac_CraftState LIMIT 1" >/dev/null 2>&1; then
    echo "bench_realtime: run $i left no summary or recording (exit $rc): $out/run-$i.log" >&2
    tail -3 "$out/run-$i.log" >&2
    continue
  fi
  [ $rc = 0 ] || echo "bench_realtime: run $i: the launcher exited $rc ($out/run-$i.log); figures from what it left" >&2
  # "  ROLE exit 0   last tick N, late inputs N, missed deadlines N, ..." and
  # "  ROLE mean period P ms (F Hz), error p50 A p99 B max C ms"
  for r in $roles; do
    awk -v r="$r" -v i="$i" -v l="$load" '
      $1 == r && /late inputs/ { for (k = 1; k <= NF; k++) { if ($k == "inputs") late = $(k + 1); if ($k == "deadlines") miss = $(k + 1) }
                                 sub(/,/, "", late); sub(/,/, "", miss) }
      $1 == r && /mean period/ { for (k = 1; k <= NF; k++) { if ($k == "period") per = $(k + 1); if ($k == "p50") a = $(k + 1)
                                 if ($k == "p99") b = $(k + 1); if ($k == "max") c = $(k + 1) } }
      END { printf "%d %s %s %s %s %s %s %s %s\n", i, r, per, a, b, c, late, miss, l }' "$sum" >>"$out/fed.txt"
  done
  ncmd=$(sqlite3 "$db" "SELECT count(*) FROM lcac_FederationControl")
  t0=$(sqlite3 "$db" "SELECT wall_time_ns FROM lcac_FederationControl ORDER BY source_ts_ns LIMIT 1")
  [ "$ncmd" = 1 ] && [ -n "$t0" ] && [ "$t0" != 0 ] || t0=
  cs="lcac_CraftState"
  per30=$(q "$db" "SELECT abs((b.source_ts_ns - a.source_ts_ns) - 1e9 / 30) / 1000.0 FROM $cs a
                   JOIN $cs b ON b.tick = a.tick + 5 AND b.craft_id = a.craft_id")
  per50=$(q "$db" "SELECT abs((b.source_ts_ns - a.source_ts_ns) - 1e9 / 50) / 1000.0 FROM lcac_TerrainPoints a
                   JOIN lcac_TerrainPoints b ON b.tick = a.tick + 3 AND b.craft_id = a.craft_id")
  s2f=$(q "$db" "SELECT (f.source_ts_ns - s.source_ts_ns) / 1000.0 FROM $cs s
                 JOIN lcac_OverlandForces f ON f.tick = s.tick AND f.craft_id = s.craft_id")
  s2s=$(q "$db" "SELECT (b.source_ts_ns - a.source_ts_ns) / 1000.0 FROM $cs a
                 JOIN $cs b ON b.tick = a.tick + 5 AND b.craft_id = a.craft_id")
  if [ -n "$t0" ]; then
    # schedule(T) = t0 + T * 1e9 / 150 ns, exactly: T * 20000000 / 3
    r2f=$(q "$db" "SELECT (source_ts_ns - ($t0 + tick * 20000000 / 3)) / 1000.0 FROM lcac_OverlandForces")
    r2s=$(q "$db" "SELECT (source_ts_ns - ($t0 + (tick - 5) * 20000000 / 3)) / 1000.0 FROM $cs WHERE tick >= 5")
  else
    r2f="- - - 0" r2s="- - - 0"
  fi
  frames=$(sqlite3 "$db" "SELECT count(*) FROM $cs")
  echo "$i $frames $per30 $per50 $s2f $r2f $s2s $r2s $load $rc" >>"$out/lat.txt"
done

[ -s "$out/lat.txt" ] || { echo "bench_realtime: no run completed"; exit 1; }
echo
echo "each federate's frame releases (summary.txt; |release - schedule| in ms; load = 1-min load average at the run's start):"
printf "%3s %-10s %11s %8s %8s %8s %6s %7s %5s\n" run federate "period ms" "err p50" "err p99" "err max" late missed load
awk '{ printf "%3s %-10s %11s %8s %8s %8s %6s %7s %5s\n", $1, $2, $3, $4, $5, $6, $7, $8, $9 }' "$out/fed.txt"
echo
echo "from the recording (us): period error |interval - period| of CraftState (30 Hz) and TerrainPoints (50 Hz); latencies"
printf "%3s %6s | %-22s | %-22s | %-13s | %-13s | %-13s | %-13s | %5s %s\n" run frames "30 Hz p50 p99 max" "50 Hz p50 p99 max" \
  "state->forces" "release->forc" "state->state" "release->stat" load exit
awk 'function f(x) { return x == "-" ? "-" : sprintf("%.0f", x) }
     { printf "%3s %6s | %6s %7s %7s | %6s %7s %7s | %6s %6s | %6s %6s | %6s %6s | %6s %6s | %5s %s\n",
       $1, $2, f($3), f($4), f($5), f($7), f($8), f($9), f($11), f($12), f($15), f($16), f($19), f($20),
       f($23), f($24), $27, $28 }' "$out/lat.txt"

med() { awk -v c="$1" '{ print $c }' "$out/lat.txt" | bench_median |
        awk '{ print ($1 == "-") ? "-" : sprintf("%.0f", $1) }'; }
fmed() { awk -v r="$1" -v c="$2" '$2 == r { print $c }' "$out/fed.txt" | bench_median; }
echo
echo "medians over the runs (targets: p99 period error < 1 ms, no missed deadline, p99 state->forces < 1 ms):"
printf "  %-34s %10s %10s %10s\n" figure p50 p99 max
for r in $roles; do
  printf "  %-34s %10s %10s %10s  late %s, missed deadlines %s\n" "$r release error (ms)" "$(fmed $r 4)" "$(fmed $r 5)" \
    "$(fmed $r 6)" "$(fmed $r 7)" "$(fmed $r 8)"
done
printf "  %-34s %10s %10s %10s\n" "CraftState 30 Hz period error (us)" "$(med 3)" "$(med 4)" "$(med 5)"
printf "  %-34s %10s %10s %10s\n" "TerrainPoints 50 Hz period err (us)" "$(med 7)" "$(med 8)" "$(med 9)"
printf "  %-34s %10s %10s\n" "state(T) -> forces(T) (us)" "$(med 11)" "$(med 12)"
printf "  %-34s %10s %10s\n" "release(T) -> forces(T) (us)" "$(med 15)" "$(med 16)"
printf "  %-34s %10s %10s\n" "state(T) -> state(T+5) (us)" "$(med 19)" "$(med 20)"
printf "  %-34s %10s %10s\n" "release(T) -> state(T+5) (us)" "$(med 23)" "$(med 24)"
printf "  %-34s %10s\n" "load (1-min average)" "$(awk '{ print $27 }' "$out/lat.txt" | bench_median)"
missed=$(awk '{ s += $8 } END { print s + 0 }' "$out/fed.txt")
echo "  missed deadlines, all federates, all runs: $missed"
