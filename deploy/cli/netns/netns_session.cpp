#include "netns/netns_session.hpp"

#include <unistd.h>

#include <fstream>

#include "core/io/atomic_file.hpp"
#include "core/step/agent_roles.hpp"
#include "launch/one_host_limit.hpp"
#include "launch/system_tool.hpp"
#include "netns/planned_host_links.hpp"

namespace covernet::cli {

namespace fs = std::filesystem;

namespace {

int outage_at(const core::LinkSpec& spec, double t) {
  for (std::size_t i = 0; i < spec.outages.size(); ++i) {
    if (spec.outages[i].start <= t && t < spec.outages[i].end) return static_cast<int>(i);
  }
  return -1;
}

// One namespace per process, or per host of the plan.
NetnsPlan plan_network(const std::vector<std::string>& agents, const std::optional<HostPlan>& hosts) {
  const int run_id = static_cast<int>(getpid());
  if (!hosts) return plan_netns(run_id, agents);
  std::vector<std::string> names;
  for (const PlannedHost& h : hosts->hosts) names.push_back(h.name);
  std::map<std::string, std::string> placed = hosts->host_of;
  placed[kClockHost] = hosts->clock_host;
  return plan_netns_hosts(run_id, names, placed);
}

}  // namespace

NetnsSession::NetnsSession(const std::vector<core::AgentSpec>& mission_agents, std::vector<HostLink> links,
                           const fs::path& run_dir, NetnsSessionOptions options)
    : options_(options), run_dir_(run_dir), links_(std::move(links)) {
  if (const std::string why = netns_unavailable_reason(); !why.empty()) throw NetnsError(why);
  if (options_.discovery == NetnsDiscovery::server && find_tool("fast-discovery-server").empty()) {
    throw NetnsError(
        "--discovery server needs /usr/bin/fast-discovery-server (Debian package fastdds-tools)");
  }
  remove_netns_leftovers();
  std::vector<std::string> agents;
  std::string ground_station;
  for (const core::AgentSpec& a : mission_agents) {
    agents.push_back(a.id);
    if (a.role == core::kGroundStationRole) ground_station = a.id;
  }
  NetnsPlan plan;
  try {
    plan = plan_network(agents, options_.hosts);
    if (options_.hosts) links_ = links_between_hosts(links_, options_.hosts->host_of);
  } catch (const std::invalid_argument& e) {
    throw NetnsError(e.what());
  }
  for (const NetnsHost& h : plan.hosts) address_of_[h.name] = h.address;

  // Profiles first: writing files can fail without anything to undo.
  fs::create_directories(run_dir_ / "netns");
  NetnsProfileOptions profile;
  profile.discovery = options_.discovery;
  if (options_.hosts) {
    profile.max_initial_peers_range = static_cast<int>(kParticipantsPerHost);
    profile.socket_buffer_bytes = kPlannedHostSocketBufferBytes;
  }
  for (const NetnsHost& h : plan.hosts) profile.peer_addresses.push_back(h.address);
  if (options_.discovery == NetnsDiscovery::server) {
    profile.server_address = plan.host(ground_station).address;
    core::write_file_atomically(
        run_dir_ / "netns" / "discovery-server.xml",
        netns_discovery_server_profile(profile.server_address, profile.socket_buffer_bytes));
  }
  for (const NetnsHost& h : plan.hosts) {
    profile.own_address = h.address;
    core::write_file_atomically(run_dir_ / "netns" / (h.name + ".xml"), netns_fastdds_profile(profile));
  }

  counted_ = counted_peers(links_, address_of_);
  topology_ = std::make_unique<NetnsTopology>(std::move(plan));
  down_.assign(links_.size(), false);
  outage_index_.assign(links_.size(), -1);
  down_since_.assign(links_.size(), {});
  capped_.assign(links_.size(), false);
  apply(down_);
  at_sim_time(0.0);

  if (options_.discovery == NetnsDiscovery::server) {
    server_ = std::make_unique<ProcessGroup>();
    std::vector<std::string> argv = topology_->exec_prefix(ground_station);
    argv.push_back(find_tool("fast-discovery-server"));
    argv.push_back("-x");
    argv.push_back(fs::absolute(run_dir_ / "netns" / "discovery-server.xml").string());
    server_->start("discovery-server", argv, (run_dir_ / "logs" / "discovery-server.log").string());
  }
}

NetnsSession::~NetnsSession() {
  server_.reset();
  topology_.reset();
}

// `who`: a host, or a process placed on one (all processes of a host share its profile).
fs::path NetnsSession::profile_of(const std::string& who) const {
  return fs::absolute(run_dir_ / "netns" / (topology_->plan().host(who).name + ".xml"));
}

std::vector<std::string> NetnsSession::command_for(const std::string& agent,
                                                   const std::vector<std::string>& argv) const {
  if (argv.empty() || access(argv[0].c_str(), X_OK) != 0) {
    throw NetnsError("cannot start " + agent + ": " + (argv.empty() ? "" : argv[0]) +
                     " is not an executable (is the build complete?)");
  }
  // `ip netns exec` and `env` each exec the next program in place (iproute2
  // 6.1; only `ip -b`/`-all` fork), so the agent is still the launcher's own
  // child and keeps the death signal start_child armed before the first exec.
  std::vector<std::string> wrapped = topology_->exec_prefix(agent);
  wrapped.push_back(find_tool("env"));
  wrapped.push_back("COVERNET_FASTDDS_PROFILE=" + profile_of(agent).string());
  wrapped.insert(wrapped.end(), argv.begin(), argv.end());
  return wrapped;
}

fs::path NetnsSession::enter_clock_host() {
  topology_->enter(kClockHost);
  return profile_of(kClockHost);
}

void NetnsSession::apply(const std::vector<bool>& down) {
  auto rules = host_rules(links_, address_of_, down);
  // Hosts whose rules went away get an empty table, so nothing stale stays
  // loaded; every link's ends count their packets.
  for (const auto& [host, _] : loaded_) rules.try_emplace(host);
  for (const auto& [host, _] : counted_) rules.try_emplace(host);
  for (const auto& [host, r] : rules) {
    auto it = loaded_.find(host);
    if (it != loaded_.end() && it->second == r) continue;
    if (it != loaded_.end()) {
      const std::string listing = topology_->list_rules(host);
      dropped_before_reloads_ += cli::dropped_packets(listing);
      for (const auto& [peer, p] : peer_packets(listing)) packets_before_reloads_[host][peer] += p;
    }
    const auto counted = counted_.find(host);
    topology_->load_rules(
        host, nft_ruleset(r, counted == counted_.end() ? std::vector<std::string>{} : counted->second));
    loaded_[host] = r;
  }
  down_ = down;
}

void NetnsSession::at_sim_time(double t) {
  last_time_ = t;
  std::vector<bool> down(links_.size(), false);
  const auto now = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const int o = outage_at(links_[i].spec, t);
    if (o != outage_index_[i]) {
      outage_index_[i] = o;
      down_since_[i] = now;
      capped_[i] = false;
    }
    if (o >= 0 && options_.lockstep && now - down_since_[i] >= options_.lockstep_outage_cap)
      capped_[i] = true;
    down[i] = o >= 0 && !capped_[i];
  }
  if (down != down_) apply(down);
}

void NetnsSession::poll() {
  if (options_.lockstep) at_sim_time(last_time_);
  write_link_packets();
}

std::uint64_t NetnsSession::dropped_packets() {
  std::uint64_t total = dropped_before_reloads_;
  for (const auto& [host, _] : loaded_) total += cli::dropped_packets(topology_->list_rules(host));
  return total;
}

std::vector<core::LinkPackets> NetnsSession::link_packets() {
  std::map<std::string, std::map<std::string, PeerPackets>> now = packets_before_reloads_;
  for (const auto& [host, _] : loaded_) {
    for (const auto& [peer, p] : peer_packets(topology_->list_rules(host))) now[host][peer] += p;
  }
  std::vector<core::LinkPackets> out;
  for (const HostLink& l : links_) {
    PeerPackets both = now[l.a][address_of_.at(l.b)];
    both += now[l.b][address_of_.at(l.a)];
    out.push_back({l.link, l.a, l.b, both.sent, both.dropped});
  }
  return out;
}

void NetnsSession::write_link_packets(bool now) {
  const auto t = std::chrono::steady_clock::now();
  if (!now && t - last_packets_write_ < std::chrono::seconds(1)) return;
  last_packets_write_ = t;
  core::write_link_packets(run_dir_ / core::kLinkPacketsFile, link_packets());
}

std::string NetnsSession::failure() {
  if (!server_) return "";
  if (auto f = server_->first_failure()) return "the Discovery Server stopped: " + f->description;
  return "";
}

}  // namespace covernet::cli
