#include "core/dtn/ack_timeout.hpp"

#include <algorithm>
#include <stdexcept>

namespace covernet::core {

AckTimeout AckTimeout::wall_clock(std::uint64_t fixed_steps, double rate, double dt) {
  if (!(rate > 0.0) || !(dt > 0.0)) throw std::invalid_argument("AckTimeout: rate and dt must be positive");
  AckTimeout t(fixed_steps);
  const double steps_per_wall_s = rate / dt;
  t.measured =
      MeasuredAckTimeout{std::max(static_cast<double>(fixed_steps), kInitialWallS * steps_per_wall_s)};
  return t;
}

}  // namespace covernet::core
