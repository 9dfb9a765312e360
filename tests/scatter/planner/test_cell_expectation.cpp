// The cell-by-cell expectation (the convergence study's reference): exact
// mass, mean and covariance of the landing distribution over the cells, and
// convergence of the expected gain in the rule's order on paper-grid states.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "scatter/planner/cell_expectation.hpp"
#include "scatter/planner/scatter_experiment.hpp"

namespace {
using namespace covernet::core;

// A paper-grid state: five drops on random targets, scattered.
ScatterGp random_state(const LandingModel& landing, std::uint64_t seed) {
  const auto v = scatter_grid(5, 1.0);
  ScatterGp gp(v, RbfKernel{});
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  for (int k = 0; k < 5; ++k) {
    const auto& open = gp.unselected();
    const std::size_t target = open[static_cast<std::size_t>(rng() % open.size())];
    gp.place(landing.landing(v[target], Eigen::Vector2d(normal(rng), normal(rng))));
  }
  return gp;
}

TEST(CellExpectation, LandingMomentsOverTheCellsAreExact) {
  const LandingModel landing{0.4, 0.4, 0.01, default_scatter_start(5, 1.0)};
  const ScatterGp gp = random_state(landing, 3);
  for (const std::size_t target : {gp.unselected().front(), gp.unselected().back()}) {
    const ScatterPoint t = gp.candidates()[target];
    const Eigen::Matrix2d sigma = landing.covariance(t);
    const auto moment = [&](auto g) { return integrate_over_cells(gp, landing, target, 12, 7.0, g); };
    // The box (radius 7) leaves out at most 4 Phi(-7) = 5e-12 of the mass.
    EXPECT_NEAR(moment([](const ScatterPoint&, std::size_t) { return 1.0; }), 1.0, 1e-11);
    EXPECT_NEAR(moment([&](const ScatterPoint& p, std::size_t) { return p.x() - t.x(); }), 0.0, 1e-10);
    EXPECT_NEAR(moment([&](const ScatterPoint& p, std::size_t) { return p.y() - t.y(); }), 0.0, 1e-10);
    const auto d = [&](const ScatterPoint& p, int i) { return p(i) - t(i); };
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) {
        EXPECT_NEAR(moment([&](const ScatterPoint& p, std::size_t) { return d(p, i) * d(p, j); }),
                    sigma(i, j), 1e-9);
      }
    }
    // The cell a node is credited to is its nearest unselected candidate.
    EXPECT_NEAR(moment([&](const ScatterPoint& p, std::size_t c) { return gp.nearest_unselected(p) == c; }),
                1.0, 1e-11);
  }
  EXPECT_THROW(integrate_over_cells(gp, LandingModel{0.0, 0.0, 0.01, {2.0, -2.0}}, gp.unselected().front(), 6,
                                    7.0, [](const ScatterPoint&, std::size_t) { return 1.0; }),
               std::invalid_argument);
}

TEST(CellExpectation, ExpectedGainConvergesInTheOrder) {
  for (const auto& [ax, ay] : {std::pair{0.3, 0.2}, std::pair{0.4, 0.4}}) {
    const LandingModel landing{ax, ay, 0.01, default_scatter_start(5, 1.0)};
    const ScatterGp gp = random_state(landing, 11);
    for (std::size_t i = 0; i < gp.unselected().size(); i += 6) {
      const std::size_t target = gp.unselected()[i];
      const double coarse = cell_expected_gain(gp, landing, target, SmiObjective::expected_delta, 8);
      const double fine = cell_expected_gain(gp, landing, target, SmiObjective::expected_delta, 14);
      // Not faster than this: the floored kernel max(exp(.), 0.01) has a kink
      // on circles of radius 3.03 around every candidate and sensor, which no
      // piece follows (measured: 1e-5 typical, 1.1e-4 worst between 8 and 14).
      EXPECT_NEAR(coarse, fine, 3e-4) << "alpha " << ax << "," << ay << " target " << target;
    }
  }
}

}  // namespace
