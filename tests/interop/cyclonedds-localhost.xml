<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS settings that meet covernet's default Fast DDS profile
  (deploy/fastdds/covernet-localhost.xml: UDP on 127.0.0.1 only, no multicast,
  discovery by unicast to participant ids 0..119 on 127.0.0.1). Cyclone then
  has to do the same: no multicast, the loopback interface, and the unicast
  peer 127.0.0.1 probed at the discovery ports of participant indices 0..119
  (7400 + 250 * domain + 10 + 2 * index, the port formula both use).
  Use it with CYCLONEDDS_URI=file://PATH (docs/interoperability.md).
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>119</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
