#include "scatter/planner/scatter_gp.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace covernet::core {

double naive_conditional_variance(const RbfKernel& kernel, const ScatterPoint& y,
                                  const std::vector<ScatterPoint>& given) {
  const auto n = static_cast<Eigen::Index>(given.size());
  if (n == 0) return kernel(y, y);
  Eigen::MatrixXd k(n, n);
  Eigen::VectorXd ky(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    ky(i) = kernel(given[i], y);
    for (Eigen::Index j = 0; j < n; ++j) k(i, j) = kernel(given[i], given[j]);
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(k);
  if (llt.info() != Eigen::Success) {
    throw std::domain_error("naive_conditional_variance: covariance is not positive definite");
  }
  const Eigen::VectorXd w = llt.matrixL().solve(ky);
  return std::max(kernel(y, y) - w.squaredNorm(), kMinConditionalVariance);
}

ScatterGp::ScatterGp(std::vector<ScatterPoint> candidates, RbfKernel kernel)
    : kernel_(kernel), candidates_(std::move(candidates)) {
  if (candidates_.empty()) throw std::invalid_argument("ScatterGp: no candidates");
  slot_.resize(candidates_.size());
  for (std::size_t c = 0; c < candidates_.size(); ++c) {
    slot_[c] = static_cast<Eigen::Index>(c);
    unselected_.push_back(c);
  }
}

const IncrementalCholesky& ScatterGp::others_factor() const {
  if (others_factored_) return others_chol_;
  const auto n = static_cast<Eigen::Index>(candidates_.size());
  Eigen::MatrixXd k(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j <= i; ++j) {
      k(i, j) = k(j, i) =
          kernel_(candidates_[static_cast<std::size_t>(i)], candidates_[static_cast<std::size_t>(j)]);
    }
  }
  IncrementalCholesky factor(std::move(k));
  // The same removals in the same order as a factor kept from the start.
  for (const Eigen::Index s : removed_before_factor_) factor.remove(s);
  others_chol_ = std::move(factor);
  removed_before_factor_.clear();
  removed_before_factor_.shrink_to_fit();
  others_factored_ = true;
  return others_chol_;
}

Eigen::VectorXd ScatterGp::kernel_to_others(const ScatterPoint& p) const {
  Eigen::VectorXd k(static_cast<Eigen::Index>(unselected_.size()));
  for (std::size_t i = 0; i < unselected_.size(); ++i) {
    k(static_cast<Eigen::Index>(i)) = kernel_(candidates_[unselected_[i]], p);
  }
  return k;
}

std::size_t ScatterGp::nearest_unselected(const ScatterPoint& p) const {
  if (unselected_.empty()) throw std::logic_error("ScatterGp: every candidate is selected");
  std::size_t best = unselected_.front();
  double best_d = (candidates_[best] - p).squaredNorm();
  for (const std::size_t c : unselected_) {
    const double d = (candidates_[c] - p).squaredNorm();
    if (d < best_d) {
      best = c;
      best_d = d;
    }
  }
  return best;
}

double ScatterGp::variance_given_placed(const ScatterPoint& p) const {
  const auto m = static_cast<Eigen::Index>(placed_.size());
  Eigen::VectorXd k(m);
  for (Eigen::Index i = 0; i < m; ++i) k(i) = kernel_(placed_[i], p);
  const double var = kernel_(p, p) - placed_chol_.solve_lower(k).squaredNorm();
  return std::max(var, kMinConditionalVariance);
}

double ScatterGp::variance_given_others(const ScatterPoint& p, std::size_t c) const {
  const Eigen::Index s = slot(c);
  if (s < 0) throw std::invalid_argument("ScatterGp: candidate is already selected");
  const IncrementalCholesky& others = others_factor();
  const double pcc = others.precision_diagonal(s);
  if (p == candidates_[c]) return std::max(1.0 / pcc, kMinConditionalVariance);
  const Eigen::VectorXd w = others.solve_lower(kernel_to_others(p));
  const Eigen::VectorXd sol = others.solve_upper(w);
  const double var_given_all = std::max(kernel_(p, p) - w.squaredNorm(), 0.0);
  return std::max(var_given_all + sol(s) * sol(s) / pcc, kMinConditionalVariance);
}

double ScatterGp::delta(const ScatterPoint& p, std::size_t c) const {
  return 0.5 * std::log(variance_given_placed(p) / variance_given_others(p, c));
}

std::size_t ScatterGp::place(const ScatterPoint& p) {
  const std::size_t c = nearest_unselected(p);
  const Eigen::Index s = slot_[c];
  if (others_factored_) {
    others_chol_.remove(s);
  } else {
    removed_before_factor_.push_back(s);
  }
  unselected_.erase(unselected_.begin() + s);
  slot_[c] = -1;
  for (std::size_t i = static_cast<std::size_t>(s); i < unselected_.size(); ++i) {
    slot_[unselected_[i]] = static_cast<Eigen::Index>(i);
  }
  const auto m = static_cast<Eigen::Index>(placed_.size());
  Eigen::VectorXd cross(m);
  for (Eigen::Index i = 0; i < m; ++i) cross(i) = kernel_(placed_[i], p);
  // A sensor whose variance given A is below the floor every conditional
  // variance here is clamped to is one A already determines: a repeated
  // observation (two drops on nearly the same spot), or, with many sensors,
  // one the floored kernel (not positive definite in general) says A more than
  // determines. Conditioning on it adds nothing but a singular or indefinite
  // K_AA, so it stays out of A; every other sensor is factorised as always.
  if (placed_chol_.append_unless_dependent(cross, kernel_(p, p), kMinConditionalVariance)) {
    placed_.push_back(p);
  } else {
    ++repeated_observations_;
  }
  return c;
}

}  // namespace covernet::core
