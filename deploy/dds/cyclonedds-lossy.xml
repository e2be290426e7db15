<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS, one machine, loopback only, on a network that loses datagrams (chaos tests):
     cyclonedds-loopback.xml plus a repair of lost datagrams within a lockstep tick. Not the
     default yet: what its frequent heartbeats cost a loss-free run is not measured, and every
     other figure was taken with Cyclone's own repair timing. -->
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
    <!-- Defaults: heartbeat 100 ms, NACK delay 100 ms, rescheduled NACK 1 s, so a lost datagram
         cost a hundred ticks' time. Small yard 60, 10 % UDP loss: 34 s with the defaults, 11 s
         with these; 30 % loss: 144 s (docs/reliability.md). -->
    <Internal>
      <HeartbeatInterval min="5ms" minsched="10ms" max="100ms">20ms</HeartbeatInterval>
      <NackDelay>5ms</NackDelay>
      <AutoReschedNackDelay>50ms</AutoReschedNackDelay>
      <!-- A host's VehicleStates of one tick leave in as few datagrams as fit (the backend
           flushes them once per tick; other topics leave at once). -->
      <WriteBatch>true</WriteBatch>
    </Internal>
  </Domain>
</CycloneDDS>
