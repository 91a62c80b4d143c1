#!/usr/bin/env bash
# deploy_local: lcac-deploy on one host, loopback only
# (deploy/cyclonedds/loopback.xml, no root needed):
#   1. the whole federation as one host of a manifest: lockstep beach gives
#      lcac-sim's CSV byte for byte, and each federate's exit is reported;
#   2. SIGTERM to lcac-deploy during a real-time run is passed on to the
#      federates: lcac-deploy reports all eight exits, returns 1 within a
#      bound, and leaves no federate behind.
#     bash tests/deploy/test_deploy_local.sh LCAC_DEPLOY LCAC_SIM DEPLOY_DIR
set -uo pipefail

if [ $# -ne 3 ]; then
  echo "usage: bash tests/deploy/test_deploy_local.sh LCAC_DEPLOY LCAC_SIM DEPLOY_DIR" >&2
  exit 2
fi
deploy=$1 sim=$2 deploy_dir=$3
work=$(mktemp -d "${TMPDIR:-/tmp}/lcac-deploy-local-test.XXXXXX")
dpid=""
cleanup() {
  [ -n "$dpid" ] && kill -KILL "$dpid" 2> /dev/null
  [ -n "${KEEP:-}" ] || rm -rf "$work"; [ -n "${KEEP:-}" ] && echo "kept $work"
}
trap cleanup EXIT
passed=0 failed=0
pass() { echo "PASS: $1"; passed=$((passed + 1)); }
fail() { echo "FAIL: $1"; failed=$((failed + 1)); }

# manifest LABEL DOMAIN MODE: all eight on host "local", loopback only
manifest() {
  cat > "$work/$1.yaml" <<EOF
format: lcac-manifest 1
exercise: deploy-local-$$-$1
domain: $2
mode: $3
scenario: beach
hosts:
  - name: local
    cyclonedds_uri: $deploy_dir/cyclonedds/loopback.xml
    federates:
      - scenario
      - weight
      - visual
      - media
      - propulsion
      - overland
      - motion
      - role: recorder
        args: [--db, $work/$1/recording.sqlite, --csv, $work/$1/trajectory.csv]
...
EOF
  mkdir -p "$work/$1"
}

"$sim" --scenario beach --out "$work/sim.csv" --quiet && pass "lcac-sim beach" || fail "lcac-sim beach"

# 1. lockstep beach through lcac-deploy (domain 43)
manifest lockstep 43 lockstep
t0=$(date +%s.%N)
timeout -k 5 200 "$deploy" --manifest "$work/lockstep.yaml" --host local --timeout 180 \
  --logs "$work/lockstep/logs" > "$work/lockstep/deploy.out" 2>&1
rc=$?
printf 'time lockstep %6.2f s (exit %d)\n' "$(echo "$(date +%s.%N) - $t0" | bc)" $rc
[ $rc -eq 0 ] && pass "lcac-deploy: every federate exited 0" \
  || { fail "lcac-deploy exit $rc"; cat "$work/lockstep/deploy.out"; }
n=$(grep -c 'exit 0 after' "$work/lockstep/deploy.out")
[ "$n" -eq 8 ] && pass "each of the 8 exits reported" || fail "$n exits reported, not 8"
cmp "$work/sim.csv" "$work/lockstep/trajectory.csv" \
  && pass "the CSV equals lcac-sim's byte for byte" || fail "the CSV differs from lcac-sim's"
[ -s "$work/lockstep/logs/recorder.log" ] && pass "--logs: logs/recorder.log" || fail "no recorder log"

# 2. SIGTERM during a real-time run (beach: 60 s of frames; domain 44)
manifest realtime 44 realtime
"$deploy" --manifest "$work/realtime.yaml" --host local --timeout 120 \
  --logs "$work/realtime/logs" > "$work/realtime/deploy.out" 2>&1 &
dpid=$!
# wait (bounded) until the federation runs: the recorder has a tick
for _ in $(seq 100); do
  grep -q "started" "$work/realtime/deploy.out" 2> /dev/null && \
    grep -qi "tick\|running\|joined" "$work/realtime/logs/recorder.log" 2> /dev/null && break
  sleep 0.1
done
sleep 1
t0=$(date +%s.%N)
kill -TERM "$dpid"
rc=124
for _ in $(seq 200); do   # at most 20 s: KILL_GRACE_S is 5
  if ! kill -0 "$dpid" 2> /dev/null; then
    wait "$dpid"
    rc=$?
    break
  fi
  sleep 0.1
done
dt=$(echo "$(date +%s.%N) - $t0" | bc)
dpid_was=$dpid
dpid=""
printf 'time sigterm %6.2f s from SIGTERM to lcac-deploy exit %d\n' "$dt" $rc
grep -q "SIGTERM: passing it on" "$work/realtime/deploy.out" \
  && pass "SIGTERM is passed on to the federates" || fail "no SIGTERM forwarding reported"
[ $rc -eq 5 ] && pass "lcac-deploy exits 5 (interrupted: the run did not complete) in ${dt} s" \
  || fail "lcac-deploy: exit $rc (expected 5, interrupted) after ${dt} s"
n=$(grep -cE '\(pid [0-9]+\) (exit [0-9]+|killed by signal [0-9]+) after' "$work/realtime/deploy.out")
[ "$n" -eq 8 ] && pass "each of the 8 exits reported" || fail "$n exits reported, not 8"
left=0
for p in $(sed -n 's/.*(pid \([0-9]*\)).*/\1/p' "$work/realtime/deploy.out"); do
  kill -0 "$p" 2> /dev/null && left=$((left + 1))
done
[ $left -eq 0 ] && pass "no federate left running" || fail "$left federates still running"
[ $failed -eq 0 ] || { cat "$work/realtime/deploy.out"; echo "(lcac-deploy pid $dpid_was)"; }

echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
