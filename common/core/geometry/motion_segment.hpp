#pragma once
// One piece of piecewise-linear motion: a camera or UAV moves at constant
// velocity from `from` at t_begin to `to` at t_end (from == to: it hovers;
// t_end may be infinite for a hover without end). Agents publish their current
// segment as telemetry, so peers can place them at any instant it covers.

#include "core/geometry/vec3.hpp"

namespace covernet::core {

struct MotionSegment {
  double t_begin = 0.0;
  double t_end = 0.0;
  Vec3 from;
  Vec3 to;

  double duration() const { return t_end - t_begin; }
  bool is_stationary() const { return from == to; }
  // Position at t, clamped to the segment's time span.
  Vec3 position_at(double t) const {
    if (!(t_end > t_begin) || t <= t_begin) return from;
    if (t >= t_end) return to;
    return from + ((t - t_begin) / (t_end - t_begin)) * (to - from);
  }
  friend bool operator==(const MotionSegment&, const MotionSegment&) = default;
};

}  // namespace covernet::core
