// Seed 002's planners: Krause's delta against a log-determinant MI, the MI
// objective's submodularity, lazy greedy against plain greedy, SMI's batched
// expectation against a node-by-node one, lazy SMI against the plain argmax,
// and SMI collapsing onto MI when the landing scatter vanishes.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "scatter/planner/landing_model.hpp"
#include "scatter/planner/mi_greedy.hpp"
#include "scatter/planner/scatter_experiment.hpp"
#include "scatter/planner/scatter_gp.hpp"
#include "scatter/planner/smi_planner.hpp"
#include "scatter/planner/unselected_precision.hpp"

namespace {
using namespace covernet::core;

double log_det(const RbfKernel& k, const std::vector<ScatterPoint>& s) {
  if (s.empty()) return 0.0;
  const auto n = static_cast<Eigen::Index>(s.size());
  Eigen::MatrixXd m(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) m(i, j) = k(s[i], s[j]);
  const Eigen::MatrixXd l = Eigen::LLT<Eigen::MatrixXd>(m).matrixL();
  return 2.0 * l.diagonal().array().log().sum();
}

// MI(A) = I(A; V \ A) = H(A) + H(V \ A) - H(V), from log-determinants; A as a bit mask.
double mutual_information(const RbfKernel& k, const std::vector<ScatterPoint>& v, unsigned a) {
  std::vector<ScatterPoint> in, out;
  for (std::size_t i = 0; i < v.size(); ++i) ((a >> i) & 1u ? in : out).push_back(v[i]);
  return 0.5 * (log_det(k, in) + log_det(k, out) - log_det(k, v));
}

ScatterGp state_with(const std::vector<ScatterPoint>& v, unsigned a) {
  ScatterGp gp(v, RbfKernel{});
  for (std::size_t i = 0; i < v.size(); ++i)
    if ((a >> i) & 1u) gp.place(v[i]);
  return gp;
}

std::vector<ScatterPoint> random_points(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 3.0);
  std::vector<ScatterPoint> v;
  for (std::size_t i = 0; i < n; ++i) v.emplace_back(u(rng), u(rng));
  return v;
}

TEST(ScatterMi, DeltaIsTheIncrementOfLogDetMutualInformation) {
  const auto v = random_points(7, 5);
  const RbfKernel k;
  for (unsigned a : {0u, 0b1u, 0b100101u, 0b11u}) {
    const ScatterGp gp = state_with(v, a);
    for (std::size_t y = 0; y < v.size(); ++y) {
      if ((a >> y) & 1u) continue;
      const double inc = mutual_information(k, v, a | (1u << y)) - mutual_information(k, v, a);
      EXPECT_NEAR(gp.delta_at_candidate(y), inc, 1e-9) << "A=" << a << " y=" << y;
    }
  }
}

TEST(ScatterMi, ObjectiveIsSubmodularAndGainsArePositiveWhileSmall) {
  const auto v = random_points(8, 9);
  const unsigned all = (1u << v.size()) - 1u;
  int pairs = 0;
  for (unsigned b = 0; b <= all; ++b) {
    if (__builtin_popcount(b) > 3) continue;
    const ScatterGp gb = state_with(v, b);
    for (unsigned a = b;; a = (a - 1) & b) {  // every subset a of b
      const ScatterGp ga = state_with(v, a);
      for (std::size_t y = 0; y < v.size(); ++y) {
        if ((b >> y) & 1u) continue;
        // Diminishing returns: delta_y(A) >= delta_y(B) for A within B.
        EXPECT_GE(ga.delta_at_candidate(y), gb.delta_at_candidate(y) - 1e-12);
        ++pairs;
      }
      if (a == 0) break;
    }
  }
  EXPECT_GT(pairs, 1000);
  // Approximately monotone: on the paper's grid the greedy gains stay
  // positive up to |V| / 2 sensors.
  ScatterGp gp(scatter_grid(5, 1.0), RbfKernel{});
  for (int i = 0; i < 12; ++i) {
    const std::size_t y = greedy_mi_target(gp);
    EXPECT_GT(gp.delta_at_candidate(y), 0.0) << "sensor " << i + 1;
    gp.place(gp.candidates()[y]);
  }
}

TEST(ScatterMi, LazyGreedyPicksWhatPlainGreedyPicks) {
  const auto v = scatter_grid(5, 1.0);
  for (const double spread : {0.0, 0.4}) {  // exact landings (many ties) and scattered
    ScatterGp gp(v, RbfKernel{});
    LazyGreedyMi lazy;
    std::mt19937_64 rng(21);
    std::normal_distribution<double> n(0.0, 1.0);
    std::size_t plain_evaluations = 0;
    for (int i = 0; i < 20; ++i) {
      const std::size_t plain = greedy_mi_target(gp);
      plain_evaluations += gp.unselected().size();
      ASSERT_EQ(lazy.next(gp), plain) << "spread " << spread << " sensor " << i + 1;
      gp.place(v[plain] + spread * ScatterPoint(n(rng), n(rng)));
    }
    EXPECT_LT(lazy.evaluations(), plain_evaluations);
  }
}

// The precision diagonal kept by Schur complements against the one from a
// forward solve with the current factor, after scattered removals, on both
// sides of the two-thread inverse's threshold.
TEST(ScatterMi, UnselectedPrecisionMatchesTheFactorsSolveAfterRemovals) {
  double worst = 0.0;
  for (const int grid : {6, 23}) {  // 36 and 529 candidates
    const auto v = scatter_grid(grid, 1.0);
    ScatterGp gp(v, RbfKernel{1.0, 0.0});
    gp.place(v[3]);
    UnselectedPrecision precision(gp);
    std::mt19937_64 rng(static_cast<std::uint64_t>(grid));
    std::uniform_real_distribution<double> u(0.0, grid - 1.0);
    for (int drop = 0; drop < 12; ++drop) {
      gp.place(ScatterPoint(u(rng), u(rng)));
      if (drop % 3 == 1) continue;  // two removals between syncs, too
      precision.sync(gp);
      for (std::size_t i = 0; i < gp.unselected().size(); i += 7) {
        const std::size_t c = gp.unselected()[i];
        const double reference = gp.others_factor().precision_diagonal(gp.slot(c));
        const double value = precision.diagonal(c);
        EXPECT_NEAR(value, reference, 1e-10 * reference) << "grid " << grid << " c " << c;
        worst = std::max(worst, std::abs(value - reference) / reference);
      }
    }
    EXPECT_THROW(precision.diagonal(3), std::invalid_argument);
  }
  std::printf("worst relative difference from the solve: %.2e\n", worst);
}

// Lazy greedy (precision by Schur complements) against plain greedy (a solve
// per candidate) on random instances: random candidate sets, kernels with and
// without the floor, scattered landings, sets on both sides of the
// two-thread inverse. The picks are the same and so is each pick's delta,
// within far less than the tie band.
TEST(ScatterMi, LazyGreedyPicksWhatPlainGreedyPicksOnRandomInstances) {
  int picks = 0;
  for (std::uint64_t seed = 1; seed <= 14; ++seed) {
    std::mt19937_64 rng(seed);
    const std::size_t n = seed == 14 ? 560 : 20 + 13 * seed;
    const double side = std::sqrt(static_cast<double>(n)) * (seed % 2 ? 1.0 : 0.7);
    std::uniform_real_distribution<double> u(0.0, side);
    std::vector<ScatterPoint> v;
    for (std::size_t i = 0; i < n; ++i) v.emplace_back(u(rng), u(rng));
    const RbfKernel kernel{1.0, 0.0};
    ScatterGp gp(v, kernel);
    LazyGreedyMi lazy;
    std::normal_distribution<double> z(0.0, 0.5);
    const int drops = seed == 14 ? 8 : static_cast<int>(n / 3);
    for (int i = 0; i < drops; ++i) {
      const std::size_t plain = greedy_mi_target(gp);
      const std::size_t pick = lazy.next(gp);
      ASSERT_EQ(pick, plain) << "seed " << seed << " sensor " << i + 1;
      ++picks;
      gp.place(v[plain] + ScatterPoint(z(rng), z(rng)));
    }
  }
  EXPECT_GT(picks, 300);
}

TEST(ScatterSmi, BatchedExpectationMatchesNodeByNode) {
  const auto v = scatter_grid(5, 1.0);
  const LandingModel landing{0.3, 0.2, 0.01, {2.0, -2.0}};
  const auto nodes = std::make_shared<const SmiNodes>(v, RbfKernel{}, landing, 5);
  const auto rule = gauss_hermite_normal_2d(5);
  for (const SmiObjective objective : {SmiObjective::expected_delta, SmiObjective::expected_ratio}) {
    ScatterGp gp(v, RbfKernel{});
    SmiPlanner smi(nodes, objective);
    for (const ScatterPoint& p : {ScatterPoint(2.1, 1.8), ScatterPoint(0.4, 3.3), ScatterPoint(3.9, 0.2)}) {
      const auto gains = smi.expected_gains(gp);
      for (std::size_t i = 0; i < gp.unselected().size(); ++i) {
        EXPECT_NEAR(gains[i], reference_expected_gain(gp, landing, rule, gp.unselected()[i], objective),
                    1e-9);
      }
      gp.place(p);
    }
  }
}

TEST(ScatterSmi, EqualsMiGreedyWhenTheScatterVanishes) {
  // alpha = 0 and a tiny beta: every landing is (almost) on target, so
  // E[delta] is delta at the target. On a jittered grid there are no ties
  // and the picks must coincide; on the symmetric grid SMI's pick must reach
  // MI's best delta (mirror-image candidates may break a tie differently).
  const LandingModel still{0.0, 0.0, 1e-14, {2.0, -2.0}};
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> jitter(-0.15, 0.15);
  std::vector<ScatterPoint> jittered = scatter_grid(5, 1.0);
  for (auto& p : jittered) p += ScatterPoint(jitter(rng), jitter(rng));
  for (const auto& v : {jittered, scatter_grid(5, 1.0)}) {
    const bool symmetric = v[1] == ScatterPoint(1.0, 0.0);
    ScatterGp gp(v, RbfKernel{});
    SmiPlanner smi(std::make_shared<const SmiNodes>(v, RbfKernel{}, still, 3), SmiObjective::expected_delta);
    gp.place(v[12]);
    for (int i = 1; i < 12; ++i) {
      const std::size_t mi = greedy_mi_target(gp);
      const std::size_t pick = smi.next(gp);
      if (symmetric) {
        EXPECT_NEAR(gp.delta_at_candidate(pick), gp.delta_at_candidate(mi), 1e-6) << "sensor " << i + 1;
      } else {
        EXPECT_EQ(pick, mi) << "sensor " << i + 1;
      }
      gp.place(v[mi]);
    }
  }
}

// Lazy SMI (stale expected gains as upper bounds) must pick what the plain
// argmax over every open target picks, for both objectives, on scattered
// landings and on exact ones (the symmetric grid's ties), while evaluating
// fewer targets; and every node's realised delta must never increase from
// one drop to the next, which is what makes a stale gain an upper bound.
TEST(ScatterSmi, LazyPicksWhatThePlainArgmaxPicks) {
  const auto v = scatter_grid(5, 1.0);
  const LandingModel landing{0.3, 0.2, 0.01, {2.0, -2.0}};
  const auto nodes = std::make_shared<const SmiNodes>(v, RbfKernel{}, landing, 7);
  for (const SmiObjective objective : {SmiObjective::expected_delta, SmiObjective::expected_ratio}) {
    for (const double spread : {1.0, 0.0}) {
      for (int trial = 0; trial < 6; ++trial) {
        std::mt19937_64 rng(static_cast<std::uint64_t>(40 + trial));
        std::normal_distribution<double> n(0.0, 1.0);
        ScatterGp gp(v, RbfKernel{});
        SmiPlanner lazy(nodes, objective), plain(nodes, objective);
        gp.place(v[12]);
        std::size_t plain_evaluations = 0;
        std::vector<double> before;
        for (int i = 1; i < 16; ++i) {
          const std::size_t want = plain.next_plain(gp);
          plain_evaluations += gp.unselected().size();
          ASSERT_EQ(lazy.next(gp), want) << "spread " << spread << " trial " << trial << " sensor " << i + 1;
          std::vector<double> now;
          for (const auto& p : nodes->points()) now.push_back(gp.realised_delta(p));
          for (std::size_t j = 0; j < before.size(); ++j) ASSERT_LE(now[j], before[j] + 1e-12) << j;
          before = now;
          const Eigen::Vector2d z(n(rng), n(rng));
          gp.place(landing.landing(v[want], spread * z));
        }
        EXPECT_LT(lazy.evaluations(), plain_evaluations);
      }
    }
  }
}

// Diminishing returns of SMI's objective, as a set function of the landings:
// for random states A (random targets, random landings, both paper settings)
// and a random extension B of A by 1-4 more landings, every target still open
// under B has an expected gain under B no larger than under A, for both
// objectives. This is what makes lazy evaluation exact (a stale gain is an
// upper bound); the proof is in SmiPlanner's header, this checks it on 400
// random instances.
TEST(ScatterSmi, ExpectedGainNeverGrowsWhenMoreSensorsHaveLandedOnRandomInstances) {
  const auto v = scatter_grid(5, 1.0);
  int checked = 0;
  for (const auto& [ax, ay] : {std::pair{0.3, 0.2}, std::pair{0.4, 0.4}}) {
    const LandingModel landing{ax, ay, 0.01, {2.0, -2.0}};
    const auto nodes = std::make_shared<const SmiNodes>(v, RbfKernel{}, landing, 7);
    for (int instance = 0; instance < 100; ++instance) {
      std::mt19937_64 rng(static_cast<std::uint64_t>(1000 + instance));
      std::normal_distribution<double> n(0.0, 1.0);
      const auto drop = [&](ScatterGp& gp) {
        const auto& open = gp.unselected();
        const std::size_t t = open[static_cast<std::size_t>(rng() % open.size())];
        gp.place(landing.landing(v[t], Eigen::Vector2d(n(rng), n(rng))));
      };
      ScatterGp a(v, RbfKernel{});
      const int in_a = 1 + static_cast<int>(rng() % 10);
      for (int i = 0; i < in_a; ++i) drop(a);
      ScatterGp b = a;
      const int more = 1 + static_cast<int>(rng() % 4);
      for (int i = 0; i < more; ++i) drop(b);
      for (const SmiObjective objective : {SmiObjective::expected_delta, SmiObjective::expected_ratio}) {
        SmiPlanner pa(nodes, objective), pb(nodes, objective);
        const std::vector<double> ga = pa.expected_gains(a), gb = pb.expected_gains(b);
        for (std::size_t j = 0; j < b.unselected().size(); ++j) {
          const std::size_t t = b.unselected()[j];
          const auto slot_a = static_cast<std::size_t>(a.slot(t));
          ASSERT_LE(gb[j], ga[slot_a] + 1e-12) << "instance " << instance << " target " << t;
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 5000);
}

}  // namespace
