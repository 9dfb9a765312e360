#pragma once
// Per-point coverage ratios with quotas, fed online one camera segment at a
// time (the ground station of a ropeway mission): C_u over any window
// [from, to] exactly from the segments received so far (docs/model.md#camera-coverage), and H1-H5
// with the points' quotas over that window.

#include <cstddef>
#include <vector>

#include "core/coverage/coverage_evaluator.hpp"
#include "core/coverage/coverage_functions.hpp"

namespace covernet::core {

class QuotaCoverage {
 public:
  // Throws std::invalid_argument unless there is one quota in [0, 1] per point.
  QuotaCoverage(std::vector<Vec3> points, std::vector<double> quotas);

  void add(const MotionSegment& segment, double range) { evaluator_.add_segment(segment, range); }

  // C_u = covered time inside [from, to] / (to - from), for every point; to > from.
  std::vector<double> ratios(double from, double to) const;
  CoverageScores scores(double from, double to) const;
  CoverageScores scores(const std::vector<double>& ratios) const;

  std::size_t size() const { return evaluator_.point_count(); }
  const std::vector<Vec3>& points() const { return evaluator_.points(); }
  const std::vector<double>& quotas() const { return quotas_; }

 private:
  CoverageEvaluator evaluator_;
  std::vector<double> quotas_;
};

}  // namespace covernet::core
