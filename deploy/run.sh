#!/usr/bin/env bash
# The README's first command: installs what building and running need (and
# nothing the tests alone need), builds, and runs the beach exercise in
# lockstep through lcac-federation, every federate a process on this
# machine.  Leaves the run's files in out/beach/.
#   bash deploy/run.sh [lcac-federation options...]   (e.g. --scenario valley)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=$top/build
out=$top/out/beach
echo "== installing the Debian packages building and running need"
bash "$top/deploy/install-deps.sh"
echo "== configuring ($build)"
cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo
echo "== building"
cmake --build "$build" -j"$(nproc)"
echo "== running lcac-federation --scenario beach --mode lockstep $*"
"$build/federates/lcac-federation" --scenario beach --mode lockstep --out "$out" "$@"
echo "== the run's files"
for f in trajectory.csv recording.sqlite summary.txt; do
  printf '  %-18s %s\n' "$f" "$out/$f"
done
for f in "$out"/*.png; do
  [ -e "$f" ] && printf '  %-18s %s\n' "$(basename "$f")" "$f"
done
echo "  logs               $out/logs/"
