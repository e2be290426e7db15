<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS, one machine with many participants (one process per vehicle): loopback as in
     cyclonedds-loopback.xml, plus two settings for the square of the participants' traffic.
     The receive buffers are as large as net.core.rmem_max allows, up to 4 MB (Debian's
     default allows 208 kB: sysctl -w net.core.rmem_max=4194304). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1" multicast="true"/>
      </Interfaces>
      <AllowMulticast>true</AllowMulticast>
    </General>
    <Discovery>
      <SPDPInterval>1s</SPDPInterval>
    </Discovery>
    <Internal>
      <WriteBatch>true</WriteBatch>
      <!-- Every participant hears every other's batch each tick: with 70 of them the default
           buffer overflows (the kernel's RcvbufErrors) and each lost datagram waits for a repair. -->
      <SocketReceiveBufferSize min="default" max="4MB"/>
      <!-- Each heartbeat asking for an answer makes every reader of the writer send an
           ACKNACK; at the default 100 ms these are most datagrams sent. Lockstep resends a
           stalled tick's samples every 500 ms anyway. -->
      <HeartbeatInterval min="5ms" minsched="20ms" max="8s">1s</HeartbeatInterval>
    </Internal>
  </Domain>
</CycloneDDS>
