#include "netns/packet_loss_rules.hpp"

#include <cmath>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

namespace covernet::cli {

std::string nft_ruleset(const std::vector<PeerRule>& rules, const std::vector<std::string>& counted) {
  std::ostringstream s;
  // Declaring the table first makes the delete valid when it does not exist
  // yet; nft applies the whole script as one transaction.
  s << "table inet " << kNftTable << " {}\n"
    << "delete table inet " << kNftTable << "\n"
    << "table inet " << kNftTable << " {\n"
    << "  chain output {\n"
    << "    type filter hook output priority 0; policy accept;\n";
  // No verdict: the packet goes on to the drop rules below.
  for (const std::string& peer : counted) s << "    ip daddr " << peer << " counter\n";
  for (const PeerRule& r : rules) {
    if (!(r.loss >= 0.0 && r.loss < 1.0)) {
      throw std::invalid_argument("packet loss for " + r.peer_address + " must be in [0, 1)");
    }
    const std::string to = "    ip daddr " + r.peer_address;
    if (r.down) {
      s << to << " counter drop\n";
      continue;
    }
    // Permille: numgen's modulus must be an integer.
    const long permille = std::lround(r.loss * 1000.0);
    if (permille > 0) s << to << " numgen random mod 1000 < " << permille << " counter drop\n";
    if (r.bytes_per_second > 0)
      s << to << " limit rate over " << r.bytes_per_second << " bytes/second counter drop\n";
  }
  s << "  }\n}\n";
  return s.str();
}

std::map<std::string, std::vector<PeerRule>> host_rules(const std::vector<HostLink>& links,
                                                        const std::map<std::string, std::string>& address_of,
                                                        const std::vector<bool>& link_down) {
  std::map<std::string, std::vector<PeerRule>> rules;
  for (std::size_t i = 0; i < links.size(); ++i) {
    const HostLink& l = links[i];
    const bool down = i < link_down.size() && link_down[i];
    const auto bytes = static_cast<std::uint64_t>(l.spec.bandwidth);
    if (!down && l.spec.packet_loss <= 0.0 && bytes == 0) continue;
    for (const auto& [from, to] : {std::pair{l.a, l.b}, std::pair{l.b, l.a}}) {
      rules[from].push_back(PeerRule{address_of.at(to), l.spec.packet_loss, bytes, down});
    }
  }
  return rules;
}

std::map<std::string, std::vector<std::string>> counted_peers(
    const std::vector<HostLink>& links, const std::map<std::string, std::string>& address_of) {
  std::map<std::string, std::vector<std::string>> peers;
  for (const HostLink& l : links) {
    peers[l.a].push_back(address_of.at(l.b));
    peers[l.b].push_back(address_of.at(l.a));
  }
  return peers;
}

namespace {

// The number after `key` in `line`, or nullopt if `key` is not there.
std::optional<std::uint64_t> number_after(const std::string& line, const std::string& key) {
  const std::size_t at = line.find(key);
  if (at == std::string::npos) return std::nullopt;
  std::uint64_t n = 0;
  for (std::size_t pos = at + key.size(); pos < line.size() && line[pos] >= '0' && line[pos] <= '9'; ++pos) {
    n = n * 10 + static_cast<std::uint64_t>(line[pos] - '0');
  }
  return n;
}

std::string word_after(const std::string& line, const std::string& key) {
  const std::size_t at = line.find(key);
  if (at == std::string::npos) return "";
  const std::size_t from = at + key.size();
  return line.substr(from, line.find(' ', from) - from);
}

bool is_drop_rule(const std::string& line) {
  const std::size_t end = line.find_last_not_of(" \t\r");
  return end != std::string::npos && end >= 3 && line.compare(end - 3, 4, "drop") == 0;
}

}  // namespace

std::map<std::string, PeerPackets> peer_packets(const std::string& listing) {
  std::map<std::string, PeerPackets> packets;
  std::istringstream lines(listing);
  for (std::string line; std::getline(lines, line);) {
    const std::string peer = word_after(line, "ip daddr ");
    const auto n = number_after(line, "counter packets ");
    if (peer.empty() || !n) continue;
    if (is_drop_rule(line)) {
      packets[peer].dropped += *n;
    } else {
      packets[peer].sent += *n;
    }
  }
  return packets;
}

std::uint64_t dropped_packets(const std::string& listing) {
  std::uint64_t total = 0;
  std::istringstream lines(listing);
  for (std::string line; std::getline(lines, line);) {
    if (!is_drop_rule(line)) continue;
    if (const auto n = number_after(line, "counter packets ")) total += *n;
  }
  return total;
}

}  // namespace covernet::cli
