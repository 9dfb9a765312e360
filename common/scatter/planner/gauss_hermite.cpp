#include "scatter/planner/gauss_hermite.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

namespace covernet::core {

void gauss_hermite_normal(int n, std::vector<double>& nodes, std::vector<double>& weights) {
  if (n < 1 || n > 64) throw std::invalid_argument("gauss_hermite_normal: n must be in 1..64");
  // Jacobi matrix of He_k: zero diagonal, off-diagonal sqrt(k); nodes are its
  // eigenvalues and weights the squared first components of its eigenvectors.
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(n, n);
  for (int k = 1; k < n; ++k) j(k, k - 1) = j(k - 1, k) = std::sqrt(static_cast<double>(k));
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(j);
  nodes.assign(static_cast<std::size_t>(n), 0.0);
  weights.assign(static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i) {
    nodes[static_cast<std::size_t>(i)] = eig.eigenvalues()(i);
    const double v = eig.eigenvectors()(0, i);
    weights[static_cast<std::size_t>(i)] = v * v;
  }
}

std::vector<QuadratureNode> gauss_hermite_normal_2d(int n) {
  std::vector<double> x;
  std::vector<double> w;
  gauss_hermite_normal(n, x, w);
  std::vector<QuadratureNode> out;
  out.reserve(x.size() * x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (std::size_t k = 0; k < x.size(); ++k) out.push_back({{x[i], x[k]}, w[i] * w[k]});
  }
  return out;
}

}  // namespace covernet::core
