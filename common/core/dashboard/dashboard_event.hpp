#pragma once
// One thing the dashboard shows changing: a JSON object with a sequence
// number, a `kind` ("mission", "telemetry", "counters", "mscr", "block",
// "link", "end"; a scatter mission adds "drop", a ropeway mission "coverage",
// "points" and "camera_lost") and the sim time it
// happened at, plus the kind's own fields. The same line goes to the live
// stream and to the run's event log, so a replay sees exactly what the page saw.

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace covernet::core {

struct DashboardEvent {
  std::uint64_t seq = 0;  // set by the hub, 1-based, increasing
  std::string kind;
  double t = 0.0;
  nlohmann::json fields = nlohmann::json::object();  // the kind's own data
};

// {"seq":..,"kind":..,"t":..,<fields>} on one line.
std::string to_json_line(const DashboardEvent& event);
// Throws std::invalid_argument naming what is wrong (not an object, missing
// or mistyped seq/kind/t).
DashboardEvent event_from_json_line(const std::string& line);

}  // namespace covernet::core
