<?xml version="1.0" encoding="UTF-8" ?>
<!-- Fast DDS across machines on a LAN with multicast discovery: UDPv4 on every interface. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>yard_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="yard_lan" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>yard_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
