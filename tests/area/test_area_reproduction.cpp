// Reproduction of the paper's Figs. 9–11 (expected shape:
// docs/reproduction.md#comparison-with-the-papers-expected-shape): the nine
// shipped area scenarios run with in-memory stores, and every claim about the
// curves is computed from the runs, once directly here from the threshold
// times and once through check_area_shape, which `covernet figure area` prints.
#include "area/area_shape.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "area/area_figure.hpp"
#include "area/area_figure_chart.hpp"
#include "area/area_thresholds.hpp"

using namespace covernet::core;

namespace {

const std::filesystem::path kScenarios = std::filesystem::path(COVERNET_SOURCE_DIR) / "deploy/scenarios";

constexpr ConnectionMode kFull = ConnectionMode::full_fixed;
constexpr ConnectionMode kMobile = ConnectionMode::mobile_intermittent;
constexpr ConnectionMode kFixed = ConnectionMode::fixed_intermittent;
constexpr SensingPolicy kXy = SensingPolicy::xy_sweep;
constexpr SensingPolicy kEddy = SensingPolicy::eddy_sweep;
constexpr SensingPolicy kBfs = SensingPolicy::bfs;

class AreaReproduction : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    runs_ = new std::vector<AreaFigureRun>(run_area_figure(load_area_figure_scenarios(kScenarios)));
  }
  static void TearDownTestSuite() {
    delete runs_;
    runs_ = nullptr;
  }

  static const std::vector<AreaFigureRun>& runs() { return *runs_; }
  static const MissionSummary& summary(ConnectionMode m, SensingPolicy p) {
    return find_run(runs(), m, p).result.summary;
  }
  // Threshold times, +infinity when never reached.
  static double t05(ConnectionMode m, SensingPolicy p) { return or_never(summary(m, p).t_mscr_05); }
  static double t085(ConnectionMode m, SensingPolicy p) { return or_never(summary(m, p).t_mscr_085); }
  static double t10(ConnectionMode m, SensingPolicy p) { return or_never(summary(m, p).t_mscr_10); }

 private:
  static double or_never(const std::optional<double>& t) {
    return t ? *t : std::numeric_limits<double>::infinity();
  }
  static std::vector<AreaFigureRun>* runs_;
};

std::vector<AreaFigureRun>* AreaReproduction::runs_ = nullptr;

std::string name(ConnectionMode m) { return short_name(m); }

}  // namespace

TEST_F(AreaReproduction, EveryMissionDeliversEveryReportAndCoversTheArea) {
  ASSERT_EQ(runs().size(), 9u);
  for (const AreaFigureRun& run : runs()) {
    SCOPED_TRACE(run.name);
    const MissionSummary& s = run.result.summary;
    EXPECT_FALSE(s.reached_time_limit);
    EXPECT_GT(s.generated, 0u);
    EXPECT_EQ(s.delivered, s.generated);
    EXPECT_NEAR(s.final_mscr, 1.0, 1e-9);
    ASSERT_TRUE(s.t_mscr_05 && s.t_mscr_085 && s.t_mscr_10);
    EXPECT_LE(*s.t_mscr_05, *s.t_mscr_085);
    EXPECT_LE(*s.t_mscr_085, *s.t_mscr_10);
  }
}

TEST_F(AreaReproduction, BfsRisesFastestAtFirstAndReachesOneLast) {
  for (ConnectionMode m : area_figure_modes()) {
    SCOPED_TRACE(name(m));
    EXPECT_LT(t05(m, kBfs), t05(m, kEddy));
    EXPECT_LT(t05(m, kBfs), t05(m, kXy));
    EXPECT_GT(t10(m, kBfs), t10(m, kEddy));
    EXPECT_GT(t10(m, kBfs), t10(m, kXy));
  }
}

TEST_F(AreaReproduction, BfsSlowsAfterAboutPointEightyFive) {
  // Still first at 0.85, then the longest way from 0.85 to 1.0.
  for (ConnectionMode m : area_figure_modes()) {
    SCOPED_TRACE(name(m));
    EXPECT_LT(t085(m, kBfs), std::min(t085(m, kXy), t085(m, kEddy)));
    const double bfs_tail = t10(m, kBfs) - t085(m, kBfs);
    EXPECT_GT(bfs_tail, t10(m, kXy) - t085(m, kXy));
    EXPECT_GT(bfs_tail, t10(m, kEddy) - t085(m, kEddy));
  }
}

TEST_F(AreaReproduction, SweepsReachOneAtAboutTheSameTime) {
  for (ConnectionMode m : area_figure_modes()) {
    SCOPED_TRACE(name(m));
    const double later = std::max(t10(m, kXy), t10(m, kEddy));
    EXPECT_LE(std::abs(t10(m, kXy) - t10(m, kEddy)), kSweepFinishTolerance * later);
  }
}

TEST_F(AreaReproduction, EddyIsAboveXyInTheMiddlePhase) {
  // Middle phase: from the first sweep's t_0.5 to the first sweep's t_0.85.
  for (ConnectionMode m : area_figure_modes()) {
    SCOPED_TRACE(name(m));
    EXPECT_LT(t05(m, kEddy), t05(m, kXy));
    const double from = std::min(t05(m, kXy), t05(m, kEddy));
    const double to = std::min(t085(m, kXy), t085(m, kEddy));
    ASSERT_LT(from, to);
    const StepComparison c = compare_mscr(find_run(runs(), m, kEddy).result.timeline,
                                          find_run(runs(), m, kXy).result.timeline, from, to);
    EXPECT_GT(c.mean_difference, 0.0);
  }
}

TEST_F(AreaReproduction, IntermittentModesRiseMoreSlowlyFixedSlowest) {
  for (SensingPolicy p : area_figure_policies()) {
    SCOPED_TRACE(display_name(p));
    for (ConnectionMode m : {kMobile, kFixed}) {
      EXPECT_GE(t05(m, p), t05(kFull, p)) << name(m);
      EXPECT_GE(t10(m, p), t10(kFull, p)) << name(m);
    }
    EXPECT_GT(t10(kFixed, p), t10(kMobile, p));
    EXPECT_GT(t10(kFixed, p), t10(kFull, p));
  }
}

TEST_F(AreaReproduction, ShapeCheckAgreesAndHoldsEverywhere) {
  const std::vector<AreaShapeFinding> findings = check_area_shape(runs());
  EXPECT_EQ(findings.size(), 21u);
  for (const AreaShapeFinding& f : findings) EXPECT_TRUE(f.holds) << f.claim << ": " << f.detail;
}

TEST_F(AreaReproduction, ShapeCheckCatchesAPolicySwap) {
  // Hand BFS's full-connected run to XY and back: the shape must break.
  std::vector<AreaFigureRun> swapped = runs();
  for (AreaFigureRun& run : swapped) {
    if (run.which.mode != kFull) continue;
    if (run.which.policy == kBfs)
      run.which.policy = kXy;
    else if (run.which.policy == kXy)
      run.which.policy = kBfs;
  }
  std::vector<std::string> failed;
  for (const AreaShapeFinding& f : check_area_shape(swapped)) {
    if (!f.holds) failed.push_back(f.claim);
  }
  EXPECT_NE(std::find(failed.begin(), failed.end(), "full: BFS reaches 0.5 first"), failed.end());
  EXPECT_NE(std::find(failed.begin(), failed.end(), "full: BFS reaches 1.0 last"), failed.end());
}

TEST_F(AreaReproduction, ThresholdTableHasOneRowPerRun) {
  const std::string csv = area_thresholds_csv(area_threshold_rows(runs()));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 10);
  EXPECT_EQ(csv.rfind("mode,policy,t_mscr_0.5,t_mscr_0.85,t_mscr_1.0,generated,delivered\n", 0), 0u);
  const MissionSummary& s = summary(kFixed, kBfs);
  EXPECT_NE(csv.find("fixed_intermittent,bfs," + format_seconds(*s.t_mscr_05) + "," +
                     format_seconds(*s.t_mscr_085) + "," + format_seconds(*s.t_mscr_10) + "," +
                     std::to_string(s.generated) + "," + std::to_string(s.delivered) + "\n"),
            std::string::npos);
  const std::string md = area_thresholds_markdown(area_threshold_rows(runs()));
  EXPECT_EQ(std::count(md.begin(), md.end(), '\n'), 11);
}

TEST_F(AreaReproduction, ChartsHaveThreeStepCurvesInPolicyColours) {
  for (ConnectionMode m : area_figure_modes()) {
    const LineChart chart = area_mscr_chart(runs(), m);
    EXPECT_EQ(chart.title, "MSCR, " + display_name(m));
    ASSERT_EQ(chart.series.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      const SensingPolicy p = area_figure_policies()[i];
      EXPECT_EQ(chart.series[i].name, display_name(p));
      EXPECT_EQ(chart.series[i].colour, policy_colour(p));
      EXPECT_EQ(chart.series[i].interpolation, Interpolation::step);
      EXPECT_EQ(chart.series[i].x.front(), 0.0);
      EXPECT_EQ(chart.series[i].y.back(), summary(m, p).final_mscr);
    }
    ASSERT_EQ(chart.reference_lines.size(), 2u);
    EXPECT_EQ(chart.reference_lines[0].y, 0.5);
    EXPECT_EQ(chart.reference_lines[1].y, 0.85);
    EXPECT_NO_THROW((void)chart.to_svg());
  }
}

TEST(AreaFigureHelpers, ThresholdCellsAndStepComparison) {
  EXPECT_EQ(format_seconds(352.5), "352.5");
  EXPECT_EQ(format_seconds(7539.0), "7539.0");
  EXPECT_EQ(format_seconds(0.25), "0.25");

  AreaThresholdRow never{{kFixed, kXy}, 10.0, std::nullopt, std::nullopt, 5, 3};
  EXPECT_EQ(area_thresholds_csv({never}).substr(area_thresholds_csv({}).size()),
            "fixed_intermittent,xy_sweep,10.0,,,5,3\n");
  EXPECT_NE(area_thresholds_markdown({never}).find("| 10.0 | never | never | 5 | 3 |"), std::string::npos);

  MscrTimeline a(1);
  a.append({1.0, 0.5, {0.5}, 1});
  a.append({3.0, 1.0, {1.0}, 2});
  MscrTimeline b(1);
  b.append({2.0, 0.75, {0.75}, 1});
  EXPECT_EQ(mscr_at(a, 0.5), 0.0);
  EXPECT_EQ(mscr_at(a, 1.0), 0.5);
  EXPECT_EQ(mscr_at(a, 2.9), 0.5);
  // Over [0, 4]: a - b is 0, 0.5, -0.25, 0.25 on the unit intervals.
  const StepComparison c = compare_mscr(a, b, 0.0, 4.0);
  EXPECT_DOUBLE_EQ(c.mean_difference, 0.5 / 4.0);
  EXPECT_DOUBLE_EQ(c.share_a_at_least_b, 0.75);
  EXPECT_THROW(compare_mscr(a, b, 1.0, 1.0), std::invalid_argument);
}

TEST(AreaFigureHelpers, MissingScenarioFolderNamesTheFile) {
  try {
    (void)load_area_figure_scenarios("/nonexistent/covernet");
    FAIL() << "expected AreaFigureError";
  } catch (const AreaFigureError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/covernet/area-xy-full.yaml"), std::string::npos)
        << e.what();
  }
}
