// The SMI rules of the convergence study (docs/reproduction.md) target by
// target against the cell-by-cell expectation (cell_expectation.hpp, order
// 14), on random paper-grid states of both settings: mean and worst error of
// the expected gain, how often the greedy pick differs and the reference gain
// it loses. Label long (about a minute of CPU): the study's table, printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "scatter/planner/cell_expectation.hpp"
#include "scatter/planner/lattice_rule.hpp"
#include "scatter/planner/scatter_experiment.hpp"
#include "scatter/planner/smi_planner.hpp"

namespace {
using namespace covernet::core;

struct Rule {
  std::string name;
  std::vector<QuadratureNode> nodes;
};

struct Errors {
  double worst = 0.0, sum = 0.0, regret = 0.0;
  int count = 0, states = 0, differs = 0;
};

TEST(SmiRuleStudy, EveryRuleAgainstTheCellByCellExpectation) {
  const auto v = scatter_grid(5, 1.0);
  const RbfKernel kernel;
  const std::vector<Rule> rules{{"gh7", gauss_hermite_normal_2d(7)},
                                {"gh11", gauss_hermite_normal_2d(11)},
                                {"gh15", gauss_hermite_normal_2d(15)},
                                {"gh21", gauss_hermite_normal_2d(21)},
                                {"gh33", gauss_hermite_normal_2d(33)},
                                {"lat1597", fibonacci_lattice_normal_2d(1597, 0)},
                                {"lat89", fibonacci_lattice_normal_2d(89, 0)},
                                {"lat144", fibonacci_lattice_normal_2d(144, 0)},
                                {"lat233", fibonacci_lattice_normal_2d(233, 0)},
                                {"lat377", fibonacci_lattice_normal_2d(377, 0)},
                                {"lat610", fibonacci_lattice_normal_2d(610, 0)}};
  for (const auto& [ax, ay] : {std::pair{0.3, 0.2}, std::pair{0.4, 0.4}}) {
    const LandingModel landing{ax, ay, 0.01, default_scatter_start(5, 1.0)};
    std::vector<std::shared_ptr<const SmiNodes>> nodes;
    for (const auto& r : rules)
      nodes.push_back(std::make_shared<const SmiNodes>(v, kernel, landing, r.nodes));
    std::vector<Errors> errors(rules.size());
    double reference_spread = 0.0;
    for (int seed = 1; seed <= 3; ++seed) {
      std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
      std::normal_distribution<double> normal;
      ScatterGp gp(v, kernel);
      for (int k = 0; k < 10; ++k) {
        if (k % 3 == 1) {  // the states after 1, 4 and 7 drops
          std::vector<double> reference;
          for (const std::size_t t : gp.unselected()) {
            reference.push_back(cell_expected_gain(gp, landing, t, SmiObjective::expected_delta, 14));
          }
          // The reference's own error, against order 10, on one target per state.
          reference_spread =
              std::max(reference_spread,
                       std::abs(reference[0] - cell_expected_gain(gp, landing, gp.unselected()[0],
                                                                  SmiObjective::expected_delta, 10)));
          const std::size_t best = static_cast<std::size_t>(
              std::max_element(reference.begin(), reference.end()) - reference.begin());
          for (std::size_t r = 0; r < rules.size(); ++r) {
            SmiPlanner planner(nodes[r], SmiObjective::expected_delta);
            const auto gains = planner.expected_gains(gp);
            for (std::size_t i = 0; i < gains.size(); ++i) {
              const double e = std::abs(gains[i] - reference[i]);
              errors[r].worst = std::max(errors[r].worst, e);
              errors[r].sum += e;
              ++errors[r].count;
            }
            const std::size_t pick =
                static_cast<std::size_t>(std::max_element(gains.begin(), gains.end()) - gains.begin());
            errors[r].differs += pick != best;
            errors[r].regret += reference[best] - reference[pick];
            ++errors[r].states;
          }
        }
        const auto& open = gp.unselected();
        const std::size_t target = open[static_cast<std::size_t>(rng() % open.size())];
        gp.place(landing.landing(v[target], Eigen::Vector2d(normal(rng), normal(rng))));
      }
    }
    std::printf("alpha (%.1f, %.1f): reference order 14 vs 10, worst %.2e\n", ax, ay, reference_spread);
    std::printf("| rule | mean abs error | worst | pick differs | mean regret |\n");
    for (std::size_t r = 0; r < rules.size(); ++r) {
      const Errors& e = errors[r];
      std::printf("| %s | %.5f | %.5f | %d of %d | %.5f |\n", rules[r].name.c_str(), e.sum / e.count, e.worst,
                  e.differs, e.states, e.regret / e.states);
    }
    EXPECT_LT(reference_spread, 1e-3);
    // The densest rules are the closest: a rule that does not converge to the
    // reference (or a wrong reference) fails here.
    EXPECT_LT(errors[4].sum, errors[0].sum);
    EXPECT_LT(errors[5].sum, errors[0].sum);
  }
}

}  // namespace
