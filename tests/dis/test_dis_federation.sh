#!/usr/bin/env bash
# test_dis_federation.sh - the DIS gateway (lcac-dis) in lockstep
# federations, on loopback: open-dis (npm, an independent decoder) receives
# its PDUs and dis_check_run holds every one against lcac-sim's rows of the
# same scenario (position within 1 cm, orientation within 1e-5 rad,
# velocity within 1 mm/s; between PDUs the dead reckoning within the
# thresholds, no gap over the 5 s heartbeat), and the federation's CSV
# stays lcac-sim's byte for byte with the gateway beside it.  Two runs of
# `run` (accelerating over sand onto grass): by the thresholds, and with
# --dis-every-frame; then a real-time run (12 s, by the thresholds), its
# PDUs held against its own CSV, and a lockstep run of two craft
# (--craft-count 2): one entity per craft, each held against its craft's
# CSV; and liftoff, from resting on the hull onto the cushion: the
# appearance's on-cushion bit follows the run's forces in every PDU, and
# both values are sent.  Domain 141, UDP ports 30911 to 30915.
#
#   bash tests/dis/test_dis_federation.sh LCAC_FEDERATION LCAC_SIM DIS_CHECK_RUN
if [ $# -ne 3 ]; then
  echo "usage: bash tests/dis/test_dis_federation.sh LCAC_FEDERATION LCAC_SIM DIS_CHECK_RUN" >&2
  exit 2
fi
fed=$1 sim=$2 checker=$3
here=$(cd "$(dirname "$0")" && pwd)
. "$here/../federation/lib.sh"
command -v node >/dev/null || { echo "FAIL: node is missing (apt-get install nodejs npm)"; exit 1; }

# a bad destination is a clear error, before anything joins
dis=$(dirname "$fed")/lcac-dis
out=$("$dis" --dis nohostport 2>&1); rc=$?
check "lcac-dis --dis without a port: usage error (exit $rc) naming it" \
  bash -c '[ "$1" -eq 2 ] && [[ "$2" == *"HOST:PORT, got '"'"'nohostport'"'"'"* ]]' _ "$rc" "$out"
out=$("$dis" --dis 127.0.0.1:70000 2>&1); rc=$?
check "lcac-dis --dis with port 70000: usage error (exit $rc)" \
  bash -c '[ "$1" -eq 2 ] && [[ "$2" == *"1..65535"* ]]' _ "$rc" "$out"
out=$(timeout 30 "$dis" --dis no-such-host.invalid:3000 --scenario run --domain 141 \
  --exercise "dis-$$-bad" --timeout 5 2>&1); rc=$?
check "lcac-dis to an unknown host: exit $rc, the address named" \
  bash -c '[ "$1" -eq 1 ] && [[ "$2" == *"no-such-host.invalid:3000"* ]]' _ "$rc" "$out"

scenario=run
timed sim "$sim" --scenario $scenario --out "$work/sim.csv" --quiet || fail "lcac-sim $scenario"
rows=$(($(wc -l < "$work/sim.csv") - 1))

# dis_run LABEL PORT MODE [launcher options]: the federation with the
# gateway, the decoder listening the while (until SIGTERM, 300 s at most).
dis_run() {
  local label=$1 port=$2 mode=$3
  shift 3
  node "$here/open_dis_decode.js" "$port" 0 300000 > "$work/$label.jsonl" 2> "$work/$label.decoder" &
  local decoder=$!
  for _ in $(seq 100); do grep -q listening "$work/$label.decoder" && break; sleep 0.1; done
  timed "$label" timeout -k 5 300 "$fed" --scenario $scenario --mode "$mode" --domain 141 \
    --exercise "dis-$$-$label" --out "$work/$label" --timeout 240 \
    --dis "127.0.0.1:$port" "$@"
  local rc=$?
  sleep 1 # the last datagrams
  kill -TERM "$decoder" 2>/dev/null
  wait "$decoder"
  check "$label: the federation with the gateway completed (exit $rc)" test "$rc" -eq 0
  check "$label: the decoder stopped cleanly" grep -q "PDUs" "$work/$label.decoder"
  [ "$mode" = lockstep ] && [ -e "$work/$label/trajectory.csv" ] &&
    check "$label: the trajectory equals lcac-sim's byte for byte" \
      cmp -s "$work/sim.csv" "$work/$label/trajectory.csv"
  node "$here/pdus_to_rows.js" "$work/$label.jsonl" > "$work/$label.rows"
}

dis_run thresholds 30911 lockstep
"$checker" "$work/sim.csv" "$work/thresholds.rows" thresholds > "$work/thresholds.check" 2>&1
rc=$?
cat "$work/thresholds.check"
check "thresholds: every PDU matches its row and the dead reckoning holds between them" \
  test "$rc" -eq 0
pdus=$(wc -l < "$work/thresholds.rows")
check "thresholds: fewer PDUs ($pdus) than frames ($rows)" test "$pdus" -lt "$rows"
check "thresholds: the gateway logs what it sent" \
  grep -q "sent $pdus Entity State PDUs for $rows craft frames" "$work/thresholds/logs/dis.log"

dis_run every 30912 lockstep --dis-every-frame
"$checker" "$work/sim.csv" "$work/every.rows" every > "$work/every.check" 2>&1
rc=$?
cat "$work/every.check"
check "every frame: a PDU per row, each matching it" test "$rc" -eq 0

# Real time: the PDUs against the run's own rows (what motion published;
# late inputs make it differ from lcac-sim's).
dis_run realtime 30913 realtime --duration 12
"$checker" "$work/realtime/trajectory.csv" "$work/realtime.rows" thresholds \
  > "$work/realtime.check" 2>&1
rc=$?
cat "$work/realtime.check"
check "real time: every PDU matches the run's row of its tick, the dead reckoning holds" \
  test "$rc" -eq 0

# Two craft: an entity each (the craft id is the entity number), each
# entity's PDUs against its craft's CSV.
dis_run fleet 30914 lockstep --duration 10 --craft-count 2
ids=$(awk '{print $9}' "$work/fleet.rows" | sort -u | tr '\n' ' ')
check "two craft: entities 1 and 2 and no other (got: $ids)" test "$ids" = "1 2 "
for k in 1 2; do
  awk -v k=$k '$9 == k' "$work/fleet.rows" > "$work/fleet-$k.rows"
  "$checker" "$work/fleet/trajectory-craft-$k.csv" "$work/fleet-$k.rows" thresholds $k \
    > "$work/fleet-$k.check" 2>&1
  rc=$?
  cat "$work/fleet-$k.check"
  check "two craft: entity $k's PDUs match craft $k's rows" test "$rc" -eq 0
done

# Liftoff: hull-borne, then on the cushion; the bit changes, so a PDU goes
# out at the change whatever the thresholds.
scenario=liftoff
timed sim-liftoff "$sim" --scenario liftoff --out "$work/sim.csv" --quiet || fail "lcac-sim liftoff"
dis_run liftoff 30915 lockstep
"$checker" "$work/sim.csv" "$work/liftoff.rows" thresholds > "$work/liftoff.check" 2>&1
rc=$?
cat "$work/liftoff.check"
check "liftoff: every PDU's appearance and state match its row" test "$rc" -eq 0
kinds=$(awk '{print $34}' "$work/liftoff.rows" | sort -u | tr '\n' ' ')
check "liftoff: hull-borne and on-cushion PDUs both sent (appearance: $kinds)" \
  test "$kinds" = "0 1073741824 "

lib_finish
