<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS across machines on a LAN with multicast: Cyclone picks the interface.
     Set CYCLONEDDS_NETWORK_INTERFACE-like choices by editing NetworkInterface (name="eth0"). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface autodetermine="true" priority="default" multicast="default"/>
      </Interfaces>
      <AllowMulticast>default</AllowMulticast>
    </General>
    <Discovery>
      <!-- Re-announce often (default 30 s): a participant announcement lost under load
           otherwise delays the whole run's start by half a minute. -->
      <SPDPInterval>2s</SPDPInterval>
    </Discovery>
    <Internal>
      <!-- A host's VehicleStates of one tick leave in as few datagrams as fit (the backend
           flushes them once per tick; other topics leave at once). -->
      <WriteBatch>true</WriteBatch>
    </Internal>
  </Domain>
</CycloneDDS>
