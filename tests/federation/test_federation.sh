#!/usr/bin/env bash
# federation_lockstep_beach: a lockstep federation run of beach gives the
# CSV of lcac-sim byte for byte, and so does a second run with the
# federates started in reverse order.
#     bash tests/federation/test_federation.sh LCAC_FEDERATION LCAC_SIM
set -uo pipefail

if [ $# -ne 2 ]; then
  echo "usage: bash tests/federation/test_federation.sh LCAC_FEDERATION LCAC_SIM" >&2
  exit 2
fi
fed=$1 sim=$2
. "$(dirname "$0")/lib.sh"

# Each run gets its own domain and exercise.
base=$(( 120 + $$ % 100 ))


timed sim "$sim" --scenario beach --out "$work/A.csv" --quiet \
  && pass "lcac-sim beach" || fail "lcac-sim beach: $(tail -3 "$work/sim.out")"
timed forward "$fed" --scenario beach --mode lockstep --out "$work/D1" --timeout 280 \
    --domain $base --exercise "fedtest-$$-1" \
  && pass "federation run (forward order)" \
  || { fail "federation run (forward order)"; tail -20 "$work/forward.out"; cat "$work/D1/summary.txt" 2>/dev/null; }
timed reverse "$fed" --scenario beach --mode lockstep --out "$work/D2" --timeout 280 --reverse \
    --domain $((base + 1)) --exercise "fedtest-$$-2" \
  && pass "federation run (reverse order)" \
  || { fail "federation run (reverse order)"; tail -20 "$work/reverse.out"; cat "$work/D2/summary.txt" 2>/dev/null; }

if cmp "$work/A.csv" "$work/D1/trajectory.csv"; then
  pass "the federation's CSV equals lcac-sim's byte for byte ($(wc -l < "$work/A.csv") lines)"
else
  fail "the federation's CSV differs from lcac-sim's"
fi
if cmp "$work/D1/trajectory.csv" "$work/D2/trajectory.csv"; then
  pass "the reverse-order run's CSV equals the forward run's"
else
  fail "the reverse-order run's CSV differs from the forward run's"
fi
# The recording read with the sqlite3 tool alone (federates/README.md, "The
# recording"): every array a column per element (pos_ned_ft_0 ..) holding
# numbers, not BLOBs (TerrainMedia's feature sequence is the one BLOB left),
# and the CSV's north, east and altitude at every tick are lcac_CraftState's
# pos_ned_ft_0, pos_ned_ft_1 and -pos_ned_ft_2, bit for bit (quote() prints a
# REAL with the digits that give it back; sqlite3's plain output has 15).
db=$work/D1/recording.sqlite
rec=$(dirname "$fed")/lcac-recorder
check_recording_sql() {
  local other typed same rows
  other=$(sqlite3 "$db" "SELECT m.name || '.' || p.name FROM sqlite_master m, pragma_table_info(m.name) p
                         WHERE m.type = 'table' AND p.type NOT IN ('INTEGER', 'REAL', 'TEXT')")
  [ "$other" = lcac_TerrainMedia.features ] \
    && pass "every column is INTEGER, REAL or TEXT but TerrainMedia's features" \
    || fail "columns neither INTEGER, REAL nor TEXT: $(echo $other)"
  typed=$(sqlite3 "$db" "
    SELECT count(*), sum(typeof(pos_ned_ft_0) || typeof(pos_ned_ft_2) || typeof(c_bn_8) = 'realrealreal')
      FROM lcac_CraftState;
    SELECT count(*), sum(typeof(alt_ft_14) || typeof(point_tick_14) = 'realinteger')
      FROM lcac_TerrainPoints")
  echo "$typed" | awk -F'|' '$1 > 0 && $1 == $2 { ok++ } END { exit ok != 2 }' \
    && pass "array elements are numbers (real, integer), not BLOBs" \
    || fail "array elements that are not numbers: $(echo $typed)"
  sqlite3 -separator , "$db" "
    SELECT tick, quote(pos_ned_ft_0), quote(pos_ned_ft_1), quote(pos_ned_ft_2) FROM lcac_CraftState
     WHERE rowid IN (SELECT max(rowid) FROM lcac_CraftState WHERE craft_id = 1 GROUP BY tick)" \
    > "$work/pos.csv"
  same=$(awk -F, 'NR == FNR { n[$1] = $2; e[$1] = $3; d[$1] = $4; next }
                  FNR > 1 && ($1 in n) && n[$1] + 0 == $3 + 0 && e[$1] + 0 == $4 + 0 && -d[$1] == $5 + 0 { k++ }
                  END { print k + 0 }' "$work/pos.csv" "$work/D1/trajectory.csv")
  rows=$(($(wc -l < "$work/D1/trajectory.csv") - 1))
  [ "$same" -eq "$rows" ] \
    && pass "lcac_CraftState's pos_ned_ft_0, _1, -_2 are the CSV's north, east, alt ($rows ticks)" \
    || fail "lcac_CraftState's pos_ned_ft_0, _1, -_2 are the CSV's north, east, alt at $same of $rows ticks"
}
# lcac-recorder --export rebuilds the CSV byte for byte; a zero the recording
# names in negative_zeros (a REAL column keeps no sign of zero) comes back as
# -0; and the export refuses a recording with no number where the CSV needs
# one, or whose negative_zeros names a column that holds no zero.
export_edited() { # SQL: --export of a copy of the recording the SQL changed
  sqlite3 "$db" ".backup '$work/edit.sqlite'" && sqlite3 "$work/edit.sqlite" "$1" \
    && "$rec" --export "$work/edit.sqlite" --csv "$work/edit.csv" --quiet > "$work/export.out" 2>&1
}
check_export() {
  "$rec" --export "$db" --csv "$work/export.csv" --quiet > "$work/export.out" 2>&1 \
    && cmp -s "$work/export.csv" "$work/D1/trajectory.csv" \
    && pass "lcac-recorder --export gives the run's CSV byte for byte" \
    || fail "lcac-recorder --export: $(tail -1 "$work/export.out")"
  local east edit want
  export_edited "UPDATE lcac_CraftState SET negative_zeros = 'pos_ned_ft_1' WHERE tick = 0"
  east=$(awk -F, 'NR == 2 { print $4 }' "$work/edit.csv")
  [ "$east" = -0 ] && cmp -s <(sed 2d "$work/edit.csv") <(sed 2d "$work/D1/trajectory.csv") \
    && pass "negative_zeros 'pos_ned_ft_1' at tick 0: east_ft -0 in the export, the rest unchanged" \
    || fail "negative_zeros 'pos_ned_ft_1' at tick 0: east_ft '$east' in the export"
  while IFS='|' read -r edit want; do
    if export_edited "$edit"; then
      fail "--export after '$edit' succeeded"
    else
      grep -qF "$want" "$work/export.out" && pass "--export refuses: ...$want" \
        || fail "--export after '$edit': '$(tail -1 "$work/export.out")', not '...$want'"
    fi
  done <<'END'
UPDATE lcac_CraftState SET negative_zeros = 'pos_ned_ft_0' WHERE tick = 5|lcac_CraftState at tick 5: its negative_zeros names 'pos_ned_ft_0', not a zero of it
UPDATE lcac_OverlandForces SET p_cushion_psf_2 = NULL WHERE tick = 10|lcac_OverlandForces at tick 10: its column p_cushion_psf_2 holds no number
END
}
if ! command -v sqlite3 > /dev/null; then
  fail "sqlite3 is not installed (deploy/install-deps.sh --tests)"
elif [ -s "$db" ] && [ -x "$rec" ]; then
  check_recording_sql
  check_export
else
  fail "no $db, or no $rec to read it with"
fi
for d in D1 D2; do
  for f in summary.txt recording.sqlite; do
    [ -s "$work/$d/$f" ] && pass "$d/$f" || fail "$d/$f missing"
  done
done
if [ $failed -ne 0 ]; then
  for r in scenario weight visual media propulsion overland motion recorder; do
    echo "--- D1/logs/$r.log (tail)"; tail -5 "$work/D1/logs/$r.log" 2>/dev/null
  done
fi
lib_finish
