#pragma once
// Everything `covernet run --netns` adds to a run: the topology (one
// namespace per process, the launcher's clock in its own; or one per host of
// a host plan), a generated Fast
// DDS profile per host in <run>/netns/, the optional Discovery Server in the
// ground station's namespace, and the scenario's real-link impairments kept
// up to date as sim time advances. Destroying it removes all of it.

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/dashboard/link_packets.hpp"
#include "core/mission/agent_spec.hpp"
#include "launch/host_plan.hpp"
#include "launch/process_group.hpp"
#include "netns/netns_fastdds_profile.hpp"
#include "netns/netns_topology.hpp"
#include "netns/packet_loss_rules.hpp"

namespace covernet::cli {

struct NetnsSessionOptions {
  NetnsDiscovery discovery = NetnsDiscovery::peers;
  bool lockstep = true;
  // Lockstep: a real outage lasts until its sim end, but at most this long in
  // wall time (the barrier would otherwise wait forever for a message held
  // behind it, and sim time could never reach the outage's end).
  std::chrono::milliseconds lockstep_outage_cap{1500};
  // --hosts: one namespace per host of the plan, holding all of its
  // processes (and the clock on the plan's clock host), instead of one per
  // process; links' impairments then apply between hosts (planned_host_links.hpp).
  std::optional<HostPlan> hosts;
};

class NetnsSession {
 public:
  // One host per agent (any mission kind); `links` are the scenario's links
  // whose real impairments apply (none for kinds without `links:`).
  // Throws NetnsError (not root, tool missing, subnet in use, a command failed).
  NetnsSession(const std::vector<core::AgentSpec>& agents, std::vector<HostLink> links,
               const std::filesystem::path& run_dir, NetnsSessionOptions options);
  ~NetnsSession();

  // `argv` (an agent's command line) run inside that agent's namespace with its profile.
  std::vector<std::string> command_for(const std::string& agent, const std::vector<std::string>& argv) const;
  // Moves the launcher's thread into the clock's namespace; returns the profile its participant must use.
  std::filesystem::path enter_clock_host();
  // Applies the real outages due at sim time `t` (call after each step).
  void at_sim_time(double t);
  // Ends lockstep outages that reached their wall-time cap (call while waiting).
  void poll();
  // Non-empty if the Discovery Server died.
  std::string failure();
  // Packets the real-link rules dropped so far (counters are read before each reload).
  std::uint64_t dropped_packets();
  // Per scenario link, packets sent both ways and how many the rules dropped, so far.
  std::vector<core::LinkPackets> link_packets();
  // Writes link_packets() to <run>/dashboard/link_packets.json (replaced
  // atomically; the ground station's dashboard and the run summary read it),
  // at most once a second unless `now`.
  void write_link_packets(bool now = false);
  const NetnsPlan& plan() const { return topology_->plan(); }

 private:
  std::filesystem::path profile_of(const std::string& host) const;
  void apply(const std::vector<bool>& down);

  NetnsSessionOptions options_;
  std::filesystem::path run_dir_;
  std::vector<HostLink> links_;
  std::map<std::string, std::string> address_of_;
  std::unique_ptr<NetnsTopology> topology_;
  std::unique_ptr<ProcessGroup> server_;  // stopped before the topology goes
  std::vector<bool> down_;                // per link, as loaded
  std::vector<int> outage_index_;         // the outage each link is in, or -1
  std::vector<std::chrono::steady_clock::time_point> down_since_;
  std::vector<bool> capped_;  // the current outage reached its wall-time cap
  std::map<std::string, std::vector<PeerRule>> loaded_;
  double last_time_ = 0.0;
  std::uint64_t dropped_before_reloads_ = 0;
  std::map<std::string, std::vector<std::string>> counted_;  // per host, the peers it counts
  std::map<std::string, std::map<std::string, PeerPackets>> packets_before_reloads_;  // host -> peer
  std::chrono::steady_clock::time_point last_packets_write_{};
};

}  // namespace covernet::cli
