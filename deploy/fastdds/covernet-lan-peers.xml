<?xml version="1.0" encoding="UTF-8"?>
<!--
  covernet profile for one machine of a multi-machine mission WITHOUT a
  Discovery Server: what a deployment with DDS Security uses, since
  DDS Security with Fast DDS 2.9's Discovery Server does not work
  (docs/security.md, "No Discovery Server"). Copy it to every machine and replace:
    192.0.2.21  this machine's address on the network the machines share (three places);
    the initial peers list: one locator per machine of the mission (this one
    may stay in the list), the two below are examples.
  UDPv4 only, bound to that one interface, no multicast; each participant
  announces itself to participant ids 0-3 (maxInitialPeersRange) on every
  listed machine, so a machine runs at most four covernet processes (an agent,
  or the ground station and the clock). QoS stays in code (common/dds/qos.cpp).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>covernet_udp_host</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>192.0.2.21</address></interfaceWhiteList>
        <maxInitialPeersRange>4</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="covernet_participant" is_default_profile="true">
      <rtps>
        <name>covernet</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>covernet_udp_host</transport_id></userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SIMPLE</discoveryProtocol>
            <!-- Lossy radio links also drop discovery traffic: a long lease, frequent announcements. -->
            <leaseDuration><sec>60</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>192.0.2.21</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>192.0.2.10</address></udpv4></locator>
            <locator><udpv4><address>192.0.2.22</address></udpv4></locator>
          </initialPeersList>
        </builtin>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>192.0.2.21</address></udpv4></locator>
        </defaultUnicastLocatorList>
      </rtps>
    </participant>
  </profiles>
</dds>
