#!/usr/bin/env bash
# Locks a site's DDS domain in one command: a DDS Security keystore in ROS 2's SROS2 layout, made
# with openssl, for Cyclone DDS's own plugins (authentication PKI-DH, access control, AES-GCM).
#
#   scripts/site-pki.sh DIR --site SITE.json [--robot NAME]... [--days N]
#
#   DIR/public/identity_ca.cert.pem       the site CA: signs every participant's identity
#   DIR/public/permissions_ca.cert.pem    the permissions CA: signs governance and permissions
#   DIR/private/*.key.pem                 the two CAs' keys (keep them off the robots)
#   DIR/enclaves/governance.xml, .p7s     one domain rule: no unauthenticated participant, join
#                                         access control, discovery/liveliness/data encrypted
#   DIR/enclaves/intent/<who>/            one enclave per participant, SROS2's file names:
#       cert.pem key.pem identity_ca.cert.pem permissions_ca.cert.pem governance.p7s
#       permissions.xml permissions.p7s
#     <who> = intentd, cameras/<id> (each "dds" camera), robots/<id> (each "dds" robot and --robot)
#
# What each may do (default DENY; topic names as on the wire):
#   intentd        subscribes intent/beliefs in partitions intent/camera/*, rt/*/amcl_pose,
#                  rt/*/cmd_vel; publishes rt/*/cmd_vel, rt/intent/{people,intents,people_poses};
#                  both on intent/servers, intent/robot_plans, intent/site_goals
#   camera <id>    publishes intent/beliefs in partition intent/camera/<id> only: intentd reads each
#                  camera's beliefs from its partition, so one camera cannot speak for another
#   robot <id>     subscribes rt/<id>/cmd_vel, publishes rt/<id>/amcl_pose, and the topics every
#                  ROS 2 node (rmw_cyclonedds) opens: ros_discovery_info, rt/rosout, rt/parameter_events
#
# Re-running on an existing DIR keeps the CAs and re-issues every enclave (new robots join, the
# others get fresh certificates signed by the same CAs). Exit 0 done, 1 failed, 2 bad arguments.
set -euo pipefail

usage() {
  echo "usage: scripts/site-pki.sh DIR --site SITE.json [--robot NAME]... [--days N]" >&2
  exit 2
}

dir=""
site=""
days=3650
extra_robots=()
while (($#)); do
  case "$1" in
    --site) site="${2:-}"; shift 2 || usage ;;
    --robot) extra_robots+=("${2:-}"); shift 2 || usage ;;
    --days) days="${2:-}"; shift 2 || usage ;;
    -h|--help) sed -n '2,27p' "$0"; exit 0 ;;
    -*) echo "site-pki: unknown option $1" >&2; usage ;;
    *) [[ -z "$dir" ]] || usage; dir="$1"; shift ;;
  esac
done
[[ -n "$dir" && -n "$site" ]] || usage
[[ "$days" =~ ^[0-9]+$ && "$days" -ge 1 ]] || { echo "site-pki: --days needs a positive integer" >&2; exit 2; }
[[ -r "$site" ]] || { echo "site-pki: cannot read site file $site" >&2; exit 1; }
command -v openssl >/dev/null || { echo "site-pki: needs openssl (apt-get install openssl)" >&2; exit 1; }

# The site's DDS participants, read with Python's json (the site file is JSON, not a shell format).
participants=$(python3 - "$site" "${extra_robots[@]}" <<'EOF'
import json, re, sys
try:
    doc = json.load(open(sys.argv[1]))
except (OSError, ValueError) as e:
    sys.exit(f"site-pki: {sys.argv[1]}: {e}")
name = re.compile(r"^[A-Za-z][A-Za-z0-9_-]{0,63}$")
out = []
for kind, key in (("cameras", "cameras"), ("robots", "robots")):
    for i, item in enumerate(doc.get(key, []) or []):
        if isinstance(item, dict) and item.get("source") == "dds":
            ident = str(item.get("id", ""))
            if not name.match(ident):
                sys.exit(f"site-pki: {sys.argv[1]}: /{key}/{i}/id {ident!r} cannot name an enclave")
            out.append(f"{kind}/{ident}")
for robot in sys.argv[2:]:
    if not name.match(robot):
        sys.exit(f"site-pki: --robot {robot!r} cannot name an enclave")
    out.append(f"robots/{robot}")
print("\n".join(dict.fromkeys(out)))
EOF
)

mkdir -p "$dir/public" "$dir/private" "$dir/enclaves"
chmod 700 "$dir/private"
pub="$dir/public"
priv="$dir/private"
quiet() { "$@" >/dev/null 2>"$dir/.openssl.err" || { cat "$dir/.openssl.err" >&2; exit 1; }; }

ca() {  # ca NAME SUBJECT: a self-signed EC P-256 CA, kept when it exists
  local name=$1 subject=$2
  [[ -s "$pub/$name.cert.pem" && -s "$priv/$name.key.pem" ]] && return
  quiet openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -sha256 \
    -keyout "$priv/$name.key.pem" -out "$pub/$name.cert.pem" -days "$days" -subj "$subject" \
    -addext basicConstraints=critical,CA:TRUE -addext keyUsage=critical,keyCertSign,cRLSign,digitalSignature
  chmod 600 "$priv/$name.key.pem"
}
site_name=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1])).get("name","site"))' "$site")
ca identity_ca "/O=intent site $site_name/CN=identity CA"
ca permissions_ca "/O=intent site $site_name/CN=permissions CA"

sign() {  # sign IN.xml OUT.p7s: S/MIME, signed by the permissions CA (what Cyclone verifies)
  quiet openssl smime -sign -text -in "$1" -out "$2" -signer "$pub/permissions_ca.cert.pem" \
    -inkey "$priv/permissions_ca.key.pem"
}

domains='<domains><id_range><min>0</min><max>230</max></id_range></domains>'
cat >"$dir/enclaves/governance.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      $domains
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>SIGN</rtps_protection_kind>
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
sign "$dir/enclaves/governance.xml" "$dir/enclaves/governance.p7s"

topics() { local t; for t in "$@"; do printf '<topic>%s</topic>' "$t"; done; }
not_before=$(date -u -d '-1 day' +%Y-%m-%dT%H:%M:%S)
not_after=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)

# <publish> or <subscribe> of TOPIC in PARTITION only (a DDS pattern).
in_partition() { printf '<%s><topics><topic>%s</topic></topics><partitions><partition>%s</partition></partitions></%s>' "$1" "$2" "$3" "$1"; }

enclave() {  # enclave WHO PUBLISH_TOPICS SUBSCRIBE_TOPICS [RULES] (topics space-separated; RULES: more criteria)
  local who=$1 publish=$2 subscribe=$3 more=${4:-}
  local e="$dir/enclaves/intent/$who" cn="/intent/$who"
  local subject="/CN=${cn//\//\\/}"  # openssl -subj: a slash inside a value is escaped
  mkdir -p "$e"
  quiet openssl req -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -sha256 \
    -keyout "$e/key.pem" -out "$e/req.csr" -subj "$subject"
  chmod 600 "$e/key.pem"
  quiet openssl x509 -req -sha256 -in "$e/req.csr" -CA "$pub/identity_ca.cert.pem" \
    -CAkey "$priv/identity_ca.key.pem" -CAcreateserial -CAserial "$priv/identity_ca.srl" \
    -out "$e/cert.pem" -days "$days"
  rm -f "$e/req.csr"
  cp "$pub/identity_ca.cert.pem" "$pub/permissions_ca.cert.pem" "$dir/enclaves/governance.p7s" "$e/"
  local rule=""
  # shellcheck disable=SC2086
  [[ -n "$publish" ]] && rule+="<publish><topics>$(topics $publish)</topics></publish>"
  # shellcheck disable=SC2086
  [[ -n "$subscribe" ]] && rule+="<subscribe><topics>$(topics $subscribe)</topics></subscribe>"
  rule+=$more
  cat >"$e/permissions.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="/intent/$who">
      <subject_name>CN=/intent/$who</subject_name>
      <validity><not_before>$not_before</not_before><not_after>$not_after</not_after></validity>
      <allow_rule>$domains$rule</allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
  sign "$e/permissions.xml" "$e/permissions.p7s"
  echo "site-pki: enclave /intent/$who"
}

ros_node_topics="ros_discovery_info rt/rosout rt/parameter_events"
# intentd: robots' commands; people and intents for ROS 2 nodes; the hot-standby pair's heartbeats
# and plans (docs/dds.md). It also reads cmd_vel: a standby watches what the driver sends.
server_topics="intent/servers intent/robot_plans intent/site_goals"
enclave intentd "rt/*/cmd_vel rt/intent/people rt/intent/intents rt/intent/people_poses $server_topics" \
  "rt/*/amcl_pose rt/*/cmd_vel $server_topics" "$(in_partition subscribe intent/beliefs 'intent/camera/*')"
while IFS= read -r who; do
  [[ -n "$who" ]] || continue
  id=${who#*/}
  case "$who" in
    cameras/*) enclave "$who" "" "" "$(in_partition publish intent/beliefs "intent/camera/$id")" ;;
    robots/*) enclave "$who" "rt/$id/amcl_pose $ros_node_topics" "rt/$id/cmd_vel $ros_node_topics" ;;
  esac
done <<<"$participants"
rm -f "$dir/.openssl.err"
echo "site-pki: keystore $dir (site CA public/identity_ca.cert.pem, permissions CA public/permissions_ca.cert.pem)"
