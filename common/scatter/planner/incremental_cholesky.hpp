#pragma once
// A lower Cholesky factor L (K = L L^T) kept up to date as variables join
// (append a row, O(n^2)) or leave (drop a row and restore the triangle with a
// rank-one update of the trailing block, O(n^2)), so that conditioning on a
// changing set never refactorises from scratch and never forms an inverse.

#include <Eigen/Core>

namespace covernet::core {

class IncrementalCholesky {
 public:
  IncrementalCholesky() = default;
  // Factorises k in one blocked pass (much faster than n appends). Throws
  // std::domain_error if k is not positive definite.
  explicit IncrementalCholesky(Eigen::MatrixXd k);

  Eigen::Index size() const { return n_; }

  // Adds a variable with covariances `cross` to the current ones (in order)
  // and variance `variance`. Throws std::domain_error if the matrix would not
  // be positive definite (the new pivot is not positive).
  void append(const Eigen::VectorXd& cross, double variance);
  // Like append, but a new variable whose pivot^2 (its variance given the
  // current ones) is below min_pivot2, zero or negative included, is left
  // out: the rule of a pivoted Cholesky for a column that depends on the
  // others (within rounding, or because the matrix is only nearly PD). Returns
  // whether it was appended; when it was, the factor is exactly append's.
  // Throws std::domain_error if min_pivot2 is not positive or the pivot is
  // not a number.
  bool append_unless_dependent(const Eigen::VectorXd& cross, double variance, double min_pivot2);
  // Removes variable i; later variables move down one place.
  void remove(Eigen::Index i);

  // x with L x = b (forward substitution); b has size() rows, any columns.
  Eigen::MatrixXd solve_lower(const Eigen::MatrixXd& b) const;
  // x with L^T x = b (back substitution).
  Eigen::MatrixXd solve_upper(const Eigen::MatrixXd& b) const;
  // The same two solves overwriting b, for callers that reuse a buffer.
  void solve_lower_in_place(Eigen::MatrixXd& b) const;
  void solve_upper_in_place(Eigen::MatrixXd& b) const;
  // The squared norm of L^-1 e_i, i.e. the diagonal entry (K^-1)_ii, computed
  // by one forward solve that starts at row i.
  double precision_diagonal(Eigen::Index i) const;

  Eigen::MatrixXd factor() const { return storage_.topLeftCorner(n_, n_); }
  // The same without a copy, valid until the factor next changes.
  Eigen::Block<const Eigen::MatrixXd> lower() const { return storage_.topLeftCorner(n_, n_); }

 private:
  // Stages the new row of L beyond the factor and returns its pivot^2.
  double new_pivot2(const Eigen::VectorXd& cross, double variance);
  // Makes the staged row part of the factor with that pivot^2 (> 0).
  void commit_pivot(double pivot2);

  Eigen::MatrixXd storage_;  // capacity-sized; the top-left n_ x n_ block is L
  Eigen::Index n_ = 0;
};

}  // namespace covernet::core
