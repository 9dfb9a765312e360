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

namespace covernet::core {

// expected_delta: E[1/2 log(s2_{p|A} / s2_{p|A-bar_p})], the increment of
// SMI(A) = E[MI(A)] as the paper defines it (the default). expected_ratio: the
// last line of the paper's eq. (6) read literally, E[s2_{p|A} / s2_{p|A-bar_p}]
// with the log dropped, which is not argmax-equivalent once inside E[.].
enum class SmiObjective { expected_delta, expected_ratio };

// The landing nodes of every candidate target and their kernel values to
// every candidate: fixed for a candidate set and landing model, so computed
// once and shared (read-only) by all runs and threads.
class SmiNodes {
 public:
  SmiNodes(const std::vector<ScatterPoint>& candidates, const RbfKernel& kernel,
           const LandingModel& landing, int quadrature_order);

  std::size_t nodes_per_target() const { return weights_.size(); }
  // Landing point of node j of target t.
  const ScatterPoint& point(std::size_t target, std::size_t j) const {
    return points_[target * weights_.size() + j];
  }
  double weight(std::size_t j) const { return weights_[j]; }
  // Column target * nodes_per_target() + j: K(candidate i, node) in row i.
  const Eigen::MatrixXd& kernel_to_candidates() const { return k_vn_; }
  const std::vector<ScatterPoint>& points() const { return points_; }

 private:
  std::vector<ScatterPoint> points_;
  std::vector<double> weights_;
  Eigen::MatrixXd k_vn_;
};

// One run's SMI planner. Keeps the kernel between the placed sensors and all
// nodes, extended by a row as each sensor lands, so no kernel value is computed twice.
class SmiPlanner {
 public:
  SmiPlanner(std::shared_ptr<const SmiNodes> nodes, SmiObjective objective);

  // Expected gain of targeting each unselected candidate, in gp.unselected() order.
  std::vector<double> expected_gains(const ScatterGp& gp);
  // argmax of expected_gains, ties to the lowest candidate index.
  std::size_t next(const ScatterGp& gp);

 private:
  void sync_placed(const ScatterGp& gp);

  std::shared_ptr<const SmiNodes> nodes_;
  SmiObjective objective_;
  Eigen::MatrixXd k_an_;  // K(placed sensor i, node), rows as sensors landed
  // Work buffers reused across steps: at 25 targets x 49 nodes they are big
  // enough that fresh allocations cost more than the solves.
  Eigen::MatrixXd open_an_;
  Eigen::MatrixXd open_un_;
  Eigen::VectorXd var_placed_;
  Eigen::VectorXd var_all_;
};

// The same expectation one node at a time through ScatterGp::realised_delta:
// slow, but independent of the batched solves; the tests' reference.
double reference_expected_gain(const ScatterGp& gp, const LandingModel& landing,
                               const std::vector<QuadratureNode>& rule, std::size_t target,
                               SmiObjective objective);

}  // namespace covernet::core
