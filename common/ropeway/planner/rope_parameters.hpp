#pragma once
// The inputs of rope placement besides the points (docs/model.md#rope-placement, paper Table 1):
// camera range r_d, rope length limit l_max, angle theta, merging coefficient q.

#include <numbers>
#include <optional>
#include <string>

namespace covernet::core {

struct RopeParameters {
  double rd = 10.0;                       // camera range [m], > 0
  double lmax = 10.0;                     // longest rope [m], > 0
  double theta = std::numbers::pi / 2.0;  // wanted angle between ropes [rad], in (0, pi]
  double q = 0.75;                        // merging coefficient, in [0, 1]

  double merge_radius() const { return q * rd; }
};

// A message naming the first bad value and its range, or nullopt.
std::optional<std::string> validate(const RopeParameters& p);

}  // namespace covernet::core
