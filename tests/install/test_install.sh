#!/usr/bin/env bash
# install_relocatable: what `cmake --install` and the .deb lay out, and that
# an installed tree runs with no path of the build machine:
#  - the prefix holds every program, lcac::core and lcac::config with their
#    headers, the CMake package, the pkg-config file, share/lcac (IDL, QoS,
#    Cyclone configurations, craft, terrain, scenarios, manifests, systemd
#    units), a man page per program, the README and the LICENSE;
#  - no installed text file names the source or the build tree;
#  - CPack's .deb holds the same tree under /usr, with Debian dependencies;
#  - with the source and the build trees hidden (a private mount namespace,
#    empty folders mounted over both), a tree installed and then moved to
#    another prefix, and the .deb unpacked anywhere, each run
#    `lcac-federation --scenario hover` with no environment set, and its
#    CSV equals the build tree's lcac-sim's byte for byte;
#  - a project outside the tree builds against the moved tree with
#    find_package(lcac) and with pkg-config, and its program runs.
#     bash test_install.sh BUILD_DIR SOURCE_DIR C_COMPILER [LINK_FLAGS]
set -uo pipefail
if [ $# -lt 3 ]; then
  echo "usage: bash test_install.sh BUILD_DIR SOURCE_DIR C_COMPILER [LINK_FLAGS]" >&2
  exit 2
fi
build=$(cd "$1" && pwd) src=$(cd "$2" && pwd) cc=$3 link_flags=${4:-}
. "$src/tests/federation/lib.sh"
unset CYCLONEDDS_URI   # the installed programs run as the README shows: no environment
cd "$work" || exit 1
programs="lcac-sim lcac-terrain lcac-federation lcac-host lcac-deploy lcac-instructor
  lcac-scenario lcac-weight lcac-visual lcac-media lcac-propulsion lcac-overland lcac-motion
  lcac-recorder lcac-dis lcac-entity lcac-replay"
data="idl/lcac.idl qos/lcac_qos.xml cyclonedds/loopback.xml craft/lcac.yaml terrain/types.yaml
  terrain/beach.ltdb terrain/valley.ltdb terrain/beach.png scenarios/hover.yaml
  manifests/one-host.yaml systemd/lcac-federate@.service systemd/lcac-exercise.target
  security/make-pki.sh"

# the files every prefix must hold: PREFIX
layout_complete() {
  local p=$1 missing=() f
  for f in $programs; do [ -x "$p/bin/$f" ] || missing+=("bin/$f"); done
  for f in $programs; do [ -s "$p/share/man/man1/$f.1" ] || missing+=("share/man/man1/$f.1"); done
  for f in $data; do [ -s "$p/share/lcac/$f" ] || missing+=("share/lcac/$f"); done
  for f in lib/liblcac_core.a lib/liblcac_config.a include/lcac/cushion.h include/lcac/config.h \
           lib/cmake/lcac/lcacConfig.cmake lib/cmake/lcac/lcacConfigVersion.cmake \
           lib/cmake/lcac/lcacTargets.cmake lib/pkgconfig/lcac.pc share/doc/lcac/LICENSE \
           share/doc/lcac/README.md; do
    [ -s "$p/$f" ] || missing+=("$f")
  done
  [ ${#missing[@]} -eq 0 ] || { echo "missing under $p: ${missing[*]}"; return 1; }
}

cmake --install "$build" --prefix "$work/first" > install.out 2>&1 \
  && pass "cmake --install" || { fail "cmake --install"; tail -5 install.out; }
grep -q "^ExecStart=$work/first/bin/lcac-%i " "$work/first/share/lcac/systemd/lcac-federate@.service" \
  && pass "the installed systemd unit runs the installed programs ($work/first/bin)" \
  || fail "the installed unit's ExecStart: $(grep ExecStart "$work/first/share/lcac/systemd/lcac-federate@.service")"
mv "$work/first" "$work/moved"
check "the moved prefix holds every program, library, header, package file, datum and man page" \
  layout_complete "$work/moved"
named=$(grep -rIl -e "$src" -e "$build" "$work/moved")
[ -z "$named" ] && pass "no installed text file names the source or the build tree" \
  || fail "installed files naming the build machine's trees: $named"
bad_version=""
for f in $programs; do
  "$work/moved/bin/$f" --version | grep -Eq "^$f [0-9]+\.[0-9]+\.[0-9]+ \(git [0-9a-z-]+\)$" \
    || bad_version+=" $f"
done
[ -z "$bad_version" ] && pass "every program answers --version with the version and the revision" \
  || fail "--version wrong for:$bad_version"

# The .deb, unpacked without installing it.
cpack --config "$build/CPackConfig.cmake" -B "$work/pkg" > cpack.out 2>&1 \
  && pass "cpack made a package" || { fail "cpack"; tail -5 cpack.out; }
deb=$(ls "$work"/pkg/lcac_*.deb 2>/dev/null | head -1)
if [ -n "$deb" ]; then
  [ "$(dpkg-deb -f "$deb" Package)" = lcac ] && dpkg-deb -f "$deb" Depends | grep -q libddsc \
    && pass "the .deb is package lcac $(dpkg-deb -f "$deb" Version), depending on $(dpkg-deb -f "$deb" Depends | tr ',' '\n' | wc -l) Debian packages" \
    || fail "the .deb's control: $(dpkg-deb -f "$deb" Package Version Depends)"
  dpkg-deb -x "$deb" "$work/deb"
  check "the .deb holds the same tree under /usr" layout_complete "$work/deb/usr"
  grep -q "^ExecStart=/usr/bin/lcac-%i " "$work/deb/usr/share/lcac/systemd/lcac-federate@.service" \
    && pass "the .deb's systemd unit runs /usr/bin's programs" || fail "the .deb's unit"
else
  fail "no .deb in $work/pkg"
fi

"$build/core/lcac-sim" --scenario hover --out "$work/reference.csv" --quiet \
  || fail "lcac-sim hover in the build tree"
cp -r "$src/tests/install/consumer" "$work/consumer"

# What runs with the source and the build trees hidden.  Each check prints
# PASS or FAIL; the tally is read back from its output.
hidden_checks() {
  set -u
  cd "$work" || exit 1
  mount --make-rprivate / && mount -t tmpfs none "$src" || { echo "FAIL: hiding $src"; return; }
  case "$build" in "$src"/*) ;; *) mount -t tmpfs none "$build" ;; esac
  ip link set lo up
  [ ! -e "$build/CMakeCache.txt" ] && [ ! -e "$src/CMakeLists.txt" ] \
    && echo "PASS: the source and the build trees are hidden" || echo "FAIL: the trees are visible"
  for p in moved deb/usr; do
    if timeout -k 5 240 "$work/$p/bin/lcac-federation" --scenario hover --out "$work/run-${p%%/*}" \
         --domain 223 --exercise "install-${p%%/*}" > "$work/run-${p%%/*}.out" 2>&1 \
       && cmp -s "$work/reference.csv" "$work/run-${p%%/*}/trajectory.csv"; then
      echo "PASS: $p: lcac-federation --scenario hover equals lcac-sim's CSV ($(wc -l < reference.csv) lines)"
    else
      echo "FAIL: $p: lcac-federation --scenario hover"; tail -5 "$work/run-${p%%/*}.out"
    fi
  done
  if CC=$cc cmake -S consumer -B consumer-build -DCMAKE_PREFIX_PATH="$work/moved" \
       -DCMAKE_EXE_LINKER_FLAGS="$link_flags" > consumer.out 2>&1 \
     && cmake --build consumer-build >> consumer.out 2>&1 \
     && consumer-build/hover_check > consumer-run.out 2>&1 \
     && grep -q "^hover at 300000 lb" consumer-run.out; then
    echo "PASS: find_package(lcac): $(cat consumer-run.out)"
  else
    echo "FAIL: find_package(lcac)"; tail -n 8 consumer.out consumer-run.out
  fi
  export PKG_CONFIG_PATH=$work/moved/lib/pkgconfig
  # shellcheck disable=SC2046  # pkg-config's flags are words
  if $cc -o pc_check consumer/hover_check.c $(pkg-config --cflags --libs lcac) $link_flags \
       > pc.out 2>&1 && ./pc_check "$(pkg-config --variable=datadir lcac)" > pc-run.out 2>&1 \
     && grep -q "^hover at 300000 lb" pc-run.out; then
    echo "PASS: pkg-config lcac: $(cat pc-run.out)"
  else
    echo "FAIL: pkg-config lcac"; tail -n 8 pc.out pc-run.out
  fi
}
export -f hidden_checks
export work src build cc link_flags
unshare -m -n bash -c hidden_checks > hidden.out 2>&1
cat hidden.out
passed=$((passed + $(grep -c '^PASS' hidden.out)))
failed=$((failed + $(grep -c '^FAIL' hidden.out)))
[ "$(grep -c '^PASS' hidden.out)" -ge 5 ] || fail "the hidden checks did not all run"
lib_finish
