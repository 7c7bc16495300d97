#!/usr/bin/env bash
# Makes the DDS-Security files of a helix deployment (README "Security"): a project CA (ECDSA
# prime256v1), for every identity of the topic catalog a key and a certificate signed by the CA,
# the governance and each identity's permissions generated from `helix topics --json`
# (security_documents.py), both signed by the CA with openssl smime.
#
# Usage: make-security.sh OUT [--days N] [--helix PATH]
#   OUT/ca.pem               project CA certificate (identity and permissions CA): every host
#   OUT/governance.p7s       signed governance: every host
#   OUT/NAME/                one identity (cert.pem, key.pem, permissions.p7s, and
#                            fastdds-profile.xml for tools that read Fast DDS XML): its host only
#   OUT/private/ca.key       the CA's key: keep it offline, never on a vehicle
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
HERE="$ROOT/deploy/security"

usage() { echo "usage: $0 OUT [--days N] [--helix PATH]" >&2; exit 2; }
[ $# -ge 1 ] || usage
OUT="$1"; shift
DAYS=365
HELIX="$ROOT/build/services/cli/helix"
while [ $# -gt 0 ]; do
  case "$1" in
    --days) DAYS="${2:?--days needs a number}"; shift 2 ;;
    --helix) HELIX="${2:?--helix needs a path}"; shift 2 ;;
    *) usage ;;
  esac
done
[[ "$DAYS" =~ ^[1-9][0-9]*$ ]] || { echo "make-security: --days must be a positive integer, not '$DAYS'" >&2; exit 2; }
[ -x "$HELIX" ] || { echo "make-security: no helix executable at '$HELIX' (build first or pass --helix)" >&2; exit 2; }
if [ -e "$OUT/ca.pem" ]; then
  echo "make-security: '$OUT' already holds a CA; remove it or choose another folder" >&2
  exit 2
fi

umask 077
mkdir -p "$OUT/private"
OUT="$(cd "$OUT" && pwd)"
ORG="helix"

openssl ecparam -name prime256v1 -genkey -noout -out "$OUT/private/ca.key"
openssl req -x509 -new -key "$OUT/private/ca.key" -sha256 -days "$DAYS" \
  -subj "/O=$ORG/CN=helix project CA" -out "$OUT/ca.pem"

sign() {  # sign IN.xml OUT.p7s
  openssl smime -sign -in "$1" -text -out "$2" -signer "$OUT/ca.pem" -inkey "$OUT/private/ca.key"
}

"$HELIX" topics --json > "$OUT/topics.json"
mapfile -t IDENTITIES < <(python3 "$HERE/security_documents.py" --out "$OUT" --days "$DAYS" < "$OUT/topics.json")
sign "$OUT/governance.xml" "$OUT/governance.p7s"

for NAME in "${IDENTITIES[@]}"; do
  DIR="$OUT/$NAME"
  openssl ecparam -name prime256v1 -genkey -noout -out "$DIR/key.ec"
  # PKCS#8, the form Fast DDS and `openssl pkey` read alike.
  openssl pkey -in "$DIR/key.ec" -out "$DIR/key.pem" && rm "$DIR/key.ec"
  openssl req -new -key "$DIR/key.pem" -subj "/O=$ORG/CN=$NAME" -out "$DIR/cert.csr"
  openssl x509 -req -in "$DIR/cert.csr" -CA "$OUT/ca.pem" -CAkey "$OUT/private/ca.key" \
    -CAcreateserial -CAserial "$OUT/private/ca.srl" -sha256 -days "$DAYS" -out "$DIR/cert.pem" 2>/dev/null
  rm "$DIR/cert.csr"
  SUBJECT="$(openssl x509 -in "$DIR/cert.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')"
  grep -q "<subject_name>$SUBJECT</subject_name>" "$DIR/permissions.xml" || {
    echo "make-security: the certificate subject '$SUBJECT' is not the one of $DIR/permissions.xml" >&2
    exit 1
  }
  sign "$DIR/permissions.xml" "$DIR/permissions.p7s"
  cat > "$DIR/fastdds-profile.xml" <<XML
<?xml version="1.0" encoding="UTF-8" ?>
<!-- DDS-Security of identity $NAME for a tool that reads Fast DDS XML profiles
     (FASTRTPS_DEFAULT_PROFILES_FILE): the properties helix's --security sets. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="helix.participant.secure" is_default_profile="true">
      <rtps>
        <propertiesPolicy>
          <properties>
            <property><name>dds.sec.auth.plugin</name><value>builtin.PKI-DH</value></property>
            <property><name>dds.sec.auth.builtin.PKI-DH.identity_ca</name><value>file://$OUT/ca.pem</value></property>
            <property><name>dds.sec.auth.builtin.PKI-DH.identity_certificate</name><value>file://$DIR/cert.pem</value></property>
            <property><name>dds.sec.auth.builtin.PKI-DH.private_key</name><value>file://$DIR/key.pem</value></property>
            <property><name>dds.sec.access.plugin</name><value>builtin.Access-Permissions</value></property>
            <property><name>dds.sec.access.builtin.Access-Permissions.permissions_ca</name><value>file://$OUT/ca.pem</value></property>
            <property><name>dds.sec.access.builtin.Access-Permissions.governance</name><value>file://$OUT/governance.p7s</value></property>
            <property><name>dds.sec.access.builtin.Access-Permissions.permissions</name><value>file://$DIR/permissions.p7s</value></property>
            <property><name>dds.sec.crypto.plugin</name><value>builtin.AES-GCM-GMAC</value></property>
          </properties>
        </propertiesPolicy>
      </rtps>
    </participant>
  </profiles>
</dds>
XML
done
chmod 644 "$OUT/ca.pem" "$OUT/governance.p7s" "$OUT"/*/cert.pem "$OUT"/*/permissions.p7s
chmod 755 "$OUT" "$OUT"/*/
chmod 700 "$OUT/private"
echo "made ${#IDENTITIES[@]} identities in $OUT: ${IDENTITIES[*]}"
