#!/usr/bin/env bash
# federation_duration_logs: lcac-federation --duration S runs every federate
# S seconds, and its lockstep trajectory equals lcac-sim --duration S's byte
# for byte (the byte-identity of test_federation.sh, on a run cut short),
# hosted as processes or as lcac-host's threads;
# and the logs of that run keep the format of docs/operations.md:
#   - every line of every federate's log, and of the launcher's stderr, is
#     "TIME LEVEL [ROLE NAME] message" (ISO 8601 UTC to the millisecond)
#   - Cyclone's multicast warning is one of those lines, never its raw
#     "EPOCH.USEC [domain] thread: ..." form
#   - no '\r' in a log written to a file (the progress is plain lines)
#   - --log-level filters: the federates' debug line is absent at info and
#     there at debug; at warning no info line is written
#     bash tests/federation/test_ops_logs.sh LCAC_FEDERATION LCAC_SIM LCAC_CSVDIFF
set -uo pipefail

if [ $# -ne 3 ]; then
  echo "usage: bash tests/federation/test_ops_logs.sh LCAC_FEDERATION LCAC_SIM LCAC_CSVDIFF" >&2
  exit 2
fi
fed=$1 sim=$2 csvdiff=$3
. "$(dirname "$0")/lib.sh"

domain=$(( 120 + $$ % 100 ))
line_re='^[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9]{2}:[0-9]{2}:[0-9]{2}\.[0-9]{3}Z (error|warning|info|debug) \[[a-z0-9.-]+ [A-Za-z0-9._-]+\] .'
roles="scenario weight visual media propulsion overland motion recorder"

timed sim "$sim" --scenario hover --duration 2 --out "$work/sim.csv" --quiet \
  && pass "lcac-sim hover --duration 2" || fail "lcac-sim: $(tail -3 "$work/sim.out")"
timed info "$fed" --scenario hover --duration 2 --out "$work/info" --timeout 120 \
    --domain $domain --exercise "ops-$$-1" \
  && pass "lcac-federation hover --duration 2" \
  || { fail "lcac-federation hover --duration 2"; tail -20 "$work/info.out"; }

# --duration: 2 s are 60 frames, the header and a row each, as lcac-sim's
rows=$(wc -l < "$work/info/trajectory.csv" 2>/dev/null || echo 0)
[ "$rows" -eq 61 ] && pass "the trajectory holds the 60 frames of 2 s (the scenario has 20 s)" \
  || fail "the trajectory has $rows lines, not 61"
if cmp "$work/sim.csv" "$work/info/trajectory.csv"; then
  pass "the federation's --duration 2 CSV equals lcac-sim's byte for byte"
else
  fail "the federation's --duration 2 CSV differs from lcac-sim's"
  "$csvdiff" "$work/sim.csv" "$work/info/trajectory.csv" | head -5
fi
grep -q "hover, lockstep, 60 frames" "$work/info.out" \
  && pass "the launcher counts the 60 frames of --duration" || fail "the launcher's frames: $(head -3 "$work/info.out")"

# lcac-host, the threads hosting, is given --duration too
timed threads "$fed" --scenario hover --duration 2 --hosting threads --out "$work/threads" \
    --timeout 120 --domain $((domain + 3)) --exercise "ops-$$-4" \
  || fail "lcac-federation --hosting threads --duration 2: $(tail -3 "$work/threads.out")"
cmp -s "$work/sim.csv" "$work/threads/trajectory.csv" \
  && pass "--hosting threads --duration 2: the CSV equals lcac-sim's byte for byte" \
  || fail "--hosting threads --duration 2: the CSV differs from lcac-sim's"

# the format, on every line of every federate's log, and on the launcher's
# stderr up to its "done" (then gnuplot, run for the plots, speaks its own)
sed '/\] done in /q' "$work/info.out" > "$work/launcher.log"
bad=0 lines=0
for f in "$work/launcher.log" "$work"/info/logs/*.log; do
  lines=$((lines + $(wc -l < "$f")))
  n=$(grep -cvE "$line_re" "$f")
  [ "$n" -gt 0 ] && { echo "  $(basename "$f"): $(grep -vE "$line_re" "$f" | head -2)"; bad=$((bad + n)); }
done
[ "$lines" -gt 50 ] && [ "$bad" -eq 0 ] && pass "all $lines log lines are TIME LEVEL [ROLE NAME] message" \
  || fail "$bad of $lines log lines out of the format"
for r in $roles; do
  grep -qE "^[0-9T:.-]+Z info \[$r $r\] joined exercise 'ops-$$-1'" "$work/info/logs/$r.log" \
    || fail "$r.log: no 'joined' info line named [$r $r]"
done
grep -qE "^[0-9T:.-]+Z info \[launcher lcac-federation\] done in " "$work/info.out" \
  && pass "the launcher's own lines: [launcher lcac-federation]" || fail "the launcher's lines"

# Cyclone's line: ours, not raw
if grep -qE '^[0-9]+\.[0-9]+ \[' "$work/info.out" "$work"/info/logs/*.log; then
  fail "a raw Cyclone line: $(grep -hE '^[0-9]+\.[0-9]+ \[' "$work/info.out" "$work"/info/logs/*.log | head -1)"
else
  pass "no raw Cyclone line (EPOCH.USEC [domain] ...)"
fi
grep -qE "^[0-9T:.-]+Z warning \[dds cyclonedds\] selected interface \"lo\" is not multicast-capable" \
  "$work/info/logs/motion.log" \
  && pass "Cyclone's multicast warning is a warning line of ours" \
  || fail "Cyclone's multicast warning not found in our format"

# no carriage return in a log file
if grep -lq $'\r' "$work/info.out" "$work"/info/logs/*.log; then
  fail "a '\\r' in $(grep -l $'\r' "$work/info.out" "$work"/info/logs/*.log | head -1)"
else
  pass "no '\\r' in the launcher's stderr nor the federates' logs (not terminals)"
fi
grep -qE "info \[launcher lcac-federation\] 100% \(tick [0-9]+\)" "$work/info.out" \
  && pass "the progress is plain info lines off a terminal" || fail "no plain progress line"

# --log-level: debug lines only at debug
grep -q " debug " "$work"/info/logs/*.log && fail "a debug line at the default level" \
  || pass "no debug line at the default level (info)"
timed debug "$fed" --scenario hover --duration 2 --out "$work/debug" --timeout 120 \
    --domain $((domain + 1)) --exercise "ops-$$-2" --log-level debug \
  || fail "lcac-federation --log-level debug: $(tail -3 "$work/debug.out")"
grep -qE "^[0-9T:.-]+Z debug \[overland overland\] craft 1\.\.1, scenario hover \(--duration given\)" \
  "$work/debug/logs/overland.log" \
  && pass "--log-level debug reaches the federates: their debug line is there" \
  || fail "no debug line in overland.log at --log-level debug"
timed warning "$fed" --scenario hover --duration 2 --out "$work/warning" --timeout 120 \
    --domain $((domain + 2)) --exercise "ops-$$-3" --log-level warning \
  || fail "lcac-federation --log-level warning: $(tail -3 "$work/warning.out")"
n=$(cat "$work/warning.out" "$work"/warning/logs/*.log | grep -cE " (info|debug) \[")
[ "$n" -eq 0 ] && grep -q "joined" "$work/info/logs/motion.log" \
  && pass "--log-level warning: no info line in any log" || fail "--log-level warning: $n info lines"
cmp -s "$work/sim.csv" "$work/warning/trajectory.csv" \
  && pass "the log level changes nothing in the run" || fail "the --log-level warning run differs"

lib_finish
