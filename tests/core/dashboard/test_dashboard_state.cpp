// DashboardState folds events into what the page shows.
#include <gtest/gtest.h>

#include "core/dashboard/dashboard_state.hpp"

using covernet::core::DashboardEvent;
using covernet::core::DashboardState;
using nlohmann::json;

namespace {
DashboardEvent ev(std::uint64_t seq, std::string kind, double t, json fields = json::object()) {
  return DashboardEvent{seq, std::move(kind), t, std::move(fields)};
}
json segment(double t0, double x) {
  return {{"t0", t0}, {"t1", t0 + 1}, {"from", {x, 0, 0}}, {"to", {x + 1, 0, 0}}};
}
}  // namespace

TEST(DashboardState, StartsEmptyInItsMode) {
  const DashboardState s("replay");
  EXPECT_EQ(s.snapshot()["mode"], "replay");
  EXPECT_EQ(s.seq(), 0u);
  EXPECT_FALSE(s.snapshot()["finished"].get<bool>());
}

TEST(DashboardState, FoldsEachKind) {
  DashboardState s;
  s.apply(ev(1, "mission", 0, {{"mission", {{"kind", "area"}, {"side", 256}}}}));
  s.apply(ev(2, "telemetry", 3,
             {{"agent", "sn0"}, {"role", "sn"}, {"activity", "flying"}, {"segment", segment(3, 10)}}));
  s.apply(ev(3, "counters", 4, {{"agent", "gn0"}, {"counters", {{"held", 5}}}}));
  s.apply(ev(4, "mscr", 5, {{"mscr", 0.25}, {"r", {0.5, 0.25}}, {"delivered", 3}}));
  s.apply(ev(5, "block", 5, {{"col", 2}, {"row", 3}, {"sensed", 4.5}}));
  s.apply(ev(6, "link", 6, {{"a", "sn0"}, {"b", "gn0"}, {"up", true}}));
  const json& j = s.snapshot();
  EXPECT_EQ(j["mission"]["side"], 256);
  EXPECT_EQ(j["agents"]["sn0"]["activity"], "flying");
  EXPECT_EQ(j["agents"]["sn0"]["track"], json::array({json::array({3.0, 10, 0})}));
  EXPECT_EQ(j["counters"]["gn0"]["held"], 5);
  EXPECT_DOUBLE_EQ(j["mscr"]["mscr"].get<double>(), 0.25);
  EXPECT_EQ(j["mscr_history"], json::array({json::array({5.0, 0.25, 0.5, 0.25})}));
  EXPECT_EQ(j["blocks"], json::array({json::array({2, 3, 5.0})}));
  EXPECT_EQ(j["links"]["sn0|gn0"]["up"], true);
  EXPECT_EQ(s.seq(), 6u);
  EXPECT_DOUBLE_EQ(j["t"].get<double>(), 6.0);
  s.apply(ev(7, "drop", 6.5, {{"sensor", 0}, {"landed", {1.5, 2}}, {"cumulative_delta", 0.25}}));
  ASSERT_EQ(s.snapshot()["drops"].size(), 1u);
  EXPECT_EQ(s.snapshot()["drops"][0]["landed"], json::array({1.5, 2}));
  EXPECT_DOUBLE_EQ(s.snapshot()["drops"][0]["t"].get<double>(), 6.5);
  EXPECT_FALSE(s.snapshot()["latest"].contains("drop"));
  s.apply(ev(8, "end", 6.5));
  EXPECT_TRUE(s.snapshot()["finished"].get<bool>());
}

TEST(DashboardState, ARestartedStationsMissionEventStartsTheDropsOver) {
  DashboardState s;
  s.apply(ev(1, "mission", 0, {{"mission", {{"kind", "scatter"}}}}));
  s.apply(ev(2, "drop", 1, {{"sensor", 0}}));
  s.apply(ev(3, "mission", 2, {{"mission", {{"kind", "scatter"}}}}));
  s.apply(ev(4, "drop", 2, {{"sensor", 0}}));
  s.apply(ev(5, "drop", 3, {{"sensor", 1}}));
  ASSERT_EQ(s.snapshot()["drops"].size(), 2u);
  EXPECT_EQ(s.snapshot()["drops"][1]["sensor"], 1);
}

TEST(DashboardState, TimeNeverGoesBackwards) {
  DashboardState s;
  s.apply(ev(1, "counters", 9, {{"agent", "a"}, {"counters", json::object()}}));
  s.apply(ev(2, "counters", 4, {{"agent", "b"}, {"counters", json::object()}}));
  EXPECT_DOUBLE_EQ(s.snapshot()["t"].get<double>(), 9.0);
}

TEST(DashboardState, TrackKeepsOnlyTheRecentPoints) {
  DashboardState s;
  for (std::size_t i = 0; i < DashboardState::kTrackPoints + 10; ++i) {
    s.apply(ev(i + 1, "telemetry", double(i),
               {{"agent", "gn0"}, {"role", "gn"}, {"segment", segment(double(i), double(i))}}));
  }
  const json& track = s.snapshot()["agents"]["gn0"]["track"];
  ASSERT_EQ(track.size(), DashboardState::kTrackPoints);
  EXPECT_EQ(track.back()[1], double(DashboardState::kTrackPoints + 9));
}

TEST(DashboardState, UnknownKindsAreKeptForLaterPanels) {
  DashboardState s;
  s.apply(ev(1, "scatter_drop", 2, {{"drone", "d0"}}));
  EXPECT_EQ(s.snapshot()["latest"]["scatter_drop"]["drone"], "d0");
}

TEST(DashboardState, FoldsARopewaysCoverageRowsPointsAndLosses) {
  DashboardState s;
  s.apply(ev(1, "mission", 0, {{"mission", {{"kind", "ropeway"}}}}));
  s.apply(ev(2, "coverage", 2, {{"h", {0.1, 0.2, 0.3, 0.4, 0.5}}, {"observations", 3}}));
  s.apply(ev(3, "points", 2, {{"c", {0.25, 0.5}}}));
  s.apply(ev(4, "camera_lost", 3, {{"camera", "cam1"}}));
  s.apply(ev(5, "coverage", 4, {{"h", {0.2, 0.3, 0.4, 0.5, 0.6}}, {"observations", 5}}));
  const json& j = s.snapshot();
  EXPECT_EQ(j["coverage"], json({{"t", 4.0}, {"h", {0.2, 0.3, 0.4, 0.5, 0.6}}, {"observations", 5}}));
  EXPECT_EQ(j["coverage_history"], json::array({json::array({2.0, 0.1, 0.2, 0.3, 0.4, 0.5}),
                                                json::array({4.0, 0.2, 0.3, 0.4, 0.5, 0.6})}));
  EXPECT_EQ(j["point_coverage"], json({{"t", 2.0}, {"c", {0.25, 0.5}}}));
  EXPECT_EQ(j["lost"], json::array({json({{"camera", "cam1"}, {"t", 3.0}})}));
  EXPECT_TRUE(j["latest"].empty());
  // A mission announced again starts the history and the losses over.
  s.apply(ev(6, "mission", 5, {{"mission", {{"kind", "ropeway"}}}}));
  EXPECT_TRUE(s.snapshot()["coverage_history"].empty());
  EXPECT_TRUE(s.snapshot()["lost"].empty());
}
