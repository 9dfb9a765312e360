#include "scatter/planner/smi_planner.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "scatter/planner/mi_greedy.hpp"

namespace covernet::core {

namespace {
double gain_of(double var_placed, double var_others, SmiObjective objective) {
  const double ratio = var_placed / var_others;
  return objective == SmiObjective::expected_delta ? 0.5 * std::log(ratio) : ratio;
}
}  // namespace

SmiNodes::SmiNodes(const std::vector<ScatterPoint>& candidates, const RbfKernel& kernel,
                   const LandingModel& landing, int quadrature_order) {
  const auto rule = gauss_hermite_normal_2d(quadrature_order);
  for (const auto& node : rule) weights_.push_back(node.weight);
  points_.reserve(candidates.size() * rule.size());
  for (const auto& target : candidates) {
    const Eigen::Matrix2d l = landing.covariance_factor(target);
    for (const auto& node : rule) points_.push_back(target + l * node.z);
  }
  k_vn_.resize(static_cast<Eigen::Index>(candidates.size()), static_cast<Eigen::Index>(points_.size()));
  for (Eigen::Index j = 0; j < k_vn_.cols(); ++j) {
    for (Eigen::Index i = 0; i < k_vn_.rows(); ++i) {
      k_vn_(i, j) = kernel(candidates[static_cast<std::size_t>(i)], points_[static_cast<std::size_t>(j)]);
    }
  }
}

SmiPlanner::SmiPlanner(std::shared_ptr<const SmiNodes> nodes, SmiObjective objective)
    : nodes_(std::move(nodes)), objective_(objective) {
  if (!nodes_) throw std::invalid_argument("SmiPlanner: no nodes");
}

void SmiPlanner::sync_placed(const ScatterGp& gp) {
  const auto have = k_an_.rows();
  const auto want = static_cast<Eigen::Index>(gp.placed().size());
  const auto n = static_cast<Eigen::Index>(nodes_->points().size());
  // Also with nothing placed yet (a second drone's first target): K_AN must
  // have its n node columns, which expected_gains() slices.
  if (want == have && k_an_.cols() == n) return;
  if (want < have) throw std::logic_error("SmiPlanner: used with a different run");
  k_an_.conservativeResize(want, n);
  for (Eigen::Index i = have; i < want; ++i) {
    const ScatterPoint& a = gp.placed()[static_cast<std::size_t>(i)];
    for (Eigen::Index j = 0; j < n; ++j) k_an_(i, j) = gp.kernel()(a, nodes_->points()[static_cast<std::size_t>(j)]);
  }
}

std::vector<double> SmiPlanner::expected_gains(const ScatterGp& gp) {
  sync_placed(gp);
  const auto& ids = gp.unselected();
  const auto n = static_cast<Eigen::Index>(ids.size());
  const auto q = static_cast<Eigen::Index>(nodes_->nodes_per_target());
  const Eigen::Index cols = n * q;
  const Eigen::MatrixXd& k_vn = nodes_->kernel_to_candidates();

  // Only the nodes of targets still open, and only the rows of U.
  open_un_.resize(n, cols);
  open_an_.resize(k_an_.rows(), cols);
  for (Eigen::Index t = 0; t < n; ++t) {
    const auto first = static_cast<Eigen::Index>(ids[static_cast<std::size_t>(t)]) * q;
    for (Eigen::Index r = 0; r < n; ++r) {
      open_un_.block(r, t * q, 1, q) =
          k_vn.block(static_cast<Eigen::Index>(ids[static_cast<std::size_t>(r)]), first, 1, q);
    }
    open_an_.middleCols(t * q, q) = k_an_.middleCols(first, q);
  }
  // open_an_ becomes L_A^-1 K_AN, then open_un_ becomes L_U^-1 K_UN and
  // finally K_UU^-1 K_UN (the s vectors), their norms taken in between.
  gp.placed_factor().solve_lower_in_place(open_an_);
  var_placed_ = (1.0 - open_an_.colwise().squaredNorm().array()).max(kMinConditionalVariance).transpose();
  gp.others_factor().solve_lower_in_place(open_un_);
  var_all_ = (1.0 - open_un_.colwise().squaredNorm().array()).max(0.0).transpose();
  gp.others_factor().solve_upper_in_place(open_un_);
  const Eigen::MatrixXd& s_u = open_un_;
  Eigen::VectorXd p_diag(n);
  for (Eigen::Index r = 0; r < n; ++r) p_diag(r) = gp.others_factor().precision_diagonal(r);

  std::vector<double> gains(ids.size(), 0.0);
  for (Eigen::Index t = 0; t < n; ++t) {
    const std::size_t target = ids[static_cast<std::size_t>(t)];
    double sum = 0.0;
    for (Eigen::Index j = 0; j < q; ++j) {
      const Eigen::Index col = t * q + j;
      const ScatterPoint& p = nodes_->point(target, static_cast<std::size_t>(j));
      const Eigen::Index s = gp.slot(gp.nearest_unselected(p));
      const double var_others =
          std::max(var_all_(col) + s_u(s, col) * s_u(s, col) / p_diag(s), kMinConditionalVariance);
      sum += nodes_->weight(static_cast<std::size_t>(j)) * gain_of(var_placed_(col), var_others, objective_);
    }
    gains[static_cast<std::size_t>(t)] = sum;
  }
  return gains;
}

std::size_t SmiPlanner::next(const ScatterGp& gp) {
  return gp.unselected()[argmax_lowest_id(gp.unselected(), expected_gains(gp))];
}

double reference_expected_gain(const ScatterGp& gp, const LandingModel& landing,
                               const std::vector<QuadratureNode>& rule, std::size_t target,
                               SmiObjective objective) {
  const ScatterPoint& t = gp.candidates().at(target);
  const Eigen::Matrix2d l = landing.covariance_factor(t);
  double sum = 0.0;
  for (const auto& node : rule) {
    const ScatterPoint p = t + l * node.z;
    const std::size_t c = gp.nearest_unselected(p);
    sum += node.weight * gain_of(gp.variance_given_placed(p), gp.variance_given_others(p, c), objective);
  }
  return sum;
}

}  // namespace covernet::core
