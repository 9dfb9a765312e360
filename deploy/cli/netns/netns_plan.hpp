#pragma once
// The layout of a `covernet run --netns` network: one network namespace per
// process ("host"), or per host of a host plan (--hosts), plus one holding the bridge, their names (all carrying a
// run-specific prefix, so leftovers of a crashed run can be found) and the
// hosts' addresses. Pure: computing the plan touches nothing.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace covernet::cli {

// The default subnet. It exists only inside the run's namespaces; the
// launcher still refuses to start if its own namespace uses it.
inline constexpr const char* kNetnsSubnet = "10.77.0.0/24";
// Every namespace and interface of a run starts with this, then the launcher's pid.
inline constexpr const char* kNetnsPrefix = "covernet-";
// The host the launcher (the lockstep clock's participant) lives in.
inline constexpr const char* kClockHost = "clock";

struct NetnsHost {
  std::string name;     // agent id, or kClockHost
  std::string netns;    // e.g. covernet-4242-gn0
  std::string veth;     // the bridge-side end, in the switch namespace (<= 15 chars)
  std::string address;  // e.g. 10.77.0.3
};

struct NetnsPlan {
  int run_id = 0;            // the launcher's pid
  std::string switch_netns;  // holds the bridge and every bridge-side veth end
  std::string bridge = "br0";
  std::string host_interface = "eth0";  // the host end of each veth, inside the host's namespace
  int prefix_length = 24;
  std::vector<NetnsHost> hosts;  // kClockHost first, then the agents in the order given
  // With a host plan: agent id -> the host it runs on (the clock's under kClockHost).
  std::map<std::string, std::string> placed;

  // A host by its name, or by an agent placed on it; throws std::out_of_range.
  const NetnsHost& host(const std::string& name) const;
  std::string cidr(const NetnsHost& h) const { return h.address + "/" + std::to_string(prefix_length); }
};

// An IPv4 subnet "a.b.c.d/n".
struct Ipv4Subnet {
  std::uint32_t network = 0;  // host byte order
  int prefix_length = 0;
  bool contains(std::uint32_t address) const;
  std::uint64_t size() const { return std::uint64_t{1} << (32 - prefix_length); }
};
// Throws std::invalid_argument naming the text if it is not a subnet.
Ipv4Subnet parse_subnet(const std::string& cidr);
std::string format_ipv4(std::uint32_t address);

// Hosts get the subnet's addresses .1, .2, … in order (clock first). Throws
// std::invalid_argument if the subnet has too few addresses or a name repeats.
NetnsPlan plan_netns(int run_id, const std::vector<std::string>& agents,
                     const std::string& subnet = kNetnsSubnet);

// A host plan's network: one namespace per host (named as given, in order),
// with `placed` (agent id -> host, the clock under kClockHost) saying who runs
// where. Throws as plan_netns, and if a placement names no host of the list.
NetnsPlan plan_netns_hosts(int run_id, const std::vector<std::string>& hosts,
                           const std::map<std::string, std::string>& placed,
                           const std::string& subnet = kNetnsSubnet);

// The launcher pid in a namespace name made by plan_netns, or nullopt if the
// name is not one of ours.
std::optional<int> netns_run_id(const std::string& netns_name);

}  // namespace covernet::cli
