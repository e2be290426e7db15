<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS, one machine: loopback only. multicast="true" matters: without it Cyclone
     treats lo as unicast-only and caps discovery at 10 participants. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1" multicast="true"/>
      </Interfaces>
      <AllowMulticast>true</AllowMulticast>
    </General>
    <Discovery>
      <!-- Re-announce often (default 30 s): a participant announcement lost under load
           otherwise delays the whole run's start by half a minute. -->
      <SPDPInterval>1s</SPDPInterval>
    </Discovery>
    <!-- Repair a lost datagram within a lockstep tick, not a tenth of a second later: the
         defaults (heartbeat 100 ms, NACK delay 100 ms) made one small-yard run under 10 %
         UDP loss take 34 s, with these 11 s; at 30 % loss 144 s (docs/reliability.md). -->
    <Internal>
      <HeartbeatInterval min="5ms" minsched="10ms" max="100ms">20ms</HeartbeatInterval>
      <NackDelay>5ms</NackDelay>
      <AutoReschedNackDelay>50ms</AutoReschedNackDelay>
    </Internal>
  </Domain>
</CycloneDDS>
