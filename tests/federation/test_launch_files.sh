#!/usr/bin/env bash
# ctest federation_launch_files: lcac-federation reads every file a run
# names before it starts a federate.  A garbage terrain database, a
# scenario with a YAML error and a truncated feature file each make it exit
# non-zero within seconds, naming the file and a line on stderr, with no
# federate started: the federate programs are stand-ins
# (LCAC_FEDERATES_DIR) that leave a mark when run, and no logs/ folder is
# made.  A control run with good files shows that the stand-ins do get run.
#     bash tests/federation/test_launch_files.sh LCAC_FEDERATION DEPLOY_DIR BEACH_LTDB
set -uo pipefail
if [ $# -ne 3 ] || [ ! -x "$1" ]; then
  echo "usage: bash tests/federation/test_launch_files.sh LCAC_FEDERATION DEPLOY_DIR BEACH_LTDB" >&2
  exit 2
fi
launcher=$1 deploy=$2 ltdb=$3
. "$(dirname "$0")/lib.sh"

# The stand-ins: each federate program only marks that it was started.
mkdir -p "$work/fake"
for role in scenario weight visual media propulsion overland motion recorder host; do
  printf '#!/bin/sh\ntouch "%s/started-%s"\n' "$work/fake" "$role" > "$work/fake/lcac-$role"
  chmod +x "$work/fake/lcac-$role"
done
export LCAC_FEDERATES_DIR=$work/fake

# A scenario folder: the beach scenario, its database and feature file.
fresh() {
  rm -rf "$work/run" "$work/fake"/started-*
  mkdir -p "$work/run"
  cp "$deploy/scenarios/beach.yaml" "$deploy/terrain/beach.features" "$ltdb" "$work/run/"
}

# refused NAME FILE: lcac-federation on the folder's beach.yaml fails fast,
# stderr naming FILE:LINE:, and nothing was started.
refused() {
  local name=$1 file=$2 rc=0 t0 t1
  t0=$(date +%s)
  timeout 20 "$launcher" --scenario "$work/run/beach.yaml" --out "$work/run/out" \
    > "$work/$name.stdout" 2> "$work/$name.stderr" || rc=$?
  t1=$(date +%s)
  check "$name: exit non-zero, not a timeout or crash (exit $rc)" \
    test "$rc" -ne 0 -a "$rc" -lt 124
  check "$name: within 5 s ($((t1 - t0)) s)" test $((t1 - t0)) -le 5
  check "$name: stderr names $file and a line" \
    grep -Eq "$file:[0-9]+: " "$work/$name.stderr"
  check "$name: no federate started" \
    test -z "$(ls "$work/fake" | grep started-)"
  check "$name: no logs folder" test ! -e "$work/run/out/logs"
  sed 's/^/    stderr: /' "$work/$name.stderr" | head -n 3
}

fresh
head -c 4000 /dev/urandom | base64 > "$work/run/beach.ltdb"
refused garbage_terrain "beach.ltdb"

fresh
# a flow sequence never closed, on line 11 of the scenario
sed -i 's/^duration_s: 60$/duration_s: [60/' "$work/run/beach.yaml"
refused yaml_error "beach.yaml"

fresh
# cut at the end of a whole line: only the end record tells it is short
head -n 8 "$deploy/terrain/beach.features" > "$work/run/beach.features"
refused truncated_features_at_a_line "beach.features"

fresh
# cut inside a line
head -c 300 "$deploy/terrain/beach.features" > "$work/run/beach.features"
refused truncated_features_in_a_line "beach.features"

# The control: with good files the stand-ins are started.
fresh
timeout 60 "$launcher" --scenario "$work/run/beach.yaml" --out "$work/run/out" --timeout 20 \
  > "$work/control.stdout" 2> "$work/control.stderr"
check "control: the federates are started with good files" \
  test -e "$work/fake/started-scenario" -a -e "$work/fake/started-recorder"

lib_finish
