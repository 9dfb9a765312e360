#pragma once
// Gauss-Hermite quadrature for expectations under a standard normal, and its
// tensor product for a 2-D one; a general N(m, L L^T) is reached as m + L z.

#include <vector>

#include <Eigen/Core>

namespace covernet::core {

struct QuadratureNode {
  Eigen::Vector2d z;  // a point of the standard 2-D normal
  double weight = 0.0;
};

// n nodes and weights with sum w_i f(x_i) ~= E[f(Z)], Z ~ N(0, 1), exact for
// polynomials of degree < 2n (Golub-Welsch on the probabilists' Hermite
// recurrence). Throws std::invalid_argument unless 1 <= n <= 64.
void gauss_hermite_normal(int n, std::vector<double>& nodes, std::vector<double>& weights);

// SMI's nodes per axis unless configured: the cheapest rule whose Fig. 5
// table is within the paired standard error of 33 x 33 in both paper settings
// (the convergence study, docs/reproduction.md); 7 x 7 is not.
inline constexpr int kDefaultSmiQuadratureOrder = 11;

// The n x n tensor-product rule for N(0, I_2); weights sum to 1.
std::vector<QuadratureNode> gauss_hermite_normal_2d(int n);

}  // namespace covernet::core
