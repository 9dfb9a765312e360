#pragma once
// Discovery through a Discovery Server on this host, for missions too large
// for every participant to meet every other one by initial peers (start-up
// grew to tens of seconds with 67 processes): the launcher starts
// fast-discovery-server on 127.0.0.1 and a free UDP port, and every process of
// the run loads a client profile (shared memory and UDP on 127.0.0.1 as
// deploy/fastdds/covernet-localhost.xml, discovery through the server)
// written to <run>/fastdds/. A client then learns only of the participants it
// shares a topic with.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "launch/process_group.hpp"

namespace covernet::cli {

// The missions from this many agents on use a Discovery Server by default.
inline constexpr std::size_t kServerDiscoveryFromAgents = 24;
// Their DDS heartbeat (unless $COVERNET_HEARTBEAT_MS says otherwise): with
// 64 SNs on two cores, 50 ms instead of 10 ms cut the CPU per step by about an
// eighth and the context switches by a quarter (docs/BENCHMARKS.md, "Swarms");
// a lost sample waits up to one period longer for its repair.
inline constexpr std::uint32_t kSwarmHeartbeatMs = 50;
// How often a client announces itself to the server until it has the
// server's DATA(p) (Fast DDS 2.9 `clientAnnouncementPeriod`, default 450 ms).
// The same timer is the only place a client matches its EDP endpoints with
// the server's, so no endpoint of a client is announced before that timer's
// first expiry: with 50 ms, a 16-SN mission's median wait from "endpoints
// made" to "links matched" fell from 1.03 to 0.25 s (docs/BENCHMARKS.md,
// "Swarms"). The timer stops once the server is matched, so it costs nothing
// afterwards. The server's own period (its discovery routine's interval while
// anything is unacknowledged) stays at 450 ms: 50 ms there cost ~13 % more CPU
// per step with 64 SNs and gained nothing measurable.
inline constexpr std::uint32_t kClientAnnouncementMs = 50;

// The client and server profiles for a server on 127.0.0.1:`port`.
std::string localhost_client_profile(int port);
std::string localhost_server_profile(int port);

class LocalDiscoveryServer {
 public:
  // Throws std::runtime_error if fast-discovery-server is missing or the
  // profiles cannot be written.
  explicit LocalDiscoveryServer(const std::filesystem::path& run_dir);
  // The profile every process of the run loads ($COVERNET_FASTDDS_PROFILE).
  const std::filesystem::path& client_profile() const { return client_profile_; }
  int port() const { return port_; }

 private:
  int port_ = 0;
  std::filesystem::path client_profile_;
  ProcessGroup server_;
};

}  // namespace covernet::cli
