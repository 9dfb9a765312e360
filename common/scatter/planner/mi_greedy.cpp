#include "scatter/planner/mi_greedy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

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

namespace {
// Below this many candidates a thread costs more than the deltas it shares.
constexpr std::size_t kParallelFirstStep = 512;

// delta_y of every id, the ids split in two interleaved halves on two threads
// (interleaved because a low slot's solve is the longest); each value is the
// same call as one at a time, so the results do not depend on the split.
std::vector<double> deltas_on_two_threads(const ScatterGp& gp, const std::vector<std::size_t>& ids) {
  std::vector<double> out(ids.size());
  const auto half = [&](std::size_t first) {
    for (std::size_t i = first; i < ids.size(); i += 2) out[i] = gp.delta_at_candidate(ids[i]);
  };
  std::thread other(half, 1);
  half(0);
  other.join();
  return out;
}
}  // namespace

std::size_t LazyGreedyMi::next(const ScatterGp& gp) {
  constexpr double kUnknown = std::numeric_limits<double>::infinity();
  if (bound_.empty()) bound_.assign(gp.candidates().size(), kUnknown);
  const auto& ids = gp.unselected();
  if (ids.empty()) throw std::logic_error("LazyGreedyMi: every candidate is selected");
  std::vector<bool> fresh(gp.candidates().size(), false);
  double best_fresh = -std::numeric_limits<double>::infinity();
  // Every bound unknown (the first call): the loop below would evaluate every
  // candidate, so evaluate them all at once, on two threads when it pays.
  if (ids.size() >= kParallelFirstStep &&
      std::all_of(ids.begin(), ids.end(), [&](std::size_t c) { return bound_[c] == kUnknown; })) {
    const std::vector<double> deltas = deltas_on_two_threads(gp, ids);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      bound_[ids[i]] = deltas[i];
      fresh[ids[i]] = true;
      best_fresh = std::max(best_fresh, deltas[i]);
    }
    evaluations_ += ids.size();
  }
  const std::size_t none = gp.candidates().size();
  const bool two_threads = ids.size() >= kParallelFirstStep;
  for (;;) {
    // The stale candidates with the largest and second largest bound, lowest
    // index on ties.
    std::size_t top = none;
    std::size_t second = none;
    for (const std::size_t c : ids) {
      if (fresh[c]) continue;
      if (top == none || bound_[c] > bound_[top]) {
        second = top;
        top = c;
      } else if (second == none || bound_[c] > bound_[second]) {
        second = c;
      }
    }
    // Stop once no stale bound reaches the tie band of the best fresh value:
    // then every candidate that plain greedy could pick has been evaluated.
    const auto settled = [&](std::size_t c) {
      return c == none || (best_fresh > -kUnknown && !scatter_tie_or_better(bound_[c], best_fresh));
    };
    if (settled(top)) break;
    // On large sets the runner-up is evaluated alongside on a second thread:
    // an evaluation the loop may not have needed never changes the pick (the
    // pick is the lowest index in the tie band of the largest fresh value,
    // and every candidate that can reach that band is evaluated either way).
    if (two_threads && !settled(second)) {
      double second_delta = 0.0;
      std::thread other([&] { second_delta = gp.delta_at_candidate(second); });
      bound_[top] = gp.delta_at_candidate(top);
      other.join();
      bound_[second] = second_delta;
      fresh[second] = true;
      ++evaluations_;
      best_fresh = std::max(best_fresh, second_delta);
    } else {
      bound_[top] = gp.delta_at_candidate(top);
    }
    fresh[top] = true;
    ++evaluations_;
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
