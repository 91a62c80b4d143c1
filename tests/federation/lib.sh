# tests/federation/lib.sh - what the federation test scripts share: the
# loopback-only Cyclone configuration, a work folder removed on exit, the
# PASS/FAIL tally and a timer.  Source it after setting nothing; then call
# lib_finish at the end.
# (more participant indices than Cyclone's 9: nine participants and a console)
export CYCLONEDDS_URI=${CYCLONEDDS_URI:-'<General><Interfaces><NetworkInterface name="lo"/></Interfaces></General><Discovery><MaxAutoParticipantIndex>32</MaxAutoParticipantIndex></Discovery>'}
work=$(mktemp -d "${TMPDIR:-/tmp}/lcac-$(basename "$0" .sh).XXXXXX")
trap 'rm -rf "$work"' EXIT
passed=0 failed=0
pass() { echo "PASS: $1"; passed=$((passed + 1)); }
fail() { echo "FAIL: $1"; failed=$((failed + 1)); }
# check LABEL COMMAND...: PASS when the command succeeds, else FAIL
check() { local label=$1; shift; if "$@"; then pass "$label"; else fail "$label"; fi; }

timed() { # label, command...: runs it (output in $work/label.out), prints its wall time
  local label=$1; shift
  local t0 t1 rc
  t0=$(date +%s.%N)
  "$@" > "$work/$label.out" 2>&1; rc=$?
  t1=$(date +%s.%N)
  printf 'time %-10s %6.2f s (exit %d)\n' "$label" "$(echo "$t1 - $t0" | bc)" "$rc"
  return $rc
}

lib_finish() {
  echo "$passed passed, $failed failed"
  [ $failed -eq 0 ]
}
