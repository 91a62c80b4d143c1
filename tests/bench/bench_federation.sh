#!/usr/bin/env bash
# bench_federation.sh - lockstep throughput of the whole federation on
# loopback against the transport's own limit (README.md, "Benchmarks").
#
# Runs the scenario in lockstep REPEAT times in each hosting (eight processes;
# the eight processes with lcac-federation --pin, the critical path on a CPU
# of its own; eight threads of one lcac-host; those threads with --pin), and
# Cyclone's ddsperf ping/pong in the same run, and prints a table.  A
# benchmark, not a test: it prints figures and exits 0 unless a run could
# not be made at all.
#
# What each figure is (from the run's recording.sqlite, every sample's writer
# source timestamp, CLOCK_REALTIME ns):
#   frames/s     (frames - 1) / (last CraftState ts - first CraftState ts):
#                the run part only; process start-up, discovery, "all
#                joined" and the recorder's and plots' work after the last
#                frame are left out.
#   frame p50/p99  the differences between consecutive CraftState(T) and
#                CraftState(T+5) timestamps: the time of one whole frame.
#   samples      rows in the recording's data tables (every topic but
#                FederateStatus and FederationControl): the samples the
#                recorder received; "expected" is what the schedule writes
#                (7 per frame, one TerrainPoints per visual tick, 2 static, and
#                the collision events recorded).
#   deliveries/frame  the samples the schedule writes, each times its
#                readers (the table in federates/README.md, recorder
#                included: CraftState 6, the static data 4, the rest 2), per
#                frame: what the transport carries per frame.  From the
#                schedule, not the recording, because a sample the recorder
#                lost was still delivered (then overwritten in its history).
#   CPU/frame    user+sys of the whole process tree (bash `times` of the
#                launcher: lcac-federation and every federate process or
#                lcac-host it waited for, so start-up, discovery, the SQLite
#                recording, the CSV and the gnuplot plots are included)
#                divided by frames.
#   marginal CPU/frame  (CPU of a SCENARIO run, median - CPU of the short
#                run) / (their difference in frames): the fixed costs left out.
#   ratio        frame p50 / (hops x ddsperf one-way p50), hops = 2 (below).
#   steal%       the share of CPU time the hypervisor kept from this virtual
#                machine during the run (/proc/stat, bench_lib.sh).
#   lcac-sim ms  the machine's speed in each round: the wall time of one
#                lcac-sim beach run (the same 1,800 frames in one thread, no
#                DDS; bench_calibrate).  This machine's windows differ by 2x
#                and more in it, and the federation's figures move with it.
#
# Hops on a frame's critical path: federates/README.md's table gives
# CraftState(T) -> overland -> OverlandForces(T) -> motion -> CraftState(T+5)
# (and, beside overland, CraftState(T) -> propulsion -> PropulsionForces(T)
# -> motion): two publish-subscribe hops.  Overland also needs FanFlow(T),
# but propulsion computes it from PilotControls(T) and BagPressure(T-5)
# alone and publishes it before CraftState(T) is in (federates/propulsion),
# and in lockstep the scenario needs only CraftState(T-5) for
# PilotControls(T), so both run beside motion's hop of frame T-5; the
# table's "FF<CS%" column is how often FanFlow(T) was written before
# CraftState(T) (from the timestamps), the check on the count.  Every other
# input of frame T (TerrainPoints, TerrainMedia(T-5)) follows from
# CraftState(T-5) or earlier.
#
# ddsperf one-way latency = half its ping round trip (ddsperf prints it so),
# 12-byte samples, between two processes ("ddsperf ping" beside "ddsperf
# pong"), and for the threads hosting also within one process (-L).
#
# Usage: bash tests/bench/bench_federation.sh [--scenario S] [--repeat N]
#          [--short S] [--out DIR] [--ddsperf-seconds S] [--timeout S]
#          [--rt-priority N] [--cpu-latency-us US]
# --rt-priority N runs the federations at SCHED_FIFO priority N
# (lcac-federation --rt-priority: the critical path at N, the others at
# N - 1, the recorder not real time; needs root or CAP_SYS_NICE).
# --cpu-latency-us US adds two rows to every round: pin-lat (the pinned
# processes) and thr-lat (the threads), each with lcac-federation
# --cpu-latency-us US, the CPUs' wake-up latency held at US (0: idle CPUs
# poll instead of halting; federates/runtime/fed_rt.h; needs root).
# --timeout bounds each federation run (default 30 s; beach takes about 6 s,
# a run whose recorder lost a sample waits the whole 30 s); --short is the
# short scenario of the marginal CPU (default hover, 600 frames).  The whole
# benchmark takes about REPEAT x (4 runs, 6 with --cpu-latency-us, + 2 ddsperf) x 10 s
# + 4 short runs.
# The federation is $LCAC_BUILD/federates/lcac-federation (default build/).
# Domains 60..67, 73..78 and 80..93 (this benchmark's: 79+i processes, 82+i threads,
# 59+i pinned, 63+i thr-pinned, 86, 87, 63 and 67 the short runs, 87+i and
# 90+i ddsperf; 72+i pin-lat, 75+i thr-lat), partitions bench-fed-PID-*,
# loopback only.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
. "$here/bench_lib.sh"

usage() {
  sed -n '/^# Usage:/,/^# Domains/p' "$0" | sed 's/^# \{0,1\}//'
}
scenario=beach short=hover repeat=3 out= dsecs=5 fedtimeout=30 rt=() latency=
while [ $# -gt 0 ]; do
  case $1 in
    --scenario) scenario=${2:?--scenario needs a name}; shift 2 ;;
    --short) short=${2:?--short needs a name}; shift 2 ;;
    --repeat) repeat=${2:?--repeat needs a count}; shift 2 ;;
    --out) out=${2:?--out needs a folder}; shift 2 ;;
    --ddsperf-seconds) dsecs=${2:?--ddsperf-seconds needs seconds}; shift 2 ;;
    --timeout) fedtimeout=${2:?--timeout needs seconds}; shift 2 ;;
    --rt-priority) rt=(--rt-priority "${2:?--rt-priority needs a priority}"); shift 2 ;;
    --cpu-latency-us) latency=${2:?--cpu-latency-us needs microseconds}; shift 2 ;;
    --help|-h) usage; exit 0 ;;
    *) echo "bench_federation: unknown option '$1' (--help)" >&2; exit 2 ;;
  esac
done
case $repeat in ''|*[!0-9]*) echo "bench_federation: --repeat '$repeat' is not a count" >&2; exit 2 ;; esac
[ "$repeat" -ge 1 ] && [ "$repeat" -le 3 ] || { echo "bench_federation: --repeat must be 1..3 (3 domains a hosting)" >&2; exit 2; }
case $dsecs in ''|*[!0-9]*) echo "bench_federation: --ddsperf-seconds '$dsecs' is not whole seconds" >&2; exit 2 ;; esac
case $latency in *[!0-9]*) echo "bench_federation: --cpu-latency-us '$latency' is not whole microseconds" >&2; exit 2 ;; esac
if [ -n "$latency" ] && [ ! -w /dev/cpu_dma_latency ]; then
  echo "bench_federation: --cpu-latency-us needs /dev/cpu_dma_latency writable (root)" >&2; exit 2
fi
fed=$(bench_find_fed "$root") || exit 1
for tool in sqlite3 ddsperf timeout; do
  command -v $tool >/dev/null || { echo "bench_federation: $tool is not installed (deploy/install-deps.sh --tests)" >&2; exit 1; }
done
out=${out:-$(mktemp -d /tmp/bench-federation.XXXXXX)}
mkdir -p "$out" || exit 1
export CYCLONEDDS_URI="file://$root/deploy/cyclonedds/loopback.xml"

# measure LABEL HOSTING I DOMAIN SCENARIO: one lockstep run; appends a row to
# $out/runs.txt (LABEL is its first column).
measure() {
  local label=$1 hosting=$2 i=$3 dom=$4 scen=$5 load cpu pin=() lat=()
  local dir="$out/$label-$i"
  case $label in pinned|pin-short|thr-pinned|thp-short|pin-lat) pin=(--pin) ;; esac
  case $label in pin-lat|thr-lat) lat=(--cpu-latency-us "$latency") ;; esac
  load=$(bench_load)
  local mark steal
  mark=$(bench_cpu_mark)
  ( timeout $((fedtimeout + 30)) "$fed" --scenario "$scen" --mode lockstep --hosting "$hosting" \
      --out "$dir" --domain "$dom" --exercise "bench-fed-$$-$label-$i" --timeout "$fedtimeout" \
      "${rt[@]}" "${pin[@]}" "${lat[@]}" \
      >"$out/$label-$i.log" 2>&1
    echo $? >"$out/$label-$i.rc"; times >"$out/$label-$i.times" )
  steal=$(bench_steal $mark)
  local rc note=ok
  rc=$(cat "$out/$label-$i.rc")
  if ! sqlite3 "$dir/recording.sqlite" "SELECT 1 FROM lcac_CraftState LIMIT 1" >/dev/null 2>&1; then
    echo "bench_federation: the $label run $i left no recording (exit $rc): $out/$label-$i.log" >&2
    tail -3 "$out/$label-$i.log" >&2
    return 1
  fi
  if [ "$rc" != 0 ]; then
    # The federates may all have finished while the recorder, not on the
    # critical path and so not waited for in lockstep, lost samples (its
    # reader's KEEP_LAST history overrun) and waited for a tick to the
    # launcher's timeout: the figures from what it recorded still stand,
    # but the run is marked.
    note="exit-$rc"
    grep -h "stopped before the end" "$dir"/logs/*.log 2>/dev/null | head -1 | sed "s/^/  $label $i: /" >&2
  fi
  cpu=$(bench_cpu_of "$out/$label-$i.times")
  local db="$dir/recording.sqlite"
  local frames span
  # frames from the ticks, so a CraftState the recorder lost does not count
  # against the rate
  read -r frames span < <(sqlite3 -separator ' ' "$db" \
    "SELECT (max(tick) - min(tick)) / 5 + 1, max(source_ts_ns) - min(source_ts_ns) FROM lcac_CraftState")
  local pct
  pct=$(sqlite3 "$db" "SELECT (b.source_ts_ns - a.source_ts_ns) / 1000.0 FROM lcac_CraftState a
                       JOIN lcac_CraftState b ON b.tick = a.tick + 5 AND b.craft_id = a.craft_id" | bench_pct)
  local lead
  lead=$(sqlite3 "$db" "SELECT 100.0 * sum(p.source_ts_ns < s.source_ts_ns) / count(*) FROM lcac_CraftState s
                        JOIN lcac_FanFlow p ON p.tick = s.tick AND p.craft_id = s.craft_id")
  local samples=0 t n vt
  for t in $(sqlite3 "$db" "SELECT name FROM sqlite_master WHERE type = 'table' AND name LIKE 'lcac_%'
                            AND name NOT IN ('lcac_FederateStatus', 'lcac_FederationControl')"); do
    n=$(sqlite3 "$db" "SELECT count(*) FROM $t")
    samples=$((samples + n))
  done
  # visual ticks 0, 3, ... below the last frame's T + 5
  vt=$(( (5 * frames + 2) / 3 ))
  # collision events are written when they happen: no schedule to expect
  # them from, so they count on both sides
  ncoll=$(sqlite3 "$db" "SELECT count(*) FROM lcac_CollisionEvent" 2>/dev/null || echo 0)
  awk -v h="$label" -v i="$i" -v f="$frames" -v s="$span" -v p="$pct" -v c="$cpu" \
      -v n="$samples" -v e="$((7 * frames + vt + 2 + ncoll))" -v d="$((frames * (6 + 6 * 2) + vt * 2 + 2 * 4 + ncoll * 2))" -v l="$load" -v lead="$lead" -v note="$note" -v st="$steal" '
    BEGIN { split(p, q, " ")
            printf "%-10s %d %6d %9.0f %9.1f %9.1f %8d %8d %7.1f %8.1f %6.1f %5s %-6s %7.2f %5s\n",
                   h, i, f, (f - 1) / (s / 1e9), q[1], q[2], n, e, d / f, c / f * 1e6, lead, l, note, c, st }' >>"$out/runs.txt"
}

echo "bench_federation: $scenario in lockstep, $repeat runs per hosting, ddsperf ${dsecs} s; $(nproc) cores; rt-priority ${rt[1]:-none}; cpu-latency-us ${latency:-none}; results in $out"
: >"$out/runs.txt"; : >"$out/ddsperf.txt"; : >"$out/calibrate.txt"
for i in $(seq 1 "$repeat"); do
  # interleaved, so a change in the machine's load falls on both hostings
  measure processes processes "$i" $((79 + i)) "$scenario"
  measure threads threads "$i" $((82 + i)) "$scenario"
  [ "$(nproc)" -ge 2 ] && measure pinned processes "$i" $((59 + i)) "$scenario"
  [ "$(nproc)" -ge 2 ] && measure thr-pinned threads "$i" $((63 + i)) "$scenario"
  if [ -n "$latency" ]; then
    [ "$(nproc)" -ge 2 ] && measure pin-lat processes "$i" $((72 + i)) "$scenario"
    measure thr-lat threads "$i" $((75 + i)) "$scenario"
  fi
  l=$(bench_load)
  echo "processes $i $(bench_ddsperf $((87 + i)) "$dsecs" "$out/ddsperf-$i.out") $l" >>"$out/ddsperf.txt"
  l=$(bench_load)
  echo "local $i $(bench_ddsperf $((90 + i)) "$dsecs" "$out/ddsperf-local-$i.out" local) $l" >>"$out/ddsperf.txt"
  echo "$i $(bench_calibrate "$root" "$out/lcac-sim-$i.csv") $(bench_load)" >>"$out/calibrate.txt"
done
# one run of a short scenario per hosting: the CPU a frame costs beyond the
# fixed costs (start-up, discovery, plots) is the difference of the two CPU
# totals over the difference of their frames
measure proc-short processes 1 86 "$short"
measure thr-short threads 1 87 "$short"
[ "$(nproc)" -ge 2 ] && measure pin-short processes 1 63 "$short"
[ "$(nproc)" -ge 2 ] && measure thp-short threads 1 67 "$short"

echo
echo "every run (times in us; CPU/frame = user+sys of the whole process tree / frames; load = 1-min load average at its start):"
printf "%-10s %s %6s %9s %9s %9s %8s %8s %7s %8s %6s %5s %-6s %7s %5s\n" hosting run frames frames/s "frame p50" "frame p99" \
  samples expected "deliv/f" "CPU/f us" "FF<CS%" load launcher "CPU s" steal%
cat "$out/runs.txt"
echo
echo "ddsperf one-way latency (us; half the ping round trip, 12 B):"
printf "%-9s %s %8s %8s %5s\n" between run p50 p99 load
awk '{ printf "%-9s %s %8s %8s %5s\n", $1, $2, $3, $4, $5 }' "$out/ddsperf.txt"

echo
echo "the machine's speed (lcac-sim beach, 1,800 frames in one thread, wall ms; the same work each round):"
awk '{ printf "  round %s: %s ms (load %s)\n", $1, $2, $3 }' "$out/calibrate.txt"
echo "  median: $(cut -d' ' -f2 "$out/calibrate.txt" | bench_median) ms"

col() { awk -v h="$1" -v c="$2" '$1 == h { print $c }' "$3" | bench_median; }
dp50=$(col processes 3 "$out/ddsperf.txt") dp99=$(col processes 4 "$out/ddsperf.txt")
dl50=$(col local 3 "$out/ddsperf.txt")
hops=2
# marginal HOSTING: (median CPU s of the long runs - CPU s of the short run) /
# (frames long - frames short), in us; empty when it cannot be had
marginal() {
  local s
  case $1 in threads) s=thr-short ;; pinned) s=pin-short ;; thr-pinned) s=thp-short ;;
    pin-lat|thr-lat) return ;; *) s=proc-short ;; esac # no short run with the request
  local cl fl cs fs
  cl=$(col "$1" 14 "$out/runs.txt") fl=$(col "$1" 3 "$out/runs.txt")
  cs=$(col $s 14 "$out/runs.txt") fs=$(col $s 3 "$out/runs.txt")
  awk -v cl="$cl" -v fl="$fl" -v cs="$cs" -v fs="$fs" \
    'BEGIN { if (cl != "-" && cs != "-" && fl > fs) printf "%.0f", (cl - cs) / (fl - fs) * 1e6 }'
}
echo
echo "medians over the runs (hops on the critical path: $hops; ddsperf between processes p50 $dp50 us, p99 $dp99 us; in one process p50 $dl50 us):"
printf "%-10s %9s %7s %9s %9s %8s %7s %8s %6s %7s %s\n" hosting frames/s target "frame p50" "frame p99" samples \
  "deliv/f" "CPU/f us" load ratio "ratio (ddsperf in one process)"
rows="processes pinned threads thr-pinned"
[ -n "$latency" ] && rows="$rows pin-lat thr-lat"
for h in $rows; do
  case $h in threads|thr-pinned|thr-lat) target=8000 ;; *) target=3000 ;; esac
  fps=$(col $h 4 "$out/runs.txt")
  [ "$fps" = - ] && { echo "$h: no run completed"; continue; }
  f50=$(col $h 5 "$out/runs.txt") f99=$(col $h 6 "$out/runs.txt")
  awk -v h=$h -v fps="$fps" -v t=$target -v f50="$f50" -v f99="$f99" -v n="$(col $h 7 "$out/runs.txt")" \
      -v d="$(col $h 9 "$out/runs.txt")" -v c="$(col $h 10 "$out/runs.txt")" -v l="$(col $h 12 "$out/runs.txt")" \
      -v dp="$dp50" -v dl="$dl50" -v k=$hops -v m="$(marginal $h)" '
    BEGIN { r = (dp == "-") ? "-" : sprintf("%.1f", f50 / (k * dp))
            rl = (dl == "-" || h !~ /^thr/) ? "" : sprintf("%.1f", f50 / (k * dl))
            printf "%-10s %9.0f %7d %9.1f %9.1f %8d %7.1f %8.1f %6s %7s %s\n", h, fps, t, f50, f99, n, d, c, l, r, rl
            if (m != "") printf "  %s: marginal CPU per frame %s us (beyond start-up, discovery and plots)\n", h, m
            printf "  %s: %.2f x the target (%s); %.0f x real time (30 frames/s)\n", h, fps / t,
                   (fps >= t) ? "met" : sprintf("short by %.0f frames/s", t - fps), fps / 30 }'
done
echo
echo "a run whose launcher column is not ok: the recorder lost samples (samples < expected) and the launcher"
echo "waited for it to its --timeout; its figures come from what was recorded (frames from the ticks)."
