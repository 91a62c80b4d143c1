#!/usr/bin/env bash
# federation_realtime: a real-time run of 20 s.
#
# The federation runs hover (600 frames, 20 s) in real time: frames released
# at absolute CLOCK_MONOTONIC times from the instructor's START, each step
# waiting for its inputs up to its budget (fed_run.h) and otherwise taking
# the newest older sample held, counted as late.  The QoS deadlines are 3
# periods (qos/lcac_qos.xml).  Oracles:
#   - no tick lost: 600 rows, ticks 0, 5, ..., 2995;
#   - the mean rates, from the writers' source timestamps in the recording
#     (CraftState: motion, TerrainPoints: visual), within 1% of 30 Hz and
#     50 Hz;
#   - the rows before the first late input (the summary's "first late
#     input") equal the lockstep run's byte for byte (lcac-sim's, which the
#     lockstep tests prove equal to the federation's); with no late input,
#     the whole CSV; after it, the hover stays within 0.1 ft of it;
#   - the summary reports late inputs, missed deadlines and the period
#     error (p50, p99, max) of every federate; printed here;
#   - as root the run is made with --rt-priority 20, and each federate's log
#     says it runs at SCHED_FIFO 20 (motion, overland, propulsion, visual:
#     the critical path and the 50 Hz visual) or 19 (scenario, media,
#     weight: below it); the recorder at neither.
# Run serially (RUN_SERIAL): timing is the point.
#     bash tests/federation/test_realtime.sh LCAC_FEDERATION LCAC_SIM
set -uo pipefail
if [ $# -ne 2 ]; then
  echo "usage: bash tests/federation/test_realtime.sh LCAC_FEDERATION LCAC_SIM" >&2
  exit 2
fi
fed=$1 sim=$2
. "$(dirname "$0")/lib.sh"
command -v sqlite3 >/dev/null || { echo "FAIL: sqlite3 is not installed (deploy/install-deps.sh --tests)"; exit 1; }
domain=119

timed sim "$sim" --scenario hover --out "$work/lockstep.csv" --quiet || fail "lcac-sim hover"
dir="$work/rt" rt=()
[ "$(id -u)" = 0 ] && rt=(--rt-priority 20)
if timed realtime "$fed" --scenario hover --mode realtime --out "$dir" --timeout 120 \
     --domain $domain --exercise "realtime-$$" "${rt[@]}"; then
  pass "the 20 s real-time run completed"
else
  fail "the real-time run failed"; tail -5 "$work/realtime.out"
fi
csv="$dir/trajectory.csv" db="$dir/recording.sqlite"
sed -n '/^federates:/,$p' "$dir/summary.txt"

# no tick lost
if awk -F, 'NR == 1 { next } { if ($1 != (NR - 2) * 5) bad = 1; n++ }
            END { exit !(n == 600 && !bad) }' "$csv"; then
  pass "no tick lost: 600 rows, ticks 0..2995 in steps of 5"
else
  fail "ticks missing or out of order: $(($(wc -l < "$csv") - 1)) rows"
fi

# mean rates from the writers' timestamps
for spec in "lcac_CraftState 30" "lcac_TerrainPoints 50"; do
  set -- $spec
  rate=$(sqlite3 "$db" "SELECT (count(*) - 1) * 1e9 / (max(source_ts_ns) - min(source_ts_ns)) FROM $1")
  if awk -v r="$rate" -v w="$2" 'BEGIN { exit !(r > 0.99 * w && r < 1.01 * w) }'; then
    pass "$1: mean rate $rate Hz, within 1% of $2 Hz"
  else
    fail "$1: mean rate $rate Hz, not within 1% of $2 Hz"
  fi
done

# equal to the lockstep run up to the first late input
late=$(sed -n 's/^first late input: tick \([0-9]*\)$/\1/p' "$dir/summary.txt")
if grep -q '^first late input: none$' "$dir/summary.txt"; then
  cmp -s "$work/lockstep.csv" "$csv" && pass "no late input, and the CSV equals the lockstep run's byte for byte" \
    || fail "no late input, but the CSV differs from the lockstep run's"
elif [ -n "$late" ]; then
  rows=$((late / 5 + 1)) # the header and the frames before the late tick
  cmp -s <(head -n $rows "$work/lockstep.csv") <(head -n $rows "$csv") \
    && pass "the $((rows - 1)) rows before the first late input (tick $late) equal the lockstep run's byte for byte" \
    || fail "rows before the first late input (tick $late) differ from the lockstep run's"
  worst=$(paste -d, <(cut -d, -f5 "$work/lockstep.csv") <(cut -d, -f5 "$csv") |
          awk -F, 'NR > 1 { d = $1 - $2; if (d < 0) d = -d; if (d > m) m = d } END { printf "%.6f", m }')
  awk -v w="$worst" 'BEGIN { exit !(w < 0.1) }' && pass "after it the hover altitude stays within 0.1 ft of lockstep's (worst $worst ft)" \
    || fail "the altitude departs from lockstep's by $worst ft"
else
  fail "the summary does not report the first late input"
fi

# what the summary reports
for role in scenario visual media propulsion overland motion; do
  line=$(grep -E "^  $role +exit" "$dir/summary.txt")
  echo "$line" | grep -q "late inputs [0-9]*, missed deadlines [0-9]*" \
    && grep -qE "^  $role +mean period [0-9.]+ ms .* error p50 [0-9.]+ p99 [0-9.]+ max [0-9.]+ ms" "$dir/summary.txt" \
    && pass "$role reports late inputs, missed deadlines and its period error" \
    || fail "$role's report is incomplete"
done
sed -n '/^real time/,$p' "$dir/summary.txt"

# the priorities, as root
if [ ${#rt[@]} -gt 0 ]; then
  for spec in motion:20 overland:20 propulsion:20 visual:20 scenario:19 media:19 weight:19; do
    role=${spec%:*} want=${spec#*:}
    got=$(sed -n 's/.*SCHED_FIFO priority \([0-9]*\).*/\1/p' "$dir/logs/$role.log" | head -1)
    [ "$got" = "$want" ] && pass "$role ran at SCHED_FIFO $want" \
      || fail "$role: SCHED_FIFO '${got:-none}', expected $want"
  done
  grep -q "SCHED_FIFO" "$dir/logs/recorder.log" && fail "the recorder ran at SCHED_FIFO" \
    || pass "the recorder at ordinary scheduling"
else
  echo "SKIP: the SCHED_FIFO priorities (not root)"
fi
lib_finish
