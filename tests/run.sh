#!/usr/bin/env bash
# The README's second command: install what is missing, build warning-free
# with gcc and run the whole suite, then again with clang under
# AddressSanitizer and UndefinedBehaviorSanitizer.
#   bash tests/run.sh
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bash "$top/deploy/install-deps.sh" --tests
jobs=$(nproc)
# tests/dis: open-dis, the independent decoder the DIS encoder is checked against
npm ci --prefix "$top/tests/dis" --no-audit --no-fund --loglevel=error >/dev/null

echo "== gcc, -Wall -Wextra -Werror"
CC=gcc cmake -S "$top" -B "$top/build-gcc" -DLCAC_WERROR=ON >/dev/null
cmake --build "$top/build-gcc" -j"$jobs"
ctest --test-dir "$top/build-gcc" --output-on-failure -j"$jobs"

echo "== clang, -Wall -Wextra -Werror, AddressSanitizer + UndefinedBehaviorSanitizer"
CC=clang cmake -S "$top" -B "$top/build-asan" -DLCAC_WERROR=ON -DLCAC_SANITIZE=ON \
  -DCMAKE_BUILD_TYPE=Debug >/dev/null
cmake --build "$top/build-asan" -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$top/build-asan" --output-on-failure -j"$jobs"
