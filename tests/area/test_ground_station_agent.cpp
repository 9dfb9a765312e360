// The ground station: counts every report exactly once, rejects what it must,
// keeps MSCR and its timeline, and rebuilds both from its report log.
#include "area/ground_station_agent.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "core/dtn/memory_bundle_store.hpp"
#include "core/dtn/report_log.hpp"
#include "core/dtn/sqlite_bundle_store.hpp"
#include "store_test_support.hpp"

using namespace covernet::core;

namespace {

// Side 4, depth 2: level 1 has 2 x 2 blocks of 2 m, level 2 has 4 x 4 of 1 m.
GroundStationConfig small_config() {
  GroundStationConfig c;
  c.side = 4.0;
  c.depth = 2;
  c.sources = {"sn0", "sn1"};
  return c;
}

Bundle report(const std::string& origin, std::uint64_t seq, double x, double y) {
  Bundle b;
  b.id = BundleId{origin, seq};
  b.destination = "ground_station";
  b.created = 1.0;
  b.report = SensingReport{Vec3{x, y, 0.0}, 1.0};
  return b;
}

Envelope from_gateway(const Bundle& b, std::uint64_t seq) {
  return Envelope{"gateway", "ground_station", seq, 0.0, BundleTransfer{b}};
}

StepOutput run_step(GroundStationAgent& gs, std::uint64_t k, std::vector<Bundle> bundles) {
  StepInput in;
  in.step = k;
  in.time = static_cast<double>(k) * 0.5;
  std::uint64_t seq = 0;
  for (const Bundle& b : bundles) in.inbox.push_back(from_gateway(b, seq++));
  return gs.step(in);
}

std::vector<BundleId> acked(const StepOutput& out) {
  std::vector<BundleId> ids;
  for (const Envelope& e : out.outbox) {
    EXPECT_EQ(e.to, "gateway");
    if (const auto* a = std::get_if<CustodyAck>(&e.payload))
      ids.insert(ids.end(), a->ids.begin(), a->ids.end());
  }
  return ids;
}

struct Station {
  MemoryBundleStore store;
  ContactModel contacts{1};
  GroundStationAgent gs;
  explicit Station(ReportLog* log = nullptr, GroundStationConfig c = small_config())
      : gs(std::move(c), store, contacts, log) {}
};

}  // namespace

TEST(GroundStationAgent, CountsEachOriginSeqOnce) {
  Station s;
  const StepOutput a = run_step(s.gs, 1,
                                {report("sn0", 0, 0.5, 0.5), report("sn0", 0, 0.5, 0.5),
                                 report("sn0", 1, 1.5, 0.5), report("sn1", 0, 3.5, 3.5)});
  EXPECT_EQ(s.gs.delivered(), 3u);
  EXPECT_EQ(a.counters.delivered, 3u);
  EXPECT_EQ(a.counters.duplicates_dropped, 1u);
  EXPECT_EQ(a.counters.held, 0u);  // the destination keeps nothing in custody
  EXPECT_TRUE(a.finished);
  // A retransmission at a later step is dropped too, and acked again.
  const StepOutput b = run_step(s.gs, 2, {report("sn1", 0, 3.5, 3.5)});
  EXPECT_EQ(s.gs.delivered(), 3u);
  EXPECT_EQ(acked(b), (std::vector<BundleId>{BundleId{"sn1", 0}}));
  ASSERT_EQ(s.gs.accepted().size(), 3u);
  EXPECT_EQ(s.gs.accepted()[0].id, (BundleId{"sn0", 0}));
  EXPECT_EQ(s.gs.accepted()[2].id, (BundleId{"sn1", 0}));
  EXPECT_DOUBLE_EQ(s.gs.accepted()[2].arrived, 0.5);
}

TEST(GroundStationAgent, RejectsReportsOutsideTheAreaOrFromUnknownOrigins) {
  Station s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Bundle> bad = {report("sn0", 0, -0.1, 1.0), report("sn0", 1, 1.0, 4.01),
                                   report("sn0", 2, nan, 1.0), report("intruder", 0, 1.0, 1.0),
                                   report("sn0", 3, 1.0, std::numeric_limits<double>::infinity())};
  const StepOutput out = run_step(s.gs, 1, bad);
  EXPECT_EQ(s.gs.delivered(), 0u);
  EXPECT_EQ(s.gs.rejected(), 5u);
  EXPECT_EQ(out.counters.rejected, 5u);
  EXPECT_DOUBLE_EQ(s.gs.mscr().mscr(), 0.0);
  EXPECT_TRUE(s.gs.timeline().rows().empty());
  EXPECT_EQ(out.counters.rejections, (Rejections{{"malformed", 5}}));
  // None acked: custody of a rejected bundle is never confirmed.
  EXPECT_TRUE(acked(out).empty());
  // A rejected bundle sent again is rejected (and counted) again.
  run_step(s.gs, 2, {report("intruder", 0, 1.0, 1.0)});
  EXPECT_EQ(s.gs.rejected(), 6u);
  // The area's far edge and corners are inside.
  run_step(s.gs, 3, {report("sn1", 0, 4.0, 4.0), report("sn1", 1, 0.0, 0.0)});
  EXPECT_EQ(s.gs.delivered(), 2u);
  EXPECT_EQ(s.gs.rejected(), 6u);
}

TEST(GroundStationAgent, TimelineRowOnlyWhenMscrChanges) {
  Station s;
  run_step(s.gs, 1, {report("sn0", 0, 0.5, 0.5)});
  run_step(s.gs, 2, {report("sn0", 1, 0.6, 0.7)});  // same finest block: no change
  run_step(s.gs, 3, {});
  run_step(s.gs, 4, {report("sn0", 2, 1.5, 0.5), report("sn1", 0, 1.25, 0.25)});  // sibling block
  run_step(s.gs, 5, {report("sn1", 1, 3.0, 3.0)});                                // another level-1 block
  const std::vector<MscrRow>& rows = s.gs.timeline().rows();
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_DOUBLE_EQ(rows[0].t, 0.5);
  EXPECT_DOUBLE_EQ(rows[0].mscr, (1.0 / 4 + 1.0 / 16) / 2);
  EXPECT_EQ(rows[0].ratios, (std::vector<double>{0.25, 1.0 / 16}));
  EXPECT_EQ(rows[0].delivered, 1u);
  EXPECT_DOUBLE_EQ(rows[1].t, 2.0);
  EXPECT_DOUBLE_EQ(rows[1].mscr, (1.0 / 4 + 2.0 / 16) / 2);
  EXPECT_EQ(rows[1].delivered, 4u);  // counts the no-change report of step 2 too
  EXPECT_DOUBLE_EQ(rows[2].t, 2.5);
  EXPECT_DOUBLE_EQ(rows[2].mscr, (2.0 / 4 + 3.0 / 16) / 2);
  EXPECT_EQ(rows[2].delivered, 5u);
  EXPECT_DOUBLE_EQ(s.gs.mscr().mscr(), rows[2].mscr);

  const std::vector<MscrRow> first = s.gs.take_new_rows();
  EXPECT_EQ(first.size(), 3u);
  EXPECT_TRUE(s.gs.take_new_rows().empty());
  run_step(s.gs, 6, {report("sn1", 2, 0.5, 3.5)});
  const std::vector<MscrRow> next = s.gs.take_new_rows();
  ASSERT_EQ(next.size(), 1u);
  EXPECT_DOUBLE_EQ(next[0].t, 3.0);
}

TEST(GroundStationAgent, LevelWeightsApply) {
  GroundStationConfig c = small_config();
  c.level_weights = {0.25, 0.75};
  Station s(nullptr, c);
  run_step(s.gs, 1, {report("sn0", 0, 0.5, 0.5)});
  EXPECT_DOUBLE_EQ(s.gs.mscr().mscr(), 0.25 * 0.25 + 0.75 / 16);
}

TEST(GroundStationAgent, AckIsDroppedDuringAGroundLinkOutage) {
  GroundStationConfig c = small_config();
  c.gateway_link.outages = {{0.0, 1.0}};
  Station s(nullptr, c);
  const StepOutput down = run_step(s.gs, 1, {report("sn0", 0, 0.5, 0.5)});
  EXPECT_TRUE(acked(down).empty());
  EXPECT_EQ(s.gs.delivered(), 1u);  // counted on arrival regardless
  const StepOutput up = run_step(s.gs, 2, {report("sn0", 0, 0.5, 0.5)});
  EXPECT_EQ(acked(up), (std::vector<BundleId>{BundleId{"sn0", 0}}));
  EXPECT_EQ(s.gs.delivered(), 1u);
}

TEST(GroundStationAgent, RestoresMscrAndTimelineFromItsLog) {
  covernet::test::TempDir dir;
  const auto path = dir.file("ground_station-reports.db");
  std::string csv;
  double mscr = 0.0;
  std::vector<LoggedReport> accepted;
  {
    ReportLog log(path);
    Station s(&log);
    run_step(s.gs, 1, {report("sn0", 0, 0.5, 0.5)});
    run_step(s.gs, 2, {report("sn0", 1, 0.6, 0.7)});  // no change: no row
    run_step(s.gs, 4, {report("sn0", 2, 1.5, 0.5), report("sn1", 0, 3.5, 3.5), report("bad", 0, 1.0, 1.0)});
    run_step(s.gs, 9, {report("sn1", 1, 2.5, 0.5)});
    ASSERT_EQ(s.gs.timeline().rows().size(), 3u);
    EXPECT_EQ(log.size(), 5u);
    csv = s.gs.timeline().to_csv();
    mscr = s.gs.mscr().mscr();
    accepted = s.gs.accepted();
  }
  ReportLog log(path);
  Station restored(&log);
  EXPECT_EQ(restored.gs.delivered(), 5u);
  EXPECT_EQ(restored.gs.accepted(), accepted);
  EXPECT_EQ(restored.gs.mscr().mscr(), mscr);
  EXPECT_EQ(restored.gs.timeline().to_csv(), csv);
  ASSERT_EQ(restored.gs.timeline().rows().size(), 3u);
  EXPECT_EQ(restored.gs.timeline().rows()[1].delivered, 4u);
  // The restored rows were written before: not handed out again as new.
  EXPECT_TRUE(restored.gs.take_new_rows().empty());
  // It carries on from there.
  run_step(restored.gs, 10, {report("sn1", 2, 0.5, 2.5)});
  EXPECT_EQ(restored.gs.delivered(), 6u);
  const std::vector<MscrRow> rows = restored.gs.take_new_rows();
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].delivered, 6u);
}

TEST(GroundStationAgent, LoggedReportIsNotCountedAgainAfterARestart) {
  // kill -9 between the report log's commit and the custody store's commit
  // leaves a report on record that the store has not seen; the gateway then
  // resends it (it never got the ack). The log, not the store, must catch it.
  covernet::test::TempDir dir;
  const auto path = dir.file("ground_station-reports.db");
  {
    ReportLog log(path);
    Station s(&log);
    run_step(s.gs, 1, {report("sn0", 0, 0.5, 0.5), report("sn0", 1, 3.5, 3.5)});
  }
  ReportLog log(path);
  Station restarted(&log);  // fresh store: it has seen nothing
  ASSERT_EQ(restarted.gs.delivered(), 2u);
  const std::string before = restarted.gs.timeline().to_csv();
  const StepOutput out = run_step(restarted.gs, 5, {report("sn0", 0, 0.5, 0.5)});
  EXPECT_EQ(restarted.gs.delivered(), 2u);
  EXPECT_EQ(out.counters.delivered, 2u);
  EXPECT_EQ(log.size(), 2u);
  EXPECT_EQ(restarted.gs.timeline().to_csv(), before);
  EXPECT_EQ(acked(out), (std::vector<BundleId>{BundleId{"sn0", 0}}));  // so the gateway stops
}

TEST(GroundStationAgent, RejectedCountSurvivesARestart) {
  covernet::test::TempDir dir;
  ContactModel contacts{1};
  {
    SqliteBundleStore store(dir.file("ground_station.db"));
    ReportLog log(dir.file("ground_station-reports.db"));
    GroundStationAgent gs(small_config(), store, contacts, &log);
    run_step(gs, 1,
             {report("intruder", 0, 1.0, 1.0), report("sn0", 0, 0.5, 0.5), report("sn0", 1, -1.0, 0.5)});
    ASSERT_EQ(gs.rejected(), 2u);
  }
  SqliteBundleStore store(dir.file("ground_station.db"));
  ReportLog log(dir.file("ground_station-reports.db"));
  GroundStationAgent restarted(small_config(), store, contacts, &log);
  EXPECT_EQ(restarted.resumed_after(), std::optional<std::uint64_t>{1});
  EXPECT_EQ(restarted.rejected(), 2u);
  EXPECT_EQ(restarted.delivered(), 1u);
  const StepOutput out = run_step(restarted, 2, {report("intruder", 1, 1.0, 1.0)});
  EXPECT_EQ(out.counters.rejected, 3u);
}
