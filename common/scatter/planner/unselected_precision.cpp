#include "scatter/planner/unselected_precision.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

namespace covernet::core {

namespace {
// Columns per block of the inverse: wide enough for Eigen's blocked
// triangular solve (BLAS-3), narrow enough to balance two threads.
constexpr Eigen::Index kBlock = 96;

// L^-1 of a lower factor L: column block [j, j + b) of the inverse is zero
// above row j and solves L[j:, j:] X = I[j:, j:j+b], so the blocks are
// independent (interleaved on two threads: the early ones are the big ones).
Eigen::MatrixXd lower_inverse(const Eigen::Block<const Eigen::MatrixXd>& l, bool two_threads) {
  const Eigen::Index n = l.rows();
  Eigen::MatrixXd inv = Eigen::MatrixXd::Zero(n, n);
  const Eigen::Index blocks = (n + kBlock - 1) / kBlock;
  const auto work = [&](Eigen::Index first, Eigen::Index step) {
    for (Eigen::Index blk = first; blk < blocks; blk += step) {
      const Eigen::Index j = blk * kBlock;
      const Eigen::Index b = std::min(kBlock, n - j);
      auto x = inv.block(j, j, n - j, b);
      x.topRows(b).setIdentity();
      l.block(j, j, n - j, n - j).triangularView<Eigen::Lower>().solveInPlace(x);
    }
  };
  if (two_threads) {
    std::thread other(work, 1, 2);
    work(0, 2);
    other.join();
  } else {
    work(0, 1);
  }
  return inv;
}
}  // namespace

UnselectedPrecision::UnselectedPrecision(const ScatterGp& gp)
    : slot0_(gp.candidates().size(), -1),
      removed_flag_(gp.candidates().size(), false),
      rows_(gp.candidates().size()),
      row_norm2_(gp.candidates().size(), 0.0) {
  const auto& ids = gp.unselected();
  for (std::size_t i = 0; i < ids.size(); ++i) slot0_[ids[i]] = static_cast<Eigen::Index>(i);
  const auto n = static_cast<Eigen::Index>(ids.size());
  inverse_ = lower_inverse(gp.others_factor().lower(), n >= kParallelInverse);
  initial_diagonal_ = inverse_.colwise().squaredNorm().transpose();
}

double UnselectedPrecision::initial(Eigen::Index a, Eigen::Index b) const {
  // Columns a and b of L0^-1 are zero above their own rows.
  const Eigen::Index from = std::max(a, b);
  const Eigen::Index len = inverse_.rows() - from;
  return inverse_.col(a).tail(len).dot(inverse_.col(b).tail(len));
}

void UnselectedPrecision::extend_row(std::size_t c) {
  std::vector<double>& row = rows_[c];
  const Eigen::Index slot = slot0_[c];
  for (std::size_t j = row.size(); j < removed_.size(); ++j) {
    const std::vector<double>& pivot_row = rows_[removed_[j]];
    double v = initial(slot, slot0_[removed_[j]]);
    for (std::size_t i = 0; i < j; ++i) v -= row[i] * pivot_row[i];
    v /= pivot_[j];
    row.push_back(v);
    row_norm2_[c] += v * v;
  }
}

void UnselectedPrecision::sync(const ScatterGp& gp) {
  if (gp.candidates().size() != slot0_.size())
    throw std::logic_error("UnselectedPrecision: used with another run");
  for (std::size_t c = 0; c < slot0_.size(); ++c) {
    if (slot0_[c] < 0 || removed_flag_[c] || !gp.selected(c)) continue;
    // c leaves U: one more row and column of P0_SS's factor, whose pivot^2
    // is (K_UU^-1)_cc for the U just before (at least 1: s2 <= 1).
    extend_row(c);
    const double pivot2 = initial_diagonal_(slot0_[c]) - row_norm2_[c];
    if (!(pivot2 > 0.0)) throw std::domain_error("UnselectedPrecision: precision is not positive definite");
    pivot_.push_back(std::sqrt(pivot2));
    removed_.push_back(c);
    removed_flag_[c] = true;
  }
}

double UnselectedPrecision::diagonal(std::size_t c) {
  if (c >= slot0_.size() || slot0_[c] < 0 || removed_flag_[c]) {
    throw std::invalid_argument("UnselectedPrecision: candidate is not unselected");
  }
  extend_row(c);
  return initial_diagonal_(slot0_[c]) - row_norm2_[c];
}

}  // namespace covernet::core
