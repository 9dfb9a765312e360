// libFuzzer target: any bytes as a monitoring-points CSV (plan-ropes,
// ropeway scenarios). Bad input must be a PointsCsvError naming the line.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ropeway/planner/monitoring_points_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto points = covernet::core::parse_monitoring_points(text, "fuzz.csv");
    if (points.empty()) __builtin_trap();  // documented: never an empty list
  } catch (const covernet::core::PointsCsvError&) {
  }
  return 0;
}
