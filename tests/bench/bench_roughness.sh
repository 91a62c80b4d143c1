#!/usr/bin/env bash
# bench_roughness.sh - how much the terrain feedback shakes the cushion: for
# each of the scenarios slope, run, valley and beach, in the default mode
# (the visual's 15 points, weighted into 25) and with --visual all25 (all
# 25 measured directly), the RMS over the run of each cushion pressure's
# frame-to-frame second difference,
#   sqrt(mean over frames i >= 2 of (p[i] - 2 p[i-1] + p[i-2])^2)   (lb/ft^2),
# for p_fwd_psf, p_aft_port_psf and p_aft_stbd_psf.  Figures only.
#
#   bash tests/bench/bench_roughness.sh [LCAC_SIM]   (default $LCAC_BUILD/core/lcac-sim,
#                                                    LCAC_BUILD default build)
#   bash tests/bench/bench_roughness.sh --csv FILE COLUMN   one column of one CSV
set -euo pipefail

# rms_d2 FILE COLUMN: the figure above for one column of an lcac-sim CSV.
rms_d2() {
  awk -F, -v col="$2" '
    NR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i
              if (!c) { print "no column " col > "/dev/stderr"; exit 2 }
              next }
    { x = $c; if (NR >= 4) { d = x - 2 * x1 + x2; s += d * d; n++ } x2 = x1; x1 = x }
    END { if (n) printf "%.3g\n", sqrt(s / n); else print "-" }' "$1"
}

if [[ ${1:-} == --help ]]; then
  sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'
  exit 0
fi
if [[ ${1:-} == --csv ]]; then
  rms_d2 "$2" "$3"
  exit 0
fi
sim=${1:-${LCAC_BUILD:-build}/core/lcac-sim}
[[ -x $sim ]] || { echo "bench_roughness.sh: no lcac-sim at $sim" >&2; exit 2; }
work=$(mktemp -d /tmp/lcac-roughness.XXXXXX)
trap 'rm -rf "$work"' EXIT
printf '%-7s %-7s %14s %14s %14s\n' scenario visual p_fwd_psf p_aft_port_psf p_aft_stbd_psf
for sc in slope run valley beach; do
  for mode in 15 all25; do
    opt=()
    [[ $mode == all25 ]] && opt=(--visual all25)
    csv=$work/$sc-$mode.csv
    if ! timeout 600 "$sim" --scenario "$sc" --out "$csv" "${opt[@]}" >/dev/null 2>"$work/err"; then
      printf '%-7s %-7s %s\n' "$sc" "$mode" "lcac-sim failed: $(tail -n 1 "$work/err")"
      continue
    fi
    printf '%-7s %-7s' "$sc" "$mode"
    for col in p_fwd_psf p_aft_port_psf p_aft_stbd_psf; do
      printf ' %14s' "$(rms_d2 "$csv" "$col")"
    done
    printf '\n'
  done
done
