#pragma once
// The proposed SMI choice: the target whose drop maximises the expected gain
// over the landing distribution N(target, Sigma(target)), the expectation
// taken by a tensor Gauss-Hermite rule mapped through Sigma's Cholesky factor.

#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "scatter/planner/gauss_hermite.hpp"
#include "scatter/planner/landing_model.hpp"
#include "scatter/planner/scatter_gp.hpp"
#include "scatter/planner/smi_local.hpp"

namespace covernet::core {

// expected_delta: E[1/2 log(s2_{p|A} / s2_{p|A-bar_p})], the increment of
// SMI(A) = E[MI(A)] as the paper defines it (the default). expected_ratio: the
// last line of the paper's eq. (6) read literally, E[s2_{p|A} / s2_{p|A-bar_p}]
// with the log dropped, which is not argmax-equivalent once inside E[.].
enum class SmiObjective { expected_delta, expected_ratio };

// The landing nodes of every candidate target and, on the exact path, their
// kernel values to every candidate: fixed for a candidate set and landing
// model, so computed once and shared (read-only) by all runs and threads.
// Whether the planners condition each node on every candidate (exact) or
// on its neighbourhood (local, smi_local.hpp) is decided here, from the
// locality settings and the number of candidates; the local path keeps no
// candidates x nodes matrix.
class SmiNodes {
 public:
  SmiNodes(const std::vector<ScatterPoint>& candidates, const RbfKernel& kernel, const LandingModel& landing,
           int quadrature_order, const SmiLocality& locality = {});
  // Any rule for N(0, I_2) (e.g. fibonacci_lattice_normal_2d), mapped through Sigma's factor.
  SmiNodes(const std::vector<ScatterPoint>& candidates, const RbfKernel& kernel, const LandingModel& landing,
           const std::vector<QuadratureNode>& rule, const SmiLocality& locality = {});

  // True when the planners take the local formulation; radius() is then its
  // neighbourhood radius (smi_neighbourhood_radius), infinite otherwise.
  bool local() const { return local_; }
  double radius() const { return radius_; }

  std::size_t nodes_per_target() const { return weights_.size(); }
  // Landing point of node j of target t.
  const ScatterPoint& point(std::size_t target, std::size_t j) const {
    return points_[target * weights_.size() + j];
  }
  double weight(std::size_t j) const { return weights_[j]; }
  // Column target * nodes_per_target() + j: K(candidate i, node) in row i
  // (empty on the local path).
  const Eigen::MatrixXd& kernel_to_candidates() const { return k_vn_; }
  const std::vector<ScatterPoint>& points() const { return points_; }

 private:
  std::vector<ScatterPoint> points_;
  std::vector<double> weights_;
  bool local_ = false;
  double radius_;
  Eigen::MatrixXd k_vn_;
};

// One run's SMI planner. Keeps the kernel between the placed sensors and all
// nodes, extended by a row as each sensor lands, so no kernel value is computed twice.
//
// next() is lazy (Minoux / CELF) and picks exactly what the plain argmax
// picks: every node's realised delta is non-increasing from one drop to the
// next (A only grows; U \ {c(p)} only shrinks, also when c(p) itself is
// taken, since then the new nearest candidate c' gives U \ {c(p), c'}), and
// the nodes and weights of a target never change, so a target's expected
// gain (both objectives) never increases and a stale value is an upper bound.
// The local path keeps that exactly: a node's conditioning sets are U and A
// intersected with a fixed ball around its cell, so U's only loses members
// and A's only gains them, and the argument above applies to them as it is.
class SmiPlanner {
 public:
  SmiPlanner(std::shared_ptr<const SmiNodes> nodes, SmiObjective objective);

  // Expected gain of targeting each unselected candidate, in gp.unselected() order.
  std::vector<double> expected_gains(const ScatterGp& gp);
  // The same for the given unselected candidates only, in their order.
  std::vector<double> expected_gains_of(const ScatterGp& gp, const std::vector<std::size_t>& targets);
  // argmax of expected_gains over `open` (unselected candidates; all of them
  // if omitted), ties to the lowest candidate index, evaluating only the
  // targets whose bound could still win.
  std::size_t next(const ScatterGp& gp);
  std::size_t next(const ScatterGp& gp, const std::vector<std::size_t>& open);
  // The plain argmax of expected_gains: the reference next() is tested against.
  std::size_t next_plain(const ScatterGp& gp);
  // Targets evaluated so far (the plain argmax evaluates every open one per step).
  std::size_t evaluations() const { return evaluations_; }
  // The local path's variances (null on the exact path or before first use).
  const LocalSmiVariances* local_variances() const { return local_.get(); }

 private:
  std::vector<double> local_gains_of(const ScatterGp& gp, const std::vector<std::size_t>& targets);
  void sync_placed(const ScatterGp& gp);
  double precision_diagonal(const ScatterGp& gp, Eigen::Index slot);

  std::shared_ptr<const SmiNodes> nodes_;
  SmiObjective objective_;
  Eigen::MatrixXd k_an_;       // K(placed sensor i, node), rows as sensors landed
  std::vector<double> bound_;  // per candidate, its last expected gain (an upper bound)
  std::size_t evaluations_ = 0;
  // (K_UU^-1)_ss by slot for the current U, computed on first use: all n of
  // them cost O(n^3), and a lazy step needs only the slots its nodes fall in.
  std::vector<double> p_diag_;
  std::size_t p_diag_step_ = static_cast<std::size_t>(-1);
  // Work buffers reused across steps: at 25 targets x 49 nodes they are big
  // enough that fresh allocations cost more than the solves.
  Eigen::MatrixXd open_an_;
  Eigen::MatrixXd open_un_;
  Eigen::VectorXd var_placed_;
  Eigen::VectorXd var_all_;
  std::unique_ptr<LocalSmiVariances> local_;
  std::vector<std::size_t> local_ids_;
  std::vector<double> local_placed_, local_others_;
};

// The same expectation one node at a time through ScatterGp::realised_delta:
// slow, but independent of the batched solves; the tests' reference.
double reference_expected_gain(const ScatterGp& gp, const LandingModel& landing,
                               const std::vector<QuadratureNode>& rule, std::size_t target,
                               SmiObjective objective);

}  // namespace covernet::core
