#pragma once
// One recorded drop of a scatter mission, as the ground station logs it, and
// its row in scatter_run.csv. Numbers are written with 17 significant digits
// so that the launcher reads back exactly what the station computed.

#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry/vec3.hpp"

namespace covernet::core {

struct ScatterDrop {
  std::uint64_t sensor = 0;  // 0-based, in command order
  std::string drone;
  std::uint64_t target_index = 0;  // candidate aimed at
  Vec3 target;
  Vec3 landed;                    // true position
  double delta = 0.0;             // realised delta of this drop
  double cumulative_delta = 0.0;  // sum over this and earlier reported drops
  double t = 0.0;                 // sim time the station recorded it
  friend bool operator==(const ScatterDrop&, const ScatterDrop&) = default;
};

// "sensor,drone,target_index,target_x,target_y,landed_x,landed_y,delta,cumulative_delta,t\n"
std::string scatter_drop_csv_header();
std::string scatter_drop_csv_row(const ScatterDrop& drop);
std::string scatter_drops_csv(const std::vector<ScatterDrop>& drops);
// Throws std::runtime_error naming the line for anything that is not such a file.
std::vector<ScatterDrop> scatter_drops_from_csv(const std::string& text);

}  // namespace covernet::core
