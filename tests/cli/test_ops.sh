#!/usr/bin/env bash
# cli_ops: the operations conventions every program shares, with no DDS
# (docs/operations.md): an unknown option in the one wording with exit 2,
# a bad numeric value refused with exit 2, every --help listing the exit
# statuses, a file that does not load exiting 3, and lcac-instructor's
# own --help.
#     bash tests/cli/test_ops.sh PROGRAM...   (the paths of the programs)
set -uo pipefail

if [ $# -lt 2 ]; then
  echo "usage: bash tests/cli/test_ops.sh PROGRAM..." >&2
  exit 2
fi
work=$(mktemp -d "${TMPDIR:-/tmp}/lcac-test-ops.XXXXXX")
trap 'rm -rf "$work"' EXIT
passed=0 failed=0
pass() { echo "PASS: $1"; passed=$((passed + 1)); }
fail() { echo "FAIL: $1"; failed=$((failed + 1)); }

declare -A path
for p in "$@"; do path[$(basename "$p")]=$p; done

# run NAME ARGS...: the program's exit status in rc, its stderr in $work/err
run() {
  local name=$1; shift
  rc=0
  timeout 30 "${path[$name]}" "$@" > "$work/out" 2> "$work/err" || rc=$?
}

# usage_refused LABEL WANT PROGRAM ARGS...: exit 2 and stderr one line,
# "PROGRAM: ... (see PROGRAM --help)", holding WANT
usage_refused() {
  local label=$1 want=$2 name=$3; shift 3
  run "$name" "$@"
  local line
  line=$(cat "$work/err")
  if [ "$rc" -eq 2 ] && [ "$(wc -l < "$work/err")" -eq 1 ] &&
     [[ "$line" == "$name: "*"$want"*" (see $name --help)" ]]; then
    pass "$name $label: exit 2, '$line'"
  else
    fail "$name $label: exit $rc, stderr '$line' (wanted exit 2 and '$name: ...$want... (see $name --help)')"
  fi
}

for name in "${!path[@]}"; do
  [ "$name" = lcac-csvdiff ] && continue # a test tool, not one of the programs
  usage_refused "--foo" "unknown option '--foo'" "$name" --foo
  run "$name" --help
  if [ "$rc" -eq 0 ] && grep -q "^Exit status: 0 done; 1 the run failed; 2 usage error" "$work/out"; then
    pass "$name --help lists the exit statuses"
  else
    fail "$name --help: exit $rc, no 'Exit status:' line"
  fi
done

# a value that is not a number, or out of range: the usage status
usage_refused "--wait abc" "--wait: seconds in [0, 3600], got 'abc'" lcac-instructor freeze --wait abc
usage_refused "--wait -1" "--wait: seconds in [0, 3600], got '-1'" lcac-instructor freeze --wait -1
usage_refused "--duration abc" "--duration: seconds in (0, 86400], got 'abc'" lcac-federation --duration abc
usage_refused "--duration 0" "--duration" lcac-sim --duration 0
usage_refused "--log-level loud" "--log-level: error|warning|info|debug, got 'loud'" \
  lcac-federation --log-level loud
for name in lcac-overland lcac-recorder lcac-host; do
  usage_refused "--duration 1e9" "the duration must be seconds in (0, 86400], got '1e9'" \
    "$name" --duration 1e9
  usage_refused "--log-level loud" "the level must be error|warning|info|debug, got 'loud'" \
    "$name" --log-level loud
  usage_refused "--timeout abc" "the timeout must be a number of seconds > 0, got 'abc'" \
    "$name" --timeout abc
done
usage_refused "--domain 999" "an integer 0..232, got '999'" lcac-federation --domain 999
usage_refused "--substeps x" "--substeps: an integer" lcac-overland --substeps x
usage_refused "--dis-site 0" "--dis-site" lcac-dis --dis-site 0
usage_refused "--dis-site 0" "--dis-site" lcac-entity --dis-site 0
usage_refused "--dis HOST:PORT" "lcac-entity sends no PDUs" lcac-entity --dis 127.0.0.1:3000
usage_refused "--stagger x" "--stagger: seconds in [0, 60], got 'x'" lcac-federation --stagger x
usage_refused "--timeout x" "--timeout: seconds > 0, got 'x'" lcac-deploy --manifest m --timeout x
usage_refused "no command" "give a command" lcac-instructor
usage_refused "a bad command" "unknown command 'pause'" lcac-instructor pause
usage_refused "save without a name" "save needs the save's name" lcac-instructor save
usage_refused "a frame federate's option" "unknown option '--craft-count'" \
  lcac-instructor freeze --craft-count 2
usage_refused "an unknown terrain" "no terrain 'moon'" lcac-terrain --out "$work/t.ltdb" \
  --types t.yaml --procedural moon

# lcac-instructor's own help: its commands, save and restore among them, and
# only the options it uses
run lcac-instructor --help
if grep -q "^usage: lcac-instructor freeze|run|reset|stop|save NAME|restore NAME" "$work/out" &&
   ! grep -qE -- "--(craft|craft-count|mode|scenario|save-dir|rt-priority|spin-us|cpus|cpu-latency-us|rejoin|duration)\b" "$work/out"; then
  pass "lcac-instructor --help: its commands with save and restore, none of the federates' options"
else
  fail "lcac-instructor --help: $(head -3 "$work/out")"
fi

# a file that cannot be read: exit 3, lcac-sim and a federate alike (the
# federate refuses it before it joins: no DDS here)
run lcac-sim --scenario "$work/none.yaml" --out "$work/x.csv"
[ "$rc" -eq 3 ] && grep -q "none.yaml" "$work/err" && pass "lcac-sim: a missing scenario file: exit 3" \
  || fail "lcac-sim: a missing scenario file: exit $rc: $(cat "$work/err")"
run lcac-motion --scenario "$work/none.yaml"
if [ "$rc" -eq 3 ] && grep -qE "^[0-9T:.-]+Z error \[motion motion\] .*none.yaml" "$work/err"; then
  pass "lcac-motion: a missing scenario file: exit 3, an error line"
else
  fail "lcac-motion: a missing scenario file: exit $rc: $(cat "$work/err")"
fi
printf 'name: broken\nduration_s: [\n' > "$work/broken.yaml"
run lcac-federation --scenario "$work/broken.yaml" --out "$work/fed"
[ "$rc" -eq 3 ] && pass "lcac-federation: a scenario that does not parse: exit 3" \
  || fail "lcac-federation: a scenario that does not parse: exit $rc: $(cat "$work/err")"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
