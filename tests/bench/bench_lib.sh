# bench_lib.sh - helpers shared by bench_federation.sh and bench_realtime.sh.
# Sourced, not run.  Figures only: nothing here passes or fails a test.

# The percentiles of the numbers on stdin, one a line: prints "p50 p99 max n"
# (nearest rank: the value at rank ceil(p n) of the sorted list), or "- - - 0"
# when there is none, so a table still lines up.
bench_pct() {
  sort -g | awk '{ v[NR] = $1 }
    function rank(p,   r) { r = int(p * NR); if (r < p * NR) r++; if (r < 1) r = 1; return v[r] }
    END { if (NR == 0) { print "- - - 0"; exit }
          printf "%.6g %.6g %.6g %d\n", rank(0.50), rank(0.99), v[NR], NR }'
}

# The median of the numbers on stdin ("-" when there is none): the figure a
# benchmark quotes over its repeats.
bench_median() {
  sort -g | awk '$1 != "-" { v[++n] = $1 }
    END { if (n == 0) { print "-"; exit }
          if (n % 2) printf "%.6g\n", v[(n + 1) / 2]
          else printf "%.6g\n", (v[n / 2] + v[n / 2 + 1]) / 2 }'
}

# The 1-minute load average now: the machine is shared, so every figure is
# quoted with the load it was measured under.
bench_load() { cut -d' ' -f1 /proc/loadavg; }

# The CPU time the hypervisor kept from this virtual machine (steal,
# /proc/stat's 8th CPU column) as a percentage of all CPU time: a run on a
# host that is busy elsewhere is late by that, whatever this machine's load.
# bench_cpu_mark prints "STEAL TOTAL" (jiffies, all CPUs) now; bench_steal
# STEAL TOTAL prints the percentage since that mark.
bench_cpu_mark() {
  awk '$1 == "cpu" { t = 0; for (i = 2; i <= 9; i++) t += $i; print $9, t; exit }' /proc/stat
}
bench_steal() {
  bench_cpu_mark | awk -v s0="$1" -v t0="$2" '{ printf "%.1f\n", ($2 > t0) ? 100 * ($1 - s0) / ($2 - t0) : 0 }'
}

# bench_ddsperf DOMAIN SECONDS OUT [local]: Cyclone's own one-way latency on
# loopback (ddsperf halves each ping's round trip), 12-byte KS samples.  By
# default ping and pong are two processes, as the federates are when hosted
# as processes; "local" runs both in one process (-L: matching within the
# process), as the federates are when hosted as threads.  Prints "p50 p99"
# in microseconds: the medians of ddsperf's per-second p50 and p99 lines,
# leaving out the first second (discovery and warm-up).  Bounded by timeout.
bench_ddsperf() {
  local dom=$1 secs=$2 out=$3 mode=${4:-}
  if [ "$mode" = local ]; then
    timeout $((secs + 15)) ddsperf -L -D "$secs" -i "$dom" ping pong >"$out" 2>&1
  else
    timeout $((secs + 20)) ddsperf -D $((secs + 3)) -i "$dom" pong >"$out.pong" 2>&1 &
    local pong=$!
    sleep 1
    timeout $((secs + 15)) ddsperf -D "$secs" -i "$dom" ping >"$out" 2>&1
    kill "$pong" 2>/dev/null
    wait "$pong" 2>/dev/null
  fi
  # lines: "[pid] T  host:pid size 12 mean Xus min Xus 50% Xus 90% Xus 99% Xus max Xus cnt N"
  local lines
  lines=$(awk '/ 50% / { for (i = 1; i < NF; i++) { if ($i == "50%") p = $(i + 1); if ($i == "99%") q = $(i + 1) }
                         sub(/us$/, "", p); sub(/us$/, "", q); print p, q }' "$out" | tail -n +2)
  if [ -z "$lines" ]; then echo "- -"; return 1; fi
  echo "$(cut -d' ' -f1 <<<"$lines" | bench_median) $(cut -d' ' -f2 <<<"$lines" | bench_median)"
}

# bench_calibrate ROOT OUT: the machine's speed now, as the wall time in ms of
# one lcac-sim beach run (1,800 frames of the whole model in one thread, no
# DDS, its CSV to OUT): the same work every time, so a slower window of a
# shared virtual machine shows here as it shows in the federation's figures.
# Prints "-" when lcac-sim is not built.
bench_calibrate() {
  local sim=${LCAC_BUILD:-$1/build}/core/lcac-sim t0 t1
  [ -x "$sim" ] || { echo "-"; return; }
  t0=$(date +%s%N)
  timeout 60 "$sim" --scenario beach --out "$2" --quiet || { echo "-"; return; }
  t1=$(date +%s%N)
  echo $(( (t1 - t0) / 1000000 ))
}

# bench_find_fed ROOT: the launcher lcac-federation in $LCAC_BUILD,
# or in build/ of the repository ROOT.
bench_find_fed() {
  local root=$1 b=${LCAC_BUILD:-$1/build}
  if [ -x "$b/federates/lcac-federation" ]; then echo "$b/federates/lcac-federation"; return 0; fi
  echo "bench: no $b/federates/lcac-federation: build first (cmake -S . -B build && cmake --build build -j2) or set LCAC_BUILD" >&2
  return 1
}

# bench_cpu_of FILE: user+sys seconds from the children line of bash's
# `times` output ("0m1.234s 0m0.567s" on the second line).
bench_cpu_of() {
  sed -n 2p "$1" | awk '{ s = 0
    for (i = 1; i <= 2; i++) { split($i, a, "m"); sub(/s$/, "", a[2]); s += a[1] * 60 + a[2] }
    printf "%.3f\n", s }'
}
