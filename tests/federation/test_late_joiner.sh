#!/usr/bin/env bash
# federation_late_joiner: federates that start late get the static data
# through durability.  The federation runs
# hover with --stagger 1.5: each federate starts 1.5 s after the one
# before it, so weight and scenario have published WeightBalance and
# InitialConditions (static_data: transient local, keep last 1) seconds
# before the later federates create their readers.  Both start orders,
# as listed and --reverse, must complete and give lcac-sim's CSV byte for
# byte, and each federate's log must report every federate started
# before it as joined (their status, transient local too).
#     bash tests/federation/test_late_joiner.sh LCAC_FEDERATION LCAC_SIM
set -uo pipefail

if [ $# -ne 2 ]; then
  echo "usage: bash tests/federation/test_late_joiner.sh LCAC_FEDERATION LCAC_SIM" >&2
  exit 2
fi
fed=$1 sim=$2
. "$(dirname "$0")/lib.sh"

# Domain 231 is this test's own (the launcher's default range is 120..230);
# the two runs follow one another, each in an exercise of its own.
domain=231
stagger=1.5
order=(scenario weight visual media propulsion overland motion recorder)


# joined_in_order DIR ROLE...: each role's log names every role before it
# in the list as joined.
joined_in_order() {
  local dir=$1; shift
  local roles=("$@") i j missing
  for ((i = 1; i < ${#roles[@]}; i++)); do
    missing=""
    for ((j = 0; j < i; j++)); do
      grep -qF "'${roles[j]}' (${roles[j]}) joined" "$dir/logs/${roles[i]}.log" 2>/dev/null \
        || missing="$missing ${roles[j]}"
    done
    if [ -z "$missing" ]; then
      pass "$(basename "$dir"): ${roles[i]} (started $((i)) x ${stagger} s late) reports the $i before it joined"
    else
      fail "$(basename "$dir"): ${roles[i]}'s log does not report as joined:$missing"
    fi
  done
}

timed sim "$sim" --scenario hover --out "$work/A.csv" --quiet \
  && pass "lcac-sim hover" || fail "lcac-sim hover: $(tail -3 "$work/sim.out")"

reversed=()
for ((i = ${#order[@]} - 1; i >= 0; i--)); do reversed+=("${order[i]}"); done

run=0
for variant in forward reverse; do
  run=$((run + 1))
  dir="$work/$variant"
  extra=()
  roles=("${order[@]}")
  if [ $variant = reverse ]; then extra=(--reverse); roles=("${reversed[@]}"); fi
  if timed "$variant" "$fed" --scenario hover --mode lockstep --out "$dir" --timeout 60 \
       --stagger $stagger "${extra[@]}" --domain $domain --exercise "latejoin-$$-$run"; then
    pass "$variant: the staggered federation run completed"
  else
    fail "$variant: the staggered federation run failed"
    tail -5 "$work/$variant.out"
    sed -n '/^federates:/,$p' "$dir/summary.txt" 2>/dev/null
  fi
  if cmp -s "$work/A.csv" "$dir/trajectory.csv"; then
    pass "$variant: the CSV equals lcac-sim's byte for byte ($(wc -l < "$work/A.csv") lines)"
  else
    fail "$variant: the CSV differs from lcac-sim's ($(wc -l < "$dir/trajectory.csv" 2>/dev/null || echo no) lines)"
  fi
  joined_in_order "$dir" "${roles[@]}"
  if [ $failed -ne 0 ]; then
    for r in weight motion recorder; do
      echo "--- $variant/logs/$r.log (tail)"; tail -4 "$dir/logs/$r.log" 2>/dev/null
    done
  fi
done
lib_finish
