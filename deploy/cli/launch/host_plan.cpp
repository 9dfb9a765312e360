#include "launch/host_plan.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "core/step/agent_roles.hpp"
#include "launch/one_host_limit.hpp"

namespace covernet::cli {

namespace {

// Everything a plan's rules are matched against.
struct Mission {
  const std::vector<core::AgentSpec>& agents;
  std::set<std::string> ids;
};

bool valid_host_name(const std::string& name) {
  if (name.empty() || name.size() > 40 || name == "switch") return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) return false;
  }
  return true;
}

// "sn12" -> ("sn", 12); no trailing number -> number -1.
std::pair<std::string, long> split_number(const std::string& id) {
  std::size_t i = id.size();
  while (i > 0 && id[i - 1] >= '0' && id[i - 1] <= '9') --i;
  if (i == id.size() || id.size() - i > 6) return {id, -1};
  return {id.substr(0, i), std::stol(id.substr(i))};
}

// The agents one `agents:` entry names: an id, or a range like sn0-sn63.
std::vector<std::string> expand_entry(const std::string& entry, const Mission& m, const std::string& where) {
  if (m.ids.count(entry) != 0) return {entry};
  const std::size_t dash = entry.find('-');
  if (dash == std::string::npos) {
    throw HostPlanError(where + ": agent '" + entry + "' is not in the scenario");
  }
  const auto [first_prefix, first] = split_number(entry.substr(0, dash));
  const auto [last_prefix, last] = split_number(entry.substr(dash + 1));
  if (first < 0 || last < 0 || first_prefix != last_prefix || first > last) {
    throw HostPlanError(where + ": '" + entry +
                        "' is neither an agent of the scenario nor a range like sn0-sn63");
  }
  std::vector<std::string> ids;
  for (long n = first; n <= last; ++n) {
    const std::string id = first_prefix + std::to_string(n);
    if (m.ids.count(id) == 0) {
      throw HostPlanError(where + ": range '" + entry + "' names agent '" + id + "', which is not in the scenario");
    }
    ids.push_back(id);
  }
  return ids;
}

std::vector<std::string> agents_of_role(const std::string& role, const Mission& m, const std::string& where) {
  std::vector<std::string> ids;
  for (const core::AgentSpec& a : m.agents) {
    if (a.role == role) ids.push_back(a.id);
  }
  if (ids.empty()) throw HostPlanError(where + ": role '" + role + "' matches no agent of the scenario");
  return ids;
}

std::vector<std::string> string_list(const YAML::Node& node, const std::string& where) {
  if (!node.IsSequence()) throw HostPlanError(where + " must be a list");
  std::vector<std::string> out;
  for (const YAML::Node& item : node) {
    if (!item.IsScalar()) throw HostPlanError(where + ": every item must be a name");
    out.push_back(item.as<std::string>());
  }
  return out;
}

void check_keys(const YAML::Node& map, const std::set<std::string>& known, const std::string& where) {
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    if (known.count(key) == 0) throw HostPlanError(where + ": unknown key '" + key + "'");
  }
}

// Places the agents one host's rules name; a second placement is an error.
void place_host(const YAML::Node& node, std::size_t index, const Mission& m, HostPlan& plan,
                std::map<std::string, std::string>& placed) {
  const std::string at = "hosts[" + std::to_string(index) + "]";
  if (!node.IsMap()) throw HostPlanError(at + " must be a map with name, and agents and/or roles");
  check_keys(node, {"name", "agents", "roles"}, at);
  if (!node["name"] || !node["name"].IsScalar()) throw HostPlanError(at + ": no name");
  PlannedHost host;
  host.name = node["name"].as<std::string>();
  if (!valid_host_name(host.name)) {
    throw HostPlanError(at + ": host name '" + host.name +
                        "' must be 1-40 letters, digits or '_' (and not 'switch')");
  }
  for (const PlannedHost& h : plan.hosts) {
    if (h.name == host.name) throw HostPlanError("host " + host.name + " is listed twice");
  }
  const std::string where = "host " + host.name;
  std::vector<std::string> ids;
  if (node["agents"]) {
    for (const std::string& e : string_list(node["agents"], where + ": agents")) {
      for (std::string& id : expand_entry(e, m, where)) ids.push_back(std::move(id));
    }
  }
  if (node["roles"]) {
    for (const std::string& r : string_list(node["roles"], where + ": roles")) {
      for (std::string& id : agents_of_role(r, m, where)) ids.push_back(std::move(id));
    }
  }
  if (ids.empty()) throw HostPlanError(where + " runs no agent (give it agents: or roles:, or drop it)");
  for (const std::string& id : ids) {
    const auto [it, fresh] = placed.emplace(id, host.name);
    if (!fresh) {
      throw HostPlanError("agent " + id + " is placed twice: on host " + it->second +
                          (it->second == host.name ? " (twice)" : " and on host " + host.name));
    }
  }
  plan.hosts.push_back(std::move(host));
}

std::string ground_station_of(const std::vector<core::AgentSpec>& agents) {
  for (const core::AgentSpec& a : agents) {
    if (a.role == core::kGroundStationRole) return a.id;
  }
  return "";
}

void check_everyone_placed(const Mission& m, const HostPlan& plan) {
  std::vector<std::string> missing;
  for (const core::AgentSpec& a : m.agents) {
    if (plan.host_of.count(a.id) == 0) missing.push_back(a.id);
  }
  if (missing.empty()) return;
  std::string list;
  for (std::size_t i = 0; i < missing.size() && i < 8; ++i) list += (i > 0 ? ", " : "") + missing[i];
  if (missing.size() > 8) list += " and " + std::to_string(missing.size() - 8) + " more";
  throw HostPlanError(std::to_string(missing.size()) + " agent" + (missing.size() == 1 ? " is" : "s are") +
                      " placed on no host: " + list);
}

void check_host_sizes(const HostPlan& plan, const std::string& server_host) {
  for (const PlannedHost& h : plan.hosts) {
    const std::string why =
        host_over_limit(h.name, h.agents.size(), h.name == plan.clock_host, h.name == server_host);
    if (!why.empty()) throw HostPlanError(why);
  }
}

HostPlan parse_checked(const YAML::Node& root, const std::vector<core::AgentSpec>& agents, bool discovery_server) {
  if (!root.IsMap()) throw HostPlanError("the plan must be a map with hosts: (and optionally clock:)");
  check_keys(root, {"hosts", "clock"}, "the plan");
  if (!root["hosts"] || !root["hosts"].IsSequence() || root["hosts"].size() == 0) {
    throw HostPlanError("the plan has no hosts: list");
  }
  Mission m{agents, {}};
  for (const core::AgentSpec& a : agents) m.ids.insert(a.id);
  HostPlan plan;
  for (std::size_t i = 0; i < root["hosts"].size(); ++i) place_host(root["hosts"][i], i, m, plan, plan.host_of);
  check_everyone_placed(m, plan);
  // Each host lists its agents in the mission's order, whatever order the rules named them in.
  for (const core::AgentSpec& a : agents) {
    for (PlannedHost& h : plan.hosts) {
      if (h.name == plan.host_of.at(a.id)) h.agents.push_back(a.id);
    }
  }
  const std::string station = ground_station_of(agents);
  if (root["clock"]) {
    plan.clock_host = root["clock"].as<std::string>();
    if (std::none_of(plan.hosts.begin(), plan.hosts.end(), [&](const PlannedHost& h) {
          return h.name == plan.clock_host;
        })) {
      throw HostPlanError("clock: host '" + plan.clock_host + "' is not one of the plan's hosts");
    }
  } else {
    plan.clock_host = station.empty() ? plan.hosts.front().name : plan.host_of.at(station);
  }
  check_host_sizes(plan, discovery_server && !station.empty() ? plan.host_of.at(station) : "");
  return plan;
}

}  // namespace

HostPlan parse_host_plan(const std::string& yaml_text, const std::string& file,
                         const std::vector<core::AgentSpec>& agents, bool discovery_server) {
  try {
    return parse_checked(YAML::Load(yaml_text), agents, discovery_server);
  } catch (const HostPlanError& e) {
    throw HostPlanError(file + ": " + e.what());
  } catch (const YAML::Exception& e) {
    throw HostPlanError(file + ": not a valid host plan: " + e.what());
  }
}

HostPlan load_host_plan(const std::string& file, const std::vector<core::AgentSpec>& agents,
                        bool discovery_server) {
  std::ifstream in(file);
  if (!in) throw HostPlanError(file + ": cannot read the host plan");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_host_plan(text.str(), file, agents, discovery_server);
}

}  // namespace covernet::cli
