#include "launch/one_host_limit.hpp"

#include "netns/netns_plan.hpp"

namespace covernet::cli {

std::size_t run_processes(std::size_t agents) { return agents + 1; }

std::size_t one_host_limit(bool netns) {
  if (!netns) return kParticipantsPerHost;
  // The subnet's network and broadcast addresses are not hosts (plan_netns).
  return static_cast<std::size_t>(parse_subnet(kNetnsSubnet).size() - 2);
}

std::string too_large_for_one_host(std::size_t agents, bool netns) {
  const std::size_t needed = run_processes(agents);
  const std::size_t limit = one_host_limit(netns);
  if (needed <= limit) return "";
  const std::string count = std::to_string(needed) + (netns ? " hosts" : " DDS participants on this host");
  const std::string room = netns ? "the --netns subnet " + std::string(kNetnsSubnet) + " has addresses for"
                                 : "one host runs in one domain (participant ids 0-" +
                                       std::to_string(limit - 1) +
                                       " of Fast DDS's port layout; deploy/fastdds/README.md)";
  return "the mission needs " + count + " (" + std::to_string(agents) +
         " agent processes and the launcher's clock), more than the " + std::to_string(limit) + " " + room +
         "; run it across several hosts: split the agents across hosts with a Discovery Server and start "
         "only the clock here with `covernet run --no-spawn`, see docs/deploy.md (\"Several machines\")";
}

std::string host_over_limit(const std::string& host, std::size_t agents, bool clock, bool discovery_server) {
  const std::size_t participants = agents + (clock ? 1 : 0) + (discovery_server ? 1 : 0);
  if (participants <= kParticipantsPerHost) return "";
  std::string parts = std::to_string(agents) + " agents";
  if (clock && discovery_server) parts += ", the launcher's clock and the Discovery Server";
  else if (clock) parts += " and the launcher's clock";
  else if (discovery_server) parts += " and the Discovery Server";
  return "host " + host + " runs " + std::to_string(participants) + " DDS participants (" + parts +
         "), more than the " + std::to_string(kParticipantsPerHost) + " one host runs (participant ids 0-" +
         std::to_string(kParticipantsPerHost - 1) + " of Fast DDS's port layout); move agents to another host";
}

}  // namespace covernet::cli
