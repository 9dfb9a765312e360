#include "ropeway/planner/rope_parameters.hpp"

#include <cmath>
#include <sstream>

namespace covernet::core {

std::optional<std::string> validate(const RopeParameters& p) {
  std::ostringstream m;
  if (!std::isfinite(p.rd) || p.rd <= 0.0) {
    m << "rd (camera range) must be > 0 m, got " << p.rd;
  } else if (!std::isfinite(p.lmax) || p.lmax <= 0.0) {
    m << "lmax (rope length limit) must be > 0 m, got " << p.lmax;
  } else if (!std::isfinite(p.theta) || p.theta <= 0.0 || p.theta > std::numbers::pi) {
    m << "theta must be in (0, 180] degrees, got " << p.theta * 180.0 / std::numbers::pi;
  } else if (!std::isfinite(p.q) || p.q < 0.0 || p.q > 1.0) {
    m << "q (merging coefficient) must be in [0, 1], got " << p.q;
  } else {
    return std::nullopt;
  }
  return m.str();
}

}  // namespace covernet::core
