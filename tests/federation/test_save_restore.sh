#!/usr/bin/env bash
# federation_save_restore: the instructor's SAVE at tick 225 writes every
# federate's state, hidden state included (the cushion's previous
# pressures and terrain-pumping history, the visual points and their ages,
# the fan speed, the bag pressure and the media the next frame reads, the
# pilot's state(T - 5), the collision volumes reached); its RESTORE at tick
# 450 continues the run from 225 (README.md, "Faults").  The scenario is
# tests/federation/data/save_restore.yaml.  Oracles, in lockstep and in
# real time (up to the first late input, as the summary reports it):
#   - the rows before the restore equal lcac-sim's byte for byte;
#   - from tick 450 the rows equal lcac-sim's rows from tick 225 byte for
#     byte (the uninterrupted run), 225 ticks later, to the end;
#   - every frame federate wrote its save file under OUT/saves/midway/;
#   - from the instructor's console (lcac-instructor save / restore) on a
#     running lockstep hover of 1000 s: the same, at the ticks the recording
#     shows (30,000 frames: a shorter run could end before a second console
#     process had joined and its restore was scheduled; beach's 1800 frames
#     did on an idle machine, and 200 s did once lockstep ran 2,000 frames/s).
#     The SAVE asked for is told from the snapshots by its name.
#     bash tests/federation/test_save_restore.sh LCAC_FEDERATION LCAC_SIM SCENARIO_FILE LCAC_INSTRUCTOR
set -uo pipefail
if [ $# -ne 4 ]; then
  echo "usage: bash tests/federation/test_save_restore.sh LCAC_FEDERATION LCAC_SIM SCENARIO_FILE LCAC_INSTRUCTOR" >&2
  exit 2
fi
fed=$1 sim=$2 scenario=$3 console=$4
. "$(dirname "$0")/lib.sh"
domain=113 save_tick=225 restore_tick=450
timed sim "$sim" --scenario "$scenario" --out "$work/sim.csv" --quiet || fail "lcac-sim"
sim_rows=$(($(wc -l < "$work/sim.csv") - 1))
body() { tail -n +"$2" "$1" | cut -d, -f3-; }

for mode in lockstep realtime; do
  dir="$work/$mode"
  if timed $mode "$fed" --scenario "$scenario" --mode $mode --out "$dir" --timeout 120 \
       --domain $domain --exercise "save-$$-$mode"; then
    pass "$mode: the run with a save and a restore completed"
  else
    fail "$mode: the run failed"; tail -5 "$work/$mode.out"; continue
  fi
  csv="$dir/trajectory.csv"
  missing=""
  for r in scenario visual media propulsion overland motion; do
    head -c 12 "$dir/saves/midway/$r.save" 2>/dev/null | grep -q "^lcac-save 1" || missing="$missing $r"
  done
  [ -z "$missing" ] && pass "$mode: every frame federate saved its state in saves/midway/" \
    || fail "$mode: no save of:$missing"
  want=$((restore_tick / 5 + sim_rows - save_tick / 5))
  rows=$(($(wc -l < "$csv") - 1))
  [ $rows -eq $want ] && pass "$mode: $rows rows: $((restore_tick / 5)) before the restore, then the scenario from tick $save_tick" \
    || fail "$mode: $rows rows, expected $want"
  late=$(sed -n 's/^first late input: tick \([0-9]*\)$/\1/p' "$dir/summary.txt")
  limit=$(( ${late:-999999999} ))
  [ $mode = lockstep ] && [ -n "$late" ] && fail "lockstep reported a late input"
  [ -n "$late" ] && echo "note: $mode: first late input at tick $late; rows compared below it"
  pre=$(( (limit < restore_tick ? limit : restore_tick) / 5 ))
  cmp -s <(head -n $((pre + 1)) "$work/sim.csv") <(head -n $((pre + 1)) "$csv") \
    && pass "$mode: the $pre rows before the restore equal lcac-sim's byte for byte" \
    || fail "$mode: the rows before the restore differ from lcac-sim's"
  post=$(( limit > restore_tick ? (limit - restore_tick) / 5 : 0 ))
  [ $post -gt $((sim_rows - save_tick / 5)) ] && post=$((sim_rows - save_tick / 5))
  if [ $post -gt 0 ]; then
    cmp -s <(body "$work/sim.csv" $((save_tick / 5 + 2)) | head -n $post) \
           <(body "$csv" $((restore_tick / 5 + 2)) | head -n $post) \
      && pass "$mode: from tick $restore_tick, $post rows repeat lcac-sim's from tick $save_tick byte for byte" \
      || fail "$mode: the rows after the restore are not the run from the save"
  fi
  [ $mode = lockstep ] && [ $post -ne $((sim_rows - save_tick / 5)) ] && fail "lockstep: only $post rows compared"
done

# ---- from the console, on a running lockstep hover of 1000 s ---------------------
command -v sqlite3 >/dev/null || { fail "sqlite3 is not installed"; lib_finish; exit 1; }
ex="save-$$-console" dir="$work/console" long="$work/hover_1000.yaml"
sed -e 's/^duration_s:.*/duration_s: 1000/' -e 's/^name:.*/name: hover_1000/' \
  "$(dirname "$0")/../../deploy/scenarios/hover.yaml" > "$long"
timed sim-long "$sim" --scenario "$long" --out "$work/beach.csv" --quiet || fail "lcac-sim hover 1000 s"
"$fed" --scenario "$long" --out "$dir" --timeout 400 --domain $domain --exercise $ex \
  > "$work/console.out" 2>&1 &
run=$!
copts=(--domain $domain --exercise $ex --quiet --timeout 20)
timeout 60 "$console" save first "${copts[@]}" > "$work/save.out" 2>&1 \
  && pass "console: save requested" || fail "console save: $(cat "$work/save.out")"
sleep 0.5
timeout 60 "$console" restore first "${copts[@]}" > "$work/restore.out" 2>&1 \
  && pass "console: restore requested" || fail "console restore: $(cat "$work/restore.out")"
wait $run && pass "console: the 1000 s hover run completed" || { fail "console: the run failed"; tail -4 "$work/console.out"; }
S=$(sqlite3 "$dir/recording.sqlite" "SELECT tick FROM lcac_FederationControl WHERE command=4 AND serial>0 AND argument='first'")
R=$(sqlite3 "$dir/recording.sqlite" "SELECT tick FROM lcac_FederationControl WHERE command=5 AND serial>0")
if [ -n "$S" ] && [ -n "$R" ]; then
  csv="$dir/trajectory.csv"
  cmp -s <(head -n $((R / 5 + 1)) "$work/beach.csv") <(head -n $((R / 5 + 1)) "$csv") \
    && pass "console: saved at $S, restored at $R: the rows before $R are lcac-sim's" \
    || fail "console: the rows before the restore differ"
  cmp -s <(body "$work/beach.csv" $((S / 5 + 2))) <(body "$csv" $((R / 5 + 2))) \
    && pass "console: from tick $R the run is lcac-sim's from tick $S byte for byte, to the end" \
    || fail "console: the rows after the restore are not the run from the save"
else
  fail "console: no SAVE or RESTORE in the recording (save '$S', restore '$R')"
fi
lib_finish
