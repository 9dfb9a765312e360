#include "netns/netns_plan.hpp"

#include <set>
#include <stdexcept>

namespace covernet::cli {

const NetnsHost& NetnsPlan::host(const std::string& name) const {
  for (const NetnsHost& h : hosts) {
    if (h.name == name) return h;
  }
  if (const auto it = placed.find(name); it != placed.end() && it->second != name) return host(it->second);
  throw std::out_of_range("no host " + name + " in the network plan");
}

bool Ipv4Subnet::contains(std::uint32_t address) const {
  const std::uint32_t mask = prefix_length == 0 ? 0 : ~std::uint32_t{0} << (32 - prefix_length);
  return (address & mask) == network;
}

Ipv4Subnet parse_subnet(const std::string& cidr) {
  auto bad = [&](const std::string& why) {
    return std::invalid_argument("'" + cidr + "' is not an IPv4 subnet a.b.c.d/n: " + why);
  };
  const auto slash = cidr.find('/');
  if (slash == std::string::npos) throw bad("no /prefix length");
  std::uint32_t address = 0;
  std::size_t pos = 0;
  for (int part = 0; part < 4; ++part) {
    std::size_t used = 0;
    int value = 0;
    try {
      value = std::stoi(cidr.substr(pos, slash - pos), &used);
    } catch (const std::exception&) {
      throw bad("bad address");
    }
    if (used == 0 || value < 0 || value > 255) throw bad("bad address");
    address = address << 8 | static_cast<std::uint32_t>(value);
    pos += used;
    if (part < 3) {
      if (pos >= slash || cidr[pos] != '.') throw bad("bad address");
      ++pos;
    }
  }
  if (pos != slash) throw bad("bad address");
  std::size_t used = 0;
  int length = -1;
  try {
    length = std::stoi(cidr.substr(slash + 1), &used);
  } catch (const std::exception&) {
    throw bad("bad prefix length");
  }
  if (slash + 1 + used != cidr.size() || length < 8 || length > 30) throw bad("prefix length must be 8..30");
  Ipv4Subnet s{address, length};
  if (!s.contains(address) || (address & ~(~std::uint32_t{0} << (32 - length))) != 0) {
    throw bad("host bits set");
  }
  return s;
}

std::string format_ipv4(std::uint32_t a) {
  return std::to_string(a >> 24) + "." + std::to_string(a >> 16 & 255) + "." + std::to_string(a >> 8 & 255) +
         "." + std::to_string(a & 255);
}

NetnsPlan plan_netns(int run_id, const std::vector<std::string>& agents, const std::string& subnet) {
  std::vector<std::string> names{kClockHost};
  names.insert(names.end(), agents.begin(), agents.end());
  return plan_netns_hosts(run_id, names, {}, subnet);
}

NetnsPlan plan_netns_hosts(int run_id, const std::vector<std::string>& names,
                           const std::map<std::string, std::string>& placed, const std::string& subnet) {
  const Ipv4Subnet net = parse_subnet(subnet);
  // The network and broadcast addresses are not hosts.
  if (names.size() + 2 > net.size()) {
    throw std::invalid_argument("subnet " + subnet + " has room for " + std::to_string(net.size() - 2) +
                                " hosts, the run needs " + std::to_string(names.size()));
  }
  std::set<std::string> seen;
  NetnsPlan plan;
  plan.run_id = run_id;
  plan.prefix_length = net.prefix_length;
  const std::string prefix = kNetnsPrefix + std::to_string(run_id) + "-";
  plan.switch_netns = prefix + "switch";
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!seen.insert(names[i]).second || names[i] == "switch") {
      throw std::invalid_argument("host name '" + names[i] + "' used twice in the network plan");
    }
    NetnsHost h;
    h.name = names[i];
    h.netns = prefix + names[i];
    // Interface names have at most 15 characters: "cv" + pid (<= 7 digits) + "-" + index.
    h.veth = "cv" + std::to_string(run_id) + "-" + std::to_string(i);
    if (h.veth.size() > 15) throw std::invalid_argument("interface name " + h.veth + " too long");
    h.address = format_ipv4(net.network + static_cast<std::uint32_t>(i) + 1);
    plan.hosts.push_back(h);
  }
  for (const auto& [agent, host] : placed) {
    if (seen.count(host) == 0) throw std::invalid_argument(agent + " is placed on host " + host + ", which is not in the network plan");
  }
  plan.placed = placed;
  return plan;
}

std::optional<int> netns_run_id(const std::string& netns_name) {
  const std::string prefix = kNetnsPrefix;
  if (netns_name.rfind(prefix, 0) != 0) return std::nullopt;
  const std::size_t start = prefix.size();
  const std::size_t dash = netns_name.find('-', start);
  if (dash == std::string::npos || dash == start || dash + 1 == netns_name.size()) return std::nullopt;
  int id = 0;
  for (std::size_t i = start; i < dash; ++i) {
    const char c = netns_name[i];
    if (c < '0' || c > '9' || id > 100000000) return std::nullopt;
    id = id * 10 + (c - '0');
  }
  return id;
}

}  // namespace covernet::cli
