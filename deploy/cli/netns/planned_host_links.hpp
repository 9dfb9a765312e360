#pragma once
// With a host plan, --netns applies a scenario link's real impairments to the
// packets between the two HOSTS its agents run on: links inside one host
// carry no real impairment (refused if they ask for one), and the links
// between one pair of hosts share one rule (refused if they ask for different ones).

#include <map>
#include <string>
#include <vector>

#include "netns/packet_loss_rules.hpp"

namespace covernet::cli {

// True if --netns would impose something on the link's real packets.
bool has_real_impairment(const core::LinkSpec& spec);

// `links` between agents rewritten as links between the hosts of `host_of`
// (agent id -> host), one per host pair. Throws std::invalid_argument naming
// the link, its agents and the host(s) for an impaired link inside one host,
// or two links between one host pair that differ in their impairments.
std::vector<HostLink> links_between_hosts(const std::vector<HostLink>& links,
                                          const std::map<std::string, std::string>& host_of);

}  // namespace covernet::cli
