<?xml version="1.0" encoding="UTF-8" ?>
<!-- PX4 v1.15's uXRCE-DDS agent as DDS sees it, for helix_test_px4_bridge, written from PX4's
     src/modules/uxrce_dds_client/utilities.hpp (not from helix's deploy/qos): its writers of
     rt/fmu/out/* BEST_EFFORT, TRANSIENT_LOCAL, KEEP_LAST (depth 0 omitted on the wire, so Fast
     DDS's default 1); its readers of rt/fmu/in/* BEST_EFFORT, VOLATILE, KEEP_LAST 2 x the uORB
     queue length (1 for the setpoints, 8 for vehicle_command). The participant is Fast DDS's
     default (UDPv4 and shared memory). -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="px4.agent">
      <rtps><name>px4_micro_xrce_dds</name></rtps>
    </participant>
    <data_writer profile_name="px4.agent.out.writer">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>BEST_EFFORT</kind></reliability>
      </qos>
    </data_writer>
    <data_reader profile_name="px4.agent.in.reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>2</depth></historyQos></topic>
      <qos>
        <durability><kind>VOLATILE</kind></durability>
        <reliability><kind>BEST_EFFORT</kind></reliability>
      </qos>
    </data_reader>
    <data_reader profile_name="px4.agent.command.reader">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos></topic>
      <qos>
        <durability><kind>VOLATILE</kind></durability>
        <reliability><kind>BEST_EFFORT</kind></reliability>
      </qos>
    </data_reader>
  </profiles>
</dds>
