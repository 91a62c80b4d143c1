#!/usr/bin/env bash
# ctest cli_errors: every error a user of lcac-sim can make on the command
# line or in a file it reads.  Each must end the run with a non-zero status
# that is not a crash or a hang (not >= 124: timeout, signals), and a
# message on stderr that names what is wrong: the option or argument, or the
# file, and for an error inside a file its line and key, in the readers'
# form (core/config/yaml_doc.h):
#     FILE:LINE: key 'NAME': message
# Also --help: status 0 and the six built-in scenarios listed.
#     bash tests/cli/test_cli.sh LCAC_SIM
#
# The scenario files are written here, so their line numbers are known; the
# craft files are the built-in deploy/craft/lcac.yaml with one change, the
# expected line worked out from that file.  Every run is bounded by
# `timeout 60`.  The last line is "N passed, M failed".
set -uo pipefail

if [ $# -ne 1 ] || [ ! -x "$1" ]; then
  echo "usage: bash tests/cli/test_cli.sh LCAC_SIM" >&2
  exit 2
fi
sim=$(cd "$(dirname "$1")" && pwd)/$(basename "$1") # the test runs in a temp directory
deploy=$(cd "$(dirname "$0")/../../deploy" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 2
passed=0 failed=0

fail() {
  failed=$((failed + 1))
  echo "FAIL: $1"
  [ -s "$tmp/stderr" ] && sed 's/^/    stderr: /' "$tmp/stderr" | head -n 5
}

# A sanitizer's report (an ASan/UBSan build) exits 1, like a user error:
# look for it in every run's stderr.
sanitizer_report() {
  grep -Eq "Sanitizer|runtime error:" "$tmp/stderr"
}

# expect_error NAME TEXT... -- ARGS...: lcac-sim ARGS fails as a user error
# (status 1..123), with stderr holding each fixed string TEXT.
expect_error() {
  local name=$1 texts=() text rc=0
  shift
  while [ "$1" != "--" ]; do
    texts+=("$1")
    shift
  done
  shift
  timeout 60 "$sim" "$@" >"$tmp/stdout" 2>"$tmp/stderr" || rc=$?
  if [ "$rc" -eq 0 ]; then
    fail "$name: exit 0, expected an error"
    return
  fi
  if [ "$rc" -ge 124 ]; then
    fail "$name: exit $rc: a timeout or a crash, not a user error"
    return
  fi
  if [ ! -s "$tmp/stderr" ]; then
    fail "$name: exit $rc with nothing on stderr"
    return
  fi
  if sanitizer_report; then
    fail "$name: a sanitizer report"
    return
  fi
  for text in "${texts[@]}"; do
    if ! grep -Fq -- "$text" "$tmp/stderr"; then
      fail "$name: stderr lacks \"$text\""
      return
    fi
  done
  passed=$((passed + 1))
}

# expect_ok NAME -- ARGS...: lcac-sim ARGS succeeds (the control for the
# file cases: the unchanged file runs, so each error is the one change).
expect_ok() {
  local name=$1 rc=0
  shift 2
  timeout 60 "$sim" "$@" >"$tmp/stdout" 2>"$tmp/stderr" || rc=$?
  if [ "$rc" -ne 0 ] || sanitizer_report; then
    fail "$name: exit $rc, expected 0"
    return
  fi
  passed=$((passed + 1))
}

out=(--out "$tmp/out.csv")

# ---- --help ----------------------------------------------------------------

rc=0
timeout 60 "$sim" --help >"$tmp/help" 2>"$tmp/stderr" || rc=$?
if [ "$rc" -ne 0 ]; then
  fail "--help: exit $rc, expected 0"
else
  missing=""
  for name in hover liftoff bump ditch slope run beach valley; do
    grep -Eq "^  $name " "$tmp/help" || missing="$missing $name"
  done
  if [ -n "$missing" ]; then
    fail "--help does not list the built-in scenarios:$missing"
  else
    passed=$((passed + 1))
  fi
fi

# ---- the command line ----------------------------------------------------

expect_error "unknown option" "lcac-sim: unknown option '--bogus' (see lcac-sim --help)" -- --bogus "${out[@]}"
expect_error "unexpected argument" "unexpected argument 'extra'" -- "${out[@]}" extra
for d in abc -1 nan inf 0 5s 1e999 ""; do
  expect_error "--duration '$d'" "--duration: expected seconds in (0, 86400], got '$d'" \
    -- --duration "$d" "${out[@]}"
done
expect_error "option without its argument" "option '--scenario' needs a value" -- "${out[@]}" --scenario
expect_error "unknown --solver" "--solver: expected realtime, single, reference or coupled, got 'cvode'" \
  -- --solver cvode "${out[@]}"
for n in 0 -3 1001 2.5 x ""; do
  expect_error "--substeps '$n'" "--substeps: expected an integer 1 to 1000, got '$n'" \
    -- --substeps "$n" "${out[@]}"
done
expect_error "--substeps with the reference" "--substeps is for the real-time scheme" \
  -- --solver reference --substeps 5 "${out[@]}"
expect_error "--substeps with the single step" "--substeps is for the real-time scheme, not --solver single" \
  -- --solver single --substeps 5 "${out[@]}"
expect_error "unknown built-in scenario" "no built-in scenario 'nosuch'" \
  -- --scenario nosuch "${out[@]}"

# ---- files that cannot be read or written ----------------------------------

expect_error "nonexistent scenario file" "$tmp/none.yaml: cannot open" \
  -- --scenario "$tmp/none.yaml" "${out[@]}"
expect_error "scenario is a directory" "$tmp" -- --scenario "$tmp/" "${out[@]}"
expect_error "nonexistent --craft" "$tmp/none-craft.yaml: cannot open" \
  -- --craft "$tmp/none-craft.yaml" "${out[@]}"
expect_error "nonexistent --types" "$tmp/none-types.yaml: cannot open" \
  -- --types "$tmp/none-types.yaml" "${out[@]}"
expect_error "unwritable --out" "/nonexistent-dir/x.csv" \
  -- --scenario hover --duration 0.1 --out /nonexistent-dir/x.csv
mkdir "$tmp/outdir"
expect_error "--out is a directory" "$tmp/outdir" \
  -- --scenario hover --duration 0.1 --out "$tmp/outdir"

# ---- scenario files ------------------------------------------------------

# scenario FILE [LINE TEXT]...: the valid scenario below, with line LINE
# replaced by TEXT (TEXT "-" deletes the line); written to FILE.
scenario() {
  local file=$1
  shift
  local script=""
  while [ $# -ge 2 ]; do
    if [ "$2" = "-" ]; then
      script+="$1d;"
    else
      script+="$1c\\
$2
"
    fi
    shift 2
  done
  sed -e "$script" >"$file" <<'EOF'
name: cli
duration_s: 0.5
terrain:
  kind: flat
  type: concrete
features:
  - {north_ft: 100, east_ft: 0, radius_ft: 1.0, height_ft: 2.0}
  - {north_ft: 100, east_ft: 10, radius_ft: 2.0, height_ft: 1.0}
weight:
  gross_weight_lbf: 300000
start:
  mode: trim
controls:
  - {t_s: 0, lift_throttle: 1.0}
...
EOF
}

scenario ok.yaml
expect_ok "the valid scenario" -- --scenario "$tmp/ok.yaml" "${out[@]}"

scenario syntax.yaml 7 "  - {north_ft: 100, east_ft: 0, radius_ft: 1.0"
expect_error "YAML syntax error" "syntax.yaml:8: YAML syntax error" \
  -- --scenario "$tmp/syntax.yaml" "${out[@]}"

scenario empty.yaml 1 - 2 - 3 - 4 - 5 - 6 - 7 - 8 - 9 - 10 - 11 - 12 - 13 - 14 - 15 -
expect_error "empty scenario file" "empty.yaml:1: empty document" \
  -- --scenario "$tmp/empty.yaml" "${out[@]}"

scenario cut.yaml 15 -
expect_error "a file cut short (no end marker)" \
  "cut.yaml:15: the file does not end with the YAML end marker '...'" \
  -- --scenario "$tmp/cut.yaml" "${out[@]}"

scenario unknown.yaml 2 "colour: red"
expect_error "unknown key" "unknown.yaml:2: key 'colour': unknown key" \
  -- --scenario "$tmp/unknown.yaml" "${out[@]}"

scenario unknown-nested.yaml 5 "  colour: red"
expect_error "unknown nested key" "unknown-nested.yaml:5: key 'terrain.colour': unknown key" \
  -- --scenario "$tmp/unknown-nested.yaml" "${out[@]}"

# A missing key is reported at the line where its mapping starts.
scenario missing.yaml 2 -
expect_error "missing required key" "missing.yaml:1: key 'duration_s': missing required key" \
  -- --scenario "$tmp/missing.yaml" "${out[@]}"

scenario missing-nested.yaml 10 "  cg_shift_body_ft: [0, 0, 0]"
expect_error "missing nested key" \
  "missing-nested.yaml:10: key 'weight.gross_weight_lbf': missing required key" \
  -- --scenario "$tmp/missing-nested.yaml" "${out[@]}"

scenario nan.yaml 2 "duration_s: .nan"
expect_error "NaN value" "nan.yaml:2: key 'duration_s': not a finite number: '.nan'" \
  -- --scenario "$tmp/nan.yaml" "${out[@]}"

scenario nan-feature.yaml 8 "  - {north_ft: 100, east_ft: 10, radius_ft: nan, height_ft: 1.0}"
expect_error "NaN in a feature" "nan-feature.yaml:8: key 'features[1].radius_ft': not a finite number" \
  -- --scenario "$tmp/nan-feature.yaml" "${out[@]}"

scenario radius.yaml 8 "  - {north_ft: 100, east_ft: 50, radius_ft: 20, height_ft: 1.0}"
expect_error "feature radius 20" \
  "radius.yaml:8: key 'features[1].radius_ft': must be in (0, 20) ft, exclusive, got 20" \
  -- --scenario "$tmp/radius.yaml" "${out[@]}"

# 2.5 ft apart, radii 1 + 2 ft.
scenario overlap.yaml 8 "  - {north_ft: 100, east_ft: 2.5, radius_ft: 2.0, height_ft: 1.0}"
expect_error "overlapping features" \
  "overlap.yaml:8: key 'features[1]': cylinder 0 overlaps cylinder 0 of features[0] (line 7)" \
  -- --scenario "$tmp/overlap.yaml" "${out[@]}"

scenario overlap-count.yaml 7 \
  "  - {north_ft: 100, east_ft: -30, radius_ft: 1.0, height_ft: 2.0, count: 3, step_east_ft: 1.5}"
expect_error "overlapping cylinders of one feature" \
  "overlap-count.yaml:7: key 'features[0]': cylinder 1 overlaps cylinder 0 of the same feature" \
  -- --scenario "$tmp/overlap-count.yaml" "${out[@]}"

scenario type.yaml 5 "  type: lava"
expect_error "unknown terrain type" "type.yaml:5: key 'terrain.type': unknown terrain type 'lava'" \
  -- --scenario "$tmp/type.yaml" "${out[@]}"

# ---- craft and terrain-type files ----------------------------------------

craft=$deploy/craft/lcac.yaml
expect_ok "the built-in craft as a file" -- --craft "$craft" --duration 0.1 "${out[@]}"

# An unknown key after the last line.
cp "$craft" craft-unknown.yaml
sed -i '$i flux_capacitor: 3' craft-unknown.yaml # before the end marker
line=$(($(wc -l <craft-unknown.yaml) - 1))
expect_error "--craft unknown key" "craft-unknown.yaml:$line: key 'flux_capacitor': unknown key" \
  -- --craft "$tmp/craft-unknown.yaml" "${out[@]}"

# gamma removed: reported at the first key of the file.
grep -v '^gamma:' "$craft" >craft-missing.yaml
line=$(grep -n -m 1 '^[a-z]' craft-missing.yaml | cut -d: -f1)
expect_error "--craft missing key" "craft-missing.yaml:$line: key 'gamma': missing required key" \
  -- --craft "$tmp/craft-missing.yaml" "${out[@]}"

sed 's/^gamma:.*/gamma: 0.5/' "$craft" >craft-value.yaml
line=$(grep -n -m 1 '^gamma:' craft-value.yaml | cut -d: -f1)
expect_error "--craft bad value" "craft-value.yaml:$line: key 'gamma': must be" \
  -- --craft "$tmp/craft-value.yaml" "${out[@]}"

printf 'types:\n  - {name: concrete, friction_coef: 0.35, colour: grey}\n...\n' >types-unknown.yaml
expect_error "--types unknown key" "types-unknown.yaml:2: key 'types[0].colour': unknown key" \
  -- --types "$tmp/types-unknown.yaml" "${out[@]}"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
