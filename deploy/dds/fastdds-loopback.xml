<?xml version="1.0" encoding="UTF-8" ?>
<!-- Fast DDS, one machine: UDPv4 on 127.0.0.1 only, no shared memory (it would bypass any
     network fault injection). Loaded by yardmesh before any default QoS is read. -->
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
