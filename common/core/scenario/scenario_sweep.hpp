#pragma once
// The grid of an experiment sweep: `--sweep KEY=V1,V2,...` for any scenario key
// path (dotted map keys, `[i]` for list items, e.g. links.sn_gn.loss or
// faults[0].at). Overrides are written into the YAML document before the
// scenario is validated, so a bad key or value fails with the scenario's own
// message naming it.

#include <yaml-cpp/yaml.h>

#include <string>
#include <utility>
#include <vector>

namespace covernet::core {

struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};

// Parses "KEY=V1,V2,..."; throws std::invalid_argument saying what is wrong.
SweepAxis parse_sweep_axis(const std::string& text);

// One point of the grid: a value for every axis, in axis order.
struct SweepSetting {
  std::vector<std::pair<std::string, std::string>> assignments;  // key, value
  // "links.sn_gn.loss=0.1,sn.batch=5" (also the setting's folder name).
  std::string label() const;
};

// Every combination; the first axis varies slowest, so the first setting
// (every axis at its first value) is the baseline the others are compared to.
// No axes: one setting without assignments. Throws std::invalid_argument if
// two axes name the same key.
std::vector<SweepSetting> sweep_grid(const std::vector<SweepAxis>& axes);

// Sets `key` to `value` (parsed as a YAML scalar) in `root`, creating missing
// maps on the way. Throws ScenarioError naming the key if the path runs into
// a value that is not a map, or a list index out of range.
void apply_override(YAML::Node root, const std::string& key, const std::string& value);

}  // namespace covernet::core
