#!/usr/bin/env bash
# bench_realtime.sh - the federation in real time for 60 s: period error,
# missed deadlines and latencies (README.md, "Benchmarks").
#
# Runs the scenario (beach: 60 s, 1800 frames) with --mode realtime REPEAT
# times in each configuration, interleaved so that a change in the shared
# machine's load falls on all of them, and prints a table per run and the
# medians side by side.  The configurations (--configs, default plain, rt,
# rt-pin and rt-lat):
#   plain    ordinary scheduling (what a federate does by default)
#   rt       lcac-federation --rt-priority P (SCHED_FIFO, memory locked;
#            every federate but the recorder, federates/runtime/fed_rt.h)
#   rt-pin   --rt-priority P --pin: the critical path (motion, overland,
#            propulsion) on a CPU of its own (federates/launch/cpu_plan.h)
#   rt-lat   --rt-priority P --cpu-latency-us 0: the CPUs' wake-up latency
#            request held at 0 while the federates run, so idle CPUs poll
#            instead of halting (federates/runtime/fed_rt.h)
#   rt-spin  --rt-priority P --spin-us U: the last U us before each release
#            spun instead of slept
# A benchmark, not a test: it prints figures and exits 0 unless a run could
# not be made at all (rt needs root or CAP_SYS_NICE: its runs fail, and say
# so, without).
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
#   state->forces  OverlandForces(T).ts - CraftState(T).ts over every T,
#                p50/p99.  Motion computes state(T) in frame T-5 and
#                publishes it at T's release (federates/motion/motion.c),
#                and overland, released at T too, computes forces(T) as
#                soon as state(T) and fan flow(T) are in; propulsion
#                publishes FanFlow(T) (from BagPressure(T-5) alone) at its
#                release of T, so it is one hop: CraftState(T) -> overland.
#                (Before, motion published state(T) at the end of frame
#                T-5's chain and overland waited for T's release: 32.8 ms.)
#   release->forces  OverlandForces(T).ts - schedule(T), schedule(T) = START's
#                wall time + T/150 s (the FederationControl START sample in the
#                recording): how long after its release frame T's forces are
#                out (the wake-up, then state -> forces).
#   state->state  CraftState(T+5).ts - CraftState(T).ts, p50/p99: one period
#                plus the change in motion's publication lag;
#                release->state = CraftState(T).ts - schedule(T): motion's
#                wake-up and publication after the release.
#   sim ms       the machine's speed just before each run: the wall time of
#                one lcac-sim beach run (bench_lib.sh bench_calibrate).
#   steal        the share of CPU time the hypervisor kept from this virtual
#                machine during the run (/proc/stat): on a host busy
#                elsewhere every figure above degrades with it.
#   wake-up floor  the machine's own: cyclictest (Debian's rt-tests) at 30 Hz,
#                SCHED_FIFO at the runs' priority, one thread per CPU, 20 s,
#                before the runs and after them: |wake - timer| p50/p99/max
#                of a thread that does nothing else.  A federate's release
#                and a period error are that wake-up and more, so a p99 of
#                the federation near this floor is the platform's, not ours.
#                Twice each time: with idle CPUs halting (no CPU latency
#                request, as plain, rt and rt-pin run) and polling (the
#                request at 0, as rt-lat runs, and cyclictest's own default).
# release-> figures are left out ("-") if the recording holds a command other
# than START (a FREEZE or RESET moves the schedule).
#
# Usage: bash tests/bench/bench_realtime.sh [--scenario S] [--repeat N]
#          [--hosting processes|threads] [--out DIR] [--configs "plain rt rt-pin rt-lat rt-spin"]
#          [--rt-priority P] [--spin-us U]
# P defaults to 50, U to 100.
# The federation is $LCAC_BUILD/federates/lcac-federation (default build/).
# Each run is bounded by the launcher's --timeout (the scenario's length
# + 60 s) and by timeout(1); beach: about 65 s a run, so the default
# (4 configurations x 3 repeats, 4 cyclictest runs) takes about 14 minutes.
# Domain 125 (the runs in turn), partitions bench-rt-PID-i, loopback only.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
. "$here/bench_lib.sh"

usage() { sed -n '/^# Usage:/,/^# Domain/p' "$0" | sed 's/^# \{0,1\}//'; }
scenario=beach repeat=3 out= hosting=processes configs="plain rt rt-pin rt-lat" prio=50 spin=100
while [ $# -gt 0 ]; do
  case $1 in
    --scenario) scenario=${2:?--scenario needs a name}; shift 2 ;;
    --repeat) repeat=${2:?--repeat needs a count}; shift 2 ;;
    --hosting) hosting=${2:?--hosting needs processes or threads}; shift 2 ;;
    --out) out=${2:?--out needs a folder}; shift 2 ;;
    --configs) configs=${2:?--configs needs names}; shift 2 ;;
    --rt-priority) prio=${2:?--rt-priority needs a priority}; shift 2 ;;
    --spin-us) spin=${2:?--spin-us needs microseconds}; shift 2 ;;
    --help|-h) usage; exit 0 ;;
    *) echo "bench_realtime: unknown option '$1' (--help)" >&2; exit 2 ;;
  esac
done
case $repeat in ''|*[!0-9]*) echo "bench_realtime: --repeat '$repeat' is not a count" >&2; exit 2 ;; esac
[ "$repeat" -ge 1 ] && [ "$repeat" -le 3 ] || { echo "bench_realtime: --repeat must be 1..3" >&2; exit 2; }
for c in $configs; do
  case $c in plain|rt|rt-pin|rt-lat|rt-spin) ;; *) echo "bench_realtime: configuration '$c': plain, rt, rt-pin, rt-lat or rt-spin" >&2; exit 2 ;; esac
done
case $prio$spin in ''|*[!0-9]*) echo "bench_realtime: --rt-priority and --spin-us take whole numbers" >&2; exit 2 ;; esac
case $hosting in processes|threads) ;; *) echo "bench_realtime: --hosting '$hosting': processes or threads" >&2; exit 2 ;; esac
fed=$(bench_find_fed "$root") || exit 1
for tool in sqlite3 timeout; do
  command -v $tool >/dev/null || { echo "bench_realtime: $tool is not installed (deploy/install-deps.sh --tests)" >&2; exit 1; }
done
out=${out:-$(mktemp -d /tmp/bench-realtime.XXXXXX)}
mkdir -p "$out" || exit 1
export CYCLONEDDS_URI="file://$root/deploy/cyclonedds/loopback.xml"
# the run's bound: the scenario's length (lcac-sim would say; beach is 60 s)
# plus start-up and the recorder's end, generously
bound=180

domain=125
roles="scenario visual media propulsion overland motion"
# query DB SQL: the latencies in us, one a line, through bench_pct
q() { sqlite3 "$1" "$2" | bench_pct; }

: >"$out/fed.txt"; : >"$out/lat.txt"
echo "bench_realtime: $scenario in real time, $hosting, $repeat runs of each of: $configs" \
  "(rt-priority $prio, spin $spin us); $(nproc) cores; results in $out"
# floor LABEL PM_QOS: cyclictest's wake-up latency, a line per CPU, into
# floor.txt, with the CPU latency request (cyclictest --latency, which it
# holds at 0 unless told) at PM_QOS us: 0 as rt-lat's federates hold it,
# 2000000000 (the kernel's "no request") as the other configurations run
floor() {
  if ! command -v cyclictest >/dev/null; then
    echo "$1 cyclictest not installed (deploy/install-deps.sh --tests: rt-tests)" >>"$out/floor.txt"; return
  fi
  local h="$out/cyclictest-$1.txt"
  if ! timeout 60 cyclictest -m -p "$prio" -t "$(nproc)" -a -i 33333 -l 600 -q -h 20000 \
      --latency="$2" >"$h" 2>&1; then
    echo "$1 cyclictest failed: $(tail -1 "$h")" >>"$out/floor.txt"; return
  fi
  # the histogram: "US COUNT COUNT ..." (one count per thread), then "# Max Latencies: ..."
  awk -v lab="$1" -v l="$(bench_load)" '
    /^[0-9]/ { for (c = 2; c <= NF; c++) { n[c] += $c; h[c, $1] = $c }; us[++k] = $1; cols = NF }
    /^# Max Latencies/ { for (c = 4; c <= NF; c++) mx[c - 2] = $c + 0 }
    END { for (c = 2; c <= cols; c++) { a = 0; p50 = p99 = "-"
            for (j = 1; j <= k; j++) { a += h[c, us[j]]
              if (p50 == "-" && a >= 0.5 * n[c]) p50 = us[j] + 0
              if (p99 == "-" && a >= 0.99 * n[c]) p99 = us[j] + 0 }
            printf "%s thread %d: p50 %s us, p99 %s us, max %s us (%d wake-ups, load %s)\n", lab, c - 2, p50, p99, mx[c], n[c], l } }' \
    "$h" >>"$out/floor.txt"
}
: >"$out/floor.txt"
floor before-halt 2000000000
floor before-poll 0
for i in $(seq 1 "$repeat"); do
for cfg in $configs; do
  case $cfg in
    plain) extra=() ;;
    rt) extra=(--rt-priority "$prio") ;;
    rt-pin) extra=(--rt-priority "$prio" --pin) ;;
    rt-lat) extra=(--rt-priority "$prio" --cpu-latency-us 0) ;;
    rt-spin) extra=(--rt-priority "$prio" --spin-us "$spin") ;;
  esac
  calib=$(bench_calibrate "$root" "$out/lcac-sim-$cfg-$i.csv")
  run=$cfg-$i dir="$out/$cfg-$i" load=$(bench_load) mark=$(bench_cpu_mark)
  timeout $((bound + 30)) "$fed" --scenario "$scenario" --mode realtime --hosting "$hosting" --out "$dir" \
    --domain $domain --exercise "bench-rt-$$-$cfg-$i" --timeout $bound "${extra[@]}" >"$out/$run.log" 2>&1
  rc=$?
  steal=$(bench_steal $mark)
  sum="$dir/summary.txt" db="$dir/recording.sqlite"
  if [ ! -s "$sum" ] || ! sqlite3 "$db" "SELECT 1 FROM lcac_CraftState LIMIT 1" >/dev/null 2>&1; then
    echo "bench_realtime: run $run left no summary or recording (exit $rc): $out/$run.log" >&2
    tail -3 "$out/$run.log" >&2
    grep -h "SCHED_FIFO refused" "$dir"/logs/*.log 2>/dev/null | head -1 >&2
    continue
  fi
  [ $rc = 0 ] || echo "bench_realtime: run $run: the launcher exited $rc ($out/$run.log); figures from what it left" >&2
  # "  ROLE exit 0   last tick N, late inputs N, missed deadlines N, ..." and
  # "  ROLE mean period P ms (F Hz), error p50 A p99 B max C ms"
  for r in $roles; do
    awk -v r="$r" -v i="$run" -v l="$load" '
      $1 == r && /late inputs/ { for (k = 1; k <= NF; k++) { if ($k == "inputs") late = $(k + 1); if ($k == "deadlines") miss = $(k + 1) }
                                 sub(/,/, "", late); sub(/,/, "", miss) }
      $1 == r && /mean period/ { for (k = 1; k <= NF; k++) { if ($k == "period") per = $(k + 1); if ($k == "p50") a = $(k + 1)
                                 if ($k == "p99") b = $(k + 1); if ($k == "max") c = $(k + 1) } }
      END { printf "%s %s %s %s %s %s %s %s %s\n", i, r, per, a, b, c, late, miss, l }' "$sum" >>"$out/fed.txt"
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
    r2s=$(q "$db" "SELECT (source_ts_ns - ($t0 + tick * 20000000 / 3)) / 1000.0 FROM $cs")
  else
    r2f="- - - 0" r2s="- - - 0"
  fi
  frames=$(sqlite3 "$db" "SELECT count(*) FROM $cs")
  echo "$run $frames $per30 $per50 $s2f $r2f $s2s $r2s $load $rc $steal $calib" >>"$out/lat.txt"
done
done

[ -s "$out/lat.txt" ] || { echo "bench_realtime: no run completed"; exit 1; }
echo
echo "each federate's frame releases (summary.txt; |release - schedule| in ms; load = 1-min load average at the run's start):"
printf "%-9s %-10s %11s %8s %8s %8s %6s %7s %5s\n" run federate "period ms" "err p50" "err p99" "err max" late missed load
awk '{ printf "%-9s %-10s %11s %8s %8s %8s %6s %7s %5s\n", $1, $2, $3, $4, $5, $6, $7, $8, $9 }' "$out/fed.txt"
echo
echo "from the recording (us): period error |interval - period| of CraftState (30 Hz) and TerrainPoints (50 Hz); latencies"
echo "(steal: the % of CPU time the hypervisor kept from this machine during the run, /proc/stat; sim ms: the"
echo "machine's speed just before the run, the wall time of one lcac-sim beach run, bench_lib.sh bench_calibrate)"
printf "%-9s %6s | %-22s | %-22s | %-13s | %-13s | %-13s | %-13s | %5s %4s %5s %s\n" run frames "30 Hz p50 p99 max" "50 Hz p50 p99 max" \
  "state->forces" "release->forc" "state->state" "release->stat" load exit steal "sim ms"
awk 'function f(x) { return x == "-" ? "-" : sprintf("%.0f", x) }
     { printf "%-9s %6s | %6s %7s %7s | %6s %7s %7s | %6s %6s | %6s %6s | %6s %6s | %6s %6s | %5s %4s %5s %s\n",
       $1, $2, f($3), f($4), f($5), f($7), f($8), f($9), f($11), f($12), f($15), f($16), f($19), f($20),
       f($23), f($24), $27, $28, $29, $30 }' "$out/lat.txt"

# medians over the runs of one configuration: med CFG COLUMN (lat.txt),
# fmed CFG FEDERATE COLUMN (fed.txt); runs are named CFG-I
med() { awk -v g="$1" -v c="$2" '{ k = $1; sub(/-[0-9]+$/, "", k) } k == g { print $c }' "$out/lat.txt" |
        bench_median | awk '{ print ($1 == "-") ? "-" : sprintf("%.0f", $1) }'; }
fmed() { awk -v g="$1" -v r="$2" -v c="$3" '{ k = $1; sub(/-[0-9]+$/, "", k) } k == g && $2 == r { print $c }' \
           "$out/fed.txt" | bench_median; }
# row LABEL KIND COLS...: one figure, "p50/p99/max" per configuration
row() {
  local label=$1 kind=$2 cfg cell; shift 2
  printf "  %-36s" "$label"
  for cfg in $configs; do
    cell=""
    for c in "$@"; do
      if [ "$kind" = lat ]; then cell="$cell/$(med "$cfg" "$c")"; else cell="$cell/$(fmed "$cfg" "$kind" "$c")"; fi
    done
    printf " %24s" "${cell#/}"
  done
  echo
}
echo
floor after-halt 2000000000
floor after-poll 0
echo "the machine's wake-up floor (cyclictest, SCHED_FIFO $prio, 30 Hz, 20 s, each CPU; halt: no CPU"
echo "latency request, idle CPUs halt, as plain, rt and rt-pin run; poll: the request at 0, as rt-lat):"
sed 's/^/  /' "$out/floor.txt"
echo
echo "medians over the runs (targets: p99 period error < 1 ms, no missed deadline, p99 state->forces < 1 ms):"
printf "  %-36s" "figure"
for cfg in $configs; do printf " %24s" "$cfg"; done
echo
for r in $roles; do
  row "$r release err p50/p99/max ms" "$r" 4 5 6
done
for r in $roles; do
  row "$r late inputs, missed deadlines" "$r" 7 8
done
row "CraftState 30 Hz period err p50/p99/max us" lat 3 4 5
row "TerrainPoints 50 Hz period err us" lat 7 8 9
row "state(T) -> forces(T) p50/p99 us" lat 11 12
row "release(T) -> forces(T) p50/p99 us" lat 15 16
row "state(T) -> state(T+5) p50/p99 us" lat 19 20
row "release(T) -> state(T) p50/p99 us" lat 23 24
printf "  %-36s" "load (1-min average), median"
for cfg in $configs; do
  printf " %24s" "$(awk -v g="$cfg" '{ k = $1; sub(/-[0-9]+$/, "", k) } k == g { print $27 }' "$out/lat.txt" | bench_median)"
done
echo
printf "  %-36s" "hypervisor steal % of CPU, median"
for cfg in $configs; do
  printf " %24s" "$(awk -v g="$cfg" '{ k = $1; sub(/-[0-9]+$/, "", k) } k == g { print $29 }' "$out/lat.txt" | bench_median)"
done
echo
printf "  %-36s" "lcac-sim beach ms (speed), median"
for cfg in $configs; do
  printf " %24s" "$(awk -v g="$cfg" '{ k = $1; sub(/-[0-9]+$/, "", k) } k == g { print $30 }' "$out/lat.txt" | bench_median)"
done
echo
printf "  %-36s" "missed deadlines, all runs"
for cfg in $configs; do
  printf " %24s" "$(awk -v g="$cfg" '{ k = $1; sub(/-[0-9]+$/, "", k) } k == g { s += $8 } END { print s + 0 }' "$out/fed.txt")"
done
echo
