#!/usr/bin/env bash
# Makes the certificates, governance and permissions of a secured yard (OMG DDS Security 1.1,
# the builtin PKI-DH, Access-Permissions and AES-GCM-GMAC plugins) in DIR:
#
#   deploy/security/make-pki.sh DIR [--hosts N] [--days D]
#       a new yard: two CAs and the identities world, stations, host-0 .. host-(N-1) (default
#       N = 8) and monitor, valid for D days (default 365)
#   deploy/security/make-pki.sh DIR --add NAME --role ROLE [--days D | --expired]
#       one more identity of ROLE (world, stations, vehicles, monitor) in an existing DIR, for
#       example vehicle-17 for a vehicle computer; --expired makes one whose validity ended
#
# Layout (what `--security DIR` of every executable reads):
#   DIR/identity_ca.pem      the identity CA's certificate (every participant trusts it)
#   DIR/permissions_ca.pem   the permissions CA's certificate
#   DIR/governance.p7s       the domain rules, signed by the permissions CA
#   DIR/NAME/identity.pem    NAME's certificate, signed by the identity CA
#   DIR/NAME/identity.key    NAME's private key
#   DIR/NAME/permissions.p7s what NAME may publish and subscribe, signed by the permissions CA
#   DIR/private/             the CAs' keys: keep them off the vehicles (--add needs them)
#
# A machine needs the three files at the top and its own identity's folder. The governance
# admits no unauthenticated participant on domains 0-230 (the most Cyclone DDS's plugins
# accept) and encrypts discovery, liveliness and every topic's data. The permissions follow the topic table of
# common/transport/include/yard/transport/topics.hpp: what a role may write is what its
# participants open writers for, and a participant that opens anything else is refused.
set -euo pipefail

usage() { sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
(($#)) || usage
dir=$1; shift
hosts=8 days=365 add="" role="" expired=""
while (($#)); do
  case $1 in
    --hosts) hosts=$2; shift 2 ;;
    --days) days=$2; shift 2 ;;
    --add) add=$2; shift 2 ;;
    --role) role=$2; shift 2 ;;
    --expired) expired=1; shift ;;
    -h|--help) usage ;;
    *) echo "make-pki: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
[[ $hosts =~ ^[1-9][0-9]*$ ]] || { echo "make-pki: --hosts must be a positive number" >&2; exit 2; }
[[ $days =~ ^[1-9][0-9]*$ ]] || { echo "make-pki: --days must be a positive number" >&2; exit 2; }
command -v openssl >/dev/null || { echo "make-pki: openssl is not installed (apt install openssl)" >&2; exit 2; }

# What each role writes: the topic table's writers column.
topics_written() {
  case $1 in
    world) echo RunConfig Tick Arrival TaskCompletion InspectionFailure VehicleStates StationStatuses ;;
    stations) echo StationStatuses ParticipantStatus ;;
    vehicles) echo VehicleStates ParticipantStatus ;;
    monitor) echo ;;
  esac
}
topics_read() {  # every role reads every topic (discovery counts on it)
  echo RunConfig Tick Arrival TaskCompletion InspectionFailure VehicleStates StationStatuses ParticipantStatus
}
role_of() {
  case $1 in world|stations|monitor) echo "$1" ;; host-*) echo vehicles ;; esac
}

subject() { echo "/C=NL/O=yardmesh/CN=$1"; }
# The subject as the permissions file spells it: the certificate's in RFC 2253 form, which
# both vendors compare it with.
subject_text() { echo "CN=$1,O=yardmesh,C=NL"; }
# The permissions' validity follows the certificate's.
iso_date() { date -u -d "$1" +%Y-%m-%dT%H:%M:%S; }
openssl_date() { date -u -d "$1" +%Y%m%d%H%M%SZ; }

new_key() { openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:prime256v1 -out "$1" 2>/dev/null; chmod 600 "$1"; }

make_ca() {  # NAME FILE-STEM
  new_key "$dir/private/$2.key"
  openssl req -x509 -new -key "$dir/private/$2.key" -subj "$(subject "$1")" -days 3650 -sha256 \
    -addext basicConstraints=critical,CA:true -addext keyUsage=critical,keyCertSign,cRLSign,digitalSignature \
    -out "$dir/$2.pem"
}

sign_xml() {  # IN OUT: S/MIME signed by the permissions CA, as both vendors read it
  openssl smime -sign -text -in "$1" -out "$2" -signer "$dir/permissions_ca.pem" \
    -inkey "$dir/private/permissions_ca.key"
}

write_governance() {
  cat >"$dir/governance.xml" <<'EOF'
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>230</max></id_range></domains>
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
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
  sign_xml "$dir/governance.xml" "$dir/governance.p7s"
}

topic_list() {
  local t
  for t in "$@"; do printf '            <topic>%s</topic>\n' "$t"; done
}

write_permissions() {  # NAME ROLE NOT-BEFORE NOT-AFTER
  local out=$dir/$1/permissions.xml written read
  read -r -a written <<<"$(topics_written "$2")"
  read -r -a read <<<"$(topics_read "$2")"
  {
    cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$1">
      <subject_name>$(subject_text "$1")</subject_name>
      <validity><not_before>$(iso_date "$3")</not_before><not_after>$(iso_date "$4")</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
EOF
    if ((${#written[@]})); then
      printf '        <publish>\n          <topics>\n'; topic_list "${written[@]}"; printf '          </topics>\n        </publish>\n'
    fi
    printf '        <subscribe>\n          <topics>\n'; topic_list "${read[@]}"; printf '          </topics>\n        </subscribe>\n'
    cat <<EOF
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  } >"$out"
  sign_xml "$out" "$dir/$1/permissions.p7s"
}

make_identity() {  # NAME ROLE NOT-BEFORE NOT-AFTER
  local work
  mkdir -p "$dir/$1"
  new_key "$dir/$1/identity.key"
  work=$(mktemp -d)
  openssl req -new -key "$dir/$1/identity.key" -subj "$(subject "$1")" -out "$work/request.csr"
  # openssl ca, unlike openssl x509, takes explicit start and end dates (an expired identity).
  : >"$work/index.txt"
  cat >"$work/ca.cnf" <<EOF
[ca]
default_ca = identity_ca
[identity_ca]
database = $work/index.txt
new_certs_dir = $work
serial = $work/serial
default_md = sha256
policy = any_subject
unique_subject = no
copy_extensions = none
x509_extensions = identity
[any_subject]
countryName = optional
organizationName = optional
commonName = supplied
[identity]
basicConstraints = critical,CA:false
keyUsage = critical,digitalSignature,keyAgreement
EOF
  openssl rand -hex 16 >"$work/serial"
  openssl ca -batch -notext -config "$work/ca.cnf" -cert "$dir/identity_ca.pem" -keyfile "$dir/private/identity_ca.key" \
    -startdate "$(openssl_date "$3")" -enddate "$(openssl_date "$4")" -in "$work/request.csr" \
    -out "$dir/$1/identity.pem" 2>"$work/ca.log" || { cat "$work/ca.log" >&2; rm -rf "$work"; exit 1; }
  rm -rf "$work"
  write_permissions "$1" "$2" "$3" "$4"
}

if [ -n "$add" ]; then
  [[ $add =~ ^[A-Za-z0-9._-]+$ ]] || { echo "make-pki: --add NAME may hold letters, digits, . _ - only" >&2; exit 2; }
  case $role in world|stations|vehicles|monitor) ;; *) echo "make-pki: --add needs --role world, stations, vehicles or monitor" >&2; exit 2 ;; esac
  for f in identity_ca.pem permissions_ca.pem private/identity_ca.key private/permissions_ca.key; do
    [ -r "$dir/$f" ] || { echo "make-pki: $dir/$f is missing: make the yard's PKI first (make-pki.sh $dir)" >&2; exit 2; }
  done
  [ ! -e "$dir/$add" ] || { echo "make-pki: $dir/$add exists already" >&2; exit 2; }
  if [ -n "$expired" ]; then
    make_identity "$add" "$role" "now - 30 days" "now - 1 day"
  else
    make_identity "$add" "$role" "now - 1 hour" "now + $days days"
  fi
  echo "make-pki: added $add ($role) in $dir"
  exit 0
fi

[ -n "$role" ] && { echo "make-pki: --role goes with --add" >&2; exit 2; }
[ ! -e "$dir/identity_ca.pem" ] || { echo "make-pki: $dir holds a PKI already (use --add, or another folder)" >&2; exit 2; }
mkdir -p "$dir/private"
chmod 700 "$dir/private"
make_ca "yardmesh identity CA" identity_ca
make_ca "yardmesh permissions CA" permissions_ca
write_governance
names=(world stations monitor)
for ((i = 0; i < hosts; i++)); do names+=("host-$i"); done
for name in "${names[@]}"; do make_identity "$name" "$(role_of "$name")" "now - 1 hour" "now + $days days"; done
echo "make-pki: $dir holds the yard's CAs, governance and ${#names[@]} identities (${names[*]})"
