// The SMI expectation's default rule against the most accurate one of the
// convergence study (docs/reproduction.md, "The quadrature"): on random GP
// states (a few sensors landed from the paper's landing model, both paper
// settings, five seeds) the default Gauss-Hermite rule's greedy pick must
// agree with 33 x 33's more often, and lose less of its gain, than the old
// 7 x 7 rule's, and its gains stay within 0.3 of 33 x 33's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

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

Errors errors_of(int order, int seeds) {
  const auto v = scatter_grid(5, 1.0);
  const RbfKernel kernel;
  Errors e;
  for (const auto& [ax, ay] : {std::pair{0.3, 0.2}, std::pair{0.4, 0.4}}) {
    const LandingModel landing{ax, ay, 0.01, default_scatter_start(5, 1.0)};
    const auto rule = std::make_shared<const SmiNodes>(v, kernel, landing, order);
    const auto reference = std::make_shared<const SmiNodes>(v, kernel, landing, 33);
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
// pick differs. The per-target gains are not that close (docs/reproduction.md:
// mean abs error about 0.07 for both 7 x 7 and 11 x 11), which is why the
// study judges whole Fig. 5 tables.
TEST(SmiQuadrature, TheDefaultRulePicksCloserToTheReferenceThanTheOldOneOnRandomStates) {
  const ScatterConfig defaults;
  const Errors chosen = errors_of(defaults.quadrature_order, 5);
  const Errors old = errors_of(7, 5);
  std::printf("GH %d: gain error mean %.5f worst %.5f; pick differs in %d of %d states, regret %.5f\n",
              defaults.quadrature_order, chosen.mean(), chosen.worst, chosen.argmax_differs, chosen.states,
              chosen.regret / chosen.states);
  std::printf("GH 7: gain error mean %.5f worst %.5f; pick differs in %d of %d states, regret %.5f\n",
              old.mean(), old.worst, old.argmax_differs, old.states, old.regret / old.states);
  EXPECT_LT(chosen.argmax_differs, old.argmax_differs);
  EXPECT_LT(chosen.regret, old.regret);
  EXPECT_LE(2 * chosen.argmax_differs, chosen.states) << "the default's pick differs in most states";
  EXPECT_LT(chosen.worst, 0.3);
}

}  // namespace
