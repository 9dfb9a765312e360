#pragma once
// Exact coverage ratio C_u = (1/T) ∫_0^T cover(u, t) dt (docs/model.md#camera-coverage) from
// piecewise-linear camera motion: on each segment |p(t) − u|² < r² is a
// quadratic inequality in t, so the covered time is one open interval per
// segment; the intervals of all cameras are united per point. No sampling.
// Works in 3-D; 2-D scenarios have z = 0.

#include <cstddef>
#include <optional>
#include <vector>

#include "core/coverage/interval_union.hpp"
#include "core/geometry/motion_segment.hpp"
#include "core/geometry/vec3.hpp"

namespace covernet::core {

// The open time interval during which a camera on `segment` is strictly
// closer than `range` to `point`; nullopt if there is none (a camera exactly
// at distance `range` never covers). A stationary segment covers all of it or
// nothing.
std::optional<TimeInterval> time_in_range(const MotionSegment& segment, Vec3 point, double range);

// Covered time per monitoring point, fed one segment at a time, so the same
// object serves the offline evaluation and a ground station whose segments
// arrive online.
class CoverageEvaluator {
 public:
  explicit CoverageEvaluator(std::vector<Vec3> points);

  // Adds a segment of a camera with the given range (> 0). O(points · log).
  void add_segment(const MotionSegment& segment, double range);
  void add_segments(const std::vector<MotionSegment>& segments, double range);

  std::size_t point_count() const { return points_.size(); }
  const std::vector<Vec3>& points() const { return points_; }
  // Times during which point i was covered by any camera.
  const IntervalUnion& covered(std::size_t i) const { return covered_.at(i); }
  // C_u over [0, horizon] for every point, in input order. horizon > 0.
  std::vector<double> coverage(double horizon) const;

 private:
  std::vector<Vec3> points_;
  std::vector<IntervalUnion> covered_;
};

// A camera for the batch form: its range and its segments.
struct CameraPath {
  double range = 0.0;
  std::vector<MotionSegment> segments;
};

// C_u over [0, horizon] for every point, in input order.
std::vector<double> coverage_ratios(const std::vector<Vec3>& points, const std::vector<CameraPath>& cameras,
                                    double horizon);

}  // namespace covernet::core
