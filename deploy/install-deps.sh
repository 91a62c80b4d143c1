#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs, skipping those already
# installed.  Debian packages only.
#   bash deploy/install-deps.sh            what building and running need
#   bash deploy/install-deps.sh --tests    and what the tests and benchmarks need
set -euo pipefail

# building and running: the compiler and CMake, the libraries the programs
# link, idlc (cyclonedds-tools), help2man for the man pages, gnuplot for the
# launcher's plots, cmocka because the build compiles the tests too
packages=(
  build-essential cmake pkg-config
  cyclonedds-dev cyclonedds-tools
  libsundials-dev libyaml-dev libgdal-dev libxml2-dev libsqlite3-dev libproj-dev
  libcmocka-dev help2man gnuplot-nox
)
if [ "${1:-}" = --tests ]; then
  packages+=(
    clang libclang-rt-14-dev libomp-dev   # the second build: clang, sanitizers (SUNDIALS asks OpenMP)
    sqlite3       # tests/federation: the recording read with the sqlite3 tool
    iproute2 bc   # tests/deploy: network namespaces and veth links (ip), timings (bc)
    openssl       # deploy/security/make-pki.sh
    time          # tests/bench/bench_fleet.sh: CPU and max RSS of each federate (/usr/bin/time)
    rt-tests      # tests/bench/bench_realtime.sh: the machine's wake-up floor (cyclictest)
    valgrind      # tests/federation/test_valgrind.sh: no uninitialised byte reaches DDS
    libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools g++   # tests/deploy/interop: Fast DDS
    nodejs        # tests/dis: open-dis, the independent DIS decoder (with npm, below)
  )
  # npm: Debian's package, unless the nodejs installed already brings its
  # own (NodeSource's does, and conflicts with Debian's)
  command -v npm >/dev/null 2>&1 || packages+=(npm)
elif [ $# -gt 0 ]; then
  echo "usage: bash deploy/install-deps.sh [--tests]" >&2
  exit 2
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  sudo_cmd=(sudo)
fi
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
