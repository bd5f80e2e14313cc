<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS on loopback only, for tests and single-host runs in sandboxes without
     multicast: unicast discovery to 127.0.0.1, one port pair per participant
     (ParticipantIndex=auto; without it no two processes find each other). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>50</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
