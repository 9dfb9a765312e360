#pragma once
// Piecewise-linear motion of one mobile camera through a list of waypoints at
// constant speed (per camera, optionally per leg), with optional hover times
// and a repetition mode. Turned into timed MotionSegments over [0, T] for the
// coverage evaluation (docs/model.md#camera-coverage).

#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "core/geometry/motion_segment.hpp"
#include "core/geometry/vec3.hpp"

namespace covernet::core {

enum class RepeatMode {
  none,            // stop and stay at the last waypoint
  loop,            // from the last waypoint straight back to the first, again and again
  back_and_forth,  // ping-pong: 1, 2, ..., n, n-1, ..., 1, 2, ...
};

std::string_view to_string(RepeatMode mode);
std::optional<RepeatMode> parse_repeat_mode(std::string_view text);

struct Waypoint {
  Vec3 position;
  // Hover on every arrival, including the start at the first waypoint, s.
  double dwell = 0.0;
  // Speed on the leg from this waypoint to the next (for back_and_forth also
  // on the way back along the same leg); the camera's speed if unset.
  std::optional<double> leg_speed;
};

class CameraTrajectory {
 public:
  // Before `start_time` the camera waits at the first waypoint. Throws
  // std::invalid_argument for no waypoints, speeds <= 0, negative dwell or
  // start, or non-finite values.
  CameraTrajectory(std::vector<Waypoint> waypoints, double speed, RepeatMode repeat = RepeatMode::none,
                   double start_time = 0.0);

  // Contiguous segments from t = 0 to `horizon` (the last one cut at the
  // horizon); hovers are stationary segments. Throws std::length_error beyond
  // kMaxSegments.
  std::vector<MotionSegment> segments(double horizon) const;
  Vec3 position_at(double t) const;

  // Length of one repetition (for none: of the whole path), s. Zero for a
  // camera that never moves or dwells; such a camera is stationary.
  double cycle_duration() const { return cycle_duration_; }
  const std::vector<Waypoint>& waypoints() const { return waypoints_; }
  double speed() const { return speed_; }
  RepeatMode repeat() const { return repeat_; }
  double start_time() const { return start_time_; }

  static constexpr std::size_t kMaxSegments = 50'000'000;

 private:
  std::vector<Waypoint> waypoints_;
  double speed_;
  RepeatMode repeat_;
  double start_time_;
  std::vector<MotionSegment> cycle_;  // one repetition, times relative to its start
  double cycle_duration_ = 0.0;
};

}  // namespace covernet::core
