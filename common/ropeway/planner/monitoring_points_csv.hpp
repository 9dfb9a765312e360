#pragma once
// Monitoring points as CSV: one point a row, `x,y,z` or `x,y` (z = 0), an
// optional header row naming the columns, blank lines and `#` comments skipped.
// A bad row is an error naming its line number.

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/geometry/vec3.hpp"

namespace covernet::core {

class PointsCsvError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Files larger than this are refused unread past it (a map of 200,000 points
// is about 6 MiB).
inline constexpr std::size_t kMaxPointsCsvBytes = std::size_t{64} << 20;

// `source` names the input in messages ("points.csv line 4: ...").
std::vector<Vec3> parse_monitoring_points(const std::string& text, const std::string& source);
std::vector<Vec3> read_monitoring_points(const std::filesystem::path& path);

// "x,y,z" header and one row per point, millimetre precision.
std::string monitoring_points_csv(const std::vector<Vec3>& points);

}  // namespace covernet::core
