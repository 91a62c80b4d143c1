#!/usr/bin/env bash
# bench_fleet.sh - many craft in one federation (README.md, "Many craft"):
# 1, 10, 100 and 300 craft, one process per federate role (each running all
# the craft: keyed instances), in lockstep and in real time.
#
# A benchmark, not a test: it prints a table and exits 0 unless a run could
# not be made at all.  The scenario is hover (the trim held: every craft the
# same), cut to --lockstep-s seconds for the lockstep runs (default 10 s:
# 300 frames) and --realtime-s for the real-time runs (default 10 s; the
# 300-craft run --realtime-300-s, default 5 s).
#
# The figures, per run:
#   frames/s     frames / (last - first CraftState source timestamp of craft
#                1), from the recording: the federation's rate (30 in real
#                time when it keeps up).
#   wall         the launcher's wall time (start-up and shut-down included).
#   late         late inputs, summed over the federates (summary.txt: each
#                federate's status counter, the sum over its craft).
#   missed       missed deadlines, summed over the federates' readers (DDS
#                counts one per instance: a craft's sample silent for 3
#                periods; a run's end costs each reader about one per craft).
#   cpu/cf       CPU (user + sys) of the whole process tree, /usr/bin/time
#                over the launcher, per craft per frame, in us; the start-up
#                (loading, discovery) is in it.
#   marg/cf      the same above the 1-craft run: (cpu(N) - cpu(1)) / ((N - 1)
#                x frames), the cost of one more craft.
#   rss          the federates' max RSS summed (each federate program runs
#                under /usr/bin/time through a wrapper in LCAC_FEDERATES_DIR),
#                MB; mem/craft = (rss(N) - rss(1)) / (N - 1), KB.
#   sim_ms       the machine's speed just before the run: the wall time of
#                one lcac-sim beach run (bench_lib.sh bench_calibrate); this
#                shared machine's slow windows take 2x and more.
#   steal%       the share of CPU time the hypervisor kept from this virtual
#                machine during the run (/proc/stat).
#   per role     each federate process's CPU seconds (user + sys) and max
#                RSS in MB, from the same /usr/bin/time.
#
# Usage: bash tests/bench/bench_fleet.sh [--counts "1 10 100 300"]
#          [--modes "lockstep realtime"] [--lockstep-s S] [--realtime-s S]
#          [--realtime-300-s S] [--rt-priority N] [--out DIR]
# --rt-priority N: the real-time runs at SCHED_FIFO priority N (lcac-federation
# --rt-priority: every federate but the recorder; needs root or CAP_SYS_NICE).
# The federation is $LCAC_BUILD/federates/lcac-federation (default build/).
# Every run is bounded by the launcher's --timeout and by timeout(1)
# (lockstep 400 s, real time the scenario + 60 s).  Domain 129, a
# partition per run (fleet-bench-PID-MODE-N), loopback only.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
. "$here/bench_lib.sh"

usage() { sed -n '/^# Usage:/,/^# partition/p' "$0" | sed 's/^# \{0,1\}//'; }
counts="1 10 100 300" modes="lockstep realtime" lock_s=10 rt_s=10 rt300_s=5 out= rtprio=
while [ $# -gt 0 ]; do
  case $1 in
    --counts) counts=${2:?--counts needs a list}; shift 2 ;;
    --modes) modes=${2:?--modes needs a list}; shift 2 ;;
    --lockstep-s) lock_s=${2:?}; shift 2 ;;
    --realtime-s) rt_s=${2:?}; shift 2 ;;
    --realtime-300-s) rt300_s=${2:?}; shift 2 ;;
    --rt-priority) rtprio=${2:?--rt-priority needs a priority}; shift 2 ;;
    --out) out=${2:?--out needs a folder}; shift 2 ;;
    --help|-h) usage; exit 0 ;;
    *) echo "bench_fleet: unknown option '$1' (--help)" >&2; exit 2 ;;
  esac
done
for v in $counts $lock_s $rt_s $rt300_s $rtprio; do
  case $v in ''|*[!0-9]*) echo "bench_fleet: '$v' is not a whole number" >&2; exit 2 ;; esac
done
for m in $modes; do
  case $m in lockstep|realtime) ;; *) echo "bench_fleet: mode '$m': lockstep or realtime" >&2; exit 2 ;; esac
done
build=${LCAC_BUILD:-$root/build}
fed=$build/federates/lcac-federation
[ -x "$fed" ] || { echo "bench_fleet: no $fed (build first, or set LCAC_BUILD)" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "bench_fleet: /usr/bin/time is missing (apt-get install time)" >&2; exit 1; }
command -v sqlite3 >/dev/null || { echo "bench_fleet: sqlite3 is missing" >&2; exit 1; }
export CYCLONEDDS_URI=${CYCLONEDDS_URI:-'<General><Interfaces><NetworkInterface name="lo"/></Interfaces></General><Discovery><MaxAutoParticipantIndex>32</MaxAutoParticipantIndex></Discovery>'}
if [ -n "$out" ]; then mkdir -p "$out"; work=$out; else
  work=$(mktemp -d "${TMPDIR:-/tmp}/bench-fleet.XXXXXX"); trap 'rm -rf "$work"' EXIT; fi
domain=129

# hover cut to S seconds: a scenario file of its own
scenario_of() {
  local s=$1 f=$work/hover_$1.yaml
  [ -f "$f" ] || sed -e "s/^duration_s:.*/duration_s: $s/" -e "s/^name:.*/name: hover_$s/" \
                   "$root/deploy/scenarios/hover.yaml" > "$f"
  echo "$f"
}

# Every federate program behind a wrapper that runs it under /usr/bin/time,
# its figures in $FLEET_TIMES/ROLE.PID ("user sys maxrss_kB").
wrap=$work/wrap
mkdir -p "$wrap"
for r in scenario weight visual media propulsion overland motion recorder; do
  printf '#!/bin/sh\nexec /usr/bin/time -f "%%U %%S %%M" -o "$FLEET_TIMES/%s.$$" "%s" "$@"\n' \
    "$r" "$build/federates/lcac-$r" > "$wrap/lcac-$r"
  chmod +x "$wrap/lcac-$r"
done

declare -A cpu1 rss1
printf '%-9s %5s %7s %8s %7s %7s %9s %9s %9s %8s %9s %6s %6s  %s\n' mode craft frames frames/s wall late \
  missed cpu/cf_us marg/cf_us rss_MB mem/craft sim_ms steal% per-role\ cpu_s/rss_MB
for mode in $modes; do
  for n in $counts; do
    if [ "$mode" = lockstep ]; then secs=$lock_s bound=400
    else secs=$rt_s; [ "$n" -ge 300 ] && secs=$rt300_s; bound=$((secs + 60)); fi
    sc=$(scenario_of "$secs")
    prio=()
    [ "$mode" = realtime ] && [ -n "$rtprio" ] && prio=(--rt-priority "$rtprio")
    frames=$((secs * 30))
    ex=fleet-bench-$$-$mode-$n dir=$work/$mode-$n
    times=$work/$mode-$n.times
    mkdir -p "$times"
    calib=$(bench_calibrate "$root" "$work/lcac-sim-$mode-$n.csv")
    mark=$(bench_cpu_mark)
    FLEET_TIMES=$times LCAC_FEDERATES_DIR=$wrap timeout $((bound + 30)) \
      /usr/bin/time -f '%e %U %S %M' -o "$work/$mode-$n.time" \
      "$fed" --scenario "$sc" --mode "$mode" --craft-count "$n" --out "$dir" \
      --domain $domain --exercise "$ex" --timeout "$bound" "${prio[@]}" > "$work/$mode-$n.log" 2>&1
    rc=$?
    steal=$(bench_steal $mark)
    read -r wall user sys _ < <(tail -1 "$work/$mode-$n.time" 2>/dev/null || echo "- 0 0 0")
    if [ $rc -ne 0 ] || [ ! -s "$dir/summary.txt" ]; then
      printf '%-9s %5s  run failed (exit %s): see %s\n' "$mode" "$n" "$rc" "$work/$mode-$n.log"
      continue
    fi
    span=$(sqlite3 "$dir/recording.sqlite" \
      "SELECT (max(source_ts_ns) - min(source_ts_ns)) / 1e9, count(*) FROM lcac_CraftState WHERE craft_id = 1" \
      2>/dev/null | tr '|' ' ')
    fps=$(echo "$span" | awk '$1 > 0 { printf "%.1f", ($2 - 1) / $1; exit } { print "-" }')
    late=$(awk '/late inputs/ { for (i = 1; i < NF; i++) if ($i == "inputs") { gsub(",", "", $(i+1)); s += $(i+1) } } END { print s + 0 }' "$dir/summary.txt")
    missed=$(awk '/missed deadlines/ { for (i = 1; i < NF; i++) if ($i == "deadlines") { gsub(",", "", $(i+1)); s += $(i+1) } } END { print s + 0 }' "$dir/summary.txt")
    cpu=$(echo "$user + $sys" | bc)
    cpucf=$(echo "$cpu $n $frames" | awk '{ printf "%.0f", 1e6 * $1 / ($2 * $3) }')
    roles=$(for f in "$times"/*; do
              [ -s "$f" ] && echo "$(basename "${f%.*}") $(tail -1 "$f")"; done |
            awk '{ printf "%s %.1f/%.0f ", $1, $2 + $3, $4 / 1024 }')
    rss=$(cat "$times"/* 2>/dev/null | awk 'NF == 3 { s += $3 } END { printf "%.1f", s / 1024 }')
    if [ "$n" -eq 1 ]; then cpu1[$mode]=$cpu rss1[$mode]=$rss marg=- mem=-
    elif [ -n "${cpu1[$mode]:-}" ]; then
      marg=$(echo "$cpu ${cpu1[$mode]} $n $frames" | awk '{ printf "%.0f", 1e6 * ($1 - $2) / (($3 - 1) * $4) }')
      mem=$(echo "$rss ${rss1[$mode]} $n" | awk '{ printf "%.0fK", 1024 * ($1 - $2) / ($3 - 1) }')
    else marg=- mem=-; fi
    printf '%-9s %5s %7s %8s %7.1f %7s %9s %9s %8s %9s %9s %6s %6s  %s\n' "$mode" "$n" "$frames" "$fps" \
      "$wall" "$late" "$missed" "$cpucf" "$marg" "$rss" "$mem" "$calib" "$steal" "$roles"
  done
done
echo "(load average now $(bench_load); runs kept in ${out:-a temporary folder})"
