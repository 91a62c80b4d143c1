#!/usr/bin/env bash
# make-pki.sh - the federation's DDS Security material (README.md, "Security"),
# for Cyclone DDS's built-in plugins (authentication PKI-DH, access control
# Permissions, cryptography AES-GCM-GMAC).
#
#   bash deploy/security/make-pki.sh --out DIR [--interface NAME] [--domains MIN-MAX]
#                                   [--days N] [--participants N] [--force]
#
# Makes in DIR:
#   ca/identity_ca.{pem,key}       the test identity CA: signs every federate's certificate
#   ca/permissions_ca.{pem,key}    the test permissions CA: signs governance and permissions
#   governance.xml, governance.p7s the domain rule (S/MIME-signed by the permissions CA)
#   ROLE/cert.pem, ROLE/key.pem    the identity of ROLE (EC P-256, signed by the identity CA)
#   ROLE/permissions.xml, .p7s     what ROLE may publish and subscribe (signed)
#   ROLE.xml                       ROLE's Cyclone configuration: the <Security> section with
#                                  file: URIs to the above, the network interface and
#                                  the participant indices (below); select it with
#                                  CYCLONEDDS_URI=file://DIR/ROLE.xml
# for ROLE in the eight federates (scenario weight visual media propulsion
# overland motion recorder), the launcher (lcac-federation's own
# participant, which reads the statuses) and "monitor", an identity that may
# subscribe to every topic and publish none.  `lcac-federation` started with
# LCAC_URI_DIR=DIR gives each federate its own ROLE.xml.
#
# Why two CAs: the DDS Security model keeps "who you are" (identity) apart
# from "what you may do" (permissions); one machine's test PKI still shows
# the split, so replacing either CA later is a local change.
#
# The governance (one domain rule for domains MIN..MAX, default 0..230:
# Cyclone 0.10 refuses ids above 230 in a governance, "Can not parse
# governance file"): unauthenticated participants refused, join access
# control on, discovery and liveliness ENCRYPTed, and for every topic read
# and write access control on, discovery and liveliness protection on,
# payload ENCRYPTed and submessages SIGNed (metadata protection).  Whole
# RTPS messages are not protected (rtps_protection_kind NONE): the
# submessage and payload protection already cover every topic, and RTPS
# protection would only add a second MAC per message.
#
# The permissions: one grant per identity, subject the identity's
# certificate subject, valid from an hour ago for --days, one allow rule
# for the domains with the exact topics of the role in partition "*" (any
# exercise), default DENY.  The table is federates/README.md's and
# idl/README.md's: each federate publishes what it writes and subscribes
# to what it reads; every federate (not the monitor) also publishes its
# FederateStatus and reads the statuses and FederationControl (the
# runtime's join, federates/runtime/fed.c).
#
# Participant indices: on an interface without multicast (lo) Cyclone
# discovers by unicast to one port per participant index on the host, and
# gives each process an index up to Discovery/MaxAutoParticipantIndex,
# default 9: nine processes of a domain fit on one host, exactly the eight
# federates and the launcher, and a tenth (a monitor; or a federate, when
# a monitor came first) is refused ("Failed to find a free participant
# index", measured with 12 rogues on the default).  Every ROLE.xml allows
# --participants (default 30) processes per host; all of a federation's
# configurations must agree on it.
#
# Signing: `openssl smime -sign -text` in the default (S/MIME) output;
# Cyclone 0.10 refuses -outform PEM ("no content type").  Needs openssl.
set -euo pipefail

usage() {
  cat <<'EOF'
usage: bash deploy/security/make-pki.sh --out DIR [--interface NAME] [--domains MIN-MAX]
                                        [--days N] [--participants N] [--force]

Makes a test CA (identity and permissions), a key and certificate per federate
role (scenario weight visual media propulsion overland motion recorder launcher
monitor), the signed governance and per-identity permissions, and per identity a
Cyclone DDS configuration DIR/ROLE.xml (use CYCLONEDDS_URI=file://DIR/ROLE.xml,
or LCAC_URI_DIR=DIR for lcac-federation).

  --out DIR         output folder (made; must be empty or absent unless --force)
  --interface NAME  the network interface in every ROLE.xml (default lo)
  --domains MIN-MAX the DDS domain ids the governance and permissions cover
                    (default 0-230; Cyclone 0.10 refuses ids above 230)
  --days N          validity of certificates and permissions, days (default 365)
  --participants N  DDS processes one host may run in a domain (default 30; Cyclone's
                    MaxAutoParticipantIndex N-1)
  --force           write into a folder that is not empty
  --help            this text
EOF
}

die() { echo "make-pki: $*" >&2; exit 2; }

out="" iface="lo" dmin=0 dmax=230 days=365 force=0 nproc_max=30
while [ $# -gt 0 ]; do
  case "$1" in
    --out) [ $# -ge 2 ] || die "--out needs a folder"; out=$2; shift 2 ;;
    --interface) [ $# -ge 2 ] || die "--interface needs a name"; iface=$2; shift 2 ;;
    --domains)
      [ $# -ge 2 ] || die "--domains needs MIN-MAX"
      [[ $2 =~ ^([0-9]+)-([0-9]+)$ ]] || die "--domains: MIN-MAX (integers), got '$2'"
      dmin=${BASH_REMATCH[1]} dmax=${BASH_REMATCH[2]}
      if [ "$dmin" -gt "$dmax" ] || [ "$dmax" -gt 230 ]; then
        die "--domains: need MIN <= MAX <= 230 (Cyclone 0.10 refuses larger ids in a governance), got '$2'"
      fi
      shift 2 ;;
    --days)
      [ $# -ge 2 ] || die "--days needs a number"
      [[ $2 =~ ^[1-9][0-9]{0,4}$ ]] || die "--days: a whole number 1..99999, got '$2'"
      days=$2; shift 2 ;;
    --participants)
      [ $# -ge 2 ] || die "--participants needs a number"
      if ! [[ $2 =~ ^[1-9][0-9]$ ]]; then die "--participants: 10..99, got '$2'"; fi
      nproc_max=$2; shift 2 ;;
    --force) force=1; shift ;;
    --help|-h) usage; exit 0 ;;
    *) echo "make-pki: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
  esac
done
[ -n "$out" ] || { echo "make-pki: --out DIR is required" >&2; usage >&2; exit 2; }
[[ $iface =~ ^[A-Za-z0-9_.:-]+$ ]] || die "--interface: not an interface name: '$iface'"
command -v openssl >/dev/null || die "openssl is not installed (apt-get install openssl)"
if [ -d "$out" ] && [ -n "$(ls -A "$out")" ] && [ $force -eq 0 ]; then
  die "$out is not empty (use --force to write into it)"
fi
mkdir -p "$out/ca"
out=$(cd "$out" && pwd)
umask 077 # private keys stay private

# ---- who may do what -------------------------------------------------------
roles=(scenario weight visual media propulsion overland motion recorder launcher monitor entity)
T_STATE=lcac_CraftState T_POINTS=lcac_TerrainPoints T_MEDIA=lcac_TerrainMedia
T_FAN=lcac_FanFlow T_BAG=lcac_BagPressure T_THRUST=lcac_PropulsionForces
T_WEIGHT=lcac_WeightBalance T_FORCES=lcac_OverlandForces T_CONTROLS=lcac_PilotControls
T_EVENT=lcac_CollisionEvent T_IC=lcac_InitialConditions T_STATUS=lcac_FederateStatus
T_CONTROL=lcac_FederationControl T_ENTITY=lcac_EntityState
all_topics="$T_STATE $T_POINTS $T_MEDIA $T_FAN $T_BAG $T_THRUST $T_WEIGHT $T_FORCES $T_CONTROLS \
$T_EVENT $T_IC $T_STATUS $T_CONTROL $T_ENTITY"
declare -A pub sub
# scenario is also the instructor: it may issue FederationControl and reads
# the collision events (idl/README.md).
pub[scenario]="$T_IC $T_CONTROLS $T_CONTROL";   sub[scenario]="$T_STATE $T_EVENT"
pub[weight]="$T_WEIGHT";                         sub[weight]=""
pub[visual]="$T_POINTS";                         sub[visual]="$T_STATE $T_WEIGHT"
pub[media]="$T_MEDIA $T_EVENT";                  sub[media]="$T_STATE $T_WEIGHT"
pub[propulsion]="$T_FAN $T_THRUST"
sub[propulsion]="$T_IC $T_WEIGHT $T_CONTROLS $T_STATE $T_BAG"
pub[overland]="$T_FORCES $T_BAG"
sub[overland]="$T_STATE $T_POINTS $T_MEDIA $T_FAN $T_WEIGHT $T_IC"
pub[motion]="$T_STATE";                          sub[motion]="$T_IC $T_WEIGHT $T_FORCES $T_THRUST"
pub[recorder]="";                                sub[recorder]="$all_topics"
pub[launcher]="";                                sub[launcher]=""
# the entity view (lcac-entity, lcac-federation --entity-view)
pub[entity]="$T_ENTITY";                         sub[entity]="$T_STATE $T_FORCES"
pub[monitor]="";                                 sub[monitor]="$all_topics"

subject_of() { echo "/C=US/O=LCAC Federation/OU=test PKI/CN=lcac-$1"; }
# The same name as the permissions document writes it (RFC 2253 order).
subject_rfc2253() { echo "CN=lcac-$1,OU=test PKI,O=LCAC Federation,C=US"; }

# ---- the CAs ---------------------------------------------------------------
newkey() { openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$1" 2>/dev/null; }
make_ca() { # NAME CN
  newkey "$out/ca/$1.key"
  openssl req -x509 -new -key "$out/ca/$1.key" -sha256 -days "$days" \
    -subj "/C=US/O=LCAC Federation/OU=test PKI/CN=$2" -out "$out/ca/$1.pem" 2>/dev/null
}
make_ca identity_ca "LCAC test identity CA"
make_ca permissions_ca "LCAC test permissions CA"

sign() { # IN.xml OUT.p7s: S/MIME text signature by the permissions CA
  openssl smime -sign -text -in "$1" -out "$2" -signer "$out/ca/permissions_ca.pem" \
    -inkey "$out/ca/permissions_ca.key"
}
domains_xml() {
  printf '%s<domains><id_range><min>%d</min><max>%d</max></id_range></domains>\n' "$1" "$dmin" "$dmax"
}

# ---- governance ------------------------------------------------------------
{
  cat <<'EOF'
<?xml version="1.0" encoding="utf-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
EOF
  domains_xml "      "
  cat <<'EOF'
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>SIGN</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
} > "$out/governance.xml"
sign "$out/governance.xml" "$out/governance.p7s"

# ---- identities, permissions, configurations -------------------------------
not_before=$(date -u -d '-1 hour' +%Y-%m-%dT%H:%M:%S)
not_after=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)
topics_xml() { # KIND(publish|subscribe) TOPICS...
  local kind=$1; shift
  [ $# -gt 0 ] || return 0
  echo "        <$kind>"
  echo "          <topics>"
  local t
  for t in "$@"; do echo "            <topic>$t</topic>"; done
  echo "          </topics>"
  echo "          <partitions><partition>*</partition></partitions>"
  echo "        </$kind>"
}
serial=100
for role in "${roles[@]}"; do
  dir="$out/$role"
  mkdir -p "$dir"
  newkey "$dir/key.pem"
  serial=$((serial + 1))
  openssl req -new -key "$dir/key.pem" -subj "$(subject_of "$role")" -out "$dir/cert.csr" 2>/dev/null
  openssl x509 -req -in "$dir/cert.csr" -CA "$out/ca/identity_ca.pem" -CAkey "$out/ca/identity_ca.key" \
    -set_serial $serial -days "$days" -sha256 -out "$dir/cert.pem" 2>/dev/null
  rm -f "$dir/cert.csr"

  p=${pub[$role]} s=${sub[$role]}
  if [ "$role" != monitor ]; then # the runtime's own topics (fed.c's join)
    p="$T_STATUS $p"
    s="$T_STATUS $T_CONTROL $s"
  fi
  s=$(tr ' ' '\n' <<<"$s" | awk 'NF && !seen[$0]++' | tr '\n' ' ') # the recorder lists them twice
  {
    cat <<EOF
<?xml version="1.0" encoding="utf-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="lcac_$role">
      <subject_name>$(subject_rfc2253 "$role")</subject_name>
      <validity>
        <not_before>$not_before</not_before>
        <not_after>$not_after</not_after>
      </validity>
      <allow_rule>
EOF
    domains_xml "        "
    # shellcheck disable=SC2086 # word splitting of the topic lists is intended
    topics_xml publish $p
    # shellcheck disable=SC2086
    topics_xml subscribe $s
    cat <<'EOF'
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  } > "$dir/permissions.xml"
  sign "$dir/permissions.xml" "$dir/permissions.p7s"

  cat > "$out/$role.xml" <<EOF
<?xml version="1.0" encoding="utf-8"?>
<!-- Cyclone DDS configuration of lcac-$role (deploy/security/make-pki.sh):
     CYCLONEDDS_URI=file://$out/$role.xml -->
<CycloneDDS>
  <Domain id="any">
    <General>
      <Interfaces><NetworkInterface name="$iface"/></Interfaces>
    </General>
    <Discovery>
      <MaxAutoParticipantIndex>$((nproc_max - 1))</MaxAutoParticipantIndex>
    </Discovery>
    <Security>
      <Authentication>
        <Library/>
        <IdentityCA>file:$out/ca/identity_ca.pem</IdentityCA>
        <IdentityCertificate>file:$dir/cert.pem</IdentityCertificate>
        <PrivateKey>file:$dir/key.pem</PrivateKey>
      </Authentication>
      <AccessControl>
        <Library/>
        <PermissionsCA>file:$out/ca/permissions_ca.pem</PermissionsCA>
        <Governance>file:$out/governance.p7s</Governance>
        <Permissions>file:$dir/permissions.p7s</Permissions>
      </AccessControl>
      <Cryptographic>
        <Library/>
      </Cryptographic>
    </Security>
  </Domain>
</CycloneDDS>
EOF
done
# The configurations and documents are readable; the keys stay 0600.
chmod 0644 "$out"/*.xml "$out"/governance.* "$out"/ca/*.pem "$out"/*/cert.pem "$out"/*/permissions.*
chmod 0755 "$out" "$out"/ca "${roles[@]/#/$out/}"
echo "make-pki: ${#roles[@]} identities in $out (CYCLONEDDS_URI=file://$out/ROLE.xml)"
