#pragma once
// The GP state of one scattering run: the candidate targets V, which of them
// are taken, and the sensors placed so far at their TRUE positions (the set
// A). A landed sensor takes the place of the nearest not-yet-selected
// candidate, so the conditioning sets are A (true positions) and U, the
// candidates not yet selected; both are held as incremental Cholesky factors.
// U's factor (n^3 / 3 flops for n candidates) is built on the first call that
// needs it: SMI on the local path never does.

#include <cstddef>
#include <vector>

#include "scatter/planner/incremental_cholesky.hpp"
#include "scatter/planner/rbf_kernel.hpp"

namespace covernet::core {

// sigma^2_{y|S} = K(y, y) - k_S(y)^T K_SS^-1 k_S(y), by one Cholesky
// factorisation of K_SS from scratch: the reference the incremental state is
// tested and benchmarked against. An empty S gives the prior variance 1.
double naive_conditional_variance(const RbfKernel& kernel, const ScatterPoint& y,
                                  const std::vector<ScatterPoint>& given);

class ScatterGp {
 public:
  // Throws std::invalid_argument if there are no candidates. Whether the
  // kernel is positive definite on them is known only once others_factor()
  // is built (it throws std::domain_error if not).
  ScatterGp(std::vector<ScatterPoint> candidates, RbfKernel kernel);

  const RbfKernel& kernel() const { return kernel_; }
  const std::vector<ScatterPoint>& candidates() const { return candidates_; }
  // A: the landed sensors conditioned on, in landing order (all of them but
  // the repeated observations); placed_factor() factorises K_AA.
  const std::vector<ScatterPoint>& placed() const { return placed_; }
  bool selected(std::size_t candidate) const { return slot_.at(candidate) < 0; }
  // Not-yet-selected candidates, ascending; slot i of others_factor() is unselected()[i].
  const std::vector<std::size_t>& unselected() const { return unselected_; }
  // Position of an unselected candidate in unselected(); -1 once selected.
  Eigen::Index slot(std::size_t candidate) const { return slot_.at(candidate); }

  const IncrementalCholesky& placed_factor() const { return placed_chol_; }
  // The factor of K_UU. Its first call factorises K over every candidate and
  // then removes the ones selected so far, in the order they were, so that
  // its bits are those of a factor kept from the start. Not safe to call
  // from two threads at once on one ScatterGp. Throws std::domain_error if
  // the kernel is not positive definite on the candidates.
  const IncrementalCholesky& others_factor() const;
  // Whether others_factor() has been built (for tests and benchmarks).
  bool others_factored() const { return others_factored_; }

  // The unselected candidate nearest p; the lowest index on a tie.
  // Requires at least one unselected candidate.
  std::size_t nearest_unselected(const ScatterPoint& p) const;

  // sigma^2_{p|A}.
  double variance_given_placed(const ScatterPoint& p) const;
  // sigma^2_{p|U \ {c}} for an unselected candidate c, via the identity
  // sigma^2_{p|U\c} = sigma^2_{p|U} + s_c^2 / P_cc, s = K_UU^-1 k_U(p), P = K_UU^-1
  // (both from solves with the factor of K_UU). With p at candidate c this is
  // 1 / P_cc exactly, which is what it returns then.
  double variance_given_others(const ScatterPoint& p, std::size_t c) const;
  // delta = 1/2 log(sigma^2_{p|A} / sigma^2_{p|U\{c}}): the gain of a sensor at p
  // that takes candidate c's place.
  double delta(const ScatterPoint& p, std::size_t c) const;
  // Krause's delta_y for a sensor exactly at candidate c.
  double delta_at_candidate(std::size_t c) const { return delta(candidates_.at(c), c); }
  // The realised delta of a sensor landing at p: delta(p, nearest_unselected(p)).
  double realised_delta(const ScatterPoint& p) const { return delta(p, nearest_unselected(p)); }

  // Records a sensor landed at p: the nearest unselected candidate becomes
  // selected and p joins A. Returns that candidate. A p that A already
  // determines (variance given A below kMinConditionalVariance) is a repeated
  // observation and stays out of A, which keeps K_AA positive definite.
  std::size_t place(const ScatterPoint& p);
  // How many landed sensors were repeated observations (not in placed()).
  std::size_t repeated_observations() const { return repeated_observations_; }

 private:
  Eigen::VectorXd kernel_to_others(const ScatterPoint& p) const;

  RbfKernel kernel_;
  std::vector<ScatterPoint> candidates_;
  std::vector<ScatterPoint> placed_;
  std::vector<std::size_t> unselected_;
  std::vector<Eigen::Index> slot_;
  IncrementalCholesky placed_chol_;
  mutable IncrementalCholesky others_chol_;
  mutable bool others_factored_ = false;
  // Slots removed from U before its factor was built, in order.
  mutable std::vector<Eigen::Index> removed_before_factor_;
  std::size_t repeated_observations_ = 0;
};

// Conditional variances are clamped up to this so that rounding on a nearly
// determined point cannot take a log of zero or of a negative number; it is
// below it, a landed sensor counts as a repeated observation (see place()).
inline constexpr double kMinConditionalVariance = 1e-12;

}  // namespace covernet::core
