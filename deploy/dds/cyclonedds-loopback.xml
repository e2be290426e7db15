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
    <Internal>
      <!-- A host's VehicleStates of one tick leave in as few datagrams as fit (the backend
           flushes them once per tick; other topics leave at once). -->
      <WriteBatch>true</WriteBatch>
    </Internal>
  </Domain>
</CycloneDDS>
