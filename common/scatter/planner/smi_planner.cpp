#include "scatter/planner/smi_planner.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "scatter/planner/mi_greedy.hpp"

namespace covernet::core {

namespace {
// Targets per lazy evaluation on the local path (after the first step).
constexpr std::size_t kLocalBatch = 4;

double gain_of(double var_placed, double var_others, SmiObjective objective) {
  const double ratio = var_placed / var_others;
  return objective == SmiObjective::expected_delta ? 0.5 * std::log(ratio) : ratio;
}
}  // namespace

SmiNodes::SmiNodes(const std::vector<ScatterPoint>& candidates, const RbfKernel& kernel,
                   const LandingModel& landing, int quadrature_order, const SmiLocality& locality)
    : SmiNodes(candidates, kernel, landing, gauss_hermite_normal_2d(quadrature_order), locality) {}

SmiNodes::SmiNodes(const std::vector<ScatterPoint>& candidates, const RbfKernel& kernel,
                   const LandingModel& landing, const std::vector<QuadratureNode>& rule,
                   const SmiLocality& locality)
    : local_(smi_is_local(locality, kernel, candidates.size())),
      radius_(local_ ? smi_neighbourhood_radius(kernel, locality.tolerance)
                     : std::numeric_limits<double>::infinity()) {
  if (const auto problem = smi_locality_problem(locality)) throw std::invalid_argument(*problem);
  for (const auto& node : rule) weights_.push_back(node.weight);
  points_.reserve(candidates.size() * rule.size());
  for (const auto& target : candidates) {
    const Eigen::Matrix2d l = landing.covariance_factor(target);
    for (const auto& node : rule) points_.push_back(target + l * node.z);
  }
  if (local_) return;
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
    for (Eigen::Index j = 0; j < n; ++j)
      k_an_(i, j) = gp.kernel()(a, nodes_->points()[static_cast<std::size_t>(j)]);
  }
}

double SmiPlanner::precision_diagonal(const ScatterGp& gp, Eigen::Index slot) {
  const std::size_t step = gp.placed().size();
  if (p_diag_step_ != step) {
    p_diag_.assign(gp.unselected().size(), -1.0);
    p_diag_step_ = step;
  }
  double& p = p_diag_[static_cast<std::size_t>(slot)];
  if (p < 0.0) p = gp.others_factor().precision_diagonal(slot);
  return p;
}

std::vector<double> SmiPlanner::expected_gains(const ScatterGp& gp) {
  return expected_gains_of(gp, gp.unselected());
}

std::vector<double> SmiPlanner::local_gains_of(const ScatterGp& gp, const std::vector<std::size_t>& targets) {
  if (!local_) {
    local_ = std::make_unique<LocalSmiVariances>(gp.candidates(), gp.kernel(), nodes_->points(),
                                                 nodes_->radius(), kSmiCellSide * gp.kernel().gamma);
  }
  const std::size_t q = nodes_->nodes_per_target();
  local_ids_.clear();
  for (const std::size_t t : targets) {
    for (std::size_t j = 0; j < q; ++j) local_ids_.push_back(t * q + j);
  }
  local_->variances(gp, local_ids_, local_placed_, local_others_);
  std::vector<double> gains(targets.size(), 0.0);
  for (std::size_t t = 0; t < targets.size(); ++t) {
    double sum = 0.0;
    for (std::size_t j = 0; j < q; ++j) {
      sum += nodes_->weight(j) * gain_of(local_placed_[t * q + j], local_others_[t * q + j], objective_);
    }
    gains[t] = sum;
  }
  return gains;
}

std::vector<double> SmiPlanner::expected_gains_of(const ScatterGp& gp,
                                                  const std::vector<std::size_t>& targets) {
  if (nodes_->local()) {
    evaluations_ += targets.size();
    return local_gains_of(gp, targets);
  }
  sync_placed(gp);
  const auto& ids = gp.unselected();
  const auto n = static_cast<Eigen::Index>(ids.size());
  const auto t_count = static_cast<Eigen::Index>(targets.size());
  const auto q = static_cast<Eigen::Index>(nodes_->nodes_per_target());
  const Eigen::Index cols = t_count * q;
  const Eigen::MatrixXd& k_vn = nodes_->kernel_to_candidates();
  evaluations_ += targets.size();

  // Only the nodes of the targets asked for, and only the rows of U.
  open_un_.resize(n, cols);
  open_an_.resize(k_an_.rows(), cols);
  for (Eigen::Index t = 0; t < t_count; ++t) {
    const auto first = static_cast<Eigen::Index>(targets[static_cast<std::size_t>(t)]) * q;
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

  std::vector<double> gains(targets.size(), 0.0);
  for (Eigen::Index t = 0; t < t_count; ++t) {
    const std::size_t target = targets[static_cast<std::size_t>(t)];
    double sum = 0.0;
    for (Eigen::Index j = 0; j < q; ++j) {
      const Eigen::Index col = t * q + j;
      const ScatterPoint& p = nodes_->point(target, static_cast<std::size_t>(j));
      const Eigen::Index s = gp.slot(gp.nearest_unselected(p));
      const double var_others = std::max(
          var_all_(col) + s_u(s, col) * s_u(s, col) / precision_diagonal(gp, s), kMinConditionalVariance);
      sum += nodes_->weight(static_cast<std::size_t>(j)) * gain_of(var_placed_(col), var_others, objective_);
    }
    gains[static_cast<std::size_t>(t)] = sum;
  }
  return gains;
}

std::size_t SmiPlanner::next_plain(const ScatterGp& gp) {
  return gp.unselected()[argmax_lowest_id(gp.unselected(), expected_gains(gp))];
}

std::size_t SmiPlanner::next(const ScatterGp& gp) { return next(gp, gp.unselected()); }

std::size_t SmiPlanner::next(const ScatterGp& gp, const std::vector<std::size_t>& open) {
  constexpr double kUnknown = std::numeric_limits<double>::infinity();
  if (open.empty()) throw std::logic_error("SmiPlanner: no open candidate");
  if (bound_.empty()) bound_.assign(gp.candidates().size(), kUnknown);
  std::vector<bool> fresh(gp.candidates().size(), false);
  double best_fresh = -kUnknown;
  for (;;) {
    // Evaluate, in one batch, every stale target whose bound reaches the tie
    // band of the best fresh gain (at first: the top bound, or all unknown ones).
    double top = -kUnknown;
    for (const std::size_t c : open) {
      if (!fresh[c]) top = std::max(top, bound_[c]);
    }
    if (top == -kUnknown || (best_fresh > -kUnknown && !scatter_tie_or_better(top, best_fresh))) break;
    const double cut = best_fresh > -kUnknown ? best_fresh : top;
    std::vector<std::size_t> batch;
    for (const std::size_t c : open) {
      const bool reaches = cut == kUnknown ? bound_[c] == kUnknown : scatter_tie_or_better(bound_[c], cut);
      if (!fresh[c] && reaches) batch.push_back(c);
    }
    // The local path's cost is per target, not per batch: after the first
    // step take the reaching targets a few at a time, highest bound first
    // (ties to the lowest index), so that a fresh value that beats the
    // remaining bounds stops the loop early. Which targets are evaluated
    // never changes the pick (see the header).
    if (nodes_->local() && cut != kUnknown && batch.size() > kLocalBatch) {
      std::partial_sort(batch.begin(), batch.begin() + kLocalBatch, batch.end(),
                        [&](std::size_t a, std::size_t b) {
                          return bound_[a] > bound_[b] || (bound_[a] == bound_[b] && a < b);
                        });
      batch.resize(kLocalBatch);
    }
    const std::vector<double> gains = expected_gains_of(gp, batch);
    for (std::size_t b = 0; b < batch.size(); ++b) {
      bound_[batch[b]] = gains[b];
      fresh[batch[b]] = true;
      best_fresh = std::max(best_fresh, gains[b]);
    }
  }
  std::vector<std::size_t> fresh_ids;
  std::vector<double> values;
  for (const std::size_t c : open) {
    if (fresh[c]) {
      fresh_ids.push_back(c);
      values.push_back(bound_[c]);
    }
  }
  return fresh_ids[argmax_lowest_id(fresh_ids, values)];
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
