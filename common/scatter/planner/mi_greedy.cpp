#include "scatter/planner/mi_greedy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace covernet::core {

bool scatter_tie_or_better(double a, double b) { return a >= b - 1e-12 * std::max(1.0, std::abs(b)); }

std::size_t argmax_lowest_id(const std::vector<std::size_t>& ids, const std::vector<double>& values) {
  if (ids.empty() || ids.size() != values.size()) {
    throw std::invalid_argument("argmax_lowest_id: need equally long, non-empty inputs");
  }
  double best = -std::numeric_limits<double>::infinity();
  for (const double v : values) best = std::max(best, v);
  std::size_t pick = ids.size();
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (scatter_tie_or_better(values[i], best) && (pick == ids.size() || ids[i] < ids[pick])) pick = i;
  }
  return pick;
}

std::size_t greedy_mi_target(const ScatterGp& gp) {
  const auto& ids = gp.unselected();
  std::vector<double> values;
  values.reserve(ids.size());
  for (const std::size_t c : ids) values.push_back(gp.delta_at_candidate(c));
  return ids[argmax_lowest_id(ids, values)];
}

double LazyGreedyMi::delta_at_candidate(const ScatterGp& gp, std::size_t c) {
  ++evaluations_;
  const double var_others = std::max(1.0 / precision_->diagonal(c), kMinConditionalVariance);
  return 0.5 * std::log(gp.variance_given_placed(gp.candidates()[c]) / var_others);
}

std::size_t LazyGreedyMi::next(const ScatterGp& gp) {
  constexpr double kUnknown = std::numeric_limits<double>::infinity();
  const auto& ids = gp.unselected();
  if (ids.empty()) throw std::logic_error("LazyGreedyMi: every candidate is selected");
  if (bound_.empty()) bound_.assign(gp.candidates().size(), kUnknown);
  if (!precision_) precision_.emplace(gp);
  precision_->sync(gp);
  std::vector<bool> fresh(gp.candidates().size(), false);
  double best_fresh = -kUnknown;
  // Every bound unknown (the first call): the loop below would evaluate every
  // candidate, one scan for the top bound each, so evaluate them all at once.
  if (std::all_of(ids.begin(), ids.end(), [&](std::size_t c) { return bound_[c] == kUnknown; })) {
    for (const std::size_t c : ids) {
      bound_[c] = delta_at_candidate(gp, c);
      fresh[c] = true;
      best_fresh = std::max(best_fresh, bound_[c]);
    }
  }
  const std::size_t none = gp.candidates().size();
  for (;;) {
    // The stale candidate with the largest bound, lowest index on ties.
    std::size_t top = none;
    for (const std::size_t c : ids) {
      if (!fresh[c] && (top == none || bound_[c] > bound_[top])) top = c;
    }
    // Stop once no stale bound reaches the tie band of the best fresh value:
    // then every candidate that plain greedy could pick has been evaluated.
    if (top == none || (best_fresh > -kUnknown && !scatter_tie_or_better(bound_[top], best_fresh))) break;
    bound_[top] = delta_at_candidate(gp, top);
    fresh[top] = true;
    best_fresh = std::max(best_fresh, bound_[top]);
  }
  std::vector<std::size_t> fresh_ids;
  std::vector<double> values;
  for (const std::size_t c : ids) {
    if (fresh[c]) {
      fresh_ids.push_back(c);
      values.push_back(bound_[c]);
    }
  }
  return fresh_ids[argmax_lowest_id(fresh_ids, values)];
}

}  // namespace covernet::core
