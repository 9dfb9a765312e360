#pragma once
// The diagonal of the precision K_UU^-1 over a run's unselected candidates U,
// kept current as candidates leave U without a triangular solve per
// candidate: P0 = K_U0U0^-1 from the explicit inverse of U0's factor (blocked,
// BLAS-3), and after the removals S the Schur complement
// P_UU = P0_UU - P0_US P0_SS^-1 P0_SU, entry by entry as they are asked for.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "scatter/planner/scatter_gp.hpp"

namespace covernet::core {

class UnselectedPrecision {
 public:
  // U0 is gp's U now. Inverts its factor (n^3/3 flops in column blocks, on
  // two threads from kParallelInverse candidates).
  explicit UnselectedPrecision(const ScatterGp& gp);

  // Takes in every candidate of U0 that gp has selected since the last call.
  void sync(const ScatterGp& gp);
  // (K_UU^-1)_cc = 1 / s2_{c|U\c} for a candidate c unselected at the last sync.
  double diagonal(std::size_t c);

  static constexpr Eigen::Index kParallelInverse = 512;

 private:
  // (K_U0U0^-1)_ab for slots a, b of U0.
  double initial(Eigen::Index a, Eigen::Index b) const;
  // Extends c's row of the factor R (R R^T = P0_SS, then P0_SU) to every removal so far.
  void extend_row(std::size_t c);

  std::vector<Eigen::Index> slot0_;  // candidate -> slot in U0, -1 if it was not in U0
  std::vector<bool> removed_flag_;
  Eigen::MatrixXd inverse_;  // L0^-1, lower triangular
  Eigen::VectorXd initial_diagonal_;
  std::vector<std::size_t> removed_;       // candidates of U0 selected since, in the order seen
  std::vector<double> pivot_;              // R's diagonal, by removal
  std::vector<std::vector<double>> rows_;  // per candidate, its entries of R by removal
  std::vector<double> row_norm2_;          // per candidate, the squared norm of its row
};

}  // namespace covernet::core
