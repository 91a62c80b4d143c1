#!/usr/bin/env bash
# federation_freeze_reset: freeze holds the state exactly, reset returns
# to the initial conditions.
#
# The scenario tests/federation/data/freeze_reset.yaml accelerates from the
# hover; its instructor timeline freezes the run at 1.5 s for 1 s of wall
# time and resets it at 3.0 s.  The instructor schedules both at ticks on
# the command grid (225 and 450, fed_run.h).  Oracles:
#   - every federate that runs frames reports FROZEN at tick 225, no
#     topic has a sample of tick 225 or later (CraftState: 230) published
#     before the instructor's RUN, and the largest gap between two
#     CraftState samples is the hold, between ticks 225 and 230;
#   - the rows before the reset equal lcac-sim's run of the same scenario
#     byte for byte (lcac-sim has no instructor): the freeze changed
#     nothing, not even the last bit;
#   - from the reset on, the rows equal lcac-sim's rows from tick 0 with
#     the ticks moved by 450: the state at 450 is the initial conditions
#     and every federate's memory (pressures, fan speed, points) was reset;
#   - the same in real time, up to the first late input if any;
#   - the instructor's console: lcac-instructor freeze, run and reset sent
#     to a running lockstep hover of 1000 s (30,000 frames: a shorter run
#     could end before a new console process had joined and its reset was
#     scheduled; beach's 1800 frames did on an idle machine, and 200 s did
#     once lockstep ran 2,000 frames/s); every frame federate reports FROZEN at
#     one tick, and the CSV is lcac-sim's up to the reset's tick (read from
#     the recording) and lcac-sim's from 0 after it.
#     bash tests/federation/test_freeze_reset.sh LCAC_FEDERATION LCAC_SIM SCENARIO_FILE LCAC_INSTRUCTOR
set -uo pipefail
if [ $# -ne 4 ]; then
  echo "usage: bash tests/federation/test_freeze_reset.sh LCAC_FEDERATION LCAC_SIM SCENARIO_FILE LCAC_INSTRUCTOR" >&2
  exit 2
fi
fed=$1 sim=$2 scenario=$3 console=$4
. "$(dirname "$0")/lib.sh"
command -v sqlite3 >/dev/null || { echo "FAIL: sqlite3 is not installed (deploy/install-deps.sh --tests)"; exit 1; }

domain=118 freeze_tick=225 reset_tick=450 hold_s=1.0
frozen_roles="scenario visual media propulsion overland motion"

timed sim "$sim" --scenario "$scenario" --out "$work/sim.csv" --quiet \
  || fail "lcac-sim: $(tail -3 "$work/sim.out")"
sim_rows=$(($(wc -l < "$work/sim.csv") - 1))

# shifted CSV FROM_LINE: the rows from that line on without their tick and time
body() { tail -n +"$2" "$1" | cut -d, -f3-; }

for mode in lockstep realtime; do
  dir="$work/$mode"
  if timed "$mode" "$fed" --scenario "$scenario" --mode $mode --out "$dir" --timeout 120 \
       --domain $domain --exercise "freeze-$$-$mode"; then
    pass "$mode: the run with a freeze and a reset completed"
  else
    fail "$mode: the run failed"; tail -5 "$work/$mode.out"
    sed -n '/^federates:/,$p' "$dir/summary.txt" 2>/dev/null
    continue
  fi
  csv="$dir/trajectory.csv" db="$dir/recording.sqlite"
  want_rows=$((reset_tick / 5 + sim_rows))
  rows=$(($(wc -l < "$csv") - 1))
  [ "$rows" -eq "$want_rows" ] && pass "$mode: $rows rows: $((reset_tick / 5)) before the reset + the scenario's $sim_rows" \
    || fail "$mode: $rows rows, expected $want_rows"

  # FROZEN at the freeze tick, by every federate that runs frames
  missing=""
  for r in $frozen_roles; do
    n=$(sqlite3 "$db" "SELECT count(*) FROM lcac_FederateStatus WHERE role='$r' AND state=3 AND tick=$freeze_tick")
    [ "${n:-0}" -gt 0 ] || missing="$missing $r"
  done
  [ -z "$missing" ] && pass "$mode: every frame-running federate reported FROZEN at tick $freeze_tick" \
    || fail "$mode: not FROZEN at tick $freeze_tick:$missing"
  # a freeze is no missed deadline: the hold of $hold_s s (16 periods of the
  # 60 ms deadline for every reader, 51 in a federate when they counted)
  # counts on none of them; a few real ones on a loaded machine may
  most=$(grep -o "missed deadlines [0-9]*" "$dir/summary.txt" | awk '$3 > m { m = $3 } END { print m + 0 }')
  [ "$most" -le 15 ] && pass "$mode: the freeze is no missed deadline (at most $most in a federate)" \
    || fail "$mode: a federate counts $most missed deadlines over a $hold_s s freeze"
  frozen_s=$(sed -n 's/.*of it frozen \([0-9.]*\) s$/\1/p' "$dir/summary.txt")
  awk -v f="${frozen_s:-0}" -v h=$hold_s 'BEGIN { exit !(f >= 0.9 * h && f <= h + 2) }' \
    && pass "$mode: the summary reports the time frozen apart: ${frozen_s} s" \
    || fail "$mode: the summary's frozen time '${frozen_s}' s is not the hold of $hold_s s"

  # the federation held still: the largest gap between two states is the
  # hold, and it lies between the freeze tick and the next frame
  read -r gap_tick gap_s < <(sqlite3 -separator ' ' "$db" "
    WITH s AS (SELECT tick, source_ts_ns, LAG(source_ts_ns) OVER (ORDER BY rowid) AS prev
               FROM lcac_CraftState)
    SELECT tick, (source_ts_ns - prev) / 1e9 FROM s WHERE prev IS NOT NULL
    ORDER BY source_ts_ns - prev DESC LIMIT 1")
  if [ "${gap_tick:-0}" -eq $((freeze_tick + 5)) ] && awk -v g="$gap_s" -v h=$hold_s 'BEGIN { exit !(g >= 0.9 * h) }'; then
    pass "$mode: no state was published while frozen: the largest gap, ${gap_s} s, ends at tick $gap_tick"
  else
    fail "$mode: the largest gap between states is ${gap_s:-?} s before tick ${gap_tick:-?} (want >= 0.9 x $hold_s s before $((freeze_tick + 5)))"
  fi
  # nothing of a tick at or past the freeze (the visual's 228, the 30 Hz
  # topics' 225) went out before the instructor's RUN
  run_ts="(SELECT min(source_ts_ns) FROM lcac_FederationControl WHERE command=2)"
  for topic in lcac_CraftState lcac_OverlandForces lcac_TerrainPoints lcac_FanFlow lcac_TerrainMedia lcac_PilotControls; do
    first_tick=$freeze_tick
    [ $topic = lcac_CraftState ] && first_tick=$((freeze_tick + 5)) # state(225) is motion's frame 220
    early=$(sqlite3 "$db" "SELECT count(*) FROM $topic WHERE tick >= $first_tick AND source_ts_ns < $run_ts")
    [ "$early" = 0 ] && pass "$mode: $topic: nothing of tick >= $first_tick before RUN" \
      || fail "$mode: $topic: $early samples of tick >= $first_tick before RUN"
  done
  # In real time an input that came late changes what follows it: compare
  # the rows before the first late input (the summary's), all of them in
  # lockstep, where no input is ever late.
  late=$(sed -n 's/^first late input: tick \([0-9]*\)$/\1/p' "$dir/summary.txt")
  limit=$(( ${late:-999999999} ))
  [ $mode = lockstep ] && [ -n "$late" ] && fail "lockstep reported a late input at tick $late"
  [ -n "$late" ] && echo "note: $mode: first late input at tick $late; rows compared below it"
  pre=$(( (limit < reset_tick ? limit : reset_tick) / 5 ))
  if cmp -s <(head -n $((pre + 1)) "$work/sim.csv") <(head -n $((pre + 1)) "$csv"); then
    pass "$mode: the $pre rows before the reset equal lcac-sim's byte for byte (the freeze changed nothing)"
  else
    fail "$mode: the rows before the reset differ from lcac-sim's"
  fi
  # from the reset: lcac-sim's rows from tick 0, 450 ticks later
  post=$(( limit > reset_tick ? (limit - reset_tick) / 5 : 0 ))
  [ $post -gt $sim_rows ] && post=$sim_rows
  if [ $post -eq 0 ]; then
    echo "note: $mode: the first late input precedes the reset: nothing after it to compare"
  elif cmp -s <(body "$work/sim.csv" 2 | head -n $post) <(body "$csv" $((reset_tick / 5 + 2)) | head -n $post); then
    pass "$mode: from tick $reset_tick, $post rows repeat lcac-sim's from tick 0 byte for byte (the initial conditions)"
  else
    fail "$mode: the rows after the reset are not the run from the initial conditions"
  fi
  [ $mode = lockstep ] && [ $post -ne $sim_rows ] && fail "lockstep: only $post rows after the reset compared"
  first=$(sed -n "$((reset_tick / 5 + 2))p" "$csv" | cut -d, -f1)
  [ "$first" = "$reset_tick" ] && pass "$mode: the reset's row is tick $reset_tick" || fail "$mode: row after the reset has tick $first"
done

# ---- the instructor's console, on a running lockstep hover of 1000 s -------
ex="console-$$" dir="$work/console" long="$work/hover_1000.yaml"
sed -e 's/^duration_s:.*/duration_s: 1000/' -e 's/^name:.*/name: hover_1000/' \
  "$(dirname "$0")/../../deploy/scenarios/hover.yaml" > "$long"
timed sim-long "$sim" --scenario "$long" --out "$work/beach.csv" --quiet || fail "lcac-sim hover 1000 s"
# both as the README starts them, with no CYCLONEDDS_URI: they agree on the
# transport by themselves (federates/launch/fedl_uri.h)
env -u CYCLONEDDS_URI "$fed" --scenario "$long" --out "$dir" --timeout 400 --domain $domain \
  --exercise $ex > "$work/console-run.out" 2>&1 &
run_pid=$!
# no pause: the console waits until the instructor is there, so the freeze
# lands early in the run, whatever the speed of the machine
copts=(--domain $domain --exercise $ex --quiet --timeout 20)
if timeout 60 env -u CYCLONEDDS_URI "$console" freeze --wait 20 "${copts[@]}" > "$work/freeze.out" 2>&1; then
  ticks=$(awk '$2 == "FROZEN" { print $4 }' "$work/freeze.out" | sort -u)
  [ "$(echo "$ticks" | wc -w)" -eq 1 ] && pass "console freeze: all six frame federates FROZEN at tick $ticks" \
    || fail "console freeze: FROZEN at ticks: $ticks"
else
  fail "console freeze: $(cat "$work/freeze.out")"
fi
sleep 1
timeout 60 env -u CYCLONEDDS_URI "$console" run --wait 20 "${copts[@]}" > "$work/run.out" 2>&1 \
  && pass "console run: the federation runs again" || fail "console run: $(cat "$work/run.out")"
timeout 60 env -u CYCLONEDDS_URI "$console" reset "${copts[@]}" > "$work/reset.out" 2>&1 \
  && pass "console reset: requested" || fail "console reset: $(cat "$work/reset.out")"
if wait $run_pid; then
  pass "console: the 1000 s hover run completed"
else
  fail "console: the run failed"; tail -5 "$work/console-run.out"
  for f in "$dir"/logs/*.log; do echo "--- $f"; grep -v "joined\|is RUNNING\|resigned" "$f" | tail -6; done
fi
csv="$dir/trajectory.csv"
R=$(sqlite3 "$dir/recording.sqlite" "SELECT tick FROM lcac_FederationControl WHERE command=3 AND serial>0")
if [ -n "$R" ]; then
  beach_rows=$(($(wc -l < "$work/beach.csv") - 1))
  [ $(($(wc -l < "$csv") - 1)) -eq $((R / 5 + beach_rows)) ] && pass "console: reset at tick $R: $((R / 5)) + $beach_rows rows" \
    || fail "console: $(($(wc -l < "$csv") - 1)) rows after a reset at $R"
  cmp -s <(head -n $((R / 5 + 1)) "$work/beach.csv") <(head -n $((R / 5 + 1)) "$csv") \
    && pass "console: the rows before the reset equal lcac-sim's (the freeze changed nothing)" \
    || fail "console: the rows before the reset differ from lcac-sim's"
  cmp -s <(body "$work/beach.csv" 2) <(body "$csv" $((R / 5 + 2))) \
    && pass "console: from tick $R the run is lcac-sim's from the initial conditions" \
    || fail "console: the rows after the reset are not the run from the initial conditions"
else
  fail "console: no RESET in the recording"
fi
lib_finish
