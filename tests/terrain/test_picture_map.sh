#!/usr/bin/env bash
# terrain_picture_map: lcac-terrain --picture FILE.png writes the raster
# FILE.png as before and, beside it, the map FILE-map.png drawn by gnuplot:
#   - the raster keeps its size (8 px per 41 ft cell here) and FILE-map.png
#     is a PNG larger than it (the axes, the legend and the scales around);
#   - the map's script (kept by a gnuplot stand-in that copies it and runs
#     the real one) has a legend entry with the name and friction of every
#     terrain type of the beach, the height scale (cbrange over the
#     database's altitudes, the colour box's label), a scale bar in feet, a
#     north arrow, north and east feet on the axes, the window covering the
#     whole database, and the features' and collision volumes' circles;
#   - its intermediate files are removed once it is drawn;
#   - with no gnuplot on PATH: the raster alone, exit 0;
#   - with a gnuplot that fails: exit non-zero, the message naming gnuplot
#     and the data kept.
#     bash tests/terrain/test_picture_map.sh LCAC_TERRAIN DEPLOY_DIR
set -uo pipefail
if [ $# -ne 2 ] || [ ! -x "$1" ]; then
  echo "usage: bash tests/terrain/test_picture_map.sh LCAC_TERRAIN DEPLOY_DIR" >&2
  exit 2
fi
terrain=$1 deploy=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/lcac-picture-map.XXXXXX")
trap 'rm -rf "$work"' EXIT
passed=0 failed=0
pass() { echo "PASS: $1"; passed=$((passed + 1)); }
fail() { echo "FAIL: $1"; failed=$((failed + 1)); }
check() { local label=$1; shift; if "$@"; then pass "$label"; else fail "$label"; fi; }
real_gnuplot=$(command -v gnuplot) || { echo "FAIL: gnuplot is not installed"; exit 1; }

# The stand-ins: one that keeps the script, one that fails.
mkdir -p "$work/keep" "$work/broken" "$work/none"
# (PATH is the stand-in's folder alone: cp by its full name)
printf '#!/bin/sh\n"%s" "$1" "%s/map.gp"\nexec "%s" "$@"\n' "$(command -v cp)" "$work" "$real_gnuplot" \
  > "$work/keep/gnuplot"
printf '#!/bin/sh\nexit 3\n' > "$work/broken/gnuplot"
chmod +x "$work/keep/gnuplot" "$work/broken/gnuplot"

# beach DIR PATH: the procedural beach with its features, picture in DIR
beach() {
  mkdir -p "$work/$1"
  PATH=$2 "$terrain" --quiet --types "$deploy/terrain/types.yaml" --procedural beach \
    --features "$deploy/terrain/beach.features" --out "$work/$1/beach.ltdb" \
    --picture "$work/$1/beach.png" > "$work/$1.out" 2>&1
}
png_size() {
  od -An -tu1 -j16 -N8 "$1" | awk '{ print $1*16777216 + $2*65536 + $3*256 + $4,
                                            $5*16777216 + $6*65536 + $7*256 + $8 }'
}

check "with gnuplot: lcac-terrain succeeds" beach map "$work/keep"
read -r rw rh < <(png_size "$work/map/beach.png")
check "the raster keeps its size, 8 px per cell (200 x 328, got $rw x $rh)" \
  test "$rw" -eq 200 -a "$rh" -eq 328
check "beach-map.png: the PNG signature" \
  test "$(od -An -tx1 -N8 "$work/map/beach-map.png" 2>/dev/null | tr -d ' \n')" = 89504e470d0a1a0a
read -r mw mh < <(png_size "$work/map/beach-map.png")
check "beach-map.png larger than the raster ($mw x $mh)" test "$mw" -gt 600 -a "$mh" -gt 600
check "only the raster, the map and the database are left" \
  test "$(ls "$work/map" | tr '\n' ' ')" = "beach-map.png beach.ltdb beach.png "
gp=$work/map.gp
for type in concrete sand marsh grass water; do
  check "the legend names $type with its friction" grep -q "title '$type (friction 0\.[0-9][0-9])'" "$gp"
done
check "the height scale: cbrange over the beach's altitudes (-6.15 .. 15.75 ft)" \
  grep -q '^set cbrange \[-6\.15[0-9]*:15\.75[0-9]*\]' "$gp"
check "the height scale's label" grep -q "^set cblabel 'terrain altitude, ft" "$gp"
check "a scale bar in feet" grep -Eq "^set label 1 '[0-9]+ ft'" "$gp"
check "a north arrow" grep -q "^set label 2 'N'" "$gp"
check "north and east feet on the axes" \
  grep -q "^set xlabel 'east, ft'; set ylabel 'north, ft'" "$gp"
check "the window covers the database (east -512.5..512.5, north -246..1435 ft)" \
  awk '/^set xrange/ { gsub(/[][]/, ""); split($3, x, ":"); okx = x[1] <= -512.5 && x[2] >= 512.5 }
       /^set yrange/ { gsub(/[][]/, ""); split($3, y, ":"); oky = y[1] <= -246 && y[2] >= 1435 }
       END { exit !(okx && oky) }' "$gp"
check "the special features' circles" grep -q "with circles .* title 'special feature" "$gp"
check "the collision volumes' circles" grep -q "with circles .* title 'collision volume" "$gp"
check "the origin: no geodetic origin in a database, said so" grep -q 'no geodetic origin' "$gp"

check "without gnuplot: lcac-terrain succeeds" beach plain "$work/none"
check "without gnuplot: the raster alone" \
  test -s "$work/plain/beach.png" -a ! -e "$work/plain/beach-map.png"

if beach broken "$work/broken"; then
  fail "a failing gnuplot fails lcac-terrain"
else
  pass "a failing gnuplot fails lcac-terrain"
fi
check "its message names gnuplot and the data kept" \
  grep -q "gnuplot .*its data kept" "$work/broken.out"
echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
