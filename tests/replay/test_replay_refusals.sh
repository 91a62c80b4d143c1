#!/usr/bin/env bash
# test_replay_refusals.sh - what lcac-replay refuses before it joins
# anything, each with exit 3 and a message naming the file: a truncated copy
# of a recording, random bytes, an SQLite database with unrelated tables, a
# file that does not exist, and a recording of another object model (both
# hashes named); lcac-recorder --export refuses the truncated copy the same
# way (one reading layer, recorder/rec_read.h).  And its command line:
# --help, --version, a missing --recording and a bad --pace (exit 2).
# The recording: a lockstep hover of 1 s, domain 177.
#
#   bash tests/replay/test_replay_refusals.sh LCAC_FEDERATION LCAC_REPLAY LCAC_RECORDER
if [ $# -ne 3 ]; then
  echo "usage: bash tests/replay/test_replay_refusals.sh LCAC_FEDERATION LCAC_REPLAY" \
    "LCAC_RECORDER" >&2
  exit 2
fi
fed=$1 replay=$2 recorder=$3
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../federation/lib.sh"
command -v sqlite3 >/dev/null || { echo "FAIL: sqlite3 is missing"; exit 1; }

out=$("$replay" --help); rc=$?
check "--help: exit 0 (got $rc), the replay's options listed" \
  bash -c '[ "$1" -eq 0 ] && [[ "$2" == *"--recording FILE"* ]] && [[ "$2" == *"--pace P"* ]]' \
  _ "$rc" "$out"
out=$("$replay" --version); rc=$?
check "--version: exit 0 (got $rc), one line naming the program" \
  bash -c '[ "$1" -eq 0 ] && [[ "$2" == lcac-replay* ]]' _ "$rc" "$out"
out=$("$replay" --pace lockstep 2>&1); rc=$?
check "no --recording: usage error (exit $rc)" \
  bash -c '[ "$1" -eq 2 ] && [[ "$2" == *"--recording FILE is required"* ]]' _ "$rc" "$out"
out=$("$replay" --recording x.sqlite --pace slow 2>&1); rc=$?
check "--pace slow: usage error (exit $rc) naming it" \
  bash -c '[ "$1" -eq 2 ] && [[ "$2" == *"--pace"*"slow"* ]]' _ "$rc" "$out"

timed live timeout -k 5 120 "$fed" --scenario hover --duration 1 --mode lockstep --domain 177 \
  --exercise "refusals-$$" --out "$work/live" --timeout 30 \
  || fail "the lockstep run for a recording"
rec=$work/live/recording.sqlite
size=$(stat -c %s "$rec")
head -c $((size / 2)) "$rec" > "$work/truncated.sqlite"
head -c 65536 /dev/urandom > "$work/random.sqlite"
sqlite3 "$work/unrelated.sqlite" "CREATE TABLE orders (id INTEGER, item TEXT);
  INSERT INTO orders VALUES (1, 'skirt');"
cp "$rec" "$work/foreign.sqlite"
sqlite3 "$work/foreign.sqlite" "UPDATE lcac_FederateStatus SET fom_hash = 81985529216486895"
ours=$(sqlite3 "$rec" "SELECT printf('%016x', fom_hash) FROM lcac_FederateStatus LIMIT 1")

# refused NAME PATTERN...: exit 3 and a message naming the file and each pattern
refused() {
  local name=$1 file=$work/$1.sqlite
  shift
  local out rc
  out=$(timeout 30 "$replay" --recording "$file" --pace lockstep --domain 177 \
    --exercise "refusals-$$-$name" --timeout 5 2>&1); rc=$?
  echo "  $name: $out"
  [ "$rc" -eq 3 ] || return 1
  [[ "$out" == *"'$file'"* ]] || return 1
  local p
  for p in "$@"; do [[ "$out" == *"$p"* ]] || return 1; done
}
check "a truncated copy: refused" refused truncated "damaged or cut short"
check "random bytes: refused" refused random "not an SQLite database"
check "unrelated tables: refused" refused unrelated "no recording of lcac-recorder"
check "no such file: refused" refused missing "cannot open"
check "another object model: refused, naming both hashes" \
  refused foreign "0x0123456789abcdef" "0x$ours"
out=$("$recorder" --export "$work/truncated.sqlite" --csv "$work/t.csv" 2>&1); rc=$?
check "lcac-recorder --export of the truncated copy: exit 3 (got $rc), refused the same way" \
  bash -c '[ "$1" -eq 3 ] && [[ "$2" == *"damaged or cut short"* ]]' _ "$rc" "$out"
out=$("$recorder" --export "$rec" --csv "$work/export.csv" 2>&1); rc=$?
check "lcac-recorder --export of the whole recording: the run's CSV (exit $rc)" \
  cmp "$work/live/trajectory.csv" "$work/export.csv"

lib_finish
