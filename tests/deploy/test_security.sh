#!/usr/bin/env bash
# deploy_security: DDS Security for the federation (README.md, "Security").
#     bash tests/deploy/test_security.sh MAKE_PKI LCAC_FEDERATION LCAC_SIM ROGUE
#
# Makes the PKI (deploy/security/make-pki.sh) in a temp folder, and a second,
# "forged" one with its own CAs, then on loopback, each run in a domain of
# 20..39 and a partition sec-PID-... of its own:
#   1. timing: the hover scenario in lockstep, plain and secure (LCAC_URI_DIR:
#      an identity per federate); both CSVs equal lcac-sim's byte for byte,
#      and both wall times are printed (the cost of security);
#   2. attack on a secure run, rogue participants (rogue.c) started first:
#      with no credentials (a plain configuration) and with forged ones
#      (the other PKI's monitor and overland), each reading CraftState and
#      injecting OverlandForces; the monitor identity reading CraftState and
#      OverlandForces and trying to write OverlandForces and PilotControls.
#      The run's CSV still equals lcac-sim's; no rogue reads a sample or
#      matches a writer or reader; the monitor's writers are refused by
#      Cyclone (dds_create_writer: DDS_RETCODE_NOT_ALLOWED_BY_SECURITY, -13);
#      the monitor (valid credentials, the same rogue program) reads both
#      topics, matching exactly the one real writer of each;
#   3. controls: the same plain rogues on a plain run read CraftState and
#      their injected forces reach motion, which refuses them (the rogue
#      publishes no status: no owner of the topic, idl/README.md "Who may
#      write a topic"), yet their ownership strength takes the instance
#      from overland, so the run stalls: without security a foreign writer
#      cannot steer the craft but can still stop it; and with valid
#      credentials (the overland's) the rogue's injected forces do reach
#      the monitor.
# So (2) cannot pass by accident: the rogue program reads and injects when
# nothing but security is in its way.  Before all that (0): permissions
# edited after signing make Cyclone refuse the participant, and the
# launcher's LCAC_URI_DIR errors are named.
# The bash -c '...' checks take their paths as $1, $2 on purpose:
# shellcheck disable=SC2016
set -uo pipefail

if [ $# -ne 4 ]; then
  echo "usage: bash tests/deploy/test_security.sh MAKE_PKI LCAC_FEDERATION LCAC_SIM ROGUE" >&2
  exit 2
fi
make_pki=$1 fed=$2 sim=$3 rogue=$4
work=$(mktemp -d "${TMPDIR:-/tmp}/lcac-security-test.XXXXXX")
declare -A rogue_pid # NAME -> pid of each rogue started
cleanup() {
  local p
  for p in "${rogue_pid[@]}"; do kill -TERM "$p" 2>/dev/null; done
  wait 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
passed=0 failed=0
pass() { echo "PASS: $1"; passed=$((passed + 1)); }
fail() { echo "FAIL: $1"; failed=$((failed + 1)); }
check() { # NAME COMMAND...
  local name=$1; shift
  if "$@"; then pass "$name"; else fail "$name"; fi
}

# Plain loopback, with room for the rogues' participant indices (the PKI's
# configurations allow the same 30, make-pki.sh's default).
PLAIN_URI='<General><Interfaces><NetworkInterface name="lo"/></Interfaces></General><Discovery><MaxAutoParticipantIndex>29</MaxAutoParticipantIndex></Discovery>'
export CYCLONEDDS_URI=$PLAIN_URI
base=$((20 + ($$ % 2) * 10)) # domains base .. base+5, within 20..39
pki=$work/pki forged=$work/forged

seconds_since() { awk -v a="$1" -v b="$(date +%s.%N)" 'BEGIN { printf "%.3f\n", b - a }'; }

timed_run() { # LABEL DOMAIN FEDERATION_TIMEOUT [VAR=VALUE ...]: the hover run, its wall time in $work/LABEL.time
  local label=$1 domain=$2 timeout_s=$3; shift 3
  local t0 rc
  t0=$(date +%s.%N)
  env "$@" timeout $((timeout_s + 30)) "$fed" --scenario hover --mode lockstep --out "$work/$label" \
    --domain "$domain" --exercise "sec-$$-$label" --timeout "$timeout_s" > "$work/$label.out" 2>&1
  rc=$?
  seconds_since "$t0" > "$work/$label.time"
  printf 'time %-8s %6.2f s (exit %d)\n' "$label" "$(cat "$work/$label.time")" "$rc"
  if [ $rc -ne 0 ] && [ "${expect_failure:-0}" -ne 1 ]; then
    tail -n 5 "$work/$label.out"
    cat "$work/$label/summary.txt" 2>/dev/null
  fi
  return $rc
}

start_rogue() { # NAME URI DOMAIN EXERCISE ROGUE-ARGS...: in the background, output in $work/NAME.rogue
  local name=$1 uri=$2 domain=$3 exercise=$4; shift 4
  CYCLONEDDS_URI=$uri "$rogue" --domain "$domain" --exercise "$exercise" --duration 90 "$@" \
    > "$work/$name.rogue" 2> "$work/$name.rogue.err" &
  rogue_pid[$name]=$!
}

wait_ready() { # NAME...: each rogue printed ready or its result (bounded: 60 s in all)
  local n deadline=$((SECONDS + 60))
  for n in "$@"; do
    while ! grep -q -E '^(ready|result)' "$work/$n.rogue" 2>/dev/null; do
      [ $SECONDS -lt $deadline ] || { echo "rogue $n not ready in time"; return 1; }
      sleep 0.1
    done
  done
}

stop_rogues() { # NAME...: SIGTERM, then wait for their results (bounded)
  local n
  for n in "$@"; do kill -TERM "${rogue_pid[$n]}" 2>/dev/null; done
  for n in "$@"; do
    for _ in $(seq 100); do grep -q '^result' "$work/$n.rogue" && break; sleep 0.1; done
  done
}

field() { # NAME KEY: the value of KEY= in rogue NAME's result line
  sed -n "s/^result .*\\b$2=\\([^ ]*\\).*/\\1/p" "$work/$1.rogue"
}

rogue_says() { # NAME KEY OP VALUE: a result field compared by test(1) (OP: =, -gt, -ge ...)
  local v
  v=$(field "$1" "$2")
  [ -n "$v" ] || { echo "  ($1: no result; stderr: $(tail -n 2 "$work/$1.rogue.err" | tr '\n' ' '))"; return 1; }
  test "$v" "$3" "$4" \
    || { echo "  ($1: $2=$v, wanted $3 $4; $(grep '^result' "$work/$1.rogue"))"; return 1; }
}

# ---- the PKIs and the reference ------------------------------------------------
t0=$(date +%s.%N)
check "make-pki.sh makes the PKI" bash "$make_pki" --out "$pki"
printf 'time make-pki %6.2f s\n' "$(seconds_since "$t0")"
check "make-pki.sh makes a second, forged PKI (other CAs)" bash "$make_pki" --out "$forged"
for r in scenario weight visual media propulsion overland motion recorder launcher monitor; do
  if ! [ -s "$pki/$r.xml" ] || ! [ -s "$pki/$r/permissions.p7s" ] || ! [ -s "$pki/$r/cert.pem" ]; then
    fail "identity $r incomplete"
  fi
done
check "every permissions document verifies against the permissions CA" bash -c '
  for p in "$1"/*/permissions.p7s "$1"/governance.p7s; do
    openssl smime -verify -in "$p" -CAfile "$1/ca/permissions_ca.pem" -out /dev/null 2>/dev/null || exit 1
  done' _ "$pki"
check "the monitor's permissions publish nothing" bash -c '! grep -q "<publish>" "$1/monitor/permissions.xml"' _ "$pki"
check "lcac-sim hover" timeout 120 "$sim" --scenario hover --out "$work/sim.csv" --quiet

# ---- 0. credentials that fail, and the launcher's errors --------------------------
# The monitor edits its signed permissions to publish what it may only read:
# the signature no longer verifies and Cyclone creates no participant.
mkdir -p "$work/tampered"
sed 's/<subscribe>/<publish>/' "$pki/monitor/permissions.p7s" > "$work/tampered/permissions.p7s"
sed "s|file:$pki/monitor/permissions.p7s|file:$work/tampered/permissions.p7s|" "$pki/monitor.xml" \
  > "$work/tampered/monitor.xml"
start_rogue tampered "file://$work/tampered/monitor.xml" $((base + 5)) "sec-$$-tampered" \
  --mode write --topic forces --duration 5
wait "${rogue_pid[tampered]}"
check "tampered permissions: the participant is refused" rogue_says tampered refused_at = participant
check "tampered permissions: ... because the signature fails" \
  grep -q "signature failure" "$work/tampered.rogue.err"
check "lcac-federation names an LCAC_URI_DIR without the launcher's configuration" bash -c '
  LCAC_URI_DIR="$1/none" "$2" --scenario hover --out "$1/x" 2>&1 | grep -q "cannot read $1/none/launcher.xml"' \
  _ "$work" "$fed"
check "lcac-federation refuses LCAC_URI_DIR with --hosting threads (one identity per process)" \
  bash -c 'LCAC_URI_DIR="$1" "$2" --scenario hover --out "$3/x" --hosting threads 2>&1 \
    | grep -q "needs --hosting processes"' _ "$pki" "$fed" "$work"

# ---- 1. timing: plain and secure --------------------------------------------
check "plain federation run" timed_run plain $base 120
check "plain run's CSV equals lcac-sim's byte for byte" cmp "$work/sim.csv" "$work/plain/trajectory.csv"
check "secure federation run (an identity per federate)" timed_run secure $((base + 1)) 120 \
  LCAC_URI_DIR="$pki"
check "secure run's CSV equals lcac-sim's byte for byte ($(wc -l < "$work/sim.csv") lines)" \
  cmp "$work/sim.csv" "$work/secure/trajectory.csv"

# ---- 2. the attack on a secure run ----------------------------------------------
d=$((base + 2)) ex="sec-$$-attack"
start_rogue plain_read "$PLAIN_URI" $d $ex --mode read --topic state
start_rogue plain_write "$PLAIN_URI" $d $ex --mode write --topic forces
start_rogue forged_read "file://$forged/monitor.xml" $d $ex --mode read --topic state
start_rogue forged_write "file://$forged/overland.xml" $d $ex --mode write --topic forces
start_rogue monitor_state "file://$pki/monitor.xml" $d $ex --mode read --topic state
start_rogue monitor_forces "file://$pki/monitor.xml" $d $ex --mode read --topic forces
start_rogue monitor_wforces "file://$pki/monitor.xml" $d $ex --mode write --topic forces
start_rogue monitor_wcontrols "file://$pki/monitor.xml" $d $ex --mode write --topic controls
attackers=(plain_read plain_write forged_read forged_write monitor_state monitor_forces
           monitor_wforces monitor_wcontrols)
check "the rogues are up before the federation" wait_ready "${attackers[@]}"
check "secure run with the rogues" timed_run attack $d 120 LCAC_URI_DIR="$pki"
sleep 0.5 # the last samples in flight
stop_rogues "${attackers[@]}"
check "(a, b) the attacked run's CSV still equals lcac-sim's byte for byte" \
  cmp "$work/sim.csv" "$work/attack/trajectory.csv"
check "(b) no credentials: the participant exists (plain DDS)" rogue_says plain_read participant = ok
check "(b) no credentials: zero CraftState samples" rogue_says plain_read samples = 0
check "(b) no credentials: its reader matched no writer" rogue_says plain_read matched = 0
check "(b) no credentials: it did write OverlandForces" rogue_says plain_write written -gt 0
check "(b) no credentials: its OverlandForces matched no reader" rogue_says plain_write matched = 0
check "forged credentials: the participant exists (its own PKI)" rogue_says forged_read participant = ok
check "forged credentials: zero CraftState samples" rogue_says forged_read samples = 0
check "forged credentials: its reader matched no writer" rogue_says forged_read matched = 0
check "forged overland: it did write OverlandForces" rogue_says forged_write written -gt 0
check "forged overland: its OverlandForces matched no reader" rogue_says forged_write matched = 0
check "(c, d) monitor: reads CraftState ($(field monitor_state samples) samples)" \
  rogue_says monitor_state samples -gt 0
check "(c, d) monitor: its CraftState reader matched exactly motion's writer" \
  rogue_says monitor_state matched = 1
check "(c) monitor: reads OverlandForces ($(field monitor_forces samples) samples)" \
  rogue_says monitor_forces samples -gt 0
check "(b, c) monitor: its OverlandForces reader matched only overland's writer, no rogue's" \
  rogue_says monitor_forces matched = 1
for t in forces controls; do
  check "(c) monitor: its $t writer is refused at dds_create_writer" rogue_says monitor_w$t refused_at = writer
  check "(c) monitor: ... with DDS_RETCODE_NOT_ALLOWED_BY_SECURITY (-13)" rogue_says monitor_w$t code = -13
  check "(c) monitor: ... and nothing written" rogue_says monitor_w$t written = 0
done
check "the attacked run's federates refused no sample (none got through to be refused)" \
  bash -c '! grep -E "rejected [1-9]" "$1"' _ "$work/attack/summary.txt"

# ---- 3. controls: the rogues work when security is not in their way --------------
d=$((base + 3)) ex="sec-$$-plainattack"
start_rogue ctl_read "$PLAIN_URI" $d $ex --mode read --topic state
start_rogue ctl_write "$PLAIN_URI" $d $ex --mode write --topic forces
check "the control rogues are up" wait_ready ctl_read ctl_write
# The hijacked run stalls (the federates give up waiting): a short bound.
expect_failure=1 timed_run plainattack $d 8
stop_rogues ctl_read ctl_write
check "control: the plain rogue reads a plain run's CraftState ($(field ctl_read samples) samples)" \
  rogue_says ctl_read samples -gt 0
check "control: the plain rogue's OverlandForces match a plain run's readers" \
  rogue_says ctl_write matched -ge 1
check "control: ... which motion refuses, not its topic owner's" \
  grep -q "lcac_OverlandForces: sample refused: from a participant not admitted" \
  "$work/plainattack/logs/motion.log"
# (the rogue's strength takes OverlandForces before overland's first
# sample, so the stalled run records no frame at all: nothing to compare)

d=$((base + 4)) ex="sec-$$-valid"
start_rogue valid_reader "file://$pki/monitor.xml" $d $ex --mode read --topic forces --stop-after 50
check "control: the monitor reader is up" wait_ready valid_reader
start_rogue valid_writer "file://$pki/overland.xml" $d $ex --mode write --topic forces
check "control: the writer with the overland's credentials is up" wait_ready valid_writer
for _ in $(seq 600); do # bounded, 60 s: the handshake, the match and 50 samples
  grep -q '^result' "$work/valid_reader.rogue" && break
  sleep 0.1
done
stop_rogues valid_reader valid_writer
check "control: valid credentials: the injected forces match a reader" rogue_says valid_writer matched = 1
check "control: valid credentials: the injected forces arrive ($(field valid_reader samples) samples)" \
  rogue_says valid_reader samples -gt 0

# ---- the cost of security ---------------------------------------------------------
plain_s=$(cat "$work/plain.time" 2>/dev/null || echo 0)
secure_s=$(cat "$work/secure.time" 2>/dev/null || echo 0)
ratio=$(awk -v s="$secure_s" -v p="$plain_s" 'BEGIN { printf "%.2f", (p > 0 ? s / p : 0) }')
printf 'cost of security: hover lockstep, plain %.2f s, secure %.2f s (%.2f x), %s frames\n' \
  "$plain_s" "$secure_s" "$ratio" "$(($(wc -l < "$work/sim.csv") - 1))"
if [ $failed -ne 0 ]; then
  for r in motion overland recorder; do
    echo "--- attack/logs/$r.log (tail)"; tail -n 5 "$work/attack/logs/$r.log" 2>/dev/null
  done
fi
echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
