<?xml version="1.0" encoding="UTF-8"?>
<!--
  covernet profile for one machine of a multi-machine mission (docs/deploy.md).
  Copy it to every machine and replace:
    192.0.2.21  this machine's address on the network the machines share (three places);
    192.0.2.10  the ground station machine's address, where fast-discovery-server listens.
  UDPv4 only, bound to that one interface, no multicast, discovery through the
  Discovery Server (server id 0, hence the prefix below), port 11811.
  This is the same profile `covernet run` generates for each namespace when it
  runs with network namespaces and a Discovery Server (see <run>/netns/*.xml). QoS stays in code (common/dds/qos.cpp).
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
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator><udpv4><address>192.0.2.10</address><port>11811</port></udpv4></locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
            <!-- Lossy radio links also drop discovery traffic: a long lease, frequent announcements. -->
            <leaseDuration><sec>60</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>192.0.2.21</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
        </builtin>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>192.0.2.21</address></udpv4></locator>
        </defaultUnicastLocatorList>
      </rtps>
    </participant>
  </profiles>
</dds>
