#include "scatter/planner/incremental_cholesky.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace covernet::core {

IncrementalCholesky::IncrementalCholesky(Eigen::MatrixXd k) {
  // In place (LLT over a Ref): the same blocked algorithm LLT<MatrixXd> runs
  // on its own copy, so the same factor bit for bit, without two more n x n
  // copies (at 2,500 candidates each is 50 MB of page faults).
  const Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(k);
  if (llt.info() != Eigen::Success) {
    throw std::domain_error("IncrementalCholesky: covariance is not positive definite");
  }
  k.triangularView<Eigen::StrictlyUpper>().setZero();
  n_ = k.rows();
  storage_ = std::move(k);
}

void IncrementalCholesky::append(const Eigen::VectorXd& cross, double variance) {
  const double pivot2 = new_pivot2(cross, variance);
  if (!(pivot2 > 0.0)) {
    storage_.row(n_).head(n_).setZero();
    throw std::domain_error("IncrementalCholesky: covariance is not positive definite");
  }
  commit_pivot(pivot2);
}

bool IncrementalCholesky::append_unless_dependent(const Eigen::VectorXd& cross, double variance,
                                                  double min_pivot2) {
  if (!(min_pivot2 > 0.0)) throw std::domain_error("IncrementalCholesky: min_pivot2 must be positive");
  const double pivot2 = new_pivot2(cross, variance);
  if (std::isnan(pivot2)) {
    storage_.row(n_).head(n_).setZero();
    throw std::domain_error("IncrementalCholesky: covariance is not a number");
  }
  if (pivot2 < min_pivot2) {
    storage_.row(n_).head(n_).setZero();
    return false;
  }
  commit_pivot(pivot2);
  return true;
}

double IncrementalCholesky::new_pivot2(const Eigen::VectorXd& cross, double variance) {
  if (cross.size() != n_) throw std::invalid_argument("IncrementalCholesky: cross has wrong size");
  if (n_ == storage_.rows()) {
    // Doubling keeps appends amortised O(n^2) rather than copying every time.
    const Eigen::Index capacity = n_ == 0 ? 16 : 2 * n_;
    Eigen::MatrixXd grown = Eigen::MatrixXd::Zero(capacity, capacity);
    grown.topLeftCorner(n_, n_) = storage_.topLeftCorner(n_, n_);
    storage_.swap(grown);
  }
  // The new row is staged in row n_ (beyond the factor, so not yet part of it).
  Eigen::VectorXd row = cross;
  if (n_ > 0) {
    storage_.topLeftCorner(n_, n_).triangularView<Eigen::Lower>().solveInPlace(row);
  }
  storage_.row(n_).head(n_) = row.transpose();
  return variance - row.squaredNorm();
}

void IncrementalCholesky::commit_pivot(double pivot2) {
  storage_(n_, n_) = std::sqrt(pivot2);
  ++n_;
}

void IncrementalCholesky::remove(Eigen::Index i) {
  if (i < 0 || i >= n_) throw std::out_of_range("IncrementalCholesky: no such variable");
  const Eigen::Index tail = n_ - i - 1;
  if (tail > 0) {
    // Dropping row i leaves L33 L33^T + l32 l32^T for the trailing block:
    // a rank-one update with Givens-like rotations. Each updated column k of
    // L33 is written straight to its place one row up and one column left
    // (column i + k, whose old values column k - 1's update has already
    // read), so no pass copies the block and no temporary holds it.
    Eigen::VectorXd x = storage_.block(i + 1, i, tail, 1);
    double* const base = storage_.data();
    const Eigen::Index ld = storage_.rows();
    for (Eigen::Index k = 0; k < tail; ++k) {
      const double* const src = base + (i + 1 + k) * ld + (i + 1);  // column k of L33
      double* const dst = base + (i + k) * ld + i;                  // where it moves to
      const double lkk = src[k];
      const double r = std::hypot(lkk, x(k));
      const double c = r / lkk;
      const double s = x(k) / lkk;
      // Rows above the diagonal of the moved column are zero in a lower factor.
      dst[k] = r;
      for (Eigen::Index j = k + 1; j < tail; ++j) {
        const double l = (src[j] + s * x(j)) / c;
        x(j) = c * x(j) - s * l;
        dst[j] = l;
      }
      if (k > 0) dst[k - 1] = 0.0;
    }
    // Shift the trailing rows of the leading columns up by one (within each
    // column: contiguous, moving towards lower addresses).
    for (Eigen::Index col = 0; col < i; ++col) {
      double* const column = base + col * ld;
      std::copy(column + i + 1, column + n_, column + i);
    }
  }
  storage_.row(n_ - 1).head(n_).setZero();
  storage_.col(n_ - 1).head(n_).setZero();
  --n_;
}

Eigen::MatrixXd IncrementalCholesky::solve_lower(const Eigen::MatrixXd& b) const {
  if (b.rows() != n_) throw std::invalid_argument("IncrementalCholesky: rhs has wrong size");
  if (n_ == 0) return b;
  return storage_.topLeftCorner(n_, n_).triangularView<Eigen::Lower>().solve(b);
}

Eigen::MatrixXd IncrementalCholesky::solve_upper(const Eigen::MatrixXd& b) const {
  if (b.rows() != n_) throw std::invalid_argument("IncrementalCholesky: rhs has wrong size");
  if (n_ == 0) return b;
  return storage_.topLeftCorner(n_, n_).triangularView<Eigen::Lower>().transpose().solve(b);
}

void IncrementalCholesky::solve_lower_in_place(Eigen::MatrixXd& b) const {
  if (b.rows() != n_) throw std::invalid_argument("IncrementalCholesky: rhs has wrong size");
  if (n_ > 0) storage_.topLeftCorner(n_, n_).triangularView<Eigen::Lower>().solveInPlace(b);
}

void IncrementalCholesky::solve_upper_in_place(Eigen::MatrixXd& b) const {
  if (b.rows() != n_) throw std::invalid_argument("IncrementalCholesky: rhs has wrong size");
  if (n_ > 0) {
    storage_.topLeftCorner(n_, n_).triangularView<Eigen::Lower>().transpose().solveInPlace(b);
  }
}

double IncrementalCholesky::precision_diagonal(Eigen::Index i) const {
  if (i < 0 || i >= n_) throw std::out_of_range("IncrementalCholesky: no such variable");
  // L^-1 e_i is zero above row i, so only the trailing block takes part.
  const Eigen::Index m = n_ - i;
  Eigen::VectorXd e = Eigen::VectorXd::Zero(m);
  e(0) = 1.0;
  storage_.block(i, i, m, m).triangularView<Eigen::Lower>().solveInPlace(e);
  return e.squaredNorm();
}

}  // namespace covernet::core
