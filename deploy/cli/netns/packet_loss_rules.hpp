#pragma once
// Real-network impairments of `covernet run --netns`: the nftables ruleset
// that imposes a link's packet loss, bandwidth cap and outage in one host's
// namespace (the links come from the mission kind's plan). Pure text
// generation; netns_topology loads the result with `nft -f`.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/mission/mission_plan.hpp"

namespace covernet::cli {

// One scenario link between two hosts, from the mission kind's plan.
using HostLink = core::HostLink;

// What one host does to the packets it sends to one peer.
struct PeerRule {
  std::string peer_address;
  double loss = 0.0;                   // drop this fraction at random
  std::uint64_t bytes_per_second = 0;  // 0: no cap; above it, packets are dropped
  bool down = false;                   // drop everything (a real outage)
  bool operator==(const PeerRule&) const = default;
};

// The nftables table every host namespace gets, replaced atomically on each load.
inline constexpr const char* kNftTable = "covernet";

// A complete `nft -f` script that replaces table inet covernet with an output
// chain holding `rules`. Loss is applied on the sender's side, so a link with
// loss p loses p of the packets in each direction. Every address in
// `counted_peers` first gets a rule that only counts (what was sent to it,
// before any drop). Throws std::invalid_argument for a loss outside [0, 1).
std::string nft_ruleset(const std::vector<PeerRule>& rules,
                        const std::vector<std::string>& counted_peers = {});

// The peers each host counts its packets to: both ends of every link.
std::map<std::string, std::vector<std::string>> counted_peers(
    const std::vector<HostLink>& links, const std::map<std::string, std::string>& address_of);

// Packets one host sent towards one peer, and how many of them its rules dropped.
struct PeerPackets {
  std::uint64_t sent = 0;
  std::uint64_t dropped = 0;
  PeerPackets& operator+=(const PeerPackets& o) {
    sent += o.sent;
    dropped += o.dropped;
    return *this;
  }
};

// Per peer address, from an `nft list table` listing of nft_ruleset's rules:
// `sent` from the counting rule, `dropped` summed over the drop rules.
std::map<std::string, PeerPackets> peer_packets(const std::string& listing);

// The rules of every host that has any, given the addresses of the hosts and
// which of the links are down now (indices into `links`).
std::map<std::string, std::vector<PeerRule>> host_rules(const std::vector<HostLink>& links,
                                                        const std::map<std::string, std::string>& address_of,
                                                        const std::vector<bool>& link_down);

// The packets the rules dropped, summed over the drop rules' counters of an `nft list` listing.
std::uint64_t dropped_packets(const std::string& listing);

}  // namespace covernet::cli
