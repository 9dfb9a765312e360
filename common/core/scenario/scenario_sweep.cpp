#include "core/scenario/scenario_sweep.hpp"

#include <set>
#include <stdexcept>

#include "core/scenario/scenario_error.hpp"

namespace covernet::core {

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string::size_type begin = 0;
  for (;;) {
    const auto end = s.find(sep, begin);
    parts.push_back(s.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    if (end == std::string::npos) return parts;
    begin = end + 1;
  }
}

// One step of a key path: a map key, or a list index.
struct PathStep {
  std::string key;
  bool is_index = false;
  std::size_t index = 0;
};

std::vector<PathStep> parse_path(const std::string& key) {
  std::vector<PathStep> steps;
  for (const std::string& part : split(key, '.')) {
    std::string name = part;
    std::vector<std::size_t> indices;
    while (!name.empty() && name.back() == ']') {
      const auto open = name.rfind('[');
      const std::string digits =
          open == std::string::npos ? "" : name.substr(open + 1, name.size() - open - 2);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) {
        throw std::invalid_argument("bad list index in key '" + key + "'");
      }
      indices.insert(indices.begin(), std::stoul(digits));
      name.erase(open);
    }
    if (name.empty()) throw std::invalid_argument("empty name in key '" + key + "'");
    steps.push_back({name});
    for (std::size_t i : indices) steps.push_back({"", true, i});
  }
  return steps;
}

// A swept value as YAML ("0.1", "[1, 2]", "{loss: 0.5}"); a malformed one is
// bad input named by its key, not yaml-cpp's text alone.
YAML::Node load_value(const std::string& key, const std::string& value) {
  try {
    return YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(key, "--sweep " + key + ": value '" + value + "' is not valid YAML (" + e.msg + ")");
  }
}

}  // namespace

SweepAxis parse_sweep_axis(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw std::invalid_argument("--sweep '" + text +
                                "': expected KEY=V1,V2,... (e.g. links.sn_gn.loss=0,0.1)");
  }
  SweepAxis axis{text.substr(0, eq), split(text.substr(eq + 1), ',')};
  parse_path(axis.key);  // reject a malformed path now
  for (const std::string& v : axis.values) {
    if (v.empty()) throw std::invalid_argument("--sweep '" + text + "': empty value");
  }
  return axis;
}

std::string SweepSetting::label() const {
  if (assignments.empty()) return "baseline";
  std::string out;
  for (const auto& [key, value] : assignments) out += (out.empty() ? "" : ",") + key + "=" + value;
  return out;
}

std::vector<SweepSetting> sweep_grid(const std::vector<SweepAxis>& axes) {
  std::set<std::string> keys;
  for (const SweepAxis& a : axes) {
    if (!keys.insert(a.key).second) throw std::invalid_argument("--sweep: key '" + a.key + "' given twice");
  }
  std::vector<SweepSetting> grid{SweepSetting{}};
  for (const SweepAxis& a : axes) {
    std::vector<SweepSetting> next;
    for (const SweepSetting& s : grid) {
      for (const std::string& v : a.values) {
        SweepSetting t = s;
        t.assignments.emplace_back(a.key, v);
        next.push_back(std::move(t));
      }
    }
    grid = std::move(next);
  }
  return grid;
}

void apply_override(YAML::Node root, const std::string& key, const std::string& value) {
  std::vector<PathStep> steps;
  try {
    steps = parse_path(key);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(key, e.what());
  }
  YAML::Node node = root;
  std::string path;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const PathStep& step = steps[i];
    const bool last = i + 1 == steps.size();
    if (step.is_index) {
      if (!node.IsSequence() || step.index >= node.size()) {
        throw ScenarioError(path, path + ": no list item [" + std::to_string(step.index) +
                                      "] to set (from --sweep " + key + ")");
      }
      path += "[" + std::to_string(step.index) + "]";
      if (last) {
        node[step.index] = load_value(key, value);
        return;
      }
      node.reset(node[step.index]);
    } else {
      if (node.IsNull()) node = YAML::Node(YAML::NodeType::Map);
      if (!node.IsMap()) {
        throw ScenarioError(path, (path.empty() ? std::string("the document") : path) +
                                      ": is not a map, cannot set '" + step.key + "' (from --sweep " + key +
                                      ")");
      }
      path += (path.empty() ? "" : ".") + step.key;
      if (last) {
        node[step.key] = load_value(key, value);
        return;
      }
      YAML::Node child = node[step.key];
      if (!child.IsDefined() || child.IsNull()) {
        node[step.key] = YAML::Node(YAML::NodeType::Map);
      }
      node.reset(node[step.key]);
    }
  }
}

}  // namespace covernet::core
