#!/usr/bin/env bash
# The two hostings give the same run: every federate its own process, and
# all eight as threads of one lcac-host process ("a test shows
# they give byte-identical lockstep results"), both equal to lcac-sim.
# With --pin (federates/launch/cpu_plan.h) too: the same CSV, and every
# federate says it runs where the plan puts it (motion, overland and
# propulsion on the first CPU the launcher may use, the others on the rest).
# With --cpu-latency-us 0 (federates/runtime/fed_rt.h): the same CSV, and
# every federate says it holds the request; without root, refused, saying why.
#     bash tests/federation/test_hosting.sh LCAC_FEDERATION LCAC_SIM
set -uo pipefail
federation=$1 sim=$2
tmp=$(mktemp -d /tmp/lcac-hosting-test.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
passed=0 failed=0
check() { # NAME COMMAND...
  local name=$1; shift
  if "$@"; then echo "PASS: $name"; passed=$((passed + 1)); else echo "FAIL: $name"; failed=$((failed + 1)); fi
}
run() { # HOSTING DIR DOMAIN [LAUNCHER OPTION...]
  local start end h=$1 d=$2 dom=$3
  shift 3
  start=$(date +%s.%N)
  timeout 300 "$federation" --scenario hover --mode lockstep --hosting "$h" --out "$d" \
    --domain "$dom" --exercise "hosting-$$-$h-$dom" --timeout 240 "$@" >"$d.log" 2>&1
  local rc=$?
  end=$(date +%s.%N)
  echo "time $h $* $(echo "$end - $start" | bc) s (exit $rc)"
  return $rc
}
timeout 120 "$sim" --scenario hover --out "$tmp/sim.csv" --quiet
check "lcac-sim hover" test -s "$tmp/sim.csv"
check "federation as processes" run processes "$tmp/P" $((200 + $$ % 10))
check "federation as threads" run threads "$tmp/T" $((211 + $$ % 10))
check "processes equal lcac-sim byte for byte" cmp "$tmp/sim.csv" "$tmp/P/trajectory.csv"
check "threads equal processes byte for byte" cmp "$tmp/P/trajectory.csv" "$tmp/T/trajectory.csv"
# the CPUs this shell may use (the launcher inherits them), one a line
my_cpus() {
  local part list
  list=$(taskset -pc $$ | sed 's/.*: //')
  for part in ${list//,/ }; do
    case $part in *-*) seq "${part%-*}" "${part#*-}" ;; *) echo "$part" ;; esac
  done | sort -n
}
# as_list CPU...: "1-3,5", as taskset and the plan write them
as_list() {
  local out= start=$1 prev=$1 c
  shift
  for c in "$@" ""; do
    if [ -n "$c" ] && [ "$c" -eq $((prev + 1)) ]; then prev=$c; continue; fi
    [ "$start" = "$prev" ] && out="$out${out:+,}$start" || out="$out${out:+,}$start-$prev"
    start=$c prev=$c
  done
  echo "$out"
}
# pinned_as_planned DIR: each federate's log says "on CPUs" with the plan's list
pinned_as_planned() {
  local cpus first rest r want got ok=0
  mapfile -t cpus < <(my_cpus)
  first=${cpus[0]} rest=$(as_list "${cpus[@]:1}")
  for r in scenario weight visual media propulsion overland motion recorder; do
    case $r in motion|overland|propulsion) want=$first ;; *) want=$rest ;; esac
    got=$(grep -ho "\[$r [a-z]*\] on CPUs [0-9,-]*" "$1"/logs/*.log | head -1 | sed 's/.*on CPUs //')
    [ "$got" = "$want" ] || { echo "  $r: on CPUs '${got:-?}', the plan says '$want' (of ${cpus[*]})"; ok=1; }
  done
  return $ok
}
if [ "$(my_cpus | wc -l)" -ge 2 ]; then
  check "processes --pin" run processes "$tmp/PP" $((222 + $$ % 4)) --pin
  check "threads --pin" run threads "$tmp/TP" $((226 + $$ % 4)) --pin
  check "processes --pin equal lcac-sim byte for byte" cmp "$tmp/sim.csv" "$tmp/PP/trajectory.csv"
  check "threads --pin equal lcac-sim byte for byte" cmp "$tmp/sim.csv" "$tmp/TP/trajectory.csv"
  check "processes --pin: every federate on the plan's CPUs" pinned_as_planned "$tmp/PP"
  check "threads --pin: every federate on the plan's CPUs" pinned_as_planned "$tmp/TP"
else
  taskset -c 0 "$federation" --pin --out "$tmp/one" >"$tmp/one.log" 2>&1
  check "--pin on one CPU: refused, saying why" grep -q "needs at least 2 CPUs" "$tmp/one.log"
fi
# latency_held DIR: every federate's log says it holds the CPU latency request
latency_held() {
  local r ok=0
  for r in scenario weight visual media propulsion overland motion recorder; do
    grep -q "\[$r [a-z]*\] CPU wake-up latency held at 0 us" "$1"/logs/*.log ||
      { echo "  $r: no 'CPU wake-up latency held at 0 us' in its log"; ok=1; }
  done
  return $ok
}
if [ -w /dev/cpu_dma_latency ]; then
  check "processes --cpu-latency-us 0" run processes "$tmp/PL" $((200 + $$ % 10)) --cpu-latency-us 0
  check "processes --cpu-latency-us 0 equal lcac-sim byte for byte" cmp "$tmp/sim.csv" "$tmp/PL/trajectory.csv"
  check "processes --cpu-latency-us 0: every federate holds it" latency_held "$tmp/PL"
else
  run processes "$tmp/PL" $((200 + $$ % 10)) --cpu-latency-us 0
  check "--cpu-latency-us without root: refused, saying why" \
    grep -q "cannot open /dev/cpu_dma_latency" "$tmp"/PL/logs/*.log
fi
for f in "$tmp"/T.log "$tmp"/T/logs/host.log; do
  [ "$failed" -gt 0 ] && [ -f "$f" ] && tail -n 20 "$f"
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
