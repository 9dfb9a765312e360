#pragma once
// Real packets per scenario link in a `covernet run --netns` run: what both
// ends sent each other and how many of those the link's nftables rules
// dropped. The launcher counts them and keeps <run>/dashboard/link_packets.json
// current; the ground station's dashboard shows them and the run summary
// reports them. Wall-time measurements: never part of what run == sim compares.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace covernet::core {

inline constexpr const char* kLinkPacketsFile = "dashboard/link_packets.json";

struct LinkPackets {
  std::string link;  // the scenario key: sn_gn, gn_gateway, gateway_ground
  std::string a;     // agent ids, as the scenario's links name them
  std::string b;
  std::uint64_t sent = 0;
  std::uint64_t dropped = 0;
  friend bool operator==(const LinkPackets&, const LinkPackets&) = default;
};

nlohmann::json to_json(const std::vector<LinkPackets>& links);
// Throws std::runtime_error naming what is missing.
std::vector<LinkPackets> link_packets_from_json(const nlohmann::json& j);

// Replaces `path` atomically (a reader never sees half a file); creates its folder.
void write_link_packets(const std::filesystem::path& path, const std::vector<LinkPackets>& links);
// Empty if the file does not exist (no --netns); throws std::runtime_error if it is corrupt.
std::vector<LinkPackets> read_link_packets(const std::filesystem::path& path);

// `links` (LinkQuality JSON objects, as in dashboard/links.json) with each
// link's packets_sent, packets_dropped and packet_loss set from `packets`.
nlohmann::json with_packets(nlohmann::json links, const std::vector<LinkPackets>& packets);

}  // namespace covernet::core
