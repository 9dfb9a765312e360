// Seed 002's Fig. 5 experiment: validation, common random numbers, a result
// independent of the thread count, and the paper's ordering in both paper
// settings judged on paired standard errors.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cstdio>
#include <iterator>
#include <vector>

#include "scatter/planner/scatter_experiment.hpp"
#include "scatter/planner/scatter_output.hpp"

namespace {
using namespace covernet::core;

TEST(ScatterExperiment, ValidatesItsConfiguration) {
  ScatterConfig c;
  EXPECT_FALSE(validate(c).has_value());
  c.alpha_x = -0.1;
  EXPECT_TRUE(validate(c).has_value());
  c = {};
  c.sensors = 26;
  EXPECT_TRUE(validate(c).has_value());
  c = {};
  c.trials = 0;
  EXPECT_TRUE(validate(c).has_value());
  EXPECT_THROW(run_scatter_experiment(c), std::invalid_argument);
}

TEST(ScatterExperiment, MethodsShareLandingDrawsAndFirstTargetIsTheCentre) {
  ScatterConfig c;
  c.sensors = 6;
  const auto smi = run_scatter_trial(c, ScatterMethod::smi, 3);
  const auto mi = run_scatter_trial(c, ScatterMethod::mi, 3);
  const auto rnd = run_scatter_trial(c, ScatterMethod::random, 3);
  EXPECT_EQ(smi.targets[0], 12u);
  EXPECT_EQ(mi.targets[0], 12u);
  EXPECT_EQ(smi.landings[0], mi.landings[0]);
  EXPECT_DOUBLE_EQ(smi.realised_delta[0], mi.realised_delta[0]);
  // Same draw, different target: L(target)^-1 (landing - target) is the same z.
  const auto grid = scatter_grid(5, 1.0);
  const LandingModel landing{c.alpha_x, c.alpha_y, c.beta, default_scatter_start(5, 1.0)};
  auto z_of = [&](const ScatterTrial& t, std::size_t k) -> Eigen::Vector2d {
    const ScatterPoint target = grid[t.targets[k]];
    return landing.covariance_factor(target).triangularView<Eigen::Lower>().solve(t.landings[k] - target);
  };
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_LT((z_of(rnd, k) - z_of(mi, k)).norm(), 1e-12);
    EXPECT_LT((z_of(smi, k) - z_of(mi, k)).norm(), 1e-12);
  }
  // Reproducible.
  EXPECT_EQ(run_scatter_trial(c, ScatterMethod::smi, 3).realised_delta, smi.realised_delta);
}

TEST(ScatterExperiment, ResultDoesNotDependOnThreadCount) {
  ScatterConfig c;
  c.trials = 12;
  c.sensors = 5;
  c.quadrature_order = 3;
  c.lattice_points = 0;
  c.threads = 1;
  const auto one = run_scatter_experiment(c);
  c.threads = 3;
  const auto three = run_scatter_experiment(c);
  EXPECT_EQ(scatter_csv(one), scatter_csv(three));
  ASSERT_EQ(one.rows.size(), 15u);
  EXPECT_DOUBLE_EQ(one.row(ScatterMethod::mi, 3).paired_diff_vs_mi, 0.0);
}

// Issue 17: a landing the placed sensors already determine is kept out of A
// and counted, trial by trial, never hidden: every candidate taken (25 of 25)
// under the floored kernel is where such landings happen.
TEST(ScatterExperiment, CountsTheTrialsWithARepeatedObservation) {
  ScatterConfig c;
  c.trials = 40;
  c.sensors = 25;
  c.quadrature_order = 3;
  c.lattice_points = 0;
  c.threads = 2;
  const auto result = run_scatter_experiment(c);
  ASSERT_EQ(result.trials_with_repeated_observations.size(), std::size(kScatterMethods));
  int total = 0;
  for (std::size_t m = 0; m < std::size(kScatterMethods); ++m) {
    int expected = 0;
    for (int t = 0; t < c.trials; ++t)
      expected += run_scatter_trial(c, kScatterMethods[m], t).repeated_observations > 0;
    EXPECT_EQ(result.trials_with_repeated_observations[m], expected) << to_string(kScatterMethods[m]);
    total += expected;
  }
  EXPECT_GT(total, 0) << "no trial hit a repeated observation: the case no longer tests the count";
}

// The paper (Fig. 5 left): SMI above MI and random, judged per count on the
// paired difference over 1,000 trials with common landings, at the default
// rule, in both paper settings, against docs/reproduction.md's converged
// tables: SMI beats random by more than 2 paired s.e. at every count; it
// beats MI by more than 2 paired s.e. at every count where the table has it
// so by 2.3 s.e. or more, and by less at every count where the table has
// 1.7 or less (counts in between are too close to the line to pin across
// compilers and libms). About 15 s of CPU.
struct Fig5Table {
  double alpha_x, alpha_y;
  std::vector<int> above;      // SMI - MI > 2.3 paired s.e. in the table
  std::vector<int> not_above;  // SMI - MI < 1.7 paired s.e. in the table
};

TEST(ScatterReproduction, SmiIsAboveMiByTwoPairedSeWhereTheConvergedTableSaysSo) {
  const Fig5Table tables[] = {
      {0.3, 0.2, {2, 4, 9, 10, 11, 12}, {1, 7, 8}},
      {0.4, 0.4, {2, 9, 10, 11, 12}, {1, 7}},
  };
  for (const Fig5Table& table : tables) {
    ScatterConfig c;
    c.alpha_x = table.alpha_x;
    c.alpha_y = table.alpha_y;
    c.trials = 1000;
    c.sensors = 12;
    const auto r = run_scatter_experiment(c);
    const auto contains = [](const std::vector<int>& v, int k) {
      return std::find(v.begin(), v.end(), k) != v.end();
    };
    for (int k = 1; k <= c.sensors; ++k) {
      const auto& smi = r.row(ScatterMethod::smi, k);
      const auto& rnd = r.row(ScatterMethod::random, k);
      std::printf("(%.1f, %.1f) k=%2d smi %.4f  smi-mi %+.4f (se %.4f, %.2f se)\n", c.alpha_x, c.alpha_y, k,
                  smi.mean, smi.paired_diff_vs_mi, smi.paired_sem_vs_mi,
                  smi.paired_sem_vs_mi > 0 ? smi.paired_diff_vs_mi / smi.paired_sem_vs_mi : 0.0);
      if (contains(table.above, k)) {
        EXPECT_GT(smi.paired_diff_vs_mi, 2.0 * smi.paired_sem_vs_mi) << "SMI not 2 s.e. above MI at " << k;
      }
      if (contains(table.not_above, k)) {
        EXPECT_LE(smi.paired_diff_vs_mi, 2.0 * smi.paired_sem_vs_mi) << "SMI 2 s.e. above MI at " << k;
      }
      // SMI - random = (SMI - MI) - (random - MI); its s.e. bounded by the sum.
      const double diff = smi.paired_diff_vs_mi - rnd.paired_diff_vs_mi;
      EXPECT_GT(diff, 2.0 * (smi.paired_sem_vs_mi + rnd.paired_sem_vs_mi)) << "SMI not above random at " << k;
    }
  }
}

}  // namespace
