// SMI's local formulation (smi_local.hpp): the bucket index against linear
// scans, the local variances against the exact ones (never below them, and
// closer as the tolerance falls), the kept-and-caught-up variances against
// fresh ones, lazy against the plain argmax on the local path, and the
// switch that keeps every paper-sized case on the exact path.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "scatter/planner/gauss_hermite.hpp"
#include "scatter/planner/point_buckets.hpp"
#include "scatter/planner/scatter_experiment.hpp"
#include "scatter/planner/scatter_gp.hpp"
#include "scatter/planner/smi_local.hpp"
#include "scatter/planner/smi_planner.hpp"

namespace {
using namespace covernet::core;

std::vector<ScatterPoint> jittered_grid(int grid, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  auto v = scatter_grid(grid, 1.0);
  for (auto& p : v) p += ScatterPoint(jitter(rng), jitter(rng));
  return v;
}

// Random targets, landings scattered by the paper's model.
void drop(ScatterGp& gp, const LandingModel& landing, std::mt19937_64& rng, int count) {
  std::normal_distribution<double> n;
  for (int i = 0; i < count; ++i) {
    const auto& open = gp.unselected();
    const std::size_t t = open[static_cast<std::size_t>(rng() % open.size())];
    gp.place(landing.landing(gp.candidates()[t], Eigen::Vector2d(n(rng), n(rng))));
  }
}

TEST(PointBuckets, NearestAndWithinMatchTheLinearScan) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-3.0, 12.0);
  for (int instance = 0; instance < 20; ++instance) {
    // Regular grids (equidistant ties), jittered ones and duplicates.
    std::vector<ScatterPoint> v = instance % 3 == 0 ? scatter_grid(9, 1.0) : jittered_grid(9, instance);
    if (instance % 4 == 1) v.push_back(v[7]);
    std::vector<char> taken(v.size(), 0);
    for (auto& t : taken) t = rng() % 3 == 0 ? 1 : 0;
    const PointBuckets buckets(v, 0.5 + 0.25 * (instance % 5));
    std::vector<std::size_t> near;
    for (int q = 0; q < 200; ++q) {
      // Far outside the box too, and exactly on grid points and midpoints.
      ScatterPoint p(u(rng), u(rng));
      if (q % 5 == 0) p = ScatterPoint(std::round(p.x()) * 0.5, std::round(p.y()));
      if (q % 7 == 0) p *= 4.0;
      std::size_t want = PointBuckets::npos;
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < v.size(); ++i) {
        const double d = (v[i] - p).squaredNorm();
        if (!taken[i] && d < best) {
          best = d;
          want = i;
        }
      }
      ASSERT_EQ(buckets.nearest(p, [&](std::size_t i) { return !taken[i]; }), want) << instance << " " << q;
      const double radius = 0.3 * (q % 11);
      buckets.within(p, radius, near);
      std::vector<std::size_t> brute;
      for (std::size_t i = 0; i < v.size(); ++i) {
        if ((v[i] - p).squaredNorm() <= radius * radius) brute.push_back(i);
      }
      ASSERT_EQ(near, brute) << instance << " " << q;
    }
  }
  EXPECT_EQ(
      PointBuckets(scatter_grid(3, 1.0), 1.0).nearest(ScatterPoint(1, 1), [](std::size_t) { return false; }),
      PointBuckets::npos);
  EXPECT_THROW(PointBuckets({}, 1.0), std::invalid_argument);
  EXPECT_THROW(PointBuckets(scatter_grid(2, 1.0), 0.0), std::invalid_argument);
}

// Conditioning on a subset only raises a variance, so the local variances
// are never below the exact ones, and both converge as the tolerance
// falls (the RBF kernel screens the far candidates only slowly, see
// docs/scatter.md, "Numerics").
TEST(ScatterSmiLocal, VariancesApproachTheExactOnesFromAboveOnRandomInstances) {
  const RbfKernel kernel{1.0, 0.0};
  const auto rule = gauss_hermite_normal_2d(3);
  for (int instance = 0; instance < 3; ++instance) {
    const auto v = jittered_grid(14, 30 + instance);
    const LandingModel landing{0.3, 0.2, 0.01, default_scatter_start(14, 1.0)};
    ScatterGp gp(v, kernel);
    std::mt19937_64 rng(static_cast<std::uint64_t>(60 + instance));
    drop(gp, landing, rng, 6 + 4 * instance);
    const SmiNodes nodes(v, kernel, landing, rule, SmiLocality{0.5, 1});
    std::vector<double> exact_placed, exact_others;
    for (const auto& p : nodes.points()) {
      exact_placed.push_back(gp.variance_given_placed(p));
      exact_others.push_back(gp.variance_given_others(p, gp.nearest_unselected(p)));
    }
    std::vector<std::size_t> ids(nodes.points().size());
    for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = i;
    double previous = std::numeric_limits<double>::infinity(), previous_placed = previous;
    for (const double tolerance : {1e-2, 1e-4, 1e-8}) {
      LocalSmiVariances local(v, kernel, nodes.points(), smi_neighbourhood_radius(kernel, tolerance), 1.0);
      std::vector<double> placed, others;
      local.variances(gp, ids, placed, others);
      double placed_worst = 0.0, others_mean = 0.0;
      for (std::size_t i = 0; i < ids.size(); ++i) {
        ASSERT_GE(placed[i], exact_placed[i] * (1.0 - 1e-9)) << tolerance << " node " << i;
        ASSERT_GE(others[i], exact_others[i] * (1.0 - 1e-9)) << tolerance << " node " << i;
        ASSERT_EQ(local.nearest_unselected(gp, nodes.points()[i]), gp.nearest_unselected(nodes.points()[i]));
        placed_worst = std::max(placed_worst, std::log(placed[i] / exact_placed[i]));
        others_mean += std::log(others[i] / exact_others[i]) / static_cast<double>(ids.size());
      }
      EXPECT_LT(placed_worst, previous_placed) << "instance " << instance << " tolerance " << tolerance;
      EXPECT_LT(others_mean, previous) << "instance " << instance << " tolerance " << tolerance;
      previous_placed = placed_worst;
      previous = others_mean;
    }
    EXPECT_LT(previous_placed, 1e-6) << "instance " << instance;
    EXPECT_LT(previous, 5e-3) << "instance " << instance;
  }
}

// With every candidate within the radius the local formulation is the exact
// one in another order of operations: the gains agree to rounding, also
// after removals, where the kept nodes catch up by rank-one steps.
TEST(ScatterSmiLocal, AWholeSetNeighbourhoodGivesTheExactGains) {
  const RbfKernel kernel{1.0, 0.0};
  const auto v = jittered_grid(7, 5);
  const LandingModel landing{0.3, 0.2, 0.01, default_scatter_start(7, 1.0)};
  const auto rule = gauss_hermite_normal_2d(5);
  const auto exact = std::make_shared<const SmiNodes>(v, kernel, landing, rule, SmiLocality{0.0, 1});
  const auto local = std::make_shared<const SmiNodes>(v, kernel, landing, rule, SmiLocality{1e-300, 1});
  ASSERT_FALSE(exact->local());
  ASSERT_TRUE(local->local());
  ASSERT_GT(local->radius(), 30.0);
  for (const SmiObjective objective : {SmiObjective::expected_delta, SmiObjective::expected_ratio}) {
    ScatterGp gp(v, kernel);
    SmiPlanner kept(local, objective);
    std::mt19937_64 rng(12);
    for (int step = 0; step < 10; ++step) {
      SmiPlanner reference(exact, objective);
      const auto want = reference.expected_gains(gp);
      const auto got = kept.expected_gains(gp);
      ASSERT_EQ(got.size(), want.size());
      for (std::size_t i = 0; i < want.size(); ++i) {
        ASSERT_NEAR(got[i], want[i], 1e-8 * (1.0 + std::abs(want[i]))) << "step " << step << " target " << i;
      }
      drop(gp, landing, rng, 1);
    }
  }
}

// The local path conditions on neighbourhoods only: planning a whole run
// never builds the candidates' n^3 factor (what makes field scale cheap).
TEST(ScatterSmiLocal, PlanningNeverFactorisesEveryCandidate) {
  const RbfKernel kernel{1.0, 0.0};
  const auto v = scatter_grid(10, 1.0);
  const LandingModel landing{0.3, 0.2, 0.01, default_scatter_start(10, 1.0)};
  const auto nodes =
      std::make_shared<const SmiNodes>(v, kernel, landing, gauss_hermite_normal_2d(5), SmiLocality{1e-5, 1});
  ASSERT_TRUE(nodes->local());
  ScatterGp gp(v, kernel);
  SmiPlanner smi(nodes, SmiObjective::expected_delta);
  std::mt19937_64 rng(3);
  gp.place(v[centre_candidate(v)]);
  for (int i = 1; i < 20; ++i) {
    const std::size_t target = smi.next(gp);
    gp.place(landing.landing(v[target], Eigen::Vector2d(std::normal_distribution<double>()(rng), 0.0)));
    ASSERT_FALSE(gp.others_factored()) << "after drop " << i + 1;
  }
}

// Lazy SMI on the local path picks what the plain argmax picks (both
// objectives, scattered and exact landings); every node's local delta never
// increases from one drop to the next (the neighbourhood of U only shrinks
// and that of A only grows), and the variances a planner keeps and catches
// up equal freshly computed ones.
TEST(ScatterSmiLocal, LazyPicksWhatThePlainArgmaxPicks) {
  const RbfKernel kernel{1.0, 0.0};
  const auto v = scatter_grid(10, 1.0);
  const LandingModel landing{0.3, 0.2, 0.01, default_scatter_start(10, 1.0)};
  const auto nodes =
      std::make_shared<const SmiNodes>(v, kernel, landing, gauss_hermite_normal_2d(5), SmiLocality{1e-3, 1});
  ASSERT_TRUE(nodes->local());
  std::vector<std::size_t> every(nodes->points().size());
  for (std::size_t i = 0; i < every.size(); ++i) every[i] = i;
  int picks = 0;
  for (const SmiObjective objective : {SmiObjective::expected_delta, SmiObjective::expected_ratio}) {
    for (const double spread : {1.0, 0.0}) {
      for (int trial = 0; trial < 3; ++trial) {
        std::mt19937_64 rng(static_cast<std::uint64_t>(70 + trial));
        std::normal_distribution<double> n;
        ScatterGp gp(v, kernel);
        SmiPlanner lazy(nodes, objective), plain(nodes, objective);
        LocalSmiVariances watch(v, kernel, nodes->points(), nodes->radius(), kSmiCellSide);
        gp.place(v[centre_candidate(v)]);
        std::size_t plain_evaluations = 0;
        std::vector<double> before;
        for (int i = 1; i < 12; ++i) {
          const std::size_t want = plain.next_plain(gp);
          plain_evaluations += gp.unselected().size();
          ASSERT_EQ(lazy.next(gp), want) << "spread " << spread << " trial " << trial << " sensor " << i + 1;
          ++picks;
          std::vector<double> placed, others, fresh_placed, fresh_others;
          watch.variances(gp, every, placed, others);
          LocalSmiVariances fresh(v, kernel, nodes->points(), nodes->radius(), kSmiCellSide);
          fresh.variances(gp, every, fresh_placed, fresh_others);
          std::vector<double> now;
          for (std::size_t j = 0; j < every.size(); ++j) {
            ASSERT_NEAR(others[j], fresh_others[j], 1e-10 * fresh_others[j] + 1e-15) << "node " << j;
            ASSERT_EQ(placed[j], fresh_placed[j]) << "node " << j;
            now.push_back(0.5 * std::log(placed[j] / others[j]));
          }
          for (std::size_t j = 0; j < before.size(); ++j) ASSERT_LE(now[j], before[j] + 1e-9) << "node " << j;
          before = now;
          gp.place(landing.landing(v[want], spread * Eigen::Vector2d(n(rng), n(rng))));
        }
        EXPECT_LT(lazy.evaluations(), plain_evaluations);
      }
    }
  }
  EXPECT_EQ(picks, 2 * 2 * 3 * 11);
}

// The paper's 25 candidates (floored kernel) and every set below 1,000
// candidates take the exact path by default; the floored kernel never falls
// below a tolerance under its floor, so it stays exact at any size.
TEST(ScatterSmiLocal, PaperSizedCasesStayOnTheExactPath) {
  const LandingModel landing{0.3, 0.2, 0.01, {2.0, -2.0}};
  const auto rule = gauss_hermite_normal_2d(1);
  EXPECT_FALSE(SmiNodes(scatter_grid(5, 1.0), RbfKernel{}, landing, rule).local());
  EXPECT_FALSE(SmiNodes(scatter_grid(5, 1.0), RbfKernel{}, landing, rule, SmiLocality{1e-4, 1}).local());
  EXPECT_TRUE(SmiNodes(scatter_grid(5, 1.0), RbfKernel{}, landing, rule, SmiLocality{0.02, 1}).local());
  EXPECT_FALSE(SmiNodes(scatter_grid(31, 1.0), RbfKernel{1.0, 0.0}, landing, rule).local());
  EXPECT_TRUE(SmiNodes(scatter_grid(32, 1.0), RbfKernel{1.0, 0.0}, landing, rule).local());
  EXPECT_TRUE(
      SmiNodes(scatter_grid(32, 1.0), RbfKernel{1.0, 0.0}, landing, rule).kernel_to_candidates().size() == 0);
  EXPECT_FALSE(
      SmiNodes(scatter_grid(32, 1.0), RbfKernel{1.0, 0.0}, landing, rule, SmiLocality{0.0, 1}).local());
  EXPECT_DOUBLE_EQ(smi_neighbourhood_radius(RbfKernel{2.0, 0.0}, 1e-4), 2.0 * std::sqrt(2.0 * std::log(1e4)));
  EXPECT_TRUE(std::isinf(smi_neighbourhood_radius(RbfKernel{}, 1e-4)));
  EXPECT_TRUE(std::isinf(smi_neighbourhood_radius(RbfKernel{1.0, 0.0}, 0.0)));
  for (const double bad : {-1e-3, 1.0, 2.0, std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_TRUE(smi_locality_problem(SmiLocality{bad, 1}).has_value()) << bad;
    EXPECT_THROW(SmiNodes(scatter_grid(3, 1.0), RbfKernel{}, landing, rule, SmiLocality{bad, 1}),
                 std::invalid_argument);
  }
  EXPECT_TRUE(smi_locality_problem(SmiLocality{1e-4, 0}).has_value());
  EXPECT_FALSE(smi_locality_problem(SmiLocality{0.0, 1}).has_value());
}

}  // namespace
