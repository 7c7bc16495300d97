<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Deployment 3 of docs/deploy.md: static unicast peers, no multicast. The one to use with
  DDS-Security across hosts (Fast DDS 2.9 has no security with the Discovery Server).
  A site file beside helix's own QoS file: load it with
    FASTRTPS_DEFAULT_PROFILES_FILE=/etc/helix/static-peers.xml
  and pick this host's profile with HELIX_PARTICIPANT_PROFILE (or --participant-profile):
  helix.participant.ground on the ground station, helix.participant.vehicle on the vehicle.
  Replace the two example addresses (ground 10.0.0.1, vehicle 10.0.0.2) with yours; a third
  host is a third profile and one more initial peer in each. Each participant listens for
  discovery on its own host's address only (which turns multicast off) and announces itself to
  the well-known ports of participant ids 0..31 on every listed host (maxInitialPeersRange:
  Fast DDS's default of 4 is too few for a host of five services). UDPv4 only: no shared memory.
  tests/integration/hosts_test.cpp flies this file with its addresses replaced.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>site.udp</transport_id>
        <type>UDPv4</type>
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="helix.participant.ground">
      <rtps>
        <name>helix</name>
        <userTransports><transport_id>site.udp</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>10.0.0.1</address></udpv4></locator>
        </defaultUnicastLocatorList>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>10.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>10.0.0.1</address></udpv4></locator>
            <locator><udpv4><address>10.0.0.2</address></udpv4></locator>
          </initialPeersList>
          <discovery_config>
            <leaseDuration><sec>5</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
    <participant profile_name="helix.participant.vehicle">
      <rtps>
        <name>helix</name>
        <userTransports><transport_id>site.udp</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>10.0.0.2</address></udpv4></locator>
        </defaultUnicastLocatorList>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>10.0.0.2</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>10.0.0.1</address></udpv4></locator>
            <locator><udpv4><address>10.0.0.2</address></udpv4></locator>
          </initialPeersList>
          <discovery_config>
            <leaseDuration><sec>5</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
