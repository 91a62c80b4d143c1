#!/usr/bin/env bash
# federation_plots: the plots lcac-federation leaves of a run.
#
# A short lockstep run up the beach (data/plots_beach.yaml: a track a few
# hundred ft north and under a foot east, the case a map at one scale both
# ways must still show) must leave in its folder:
#   - trajectory, heave_gap, speed_heading, forces, pressures and attitude
#     .png, each a PNG (its signature) of 500..4000 px a side and over 10 kB
#     (not an empty frame);
#   - plots.gp, in which every plot's title names the scenario, the mode
#     and the date (UTC, today);
#   - a map window (the first xrange, east, and yrange, north, of plots.gp)
#     holding the CSV's track with at least a craft length (80 ft) to spare
#     on every side, at one scale both ways (ft per px east = north, 1%),
#     with tics far enough apart that their labels cannot overlap (east
#     >= 100 px, north >= 50 px);
#   - plot-data/track.dat holding the CSV's track row for row, footprints
#     (at least two: the craft goes more than 120 ft), the log's 31
#     cylinders among the features, and a legend naming the sand and the
#     water the window shows.
# Domain 229, its own.
#     bash tests/federation/test_plots.sh LCAC_FEDERATION SCENARIO_YAML
set -uo pipefail
if [ $# -ne 2 ] || [ ! -x "$1" ]; then
  echo "usage: bash tests/federation/test_plots.sh LCAC_FEDERATION SCENARIO_YAML" >&2
  exit 2
fi
fed=$1 scenario=$2
. "$(dirname "$0")/lib.sh"
command -v gnuplot >/dev/null || { echo "FAIL: gnuplot is not installed (deploy/install-deps.sh)"; exit 1; }

dir=$work/run
day_before=$(date -u +%Y-%m-%d)
if timed run "$fed" --scenario "$scenario" --mode lockstep --out "$dir" --timeout 200 \
     --domain 229 --exercise "plots-$$"; then
  pass "the lockstep run completed"
else
  fail "the lockstep run failed"; tail -20 "$work/run.out"
fi
day_after=$(date -u +%Y-%m-%d)
gp=$dir/plots.gp csv=$dir/trajectory.csv

# png_size FILE: "WIDTH HEIGHT" from the PNG's IHDR chunk
png_size() {
  od -An -tu1 -j16 -N8 "$1" | awk '{ print $1*16777216 + $2*65536 + $3*256 + $4,
                                            $5*16777216 + $6*65536 + $7*256 + $8 }'
}
for name in trajectory heave_gap speed_heading forces pressures attitude; do
  png=$dir/$name.png
  if [ ! -s "$png" ]; then fail "$name.png: missing"; continue; fi
  check "$name.png: the PNG signature" \
    test "$(od -An -tx1 -N8 "$png" | tr -d ' \n')" = 89504e470d0a1a0a
  read -r w h < <(png_size "$png")
  check "$name.png: $w x $h px, 500..4000 a side" \
    test "$w" -ge 500 -a "$w" -le 4000 -a "$h" -ge 500 -a "$h" -le 4000
  bytes=$(stat -c %s "$png")
  check "$name.png: $bytes bytes, over 10 kB" test "$bytes" -gt 10240
done

# Every plot's title: the scenario, the mode, today's date in UTC.  The
# title is set between a plot's "set output" and the next one.
if awk -v a="$day_before" -v b="$day_after" '
     /^set output/ { if (out != "" && !ok) bad = bad " " out; out = $3; ok = 0 }
     /title/ && /scenario plots_beach, lockstep, [0-9-]+ [0-9:]+ UTC/ &&
       (index($0, a) || index($0, b)) { ok = 1 }
     END { if (out != "" && !ok) bad = bad " " out; if (bad != "") print "untitled:" bad;
           exit !(out != "" && bad == "") }' "$gp"; then
  pass "every plot is titled with the scenario, the mode and today's UTC date"
else
  fail "a plot without the run in its title"
fi
check "six plots in plots.gp" test "$(grep -c '^set output' "$gp")" -eq 6

# The map's window against the CSV's track.
read -r w0 w1 < <(grep -m1 '^set xrange' "$gp" | tr -d '[]' | awk -F'[ :]' '{ print $3, $4 }')
read -r s0 s1 < <(grep -m1 '^set yrange' "$gp" | tr -d '[]' | awk -F'[ :]' '{ print $3, $4 }')
read -r n_lo n_hi e_lo e_hi < <(awk -F, 'NR > 1 { if (n == 0 || $3 < a) a = $3; if (n == 0 || $3 > b) b = $3;
                                       if (n == 0 || $4 < c) c = $4; if (n == 0 || $4 > d) d = $4; n++ }
                                       END { print a, b, c, d }' "$csv")
echo "    window east $w0..$w1, north $s0..$s1 ft; track east $e_lo..$e_hi, north $n_lo..$n_hi ft"
check "the track is inside the window with a craft length to spare" \
  awk -v w0="$w0" -v w1="$w1" -v s0="$s0" -v s1="$s1" -v a="$n_lo" -v b="$n_hi" -v c="$e_lo" -v d="$e_hi" \
    'BEGIN { exit !(w0 <= c - 80 && w1 >= d + 80 && s0 <= a - 80 && s1 >= b + 80) }'
check "the track went far enough to be a long, thin one (over 150 ft north)" \
  awk -v a="$n_lo" -v b="$n_hi" 'BEGIN { exit !(b - a > 150) }'
read -r pw ph < <(grep -m1 '^# map:' "$gp" | sed 's/.*plot area \([0-9]*\) x \([0-9]*\) px.*/\1 \2/')
xt=$(grep -m1 '^set xtics' "$gp" | awk '{ print $3 }')
yt=$(grep -m1 '^set xtics' "$gp" | awk '{ print $8 }')
echo "    plot area $pw x $ph px, tics east $xt ft, north $yt ft"
check "one scale both ways (ft per px east = north, within 1%)" \
  awk -v e="$(echo "$w1 - $w0" | bc)" -v n="$(echo "$s1 - $s0" | bc)" -v pw="$pw" -v ph="$ph" \
    'BEGIN { r = (e / pw) / (n / ph); exit !(r > 0.99 && r < 1.01) }'
check "east tic labels at least 100 px apart" \
  awk -v t="$xt" -v e="$(echo "$w1 - $w0" | bc)" -v pw="$pw" 'BEGIN { exit !(t * pw / e >= 100) }'
check "north tic labels at least 50 px apart" \
  awk -v t="$yt" -v n="$(echo "$s1 - $s0" | bc)" -v ph="$ph" 'BEGIN { exit !(t * ph / n >= 50) }'
check "the plot area is at least 400 px on its narrow side ($pw x $ph)" \
  test "$pw" -ge 400 -a "$ph" -ge 400

# The plots' data.
data=$dir/plot-data
check "track.dat holds the CSV's track row for row" \
  awk 'NR == FNR { if (FNR > 1) { n[FNR - 1] = $3; e[FNR - 1] = $4; rows = FNR - 1 } next }
       /^#/ { next } { k++; if ((n[k] - $2)^2 + (e[k] - $3)^2 > 1e-6) bad = 1 }
       END { exit !(k == rows && rows > 0 && !bad) }' FS=, "$csv" FS=' ' "$data/track.dat"
fp=$(awk 'NF == 0 { blank++ } END { print blank / 2 }' "$data/footprints.dat")
check "at least two footprints ($fp)" test "${fp%.*}" -ge 2
check "the log's 31 cylinders among the features on the map" \
  test "$(wc -l < "$data/terrain-features.dat")" -ge 31
check "the legend names the sand" grep -q "title 'sand (friction" "$gp"
check "the legend names the water" grep -q "title 'water (friction" "$gp"
check "the map names the geodetic origin" grep -q 'geodetic origin (north 0, east 0' "$gp"
lib_finish
