<?xml version="1.0" encoding="UTF-8" ?>
<!-- Fast DDS, one machine, on a network that loses datagrams (chaos tests): fastdds-loopback.xml
     (UDPv4 on 127.0.0.1 only, no shared memory, which would bypass the loss) plus a repair of a
     lost datagram within a few lockstep ticks. A reliable Fast DDS reader asks for what it
     missed only when a heartbeat tells it (yardmesh's default heartbeat is 250 ms, Fast DDS's
     own 3 s), and both sides then wait 5 ms by default before answering. Small yard 40
     orchestrated seed 8, 3 agent hosts, 10 % UDP loss: 287 s with a 20 ms heartbeat, 155 s
     with 10 ms, 691 s with 5 ms (more heartbeats, more of them lost, more CPU); with the
     250 ms default it had reached only tick 1,091 of about 11,750 after 5 minutes
     (docs/reliability.md). Only for bounded test runs: every heartbeat also announces the
     history's missing sequence numbers as GAPs, which Fast DDS 2.9 readers handle one number
     (and one system call) at a time, so a long drained run slows to a crawl as they add up. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>yard_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="yard_lossy" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>yard_udp_loopback</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
    <data_writer profile_name="yard_lossy_writer" is_default_profile="true">
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
        <nackSupressionDuration><sec>0</sec><nanosec>0</nanosec></nackSupressionDuration>
      </times>
    </data_writer>
    <data_reader profile_name="yard_lossy_reader" is_default_profile="true">
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
      </times>
    </data_reader>
  </profiles>
</dds>
