#pragma once
// The Fast DDS profile of one host in `covernet run --netns`, generated into
// the run folder: UDPv4 only (shared memory would bypass the veths and the
// loss rules), bound to the host's own address, no multicast, and discovery
// either by initial peers (every host's address) or through a Discovery
// Server. Writer and reader QoS stay in code (common/dds/qos.cpp).

#include <string>
#include <vector>

namespace covernet::cli {

enum class NetnsDiscovery { peers, server };

// The Discovery Server's port and the GUID prefix `fast-discovery-server -i 0` uses.
inline constexpr int kDiscoveryServerPort = 11811;
inline constexpr const char* kDiscoveryServerPrefix = "44.53.00.5f.45.50.52.4f.53.49.4d.41";

struct NetnsProfileOptions {
  std::string own_address;
  NetnsDiscovery discovery = NetnsDiscovery::peers;
  std::vector<std::string> peer_addresses;  // peers: every host's address (own included)
  std::string server_address;               // server: where fast-discovery-server listens
  // Packet loss also drops discovery traffic: a lease far above the
  // announcement period keeps a lossy peer from being declared gone.
  int lease_duration_s = 60;
  int announcement_period_s = 1;
  // Participant ids initial peers reach on each address: a few for one
  // process per host, the one-host limit's ids when a host plan puts many on one.
  int max_initial_peers_range = 4;
  // SO_SNDBUF / SO_RCVBUF of the UDP sockets, 0: Fast DDS's default. A host
  // of many processes needs more: with 70 on one, the clock's, the ground
  // station's and the Discovery Server's sockets overflowed by the hundred thousand.
  int socket_buffer_bytes = 0;
};

// The socket buffers of the hosts of a host plan (the kernel caps them at net.core.rmem_max / wmem_max).
inline constexpr int kPlannedHostSocketBufferBytes = 4 << 20;

// The XML text, defining participant profile covernet_participant.
std::string netns_fastdds_profile(const NetnsProfileOptions& options);

// The profile for `fast-discovery-server -x FILE` at `address`: a SERVER with
// our prefix on port kDiscoveryServerPort, UDPv4 bound to that address only.
// Without it the tool adds shared memory and loopback, and a client in the
// same namespace (the ground station) is answered on 127.0.0.1, where it does
// not listen.
std::string netns_discovery_server_profile(const std::string& address, int socket_buffer_bytes = 0);

}  // namespace covernet::cli
