<?xml version="1.0" encoding="UTF-8"?>
<!--
  Profile of the Fast DDS Discovery Server of a multi-machine mission, on the
  ground station's machine (docs/deploy.md):
    fast-discovery-server -x /etc/covernet/discovery-server.xml
  Replace 192.0.2.10 by the ground station machine's address (three places).
  SERVER with the prefix of server id 0 (the one covernet-lan-client.xml names),
  UDPv4 bound to that one interface, port 11811. Without this file the tool adds
  shared memory and loopback and answers the ground station, a client on the same
  machine, on 127.0.0.1, where that client does not listen: it never joins.
  It is the profile `covernet run` generates in <run>/netns/discovery-server.xml
  for its emulated hosts with server discovery.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>covernet_udp_server</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>192.0.2.10</address></interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="covernet_discovery_server" is_default_profile="true">
      <rtps>
        <prefix>44.53.00.5f.45.50.52.4f.53.49.4d.41</prefix>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>covernet_udp_server</transport_id></userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SERVER</discoveryProtocol>
            <leaseDuration><sec>60</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>192.0.2.10</address><port>11811</port></udpv4></locator>
          </metatrafficUnicastLocatorList>
        </builtin>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>192.0.2.10</address></udpv4></locator>
        </defaultUnicastLocatorList>
      </rtps>
    </participant>
  </profiles>
</dds>
