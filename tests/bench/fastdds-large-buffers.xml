<?xml version="1.0" encoding="UTF-8" ?>
<!-- For bench_transport only (YARD_FASTDDS_PROFILE): deploy/dds/fastdds-loopback.xml with 4 MiB
     socket buffers. Without them the lockstep tick from 4 host processes over Fast DDS never
     completes (datagrams overflow the 212 KiB default receive buffer; docs/vendor-issues.md,
     "One datagram per sample and reader"). Not a deploy profile: whole runs pass with the
     system's buffers, and Linux caps larger requests at net.core.rmem_max silently. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>yard_udp_loopback</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="yard_loopback" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>yard_udp_loopback</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
