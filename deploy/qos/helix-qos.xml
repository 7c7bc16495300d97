<?xml version="1.0" encoding="UTF-8" ?>
<!--
  helix QoS profiles (Fast DDS 2.9 XML). Services pick them by name through the
  DDS layer (services/dds): one participant profile and, per topic class, a
  "<class>.writer" and a "<class>.reader" profile.

  helix.durable  motion library, planned trajectories: RELIABLE + TRANSIENT_LOCAL,
                 KEEP_LAST 1 per instance, so a late joiner gets the last value.
                 Writer heartbeat 100 ms so late joiners are served fast (platform trap 4).
                 ASYNCHRONOUS: the DDS layer sends these writers through the participant's
                 flow controller "helix.paced" (128 KB per 2 ms, services/dds participant.hpp),
                 so a late joiner's 64 plans (14 MB) arrive paced instead of as one burst that
                 overflows its socket (thousands of datagrams dropped and repaired).
  helix.stream   high-rate streams (truth state, sensors, estimate, actuator commands,
                 tracking status, clock): RELIABLE, volatile, KEEP_LAST 8, 200 ms deadline
                 (10 missed samples at 50 Hz).
  helix.command  requests and replies (path requests, primitive requests): RELIABLE,
                 volatile, KEEP_ALL.
  helix.reply    replies to requests (primitive and plan replies): RELIABLE, TRANSIENT_LOCAL,
                 KEEP_LAST 64 per key (plan replies have no key: 64 in all), so a requester
                 whose reader matches the server's writer only after the answer was sent
                 still receives it (it filters on requester and request_id).
  helix.health   heartbeats at 1 Hz: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1 per service,
                 3 s deadline (a monitor joining late sees each service's last beat).

  Resource limits, set on purpose (Fast DDS's default is 10 instances, and a durable writer
  whose instances are full refuses to write): every keyed class holds up to MAX_VEHICLES = 64
  instances (idl/common.idl; vehicles, or libraries), health up to 512 (8 services per vehicle),
  commands up to 256 (a request for a vehicle beyond the limit must still reach the service
  that answers it with the reason); samples per instance = the history depth (KEEP_ALL
  commands: 64 waiting per key).
  tests/unit/dds/qos_limits_test.cpp checks these numbers against the contract.

  Liveliness: every writer asserts AUTOMATIC liveliness with a 2 s lease, so a reader
  notices a dead peer (kill -9, lost host) within about 2 s. Unbounded sequences
  (trajectories, libraries) need the dynamic history memory policy.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>helix.udp</transport_id>
        <type>UDPv4</type>
        <!-- initial peers are tried on the well-known ports of participant ids 0..31 -->
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>
    <!-- The default: UDPv4 only, no shared memory. Debian 12's Fast DDS 2.9.1 shared-memory
         transport does not survive a kill -9 well: a participant restarted on the same host
         (it takes the dead one's port) got the motion library 1.2-4.3 s after it started
         instead of 0.13-1.0 s, and in about one restart in six not within 30 s (over UDP: 0
         in 45; README "Reliability"; eProsima/Fast-DDS#4728, #5053). A helicopter's services
         must come back after a crash, so the default gives up shared memory's lower latency
         (measured in the README); helix.participant.shm keeps it for those who want it. -->
    <participant profile_name="helix.participant">
      <rtps>
        <name>helix</name>
        <userTransports>
          <transport_id>helix.udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>5</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
    <!-- Fast DDS's builtin transports, UDPv4 and shared memory (used between participants of one
         host): lower latency, but a restart after kill -9 may not be served (above). -->
    <participant profile_name="helix.participant.shm">
      <rtps>
        <name>helix</name>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>5</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
    <!-- With DDS-Security (--security) the default participant profile is this one: UDPv4 on the
         loopback, discovery by unicast to this host's well-known ports, no multicast and no
         shared memory. Debian 12's Fast DDS 2.9.1 has a data race in its SecurityManager when
         handshakes with several participants are processed by different receive threads
         (eProsima/Fast-DDS#3362, fixed in 2.9.2): with multicast discovery one secure launch of
         the experiment in about five left a pair of participants unauthenticated for good; with
         discovery on one unicast locator (one receive thread) none in 20 (README "Security").
         Across hosts: a profile of the same shape listing the hosts (docs/security.md). -->
    <participant profile_name="helix.participant.secure">
      <rtps>
        <name>helix</name>
        <userTransports>
          <transport_id>helix.udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </defaultUnicastLocatorList>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
          <discovery_config>
            <leaseDuration><sec>5</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <data_writer profile_name="helix.durable.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>64</max_samples><max_instances>64</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance><allocated_samples>1</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>5</sec></max_blocking_time>
        </reliability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>2</sec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>500000000</nanosec></announcement_period>
        </liveliness>
        <publishMode><kind>ASYNCHRONOUS</kind></publishMode>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="helix.durable.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>64</max_samples><max_instances>64</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance><allocated_samples>1</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>2</sec></lease_duration>
        </liveliness>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <data_writer profile_name="helix.stream.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
        <resourceLimitsQos><max_samples>512</max_samples><max_instances>64</max_instances>
          <max_samples_per_instance>8</max_samples_per_instance><allocated_samples>8</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>VOLATILE</kind></durability>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>0</sec><nanosec>20000000</nanosec></max_blocking_time>
        </reliability>
        <deadline><period><sec>0</sec><nanosec>200000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>2</sec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>500000000</nanosec></announcement_period>
        </liveliness>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="helix.stream.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
        <resourceLimitsQos><max_samples>512</max_samples><max_instances>64</max_instances>
          <max_samples_per_instance>8</max_samples_per_instance><allocated_samples>8</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>VOLATILE</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>200000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>2</sec></lease_duration>
        </liveliness>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <data_writer profile_name="helix.command.writer">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>16384</max_samples><max_instances>256</max_instances>
          <max_samples_per_instance>64</max_samples_per_instance><allocated_samples>8</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>VOLATILE</kind></durability>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec></max_blocking_time>
        </reliability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>2</sec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>500000000</nanosec></announcement_period>
        </liveliness>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="helix.command.reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>16384</max_samples><max_instances>256</max_instances>
          <max_samples_per_instance>64</max_samples_per_instance><allocated_samples>8</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>VOLATILE</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>2</sec></lease_duration>
        </liveliness>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <data_writer profile_name="helix.reply.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
        <resourceLimitsQos><max_samples>4096</max_samples><max_instances>64</max_instances>
          <max_samples_per_instance>64</max_samples_per_instance><allocated_samples>8</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec></max_blocking_time>
        </reliability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>2</sec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>500000000</nanosec></announcement_period>
        </liveliness>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="helix.reply.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
        <resourceLimitsQos><max_samples>4096</max_samples><max_instances>64</max_instances>
          <max_samples_per_instance>64</max_samples_per_instance><allocated_samples>8</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>2</sec></lease_duration>
        </liveliness>
      </qos>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_reader>

    <data_writer profile_name="helix.health.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>512</max_samples><max_instances>512</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance><allocated_samples>1</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
        <deadline><period><sec>3</sec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>2</sec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>500000000</nanosec></announcement_period>
        </liveliness>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="helix.health.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>512</max_samples><max_instances>512</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance><allocated_samples>1</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind></reliability>
        <deadline><period><sec>3</sec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>2</sec></lease_duration>
        </liveliness>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
    <!-- PX4's topics through its uXRCE-DDS agent (helix-px4-bridge; PX4 v1.15
         uxrce_dds_client/utilities.hpp): PX4 writes rt/fmu/out/* BEST_EFFORT, TRANSIENT_LOCAL,
         KEEP_LAST 1 and reads rt/fmu/in/* BEST_EFFORT, VOLATILE. A RELIABLE reader of PX4 would
         never match; the newest sample is all that matters either way. -->
    <data_reader profile_name="px4.out.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <durability><kind>VOLATILE</kind></durability>
        <reliability><kind>BEST_EFFORT</kind></reliability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
    <data_writer profile_name="px4.in.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <durability><kind>VOLATILE</kind></durability>
        <reliability><kind>BEST_EFFORT</kind></reliability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
  </profiles>
</dds>
