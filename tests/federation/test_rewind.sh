#!/usr/bin/env bash
# federation_rewind: a rewind goes back to the latest snapshot at or
# before the time asked, and the exercise goes on live from there.
#   - lockstep, the timeline's rewind at 6 s to 2.5 s with a snapshot
#     every second (tests/federation/data/rewind.yaml): the recording's
#     RESTORE names the snapshot whose run time is the latest at or before
#     2.5 s among the SAVEs the instructor issued; the rows before the
#     rewind equal lcac-sim's byte for byte, and from the rewind's tick the
#     rows equal lcac-sim's from the snapshot's tick, byte for byte, to the
#     end; every frame federate's snapshot is on disk, and no more than the
#     newest 31 of them (fed_snapshots.h) when 40 were taken;
#   - real time, from the console (lcac-instructor rewind --to-s 3) on a
#     running exercise, started as the README starts it: the rewind applies
#     within 1 s of the request (the first state of the rewind's tick
#     against the request, both stamped by their writers); the rows after
#     it are the run from the snapshot up to the first late input; and no
#     federate misses more deadlines in the 2 s after the rewind than in
#     the 2 s before it (the summary's total beside).
#     bash tests/federation/test_rewind.sh LCAC_FEDERATION LCAC_SIM SCENARIO_FILE LCAC_INSTRUCTOR
set -uo pipefail
if [ $# -ne 4 ]; then
  echo "usage: bash tests/federation/test_rewind.sh LCAC_FEDERATION LCAC_SIM SCENARIO_FILE LCAC_INSTRUCTOR" >&2
  exit 2
fi
fed=$1 sim=$2 scenario=$3 console=$4
. "$(dirname "$0")/lib.sh"
command -v sqlite3 >/dev/null || { fail "sqlite3 is not installed (deploy/install-deps.sh --tests)"; lib_finish; exit 1; }
domain=131
body() { tail -n +"$2" "$1" | cut -d, -f3-; }
q() { sqlite3 "$1/recording.sqlite" "$2"; }

# The RESTORE in a recording: "R S" (its tick, the snapshot's tick), or nothing.
restore_of() {
  q "$1" "SELECT tick, argument FROM lcac_FederationControl WHERE command=5 AND serial>0" |
    sed -n 's/^\([0-9]*\)|snapshot-\([0-9]*\):.*/\1 \2/p'
}

# the rows of run DIR against lcac-sim's (REF), around a rewind at R to
# snapshot S, up to tick LIMIT; the rows compared after it in $compared
compare_rows() {
  local label=$1 dir=$2 ref=$3 R=$4 S=$5 limit=$6 pre post
  pre=$(( (limit < R ? limit : R) / 5 ))
  cmp -s <(head -n $((pre + 1)) "$ref") <(head -n $((pre + 1)) "$dir/trajectory.csv") \
    && pass "$label: the $pre rows before the rewind equal lcac-sim's byte for byte" \
    || fail "$label: the rows before the rewind differ from lcac-sim's"
  post=$(( limit > R ? (limit - R) / 5 : 0 ))
  local most=$(( $(wc -l < "$ref") - 1 - S / 5 ))
  [ $post -gt $most ] && post=$most
  compared=$post
  if [ $post -eq 0 ]; then  # real time: a late input before the rewind
    echo "note: $label: no row after the rewind before the first late input"
    return
  fi
  cmp -s <(body "$ref" $((S / 5 + 2)) | head -n $post) \
         <(body "$dir/trajectory.csv" $((R / 5 + 2)) | head -n $post) \
    && pass "$label: from tick $R, $post rows repeat lcac-sim's from tick $S byte for byte" \
    || fail "$label: the rows after the rewind are not the run from the snapshot ($post rows)"
}

timed sim "$sim" --scenario "$scenario" --out "$work/sim.csv" --quiet || fail "lcac-sim"
sim_rows=$(($(wc -l < "$work/sim.csv") - 1))

# ---- lockstep, the timeline's rewind --------------------------------------------
dir=$work/lockstep
timed lockstep "$fed" --scenario "$scenario" --mode lockstep --out "$dir" --timeout 120 \
    --snapshot-every 1 --domain $domain --exercise "rewind-$$-lockstep" \
  && pass "lockstep: the run with a rewind completed" || { fail "lockstep: the run failed"; tail -5 "$work/lockstep.out"; }
read -r R S <<< "$(restore_of "$dir")"
if [ -n "${R:-}" ]; then
  # the oracle: of the snapshots issued before R, the latest at or before
  # 2.5 s of run time (no jump before R, so run time = tick / 150)
  want=$(q "$dir" "SELECT max(tick) FROM lcac_FederationControl WHERE command=4 AND serial>0
                   AND argument LIKE 'snapshot-%' AND tick < $R AND tick <= 375")
  [ "$S" = "$want" ] && pass "lockstep: rewound at tick $R to the snapshot of tick $S, the latest at or before 2.5 s" \
    || fail "lockstep: rewound to snapshot $S, expected $want"
  rows=$(($(wc -l < "$dir/trajectory.csv") - 1))
  [ $rows -eq $((R / 5 + sim_rows - S / 5)) ] && pass "lockstep: $rows rows: $((R / 5)) before the rewind, then the run from tick $S" \
    || fail "lockstep: $rows rows, expected $((R / 5 + sim_rows - S / 5))"
  compare_rows lockstep "$dir" "$work/sim.csv" "$R" "$S" 999999999
  [ "$compared" -eq $((sim_rows - S / 5)) ] || fail "lockstep: only $compared rows compared"
  missing=""
  for r in scenario visual media propulsion overland motion; do
    head -c 12 "$dir/saves/snapshot-$S/$r.save" 2>/dev/null | grep -q "^lcac-save 1" || missing="$missing $r"
  done
  [ -z "$missing" ] && pass "lockstep: every frame federate's snapshot of tick $S is in saves/" \
    || fail "lockstep: no snapshot of tick $S from:$missing"
else
  fail "lockstep: no RESTORE of a snapshot in the recording"
fi

# ---- the newest kept: 44 snapshots of a 45 s hover, one a second ----------------
dir=$work/kept
timed kept "$fed" --scenario hover --duration 45 --mode lockstep --out "$dir" --timeout 120 \
    --snapshot-every 1 --domain $domain --exercise "rewind-$$-kept" || fail "kept: the hover failed"
issued=$(q "$dir" "SELECT count(*) FROM lcac_FederationControl WHERE command=4 AND serial>0")
newest=$(q "$dir" "SELECT max(tick) FROM lcac_FederationControl WHERE command=4 AND serial>0")
on_disk=$(ls -d "$dir"/saves/snapshot-* 2>/dev/null | wc -l)
whole=0
for d in "$dir"/saves/snapshot-*; do
  [ "$(ls "$d" | wc -l)" -ge 6 ] && whole=$((whole + 1))
done
[ "$issued" -ge 40 ] && [ "$on_disk" -eq 31 ] && [ "$whole" -eq 31 ] && [ -d "$dir/saves/snapshot-$newest" ] \
  && pass "kept: $issued snapshots taken, the newest 31 on disk, each with every federate's file" \
  || fail "kept: $issued taken, $on_disk on disk ($whole with every federate's), newest $newest"

# ---- real time, from the console ------------------------------------------------
long=$work/rewind_rt.yaml
sed -e '/^instructor:/,/command: rewind/d' -e 's/^duration_s:.*/duration_s: 12/' \
    -e 's/^name:.*/name: rewind_rt/' "$scenario" > "$long"
timed sim-rt "$sim" --scenario "$long" --out "$work/sim_rt.csv" --quiet || fail "lcac-sim (12 s)"
dir=$work/realtime ex="rewind-$$-realtime"
env -u CYCLONEDDS_URI "$fed" --scenario "$long" --mode realtime --out "$dir" --timeout 90 \
    --snapshot-every 1 --domain $domain --exercise "$ex" > "$work/realtime.out" 2>&1 &
run=$!
for ((k = 0; k < 300; k++)); do  # at most 30 s: until the run passes 6 s (tick 900)
  tick=$(sed -n 's/.*% (tick \([0-9]*\)).*/\1/p' "$work/realtime.out" | tail -1)
  [ "${tick:-0}" -ge 900 ] && break
  sleep 0.1
done
env -u CYCLONEDDS_URI timeout 60 "$console" rewind --to-s 3 --domain $domain --exercise "$ex" \
    --timeout 20 > "$work/rewind.out" 2>&1 \
  && pass "realtime: rewind requested at tick ${tick:-?}" || fail "realtime: rewind: $(cat "$work/rewind.out")"
wait $run && pass "realtime: the run completed" || { fail "realtime: the run failed"; tail -5 "$work/realtime.out"; }
read -r R S <<< "$(restore_of "$dir")"
if [ -n "${R:-}" ]; then
  asked=$(q "$dir" "SELECT min(source_ts_ns) FROM lcac_FederationControl WHERE command=7 AND serial<0")
  applied=$(q "$dir" "SELECT min(source_ts_ns) FROM lcac_CraftState WHERE tick >= $R")
  ms=$(( (applied - asked) / 1000000 ))
  [ "$ms" -ge 0 ] && [ "$ms" -lt 1000 ] \
    && pass "realtime: the rewind to the snapshot of tick $S applied at tick $R, $ms ms after the request" \
    || fail "realtime: the rewind applied $ms ms after the request"
  late=$(sed -n 's/^first late input: tick \([0-9]*\)$/\1/p' "$dir/summary.txt")
  [ -n "$late" ] && echo "note: realtime: first late input at tick $late; rows compared below it"
  compare_rows realtime "$dir" "$work/sim_rt.csv" "$R" "$S" $(( ${late:-999999999} ))
  # missed deadlines: every federate's counter 2 s (300 ticks) either side of R
  missed() {
    q "$dir" "SELECT coalesce(sum(m), 0) FROM (SELECT max(missed_deadlines) - min(missed_deadlines) AS m
              FROM lcac_FederateStatus WHERE tick BETWEEN $1 AND $2 GROUP BY federate)"
  }
  before=$(missed $((R - 300)) "$R") after=$(missed "$R" $((R + 300)))
  total=$(sed -n 's/.*missed deadlines \([0-9]*\).*/\1/p' "$dir/summary.txt" | paste -sd+ | bc)
  [ "$after" -le "$before" ] \
    && pass "realtime: missed deadlines in the 2 s after the rewind $after, before it $before (the run: ${total:-?})" \
    || fail "realtime: missed deadlines in the 2 s after the rewind $after, before it $before"
else
  fail "realtime: no RESTORE of a snapshot in the recording"; tail -5 "$work/realtime.out"
fi
lib_finish
