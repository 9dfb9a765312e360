#pragma once
// How long a hop waits for a custody ack before it sends a bundle again: a
// fixed number of steps in `covernet sim` and lockstep (where an ack always
// takes two), or, on the wall clock, what each link's measured round trip needs.

#include <cstdint>
#include <optional>

namespace covernet::core {

struct MeasuredAckTimeout {
  double initial_steps = 0.0;  // before a link's first round trip is measured
  unsigned max_backoff = 6;    // doublings of one bundle's timeout while it goes unacknowledged
};

struct AckTimeout {
  AckTimeout(std::uint64_t steps = 2) : fixed_steps(steps) {}  // NOLINT: a plain step count is the fixed kind

  // The floor in both kinds: an ack cannot come back in fewer steps.
  std::uint64_t fixed_steps;
  std::optional<MeasuredAckTimeout> measured;

  // The timeout of a clock ticking `rate` sim seconds per wall second with
  // steps of `dt`: measured, starting from kInitialWallS of wall time.
  static AckTimeout wall_clock(std::uint64_t fixed_steps, double rate, double dt);
  // Before any sample: RFC 6298 says 1 s for the Internet; a DDS round trip
  // between processes on one LAN is milliseconds even under load.
  static constexpr double kInitialWallS = 0.25;
};

}  // namespace covernet::core
