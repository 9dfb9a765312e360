#include "core/coverage/coverage_evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace covernet::core {

std::optional<TimeInterval> time_in_range(const MotionSegment& segment, Vec3 point, double range) {
  const double duration = segment.t_end - segment.t_begin;
  if (!(duration > 0.0)) return std::nullopt;

  // Position p(λ) = from + λ·D for λ in [0, 1]; solve |d + λD|² − r² < 0 with
  // d = from − u, i.e. a λ² + 2bλ + c < 0. Working in λ avoids dividing by
  // the duration, and c = 0 exactly when the camera sits at distance r.
  const Vec3 d = segment.from - point;
  const Vec3 D = segment.to - segment.from;
  const double a = dot(D, D);
  const double b = dot(d, D);
  const double c = dot(d, d) - range * range;

  double low = 0.0;
  double high = 1.0;
  if (a == 0.0) {
    if (!(c < 0.0)) return std::nullopt;
  } else {
    const double discriminant = b * b - a * c;
    if (!(discriminant > 0.0)) return std::nullopt;  // misses, or touches at one instant
    // Numerically stable roots: q has no cancellation, the roots are q/a and c/q.
    const double q = -(b + std::copysign(std::sqrt(discriminant), b));
    double r1 = q / a;
    double r2 = c / q;
    if (r1 > r2) std::swap(r1, r2);
    low = std::max(0.0, r1);
    high = std::min(1.0, r2);
    if (!(low < high)) return std::nullopt;
  }
  const double t0 = low == 0.0 ? segment.t_begin : segment.t_begin + low * duration;
  const double t1 = high == 1.0 ? segment.t_end : segment.t_begin + high * duration;
  if (!(t0 < t1)) return std::nullopt;
  return TimeInterval{t0, t1};
}

CoverageEvaluator::CoverageEvaluator(std::vector<Vec3> points)
    : points_(std::move(points)), covered_(points_.size()) {}

void CoverageEvaluator::add_segment(const MotionSegment& segment, double range) {
  if (!(range > 0.0) || !std::isfinite(range)) {
    throw std::invalid_argument("coverage: camera range must be positive and finite");
  }
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (auto interval = time_in_range(segment, points_[i], range)) covered_[i].insert(*interval);
  }
}

void CoverageEvaluator::add_segments(const std::vector<MotionSegment>& segments, double range) {
  for (const MotionSegment& s : segments) add_segment(s, range);
}

std::vector<double> CoverageEvaluator::coverage(double horizon) const {
  if (!(horizon > 0.0) || !std::isfinite(horizon)) {
    throw std::invalid_argument("coverage: horizon must be positive and finite");
  }
  std::vector<double> out;
  out.reserve(points_.size());
  for (const IntervalUnion& u : covered_) {
    out.push_back(std::min(1.0, u.measure_within(0.0, horizon) / horizon));
  }
  return out;
}

std::vector<double> coverage_ratios(const std::vector<Vec3>& points, const std::vector<CameraPath>& cameras,
                                    double horizon) {
  CoverageEvaluator evaluator(points);
  for (const CameraPath& camera : cameras) evaluator.add_segments(camera.segments, camera.range);
  return evaluator.coverage(horizon);
}

}  // namespace covernet::core
