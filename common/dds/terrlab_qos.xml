<?xml version="1.0" encoding="UTF-8"?>
<!-- QoS of every TerrLab DDS entity. Code picks profiles by name; tune here, not in code.
     Lockstep traffic is RELIABLE. Completeness does not depend on acknowledgements (the lockstep counts do
     that, lockstep_participant.h): the heartbeat only lets a writer drop acknowledged samples from its
     KEEP_ALL history and repairs lost UDP packets. With the 3 s default the 400-sample history filled and
     the barrier stalled (../shared/docs/TOOLCHAIN.md); every 5 ms, each writer's heartbeat and each reader's
     answer were two wake-ups more per writer and reader every 5 ms. Every 50 ms with a 20000-sample history:
     the default loop 0.80x the wall time and 0.85x the CPU of 5 ms, same bytes (200 ms gained nothing more). -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>terrlab_udpv4</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <!-- Default transports of Fast DDS: shared memory between processes of one host, UDPv4 otherwise. -->
    <participant profile_name="terrlab_shm">
      <rtps>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- UDPv4 only (no shared memory): what crosses hosts, and the check that results do not depend on it. -->
    <participant profile_name="terrlab_udp">
      <rtps>
        <userTransports>
          <transport_id>terrlab_udpv4</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- Data and clock topics: every sample must arrive, in order, none dropped. -->
    <data_writer profile_name="terrlab_stream_writer">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>20000</max_samples><max_samples_per_instance>20000</max_samples_per_instance></resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>5</sec></max_blocking_time>
        </reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
        <initialHeartbeatDelay><sec>0</sec><nanosec>0</nanosec></initialHeartbeatDelay>
      </times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="terrlab_stream_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <times>
        <initialAcknackDelay><sec>0</sec><nanosec>0</nanosec></initialAcknackDelay>
        <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
      </times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- Durable topics (SensorInfo, ScenarioConfig, ParticipantStatus): late joiners get the last 64 samples
         of every writer -- every sensor's SensorInfo (one writer writes them all at step 0), every state of a
         participant. A depth of 1 lost a sensor's SensorInfo under load: the second write replaced the first
         in the history before a reader had it (multihost_test, discovery server, load 23). -->
    <data_writer profile_name="terrlab_durable_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>5</sec></max_blocking_time>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>20000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
      </times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="terrlab_durable_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <initialAcknackDelay><sec>0</sec><nanosec>0</nanosec></initialAcknackDelay>
        <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
      </times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
  </profiles>
</dds>
