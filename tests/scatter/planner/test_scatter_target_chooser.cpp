// ScatterTargetChooser, the online planner of a scatter mission: with one
// drone it picks what the Fig. 5 experiment picks, it never picks a target
// another drone is flying to, and its random stream survives a restart.
#include "scatter/planner/scatter_target_chooser.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <vector>

using namespace covernet::core;

namespace {

ScatterConfig paper_config(std::uint64_t seed) {
  ScatterConfig c;
  c.seed = seed;
  c.sensors = 12;
  return c;
}

LandingModel landing_of(const ScatterConfig& c) {
  return {c.alpha_x, c.alpha_y, c.beta, default_scatter_start(c.grid, c.spacing)};
}

// The chooser's targets when the sensors land where trial `trial` of the
// experiment put them.
std::vector<std::size_t> online_targets(const ScatterConfig& c, ScatterMethod method,
                                        const ScatterTrial& trial) {
  const std::vector<ScatterPoint> candidates = scatter_grid(c.grid, c.spacing);
  ScatterTargetChooser chooser(method, candidates, c.kernel, {landing_of(c)}, smi_rule(c), c.seed);
  ScatterGp gp(candidates, c.kernel);
  std::vector<std::size_t> targets;
  for (std::size_t k = 0; k < trial.landings.size(); ++k) {
    targets.push_back(chooser.next(gp, 0, k, {}));
    gp.place(trial.landings[k]);
  }
  return targets;
}

}  // namespace

TEST(ScatterTargetChooser, OneDronePicksWhatTheExperimentPicks) {
  for (ScatterMethod method : kScatterMethods) {
    const ScatterConfig c = paper_config(7);
    const ScatterTrial trial = run_scatter_trial(c, method, 0);
    ASSERT_EQ(trial.targets.size(), 12u);
    EXPECT_EQ(online_targets(c, method, trial), trial.targets) << to_string(method);
  }
  // Another trial of the deterministic methods: other landings, other targets, still the same picks.
  for (ScatterMethod method : {ScatterMethod::smi, ScatterMethod::mi}) {
    const ScatterConfig c = paper_config(7);
    const ScatterTrial trial = run_scatter_trial(c, method, 3);
    EXPECT_EQ(online_targets(c, method, trial), trial.targets) << to_string(method);
  }
}

TEST(ScatterTargetChooser, TheFirstTargetIsTheCentreUnlessAnotherDroneFliesThere) {
  const ScatterConfig c = paper_config(1);
  const std::vector<ScatterPoint> candidates = scatter_grid(c.grid, c.spacing);
  const std::size_t centre = centre_candidate(candidates);
  EXPECT_EQ(centre, 12u);  // (2, 2) on the 5 x 5 grid
  for (ScatterMethod method : {ScatterMethod::smi, ScatterMethod::mi}) {
    ScatterTargetChooser chooser(method, candidates, c.kernel, {landing_of(c), landing_of(c)}, smi_rule(c),
                                 c.seed);
    const ScatterGp gp(candidates, c.kernel);
    EXPECT_EQ(chooser.next(gp, 0, 0, {}), centre) << to_string(method);
    const std::size_t second = chooser.next(gp, 1, 0, {centre});
    EXPECT_NE(second, centre) << to_string(method);
    EXPECT_LT(second, candidates.size());
  }
}

TEST(ScatterTargetChooser, NeverPicksAPendingTarget) {
  const ScatterConfig c = paper_config(2);
  const std::vector<ScatterPoint> candidates = scatter_grid(c.grid, c.spacing);
  for (ScatterMethod method : kScatterMethods) {
    ScatterTargetChooser chooser(method, candidates, c.kernel, {landing_of(c)}, smi_rule(c), c.seed);
    ScatterGp gp(candidates, c.kernel);
    gp.place(candidates[12]);
    std::set<std::size_t> pending;
    // Every pick joins the pending set, so each must be new and unselected.
    for (std::size_t k = 1; k < candidates.size(); ++k) {
      const std::size_t t = chooser.next(gp, 0, k, pending);
      EXPECT_FALSE(pending.contains(t)) << to_string(method) << " pick " << k;
      EXPECT_FALSE(gp.selected(t)) << to_string(method) << " pick " << k;
      pending.insert(t);
    }
    EXPECT_EQ(pending.size(), candidates.size() - 1);
    EXPECT_THROW(chooser.next(gp, 0, candidates.size(), pending), std::logic_error) << to_string(method);
  }
}

TEST(ScatterTargetChooser, RandomStreamSurvivesASaveAndRestore) {
  const ScatterConfig c = paper_config(5);
  const std::vector<ScatterPoint> candidates = scatter_grid(c.grid, c.spacing);
  const ScatterGp gp(candidates, c.kernel);
  ScatterTargetChooser running(ScatterMethod::random, candidates, c.kernel, {landing_of(c)},
                               gauss_hermite_normal_2d(7), c.seed);
  for (std::size_t k = 0; k < 3; ++k) running.next(gp, 0, k, {});
  const std::string saved = running.random_state();

  ScatterTargetChooser restarted(ScatterMethod::random, candidates, c.kernel, {landing_of(c)},
                                 gauss_hermite_normal_2d(7), c.seed);
  ScatterTargetChooser fresh(ScatterMethod::random, candidates, c.kernel, {landing_of(c)},
                             gauss_hermite_normal_2d(7), c.seed);
  restarted.restore_random_state(saved);
  std::vector<std::size_t> a, b, f;
  for (std::size_t k = 3; k < 20; ++k) {
    a.push_back(running.next(gp, 0, k, {}));
    b.push_back(restarted.next(gp, 0, k, {}));
    f.push_back(fresh.next(gp, 0, k, {}));
  }
  EXPECT_EQ(a, b);
  EXPECT_NE(a, f);  // the restored stream is not simply restarted
  EXPECT_THROW(restarted.restore_random_state("not a generator"), std::runtime_error);
}
