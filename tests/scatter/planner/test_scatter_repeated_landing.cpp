// Seed 002's GP when landings make K_AA singular or indefinite: two drops on
// the same spot (or within rounding of it), or many sensors under the floored
// kernel. Such a sensor is a repeated observation and stays out of the
// conditioning set A; a landing the GP can still tell apart is factorised
// exactly as before.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "scatter/planner/incremental_cholesky.hpp"
#include "scatter/planner/rbf_kernel.hpp"
#include "scatter/planner/scatter_experiment.hpp"
#include "scatter/planner/scatter_gp.hpp"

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
  IncrementalCholesky robust;
  std::vector<ScatterPoint> so_far;
  for (const ScatterPoint& p : pts) {
    const Eigen::VectorXd cross = cross_to(k, so_far, p);
    plain.append(cross, 1.0);
    EXPECT_TRUE(robust.append_unless_dependent(cross, 1.0, kMinConditionalVariance));
    so_far.push_back(p);
  }
  EXPECT_TRUE(plain.factor() == robust.factor());  // exact, not approximate
}

TEST(ScatterRepeatedLanding, ADependentVariableIsLeftOutInsteadOfFailing) {
  const RbfKernel k;
  const std::vector<ScatterPoint> pts{{0, 0}, {1, 0}};
  IncrementalCholesky chol;
  chol.append(cross_to(k, {}, pts[0]), 1.0);
  chol.append(cross_to(k, {pts[0]}, pts[1]), 1.0);
  const Eigen::VectorXd again = cross_to(k, pts, pts[1]);
  const Eigen::MatrixXd before = chol.factor();
  // The strict append refuses; the robust one leaves it out. Neither changes the factor.
  EXPECT_THROW(chol.append(again, 1.0), std::domain_error);
  EXPECT_TRUE(chol.factor() == before);
  EXPECT_FALSE(chol.append_unless_dependent(again, 1.0, kMinConditionalVariance));
  EXPECT_TRUE(chol.factor() == before);
  // An indefinite extension (a variance below what the others explain) too.
  EXPECT_FALSE(chol.append_unless_dependent(again, 0.5, kMinConditionalVariance));
  EXPECT_TRUE(chol.factor() == before);
  // And the factor goes on as if nothing had been offered.
  const ScatterPoint far(3, 3);
  IncrementalCholesky fresh;
  fresh.append(cross_to(k, {}, pts[0]), 1.0);
  fresh.append(cross_to(k, {pts[0]}, pts[1]), 1.0);
  fresh.append(cross_to(k, pts, far), 1.0);
  EXPECT_TRUE(chol.append_unless_dependent(cross_to(k, pts, far), 1.0, kMinConditionalVariance));
  EXPECT_TRUE(chol.factor() == fresh.factor());
}

TEST(ScatterRepeatedLanding, BadInputIsStillRefused) {
  IncrementalCholesky chol;
  chol.append(Eigen::VectorXd(0), 1.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(chol.append_unless_dependent(Eigen::VectorXd::Constant(1, nan), 1.0, 1e-12),
               std::domain_error);
  EXPECT_THROW(chol.append_unless_dependent(Eigen::VectorXd::Zero(1), 1.0, 0.0), std::domain_error);
  EXPECT_THROW(chol.append_unless_dependent(Eigen::VectorXd::Zero(2), 1.0, 1e-12), std::invalid_argument);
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
    const std::size_t before = gp.unselected().size();
    EXPECT_NO_THROW(gp.place(q));
    EXPECT_EQ(gp.unselected().size(), before - 1) << "the landing still takes a candidate's place";
    EXPECT_EQ(gp.repeated_observations(), 1u) << "apart " << apart;
    EXPECT_EQ(gp.placed().size(), 1u);
    EXPECT_EQ(gp.placed_factor().size(), 1);
    for (const ScatterPoint& probe : {ScatterPoint(0, 0), ScatterPoint(3.7, 0.4), p}) {
      EXPECT_TRUE(std::isfinite(gp.realised_delta(probe))) << probe.transpose();
      EXPECT_NEAR(gp.variance_given_placed(probe), naive_conditional_variance(gp.kernel(), probe, {p}),
                  1e-12);
    }
    gp.place(ScatterPoint(4, 4));
    EXPECT_EQ(gp.placed().size(), 2u);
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
  EXPECT_EQ(gp.placed().size(), 5u);
  EXPECT_EQ(gp.repeated_observations(), 20u);
}

}  // namespace
