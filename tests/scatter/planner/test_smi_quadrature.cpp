// The SMI expectation's default rule against the most accurate one of the
// convergence study (docs/reproduction.md, "The quadrature"), the 1,597-point
// lattice (which SmiRuleStudy checks against the cell-by-cell expectation):
// on random GP states (a few sensors landed from the paper's landing model,
// both paper settings, five seeds) the default lattice's greedy pick must
// agree with the reference's more often, and lose less of its gain, than
// the earlier defaults (Gauss-Hermite 7 x 7 and 11 x 11), and its gains stay
// within 0.05 of the reference's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <utility>
#include <vector>

#include "scatter/planner/lattice_rule.hpp"
#include "scatter/planner/scatter_experiment.hpp"
#include "scatter/planner/scatter_gp.hpp"
#include "scatter/planner/smi_planner.hpp"

namespace {
using namespace covernet::core;

struct Errors {
  double worst = 0.0;  // max over states and targets of abs(gain - reference gain)
  double sum = 0.0;    // of abs(gain - reference gain)
  int count = 0;
  int states = 0;
  int argmax_differs = 0;  // states where the rule's greedy pick is not the reference's
  double regret = 0.0;     // sum over states of the reference gain lost by the rule's pick
  double mean() const { return sum / count; }
};

Errors errors_of(const std::vector<QuadratureNode>& nodes, int seeds) {
  const auto v = scatter_grid(5, 1.0);
  const RbfKernel kernel;
  Errors e;
  for (const auto& [ax, ay] : {std::pair{0.3, 0.2}, std::pair{0.4, 0.4}}) {
    const LandingModel landing{ax, ay, 0.01, default_scatter_start(5, 1.0)};
    const auto rule = std::make_shared<const SmiNodes>(v, kernel, landing, nodes);
    const auto reference =
        std::make_shared<const SmiNodes>(v, kernel, landing, fibonacci_lattice_normal_2d(1597, 0));
    for (int seed = 1; seed <= seeds; ++seed) {
      std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
      std::normal_distribution<double> normal;
      ScatterGp gp(v, kernel);
      for (int k = 0; k < 10; ++k) {
        // The state after k drops on random open targets.
        if (k >= 1 && k % 3 == 1) {
          SmiPlanner a(rule, SmiObjective::expected_delta), b(reference, SmiObjective::expected_delta);
          const auto ga = a.expected_gains(gp), gb = b.expected_gains(gp);
          for (std::size_t t = 0; t < ga.size(); ++t) {
            e.worst = std::max(e.worst, std::abs(ga[t] - gb[t]));
            e.sum += std::abs(ga[t] - gb[t]);
            ++e.count;
          }
          const std::size_t pick = a.next_plain(gp), best = b.next_plain(gp);
          e.argmax_differs += pick != best;
          e.regret +=
              gb[static_cast<std::size_t>(gp.slot(best))] - gb[static_cast<std::size_t>(gp.slot(pick))];
          ++e.states;
        }
        const auto& open = gp.unselected();
        const std::size_t target = open[static_cast<std::size_t>(rng() % open.size())];
        gp.place(landing.landing(v[target], Eigen::Vector2d(normal(rng), normal(rng))));
      }
    }
  }
  return e;
}

// What the greedy planner needs from the expectation is its argmax: judged
// by the reference gain lost by the rule's pick (regret) and how often the
// pick differs; the gains themselves too (docs/reproduction.md: Gauss-Hermite
// is off by 0.02-0.08 per target, the default lattice by about 0.003).
TEST(SmiQuadrature, TheDefaultRulePicksCloserToTheReferenceThanTheEarlierOnesOnRandomStates) {
  const ScatterConfig defaults;
  ASSERT_EQ(defaults.lattice_points, kDefaultSmiLatticePoints);
  const Errors chosen = errors_of(smi_rule(defaults), 5);
  const Errors gh7 = errors_of(gauss_hermite_normal_2d(7), 5);
  const Errors gh11 = errors_of(gauss_hermite_normal_2d(11), 5);
  for (const auto& [name, e] :
       {std::pair{"default", chosen}, std::pair{"GH 7", gh7}, std::pair{"GH 11", gh11}}) {
    std::printf("%s: gain error mean %.5f worst %.5f; pick differs in %d of %d states, regret %.5f\n", name,
                e.mean(), e.worst, e.argmax_differs, e.states, e.regret / e.states);
  }
  EXPECT_LT(chosen.argmax_differs, gh7.argmax_differs);
  EXPECT_LE(chosen.argmax_differs, gh11.argmax_differs);
  EXPECT_LT(chosen.regret, gh7.regret);
  EXPECT_LE(chosen.regret, gh11.regret);
  EXPECT_LT(chosen.mean(), gh11.mean() / 4);
  EXPECT_LT(chosen.worst, 0.05);
}

}  // namespace
