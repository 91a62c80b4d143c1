#!/usr/bin/env bash
# federation_entity_view / deploy_interop_entity: a generic DDS reader of
# the entity view (lcac-federation --entity-view, lcac-entity).  The
# reader asks for its vendor's default QoS but reliable and transient
# local, nothing else (tests/federation/entity_reader.c with Cyclone,
# tests/deploy/interop/fastdds_entity_reader.cpp with Fast DDS 2.9), and is
# started after the run has begun: a real-time hover of 8 s, the reader
# once the run is past 15 %, so that it is a late joiner whatever the
# machine's speed, and the run goes on long enough for its frames.  It
# must match (no REQUESTED_INCOMPATIBLE_QOS), get the last sample of each
# craft at once (its first tick > 0) and then the frames, with one craft
# and with --craft-count 3 (three instances); every sample it took must
# agree with the run's trajectory CSV row of its tick (entity_check: the
# position back in the terrain's axes within 1 cm, on cushion as the
# row's forces say, the DIS gateway's identity).  The recording has the
# EntityState table.  Loopback only, bounded by timeout(1).
#     bash tests/federation/test_entity_view.sh LCAC_FEDERATION ENTITY_CHECK cyclone|fastdds READER DOMAIN
set -uo pipefail

if [ $# -ne 5 ]; then
  echo "usage: bash tests/federation/test_entity_view.sh LCAC_FEDERATION ENTITY_CHECK cyclone|fastdds READER DOMAIN" >&2
  exit 2
fi
fed=$1 check_rows=$2 kind=$3 reader=$4 domain0=$5
. "$(dirname "$0")/lib.sh"
fed_pid=
trap '[ -n "$fed_pid" ] && kill "$fed_pid" 2>/dev/null; rm -rf "$work"' EXIT
duration=8

# wait_progress FILE PCT: until the launcher's progress line says PCT % or
# more (at most 60 s); 0 when it did.
wait_progress() {
  local file=$1 pct=$2 i
  for i in $(seq 600); do
    if sed -n 's/.*lcac-federation\]* \([0-9]*\)% (tick.*/\1/p' "$file" 2>/dev/null |
        awk -v p="$pct" '$1 >= p { found = 1 } END { exit !found }'; then
      return 0
    fi
    kill -0 "$fed_pid" 2>/dev/null || return 1
    sleep 0.1
  done
  return 1
}

# read_run CASE CRAFT_COUNT DOMAIN
read_run() {
  local case=$1 n=$2 domain=$3 dir="$work/$1" exercise="entity-$$-$1" rc
  mkdir -p "$dir"
  timeout 120 "$fed" --scenario hover --mode realtime --duration $duration --entity-view \
    --craft-count "$n" --domain "$domain" --exercise "$exercise" --out "$dir/D" \
    > "$dir/fed.out" 2>&1 &
  fed_pid=$!
  if ! wait_progress "$dir/fed.out" 15; then
    fail "$case: the run never got to 15 %"; tail -20 "$dir/fed.out"
  fi
  if [ "$kind" = cyclone ]; then
    timeout 60 "$reader" "$domain" "$exercise" "$n" 60 40 "$dir/rows.csv" > "$dir/reader.out" 2>&1
  else
    timeout 60 "$reader" --domain "$domain" --exercise "$exercise" --craft-count "$n" \
      --min-samples 60 --timeout 40 --out "$dir/rows.csv" > "$dir/reader.out" 2>&1
  fi
  rc=$?
  cat "$dir/reader.out"
  [ $rc -eq 0 ] && pass "$case: the $kind reader (default QoS + reliable, transient local) matched, no incompatible QoS, 60 samples of each of $n craft" \
    || fail "$case: the $kind reader exit $rc"
  check "$case: the reader saw no requested incompatible QoS" \
    grep -q "requested incompatible QoS 0 " "$dir/reader.out"
  # a late joiner: each craft's first sample is the one kept for it, not tick 0
  check "$case: each craft's first sample is a kept one (tick > 0): a late joiner's" \
    awk -v n="$n" '/^craft [0-9]+: .* the first at tick/ { if ($NF > 0) late++ } END { exit late != n }' "$dir/reader.out"
  wait "$fed_pid"; rc=$?; fed_pid=
  [ $rc -eq 0 ] && pass "$case: lcac-federation --entity-view exit 0" \
    || { fail "$case: lcac-federation exit $rc"; tail -20 "$dir/fed.out"; tail -5 "$dir/D/logs/entity.log"; }
  check "$case: summary.txt: entity exit 0" grep -q "^  entity  *exit 0" "$dir/D/summary.txt"
  "$check_rows" "$dir/rows.csv" "$n" "$dir/D" > "$dir/check.out" 2>&1; rc=$?
  cat "$dir/check.out"
  [ $rc -eq 0 ] && pass "$case: every sample agrees with the run's CSV row of its tick ($(tail -1 "$dir/check.out"))" \
    || fail "$case: samples against the run's CSV"
  local recorded
  recorded=$(sqlite3 "$dir/D/recording.sqlite" "SELECT COUNT(DISTINCT craft_id) FROM lcac_EntityState" 2>&1)
  check "$case: the recording's lcac_EntityState table holds the $n craft ($recorded)" test "$recorded" = "$n"
}

read_run one 1 "$domain0"
read_run three 3 $((domain0 + 1))
lib_finish
