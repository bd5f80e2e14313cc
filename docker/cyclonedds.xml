<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS for the containers of docker/compose.yaml: discovery by multicast on the
     compose network (a Linux bridge forwards it between the containers; nothing leaves the
     host). Each container has one interface, eth0, which autodetermine picks.
     Where multicast is not available (some overlay networks, the test sandbox) use unicast
     peers instead: set AllowMulticast to false, uncomment ParticipantIndex and the Peers,
     one per service name. ROS 2 robots on rmw_cyclonedds use domain 0 by default, as here. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface autodetermine="true" priority="default" multicast="default"/>
      </Interfaces>
      <AllowMulticast>spdp</AllowMulticast>
      <MaxMessageSize>65500B</MaxMessageSize>
    </General>
    <Discovery>
      <!-- <ParticipantIndex>auto</ParticipantIndex>
           <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
           <Peers>
             <Peer address="intentd"/>
             <Peer address="camera-1"/> <Peer address="camera-3"/> <Peer address="camera-8"/>
             <Peer address="youbot-1"/> <Peer address="youbot-2"/>
           </Peers> -->
    </Discovery>
  </Domain>
</CycloneDDS>
