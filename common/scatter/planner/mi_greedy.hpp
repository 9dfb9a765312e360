#pragma once
// Krause's greedy mutual-information choice of the next target: the
// unselected candidate with the largest delta_y = 1/2 log(s2_{y|A} / s2_{y|A-bar}).
// Ties (within a relative 1e-12, so that rounding does not decide between
// mirror-image candidates) go to the lowest candidate index, in both the
// plain and the lazy form, so the two pick the same sequence.

#include <cstddef>
#include <optional>
#include <vector>

#include "scatter/planner/scatter_gp.hpp"
#include "scatter/planner/unselected_precision.hpp"

namespace covernet::core {

// True when a is within the tie tolerance below b or above it.
bool scatter_tie_or_better(double a, double b);

// Index into ids of the largest value, ties to the smallest id.
// Requires non-empty, equally long ids and values.
std::size_t argmax_lowest_id(const std::vector<std::size_t>& ids, const std::vector<double>& values);

// Evaluates delta_y at every unselected candidate.
std::size_t greedy_mi_target(const ScatterGp& gp);

// Lazy greedy (Minoux): keeps each candidate's last delta as an upper bound
// and re-evaluates only candidates whose bound could still win. Valid here
// because delta_y never increases from one drop to the next, scattering
// included: A only grows (s2_{y|A} can only fall) and A-bar = U \ {y} only
// shrinks (s2_{y|A-bar} can only rise), whatever position a sensor landed at.
// One object per run: the bounds belong to that run's ScatterGp. Its delta_y
// takes s2_{y|U\y} = 1 / (K_UU^-1)_yy from an UnselectedPrecision (the first
// call inverts the factor once; later ones cost O(|U| + |A|^2) per delta)
// instead of a triangular solve per candidate, so it rounds differently from
// ScatterGp::delta_at_candidate (what greedy_mi_target uses), by far less
// than the tie band.
class LazyGreedyMi {
 public:
  std::size_t next(const ScatterGp& gp);
  // delta evaluations so far (plain greedy does one per unselected candidate per step).
  std::size_t evaluations() const { return evaluations_; }

 private:
  double delta_at_candidate(const ScatterGp& gp, std::size_t c);

  std::vector<double> bound_;
  std::optional<UnselectedPrecision> precision_;
  std::size_t evaluations_ = 0;
};

}  // namespace covernet::core
