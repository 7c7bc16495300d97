#!/usr/bin/env python3
"""The DDS-Security governance and one permissions document per identity, generated from the
topic catalog (`helix topics --json` on stdin): who may write and read each topic is written
once, in services/dds/src/topic_catalog.cpp. Prints the identities, one per line.

Usage: helix topics --json | security_documents.py --out DIR --days N
"""
import argparse
import datetime
import json
import os
import sys
from xml.sax.saxutils import escape

DOMAINS = "<domains><id_range><min>0</min><max>232</max></id_range></domains>"
ORGANISATION = "helix"


def subject(identity):
    """The certificate subject make-security.sh gives `identity`, as RFC 2253."""
    return f"CN={identity},O={ORGANISATION}"


def topic_rule(expression):
    # Every topic: discovery and liveliness protected, access-controlled both ways, its
    # submessages and payload encrypted (AES-GCM).
    return f"""      <topic_rule>
        <topic_expression>{escape(expression)}</topic_expression>
        <enable_discovery_protection>true</enable_discovery_protection>
        <enable_liveliness_protection>true</enable_liveliness_protection>
        <enable_read_access_control>true</enable_read_access_control>
        <enable_write_access_control>true</enable_write_access_control>
        <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
        <data_protection_kind>ENCRYPT</data_protection_kind>
      </topic_rule>
"""


def governance(topics):
    rules = "".join(topic_rule(t["name"]) for t in topics)
    # Any topic not in the catalog is protected the same way, so only a permission opens it.
    rules += topic_rule("*")
    return f"""<?xml version="1.0" encoding="utf-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      {DOMAINS}
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
{rules}      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
"""


def topic_list(kind, names):
    if not names:
        return ""
    inner = "".join(f"<topic>{escape(n)}</topic>" for n in names)
    return f"        <{kind}><topics>{inner}</topics></{kind}>\n"


def permissions(identity, topics, not_before, not_after):
    writes = [t["name"] for t in topics if identity in t["writers"]]
    reads = [t["name"] for t in topics if identity in t["readers"]]
    return f"""<?xml version="1.0" encoding="utf-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="{escape(identity)}">
      <subject_name>{escape(subject(identity))}</subject_name>
      <validity>
        <not_before>{not_before}</not_before>
        <not_after>{not_after}</not_after>
      </validity>
      <allow_rule>
        {DOMAINS}
{topic_list("publish", writes)}{topic_list("subscribe", reads)}      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
"""


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True)
    parser.add_argument("--days", type=int, required=True)
    args = parser.parse_args()
    catalog = json.load(sys.stdin)
    topics = catalog["topics"]
    identities = sorted({i for t in topics for i in t["writers"] + t["readers"]})
    now = datetime.datetime.now(datetime.timezone.utc).replace(microsecond=0, tzinfo=None)
    not_before = (now - datetime.timedelta(minutes=5)).isoformat()
    not_after = (now + datetime.timedelta(days=args.days)).isoformat()
    with open(os.path.join(args.out, "governance.xml"), "w", encoding="utf-8") as f:
        f.write(governance(topics))
    for identity in identities:
        folder = os.path.join(args.out, identity)
        os.makedirs(folder, exist_ok=True)
        with open(os.path.join(folder, "permissions.xml"), "w", encoding="utf-8") as f:
            f.write(permissions(identity, topics, not_before, not_after))
        print(identity)


if __name__ == "__main__":
    main()
