// Seed 002's GP when landings make K_AA (nearly) singular: two drops on the
// same spot, or within rounding of it. The new sensor is a repeated
// observation and joins with a nugget; a landing the GP can still tell apart
// is factorised exactly as before.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "core/scatter/incremental_cholesky.hpp"
#include "core/scatter/rbf_kernel.hpp"
#include "core/scatter/scatter_experiment.hpp"
#include "core/scatter/scatter_gp.hpp"

namespace {
using namespace covernet::core;

Eigen::VectorXd cross_to(const RbfKernel& k, const std::vector<ScatterPoint>& pts, const ScatterPoint& p) {
  Eigen::VectorXd cross(static_cast<Eigen::Index>(pts.size()));
  for (std::size_t i = 0; i < pts.size(); ++i) cross(static_cast<Eigen::Index>(i)) = k(pts[i], p);
  return cross;
}

TEST(ScatterRepeatedLanding, AboveTheFloorTheFactorIsAppendsBitForBit) {
  const RbfKernel k;
  const std::vector<ScatterPoint> pts{{0, 0}, {1, 0.5}, {2.5, 1}, {0.2, 3}, {1.1, 0.4}};
  IncrementalCholesky plain;
  IncrementalCholesky nugget;
  std::vector<ScatterPoint> so_far;
  for (const ScatterPoint& p : pts) {
    const Eigen::VectorXd cross = cross_to(k, so_far, p);
    plain.append(cross, 1.0);
    EXPECT_EQ(nugget.append_with_nugget(cross, 1.0, kMinConditionalVariance), 0.0);
    so_far.push_back(p);
  }
  EXPECT_TRUE(plain.factor() == nugget.factor());  // exact, not approximate
}

TEST(ScatterRepeatedLanding, TheSameVariableTwiceGetsANuggetInsteadOfFailing) {
  const RbfKernel k;
  const std::vector<ScatterPoint> pts{{0, 0}, {1, 0}};
  IncrementalCholesky chol;
  chol.append(cross_to(k, {}, pts[0]), 1.0);
  chol.append(cross_to(k, {pts[0]}, pts[1]), 1.0);
  const Eigen::VectorXd again = cross_to(k, pts, pts[1]);
  // The strict append refuses, and leaves the factor as it was.
  const Eigen::MatrixXd before = chol.factor();
  EXPECT_THROW(chol.append(again, 1.0), std::domain_error);
  EXPECT_TRUE(chol.factor() == before);
  const double nugget = chol.append_with_nugget(again, 1.0, kMinConditionalVariance);
  EXPECT_GT(nugget, 0.0);
  EXPECT_LE(nugget, kMinConditionalVariance + 1e-15);
  ASSERT_EQ(chol.size(), 3);
  // L L^T is K with the nugget on the repeated variable's diagonal.
  Eigen::MatrixXd expected(3, 3);
  const std::vector<ScatterPoint> all{pts[0], pts[1], pts[1]};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) expected(i, j) = k(all[i], all[j]);
  expected(2, 2) += nugget;
  const Eigen::MatrixXd l = chol.factor();
  EXPECT_LT((l * l.transpose() - expected).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_NEAR(l(2, 2) * l(2, 2), kMinConditionalVariance, 1e-27);
  // The factor stays usable: solves are finite.
  const Eigen::MatrixXd x = chol.solve_upper(chol.solve_lower(Eigen::MatrixXd::Ones(3, 1)));
  EXPECT_TRUE(x.allFinite());
}

TEST(ScatterRepeatedLanding, BadInputIsStillRefused) {
  IncrementalCholesky chol;
  chol.append(Eigen::VectorXd(0), 1.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(chol.append_with_nugget(Eigen::VectorXd::Constant(1, nan), 1.0, 1e-12), std::domain_error);
  EXPECT_THROW(chol.append_with_nugget(Eigen::VectorXd::Zero(1), 1.0, 0.0), std::domain_error);
  EXPECT_THROW(chol.append_with_nugget(Eigen::VectorXd::Zero(2), 1.0, 1e-12), std::invalid_argument);
  EXPECT_EQ(chol.size(), 1);
}

// Drops onto the same spot (exactly, and 1e-9 m apart) complete, count as
// repeated observations, and leave every later variance and delta finite.
TEST(ScatterRepeatedLanding, TwoDropsOnTheSameSpotKeepTheGpUsable) {
  for (const double apart : {0.0, 1e-9}) {
    ScatterGp gp(scatter_grid(5, 1.0), RbfKernel{});
    const ScatterPoint p(1.3, 2.2);
    gp.place(p);
    EXPECT_EQ(gp.repeated_observations(), 0u);
    const ScatterPoint q = p + ScatterPoint(apart, 0.0);
    EXPECT_NEAR(gp.variance_given_placed(q), kMinConditionalVariance, 1e-15);
    EXPECT_NO_THROW(gp.place(q));
    EXPECT_EQ(gp.repeated_observations(), 1u) << "apart " << apart;
    for (const ScatterPoint& probe : {ScatterPoint(0, 0), ScatterPoint(3.7, 0.4), p}) {
      EXPECT_TRUE(std::isfinite(gp.realised_delta(probe))) << probe.transpose();
      EXPECT_GE(gp.variance_given_placed(probe), kMinConditionalVariance);
    }
    gp.place(ScatterPoint(4, 4));
    EXPECT_EQ(gp.placed().size(), 3u);
    EXPECT_EQ(gp.repeated_observations(), 1u);
  }
}

// Every candidate taken, sensors landing on a handful of spots over and over.
TEST(ScatterRepeatedLanding, TwentyFiveSensorsOnFiveSpotsComplete) {
  ScatterGp gp(scatter_grid(5, 1.0), RbfKernel{});
  const std::vector<ScatterPoint> spots{{0, 0}, {2, 2}, {4, 4}, {0, 4}, {4, 0}};
  for (int k = 0; k < 25; ++k) {
    const ScatterPoint p = spots[static_cast<std::size_t>(k) % spots.size()];
    if (!gp.unselected().empty()) {
      EXPECT_TRUE(std::isfinite(gp.realised_delta(p)));
    }
    gp.place(p);
  }
  EXPECT_EQ(gp.unselected().size(), 0u);
  EXPECT_EQ(gp.repeated_observations(), 20u);
}

}  // namespace
