<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS where multicast is blocked: unicast discovery to a list of peer hosts.
     YARD_DDS_PEER_1..6 name the hosts (addresses or names); unset ones default to
     127.0.0.1. Add Peer lines for more hosts. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <!-- Re-announce often (default 30 s): a lost announcement otherwise delays the start. -->
      <SPDPInterval>2s</SPDPInterval>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>120</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="${YARD_DDS_PEER_1:-127.0.0.1}"/>
        <Peer address="${YARD_DDS_PEER_2:-127.0.0.1}"/>
        <Peer address="${YARD_DDS_PEER_3:-127.0.0.1}"/>
        <Peer address="${YARD_DDS_PEER_4:-127.0.0.1}"/>
        <Peer address="${YARD_DDS_PEER_5:-127.0.0.1}"/>
        <Peer address="${YARD_DDS_PEER_6:-127.0.0.1}"/>
      </Peers>
    </Discovery>
    <Internal>
      <!-- A host's VehicleStates of one tick leave in as few datagrams as fit (the backend
           flushes them once per tick; other topics leave at once). -->
      <WriteBatch>true</WriteBatch>
    </Internal>
  </Domain>
</CycloneDDS>
