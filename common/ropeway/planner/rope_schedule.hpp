#pragma once
// How a rope camera moves along its rope (docs/model.md#rope-placement): end to end and back at a
// constant speed, hovering at each end on arrival for that end's dwell time
// (patrol: no dwell; dwell: longer at the end whose merged point has the
// higher quota). The motion is a chain of legs, each a travel or a hover, so
// a camera's whole path is exact piecewise-linear motion with timestamps.

#include <array>
#include <cstddef>

#include "core/geometry/motion_segment.hpp"
#include "core/geometry/vec3.hpp"

namespace covernet::core {

struct RopeLeg {
  MotionSegment motion;
  bool hover = false;
  std::size_t end = 0;  // 0 or 1: the end it hovers at or travels towards
  friend bool operator==(const RopeLeg&, const RopeLeg&) = default;
};

class RopeSchedule {
 public:
  // Throws std::invalid_argument for a non-positive speed, a negative dwell or
  // ends that coincide.
  RopeSchedule(std::array<Vec3, 2> ends, double speed, std::array<double, 2> dwell);

  // The first leg: at end 0 from t = 0 (hovering first if end 0 has a dwell).
  RopeLeg first() const;
  // The leg that follows `leg` when it ends.
  RopeLeg after(const RopeLeg& leg) const;
  // `leg` replanned at instant t inside it after a dwell change: a travel keeps
  // going to its end, a hover ends at its start plus the end's (new) dwell, but
  // not before t.
  RopeLeg continued(const RopeLeg& leg, double t) const;

  void set_dwell(std::size_t end, double seconds);
  double dwell(std::size_t end) const { return dwell_.at(end); }
  const std::array<Vec3, 2>& ends() const { return ends_; }
  double speed() const { return speed_; }

 private:
  RopeLeg hover_at(std::size_t end, double t) const;
  RopeLeg travel_to(std::size_t end, double t, Vec3 from) const;

  std::array<Vec3, 2> ends_;
  double speed_;
  std::array<double, 2> dwell_;
};

}  // namespace covernet::core
