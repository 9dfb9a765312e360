// Seed 002's GP model: the floored RBF kernel, hand-computed conditional
// variances, the incremental Cholesky factor against refactorising, and the
// scattering state's two variances against naive conditioning sets.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <vector>

#include "scatter/planner/gauss_hermite.hpp"
#include "scatter/planner/incremental_cholesky.hpp"
#include "scatter/planner/rbf_kernel.hpp"
#include "scatter/planner/scatter_experiment.hpp"
#include "scatter/planner/scatter_gp.hpp"

namespace {
using namespace covernet::core;

TEST(ScatterKernel, RbfWithFloorRaisesSmallValuesToEpsilon) {
  const RbfKernel k;
  EXPECT_DOUBLE_EQ(k({0, 0}, {0, 0}), 1.0);
  EXPECT_DOUBLE_EQ(k({0, 0}, {1, 0}), std::exp(-0.5));
  EXPECT_DOUBLE_EQ(k({0, 0}, {4, 0}), 0.01);  // exp(-8) = 3.4e-4 < 0.01
}

TEST(ScatterGpVariance, HandComputedTwoAndThreePoints) {
  const RbfKernel k;
  EXPECT_NEAR(naive_conditional_variance(k, {0, 0}, {}), 1.0, 1e-15);
  EXPECT_NEAR(naive_conditional_variance(k, {0, 0}, {{1, 0}}), 1.0 - std::exp(-1.0), 1e-14);
  // y = (1, 0) between (0, 0) and (2, 0): 1 - 2 e^-1 / (1 + e^-2).
  const double e1 = std::exp(-1.0);
  const double e2 = std::exp(-2.0);
  EXPECT_NEAR(naive_conditional_variance(k, {1, 0}, {{0, 0}, {2, 0}}), 1.0 - 2.0 * e1 / (1.0 + e2), 1e-14);
  // Far apart, the floor leaves a covariance of 0.01: 1 - 0.01^2.
  EXPECT_NEAR(naive_conditional_variance(k, {0, 0}, {{5, 0}}), 1.0 - 1e-4, 1e-15);

  // The same through ScatterGp: V = {(0,0), (1,0), (2,0)}, nothing placed.
  const ScatterGp gp({{0, 0}, {1, 0}, {2, 0}}, k);
  EXPECT_NEAR(gp.variance_given_placed({1, 0}), 1.0, 1e-15);
  EXPECT_NEAR(gp.variance_given_others({1, 0}, 1), 1.0 - 2.0 * e1 / (1.0 + e2), 1e-13);
  // A point off the grid that would take (2,0)'s place: conditioned on (0,0), (1,0).
  EXPECT_NEAR(gp.variance_given_others({1.7, 0.2}, 2),
              naive_conditional_variance(k, {1.7, 0.2}, {{0, 0}, {1, 0}}), 1e-13);
  EXPECT_NEAR(gp.delta_at_candidate(1), 0.5 * std::log(1.0 / (1.0 - 2.0 * e1 / (1.0 + e2))), 1e-12);
}

TEST(ScatterCholesky, AppendAndRemoveMatchRefactorising) {
  const RbfKernel k;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 4.0);
  std::vector<ScatterPoint> pts;
  IncrementalCholesky chol;
  auto check = [&] {
    const auto n = static_cast<Eigen::Index>(pts.size());
    Eigen::MatrixXd m(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j) m(i, j) = k(pts[i], pts[j]);
    const Eigen::MatrixXd naive = Eigen::LLT<Eigen::MatrixXd>(m).matrixL();
    ASSERT_EQ(chol.size(), n);
    EXPECT_LT((chol.factor() - naive).cwiseAbs().maxCoeff(), 1e-10);
  };
  for (int step = 0; step < 60; ++step) {
    if (pts.size() > 3 && step % 3 == 2) {
      const auto i = static_cast<Eigen::Index>(rng() % pts.size());
      chol.remove(i);
      pts.erase(pts.begin() + i);
    } else {
      const ScatterPoint p(u(rng), u(rng));
      Eigen::VectorXd cross(static_cast<Eigen::Index>(pts.size()));
      for (std::size_t i = 0; i < pts.size(); ++i) cross(static_cast<Eigen::Index>(i)) = k(pts[i], p);
      chol.append(cross, 1.0);
      pts.push_back(p);
    }
    check();
  }
  EXPECT_THROW(chol.append(Eigen::VectorXd(0), 1.0), std::invalid_argument);
}

// The removal as first written (rotations in place, then the trailing block
// copied one row up and one column left through a temporary): remove() moves
// each column as it rotates it and must give the same factor bit for bit.
Eigen::MatrixXd removed_by_block_copy(Eigen::MatrixXd l, Eigen::Index i) {
  const Eigen::Index n = l.rows();
  const Eigen::Index tail = n - i - 1;
  if (tail > 0) {
    Eigen::VectorXd x = l.block(i + 1, i, tail, 1);
    auto l33 = l.block(i + 1, i + 1, tail, tail);
    for (Eigen::Index k = 0; k < tail; ++k) {
      const double lkk = l33(k, k);
      const double r = std::hypot(lkk, x(k));
      const double c = r / lkk;
      const double s = x(k) / lkk;
      l33(k, k) = r;
      for (Eigen::Index j = k + 1; j < tail; ++j) {
        l33(j, k) = (l33(j, k) + s * x(j)) / c;
        x(j) = c * x(j) - s * l33(j, k);
      }
    }
    l.block(i, 0, tail, i) = l.block(i + 1, 0, tail, i).eval();
    l.block(i, i, tail, tail) = l.block(i + 1, i + 1, tail, tail).eval();
  }
  return l.topLeftCorner(n - 1, n - 1);
}

TEST(ScatterCholesky, RemoveGivesTheBlockCopysFactorBitForBit) {
  const RbfKernel k{1.0, 0.0};
  const auto pts = scatter_grid(7, 0.8);
  const auto n = static_cast<Eigen::Index>(pts.size());
  Eigen::MatrixXd m(n, n);
  for (Eigen::Index a = 0; a < n; ++a)
    for (Eigen::Index b = 0; b < n; ++b) m(a, b) = k(pts[a], pts[b]);
  IncrementalCholesky chol(m);
  std::mt19937_64 rng(11);
  // First, last, and random rows, down to one variable.
  for (Eigen::Index left = n; left > 1; --left) {
    const Eigen::Index i = left == n ? 0 : left == n - 1 ? left - 1 : static_cast<Eigen::Index>(rng() % left);
    const Eigen::MatrixXd expected = removed_by_block_copy(chol.factor(), i);
    chol.remove(i);
    ASSERT_EQ(chol.size(), left - 1);
    ASSERT_TRUE(chol.factor() == expected) << "removing row " << i << " of " << left;
    // The upper triangle stays zero (solves read only the lower one, but
    // later removals move these entries).
    ASSERT_TRUE(chol.factor().triangularView<Eigen::StrictlyUpper>().toDenseMatrix().isZero(0.0));
  }
}

TEST(ScatterCholesky, FlooredKernelIsPositiveDefiniteOnThePaperGrid) {
  // max(K, eps) is not a kernel in general: it factorises on the paper's 5x5
  // grid but not on 10x10 (the many far pairs raised to eps make it
  // indefinite), which is why larger sets use floor = 0 (docs/scatter.md).
  EXPECT_NO_THROW(ScatterGp(scatter_grid(5, 1.0), RbfKernel{}).others_factor());
  EXPECT_THROW(ScatterGp(scatter_grid(10, 1.0), RbfKernel{}).others_factor(), std::domain_error);
  EXPECT_NO_THROW(ScatterGp(scatter_grid(20, 1.0), RbfKernel{1.0, 0.0}).others_factor());
}

TEST(ScatterGpState, IncrementalVariancesMatchNaiveAfterScatteredLandings) {
  const RbfKernel k;
  const auto v = scatter_grid(5, 1.0);
  ScatterGp gp(v, k);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n(0.0, 0.6);
  std::vector<ScatterPoint> placed;
  for (int step = 0; step < 10; ++step) {
    const ScatterPoint target = v[rng() % v.size()];
    const ScatterPoint p = target + ScatterPoint(n(rng), n(rng));
    // Check a few probe points (a landing, a candidate) against naive sets.
    for (const ScatterPoint& probe : {p, v[gp.unselected().front()], ScatterPoint(2.3, 1.1)}) {
      const std::size_t c = gp.nearest_unselected(probe);
      std::vector<ScatterPoint> rest;
      for (const std::size_t o : gp.unselected())
        if (o != c) rest.push_back(v[o]);
      EXPECT_NEAR(gp.variance_given_placed(probe), naive_conditional_variance(k, probe, placed), 1e-10);
      EXPECT_NEAR(gp.variance_given_others(probe, c), naive_conditional_variance(k, probe, rest), 1e-10);
    }
    const std::size_t c = gp.place(p);
    EXPECT_TRUE(gp.selected(c));
    placed.push_back(p);
  }
  EXPECT_EQ(gp.unselected().size(), 15u);
}

// U's factor built late (after some landings) holds the bits of one kept
// from the start, whose removals happened one landing at a time.
TEST(ScatterGpState, FactorBuiltLateEqualsOneKeptFromTheStart) {
  const RbfKernel k{1.0, 0.0};
  const auto v = scatter_grid(12, 1.0);
  ScatterGp early(v, k), late(v, k);
  early.others_factor();
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0.0, 0.7);
  for (int step = 0; step < 30; ++step) {
    const ScatterPoint p = v[rng() % v.size()] + ScatterPoint(n(rng), n(rng));
    ASSERT_EQ(early.place(p), late.place(p));
    ASSERT_TRUE(early.others_factored());
    ASSERT_FALSE(late.others_factored());
  }
  ASSERT_TRUE(late.others_factor().factor() == early.others_factor().factor());
  // From here on both remove as they go.
  for (int step = 0; step < 5; ++step) {
    const ScatterPoint p = v[rng() % v.size()] + ScatterPoint(n(rng), n(rng));
    ASSERT_EQ(early.place(p), late.place(p));
  }
  ASSERT_TRUE(late.others_factor().factor() == early.others_factor().factor());
  EXPECT_EQ(late.others_factor().size(), static_cast<Eigen::Index>(v.size() - 35));
}

TEST(ScatterQuadrature, GaussHermiteIntegratesNormalMoments) {
  std::vector<double> x;
  std::vector<double> w;
  gauss_hermite_normal(7, x, w);
  double m0 = 0, m2 = 0, m4 = 0, m6 = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    m0 += w[i];
    m2 += w[i] * x[i] * x[i];
    m4 += w[i] * std::pow(x[i], 4);
    m6 += w[i] * std::pow(x[i], 6);
  }
  EXPECT_NEAR(m0, 1.0, 1e-13);
  EXPECT_NEAR(m2, 1.0, 1e-12);
  EXPECT_NEAR(m4, 3.0, 1e-11);
  EXPECT_NEAR(m6, 15.0, 1e-10);
  double sum = 0;
  for (const auto& node : gauss_hermite_normal_2d(5)) sum += node.weight;
  EXPECT_NEAR(sum, 1.0, 1e-13);
}

}  // namespace
