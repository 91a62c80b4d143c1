#!/usr/bin/env bash
# deploy_manifest: lcac-deploy's checks of a manifest (federates/launch/
# deploy_manifest.c), each error with its file and line; the shipped
# manifests pass --check; --systemd-env writes the unit's environment files.
# No DDS: nothing is started.
#     bash tests/deploy/test_manifest.sh LCAC_DEPLOY DEPLOY_DIR
set -uo pipefail

if [ $# -ne 2 ]; then
  echo "usage: bash tests/deploy/test_manifest.sh LCAC_DEPLOY DEPLOY_DIR" >&2
  exit 2
fi
deploy=$1 deploy_dir=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/lcac-manifest-test.XXXXXX")
trap 'rm -rf "$work"' EXIT
passed=0 failed=0
pass() { echo "PASS: $1"; passed=$((passed + 1)); }
fail() { echo "FAIL: $1"; failed=$((failed + 1)); }

# A good manifest: line numbers below count from this text.
good() {
  cat <<'EOF'
exercise: test-manifest
domain: 43
mode: lockstep
scenario: hover
hosts:
  - name: a
    environment: [LCAC_IFACE=eth0]
    federates: [scenario, weight, visual, media]
  - name: b
    federates:
      - propulsion
      - overland
      - motion
      - role: recorder
        args: [--db, x.sqlite, --csv, x.csv]
...
EOF
}

# refused NAME EXPECTED: the manifest $work/NAME.yaml is refused (exit 3, a
# file that does not load: lcac/exit_codes.h)
# with a message containing EXPECTED (which names the file and line)
refused() {
  local name=$1 expected=$2 out rc
  out=$("$deploy" --manifest "$work/$name.yaml" --check 2>&1)
  rc=$?
  if [ $rc -eq 3 ] && [[ "$out" == *"$work/$name.yaml:$expected"* ]]; then
    pass "$name: refused: ${out#*] }"
  else
    fail "$name: exit $rc, expected 3 and '$name.yaml:$expected', got: $out"
  fi
}

# bad NAME SED EXPECTED: the good manifest edited by sed is refused so
bad() {
  good | sed "$2" > "$work/$1.yaml"
  refused "$1" "$3"
}

good > "$work/good.yaml"
out=$("$deploy" --manifest "$work/good.yaml" --check 2>&1) \
  && [[ "$out" == *"host b: propulsion overland motion recorder"* ]] \
  && [[ "$out" == *"lcac-recorder --domain 43 --exercise test-manifest --mode lockstep --scenario hover --name recorder --db x.sqlite --csv x.csv"* ]] \
  && pass "a good manifest passes --check, with its plan" || fail "good manifest: $out"

bad domain 's/^domain: 43/domain: 233/' "2: key 'domain': must be 0..232"
bad domain_text 's/^domain: 43/domain: four/' "2: key 'domain'"
bad no_exercise '/^exercise/d' "1: key 'exercise': missing required key"
bad exercise 's/^exercise: .*/exercise: "bad*name"/' "1: key 'exercise': the exercise is a DDS partition"
bad mode 's/^mode: lockstep/mode: fast/' "3: key 'mode': must be lockstep or realtime"
bad typo 's/^scenario:/senario:/' "4: key 'senario': unknown key (did you mean 'scenario'?)"
bad role 's/\[scenario, weight/[scenario, wieght/' "8: key 'hosts[0].federates[1]': unknown role 'wieght'"
bad role_map 's/- role: recorder/- role: recorderr/' "14: key 'hosts[1].federates[3].role': unknown role"
bad twice 's/- motion/- media/' "13: key 'hosts[1].federates[2]': a second federate named 'media'"
bad no_motion 's/- motion/- {role: media, name: media-2}/' "5: key 'hosts': no host runs the motion federate"
bad host_twice 's/name: b/name: a/' "9: key 'hosts[1].name': a second host named 'a'"
bad host_name 's/name: b/name: "b c"/' "9: key 'hosts[1].name': a host name is"
bad env 's/LCAC_IFACE=eth0/LCAC IFACE=eth0/' "7: key 'hosts[0].environment[0]': must read NAME=value"
bad uri 's|environment: .*|cyclonedds_uri: no-such-file.xml|' "7: key 'hosts[0].cyclonedds_uri': cannot read the configuration file"
bad peer 's/^hosts:/peers: [10.0.0.1, "10.0.0.2\/>"]\nhosts:/' "5: key 'peers': '10.0.0.2/>' is not an address"
bad timeout 's/^hosts:/timeout: -1\nhosts:/' "5: key 'timeout': seconds > 0"
bad args 's/        args: .*/        args: --db/' "15: key 'hosts[1].federates[3].args'"
bad empty_host 's/^    federates: \[scenario, weight, visual, media\]/    federates: []/' "8: key 'hosts[0].federates': a host runs at least one federate"
bad syntax 's/^  - name: b/  - name: b\n  oops/' "11: YAML syntax error: could not find expected ':' (while scanning a simple key at line 10)"
# the scenario and what it names load before any federate starts
bad scenario_file 's|^scenario: .*|scenario: /no/such/scenario.yaml|' " scenario /no/such/scenario.yaml: /no/such/scenario.yaml: cannot open"
printf 'format: lcac-manifest 2\n...\n' > "$work/format.yaml"
refused format "1: key 'format'"
good | sed '$d' > "$work/cut.yaml" # cut short: the end marker gone
refused cut "16: the file does not end with the YAML end marker"

out=$("$deploy" --manifest "$work/no-such.yaml" --check 2>&1)
[ $? -eq 3 ] && [[ "$out" == *"no-such.yaml"*"cannot open"* ]] \
  && pass "a missing manifest: ${out#*] }" || fail "missing manifest: $out"
out=$("$deploy" --manifest "$work/good.yaml" --host nowhere 2>&1)
[ $? -eq 2 ] && [[ "$out" == *"has no host 'nowhere'; its hosts: a b"* ]] \
  && pass "an unknown --host names the manifest's hosts" || fail "unknown host: $out"
"$deploy" --help | grep -q -- "--manifest FILE" && pass "--help" || fail "--help"
out=$("$deploy" --manifest "$work/good.yaml" --bogus 2>&1)
[ $? -eq 2 ] && [[ "$out" == *"unknown option '--bogus'"* ]] && pass "an unknown option" \
  || fail "unknown option: $out"
out=$("$deploy" --manifest "$work/good.yaml" --timeout 0 2>&1)
[ $? -eq 2 ] && [[ "$out" == *"--timeout: seconds > 0"* ]] && pass "a bad --timeout" \
  || fail "bad timeout: $out"

for m in "$deploy_dir"/manifests/*.yaml; do
  "$deploy" --manifest "$m" --check > "$work/check.out" 2>&1 \
    && pass "shipped $(basename "$m") passes --check" \
    || fail "shipped $(basename "$m"): $(cat "$work/check.out")"
done

# --systemd-env: one file per federate of the host, the values the unit reads
if "$deploy" --manifest "$deploy_dir/manifests/two-hosts-unicast.yaml" --host sim-b \
     --systemd-env "$work/env" > "$work/env.out" 2>&1; then
  f="$work/env/recorder.env"
  if [ "$(ls "$work/env" | tr '\n' ' ')" = "motion.env overland.env propulsion.env recorder.env " ] \
     && grep -qx "LCAC_DOMAIN='40'" "$f" && grep -qx "LCAC_EXERCISE='beach-two-hosts'" "$f" \
     && grep -qx "LCAC_MODE='lockstep'" "$f" && grep -qx "LCAC_SCENARIO='beach'" "$f" \
     && grep -qx "LCAC_IFACE='eth0'" "$f" \
     && grep -q "^LCAC_ARGS='--name recorder --timeout 60 --db beach-two-hosts.sqlite" "$f" \
     && grep -q "^CYCLONEDDS_URI='file://.*/cyclonedds/multihost-unicast.xml,<Discovery><Peers><Peer address=\"192.168.10.11\"/>" "$f"; then
    pass "--systemd-env writes ROLE.env with domain, exercise, mode, scenario, args, URI and peers"
  else
    fail "--systemd-env: $(ls "$work/env"; cat "$f")"
  fi
else
  fail "--systemd-env: $(cat "$work/env.out")"
fi

echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
