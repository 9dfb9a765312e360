#include "core/mission/fault.hpp"

#include <algorithm>
#include <limits>

namespace covernet::core {

const char* to_string(FaultAction action) { return action == FaultAction::kill ? "kill" : "freeze"; }

namespace {
std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}
}  // namespace

std::vector<Fault> read_faults(YamlReader root, const std::vector<std::string>& agents, double time_limit,
                               const std::vector<std::string>& permanent_targets) {
  std::vector<Fault> faults;
  std::vector<YamlReader> nodes = root.optional_list("faults");
  for (YamlReader node : nodes) {
    Fault f;
    f.action =
        node.require_choice("action", {"kill", "freeze"}) == "kill" ? FaultAction::kill : FaultAction::freeze;
    YamlReader target = node.child("target");
    f.target = target.as<std::string>();
    if (std::find(agents.begin(), agents.end(), f.target) == agents.end()) {
      target.fail("no agent '" + f.target + "' in this mission (agents: " + joined(agents) + ")");
    }
    f.at = node.require<double>("at", ValueRange::closed(0.0, time_limit));
    // The key says what the time means: a killed process is restarted, a
    // frozen one resumes.
    const bool may_stay_dead =
        std::find(permanent_targets.begin(), permanent_targets.end(), f.target) != permanent_targets.end();
    if (f.action == FaultAction::kill && may_stay_dead && !node.has("restart_after")) {
      f.duration = std::numeric_limits<double>::infinity();
    } else {
      f.duration = f.action == FaultAction::kill
                       ? node.require<double>("restart_after", ValueRange::closed(0.0, 1e7))
                       : node.require<double>("duration", ValueRange::closed(0.0, 1e7));
    }
    faults.push_back(f);
  }
  for (std::size_t i = 0; i < faults.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      const Fault& a = faults[j];
      const Fault& b = faults[i];
      if (a.target != b.target) continue;
      // Zero-length windows still occupy their instant.
      const bool overlap = b.at < std::max(a.end(), a.at + 1e-9) && a.at < std::max(b.end(), b.at + 1e-9);
      if (overlap) {
        nodes[i].fail("overlaps faults[" + std::to_string(j) + "] on '" + b.target + "' ([" +
                      format_number(a.at) + ", " + format_number(a.end()) + ") and [" + format_number(b.at) +
                      ", " + format_number(b.end()) + ") s)");
      }
    }
  }
  std::stable_sort(faults.begin(), faults.end(), [](const Fault& a, const Fault& b) { return a.at < b.at; });
  return faults;
}

}  // namespace covernet::core
