// Validation that holds without DDS Security: any participant can publish an
// envelope under any name, so the agents are fed forged inboxes directly (the
// plain-mode attack), one rule per test, then each attack is run inside a
// whole `sim` mission, which must still reach MSCR 1 with every report
// delivered once and the rejection counted.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "area/area_mission.hpp"
#include "area/gateway_uav_agent.hpp"
#include "area/ground_station_agent.hpp"
#include "area/mission_summary.hpp"
#include "area/report_plausibility.hpp"
#include "core/dtn/memory_bundle_store.hpp"
#include "core/lockstep/in_process_runner.hpp"
#include "core/step/outbox.hpp"
#include "in_process_area_run.hpp"

using namespace covernet::core;

namespace {

constexpr std::uint64_t kForgedSeq = std::uint64_t{1} << 40;  // clear of every real sender's seqs

// --- agent level -----------------------------------------------------------

// Two SNs, plans of 3 points each, 10 s per sensing hover.
std::shared_ptr<const ReportPlausibility> two_sn_plans() {
  std::map<std::string, std::vector<Vec3>> plans{
      {"sn0", {{1.0, 1.0, 0.0}, {3.0, 1.0, 0.0}, {3.0, 3.0, 0.0}}},
      {"sn1", {{1.0, 3.0, 0.0}, {1.0, 2.0, 0.0}, {2.0, 2.0, 0.0}}}};
  return std::make_shared<const ReportPlausibility>(std::move(plans), 10.0, 0.5, "ground_station");
}

Bundle report(const std::string& origin, std::uint64_t seq, Vec3 at, double sensed_at) {
  Bundle b;
  b.id = BundleId{origin, seq};
  b.destination = "ground_station";
  b.created = sensed_at;
  b.report = SensingReport{at, sensed_at};
  return b;
}

Envelope envelope(const std::string& from, const std::string& to, Payload p, std::uint64_t seq = 0) {
  return Envelope{from, to, seq, 0.0, std::move(p)};
}

StepOutput run(Agent& a, std::uint64_t step, std::vector<Envelope> inbox) {
  StepInput in;
  in.step = step;
  in.time = static_cast<double>(step) * 0.5;
  in.inbox = std::move(inbox);
  std::sort(in.inbox.begin(), in.inbox.end(), inbox_order);
  return a.step(in);
}

std::vector<BundleId> acked_to(const StepOutput& out, const std::string& peer) {
  std::vector<BundleId> ids;
  for (const Envelope& e : out.outbox) {
    if (const auto* a = std::get_if<CustodyAck>(&e.payload); a && e.to == peer)
      ids.insert(ids.end(), a->ids.begin(), a->ids.end());
  }
  return ids;
}

struct Station {
  MemoryBundleStore store;
  ContactModel contacts{1};
  GroundStationAgent gs;
  Station() : gs(config(), store, contacts) {}
  static GroundStationConfig config() {
    GroundStationConfig c;
    c.side = 4.0;
    c.depth = 2;
    c.sources = {"sn0", "sn1"};
    c.plausibility = two_sn_plans();
    return c;
  }
};

// A GN hovering next to sn0 and sn1 whose gateway link is down until t = 100.
struct Gn {
  MemoryBundleStore store;
  ContactModel contacts{1};
  GatewayUavAgent gn;
  Gn() : gn(config(), store, contacts) {}
  static GatewayUavConfig config() {
    GatewayUavConfig c;
    c.id = "gn0";
    c.route = {Vec3{2.0, 2.0, 0.0}};
    c.sns = {"sn0", "sn1"};
    c.gateway_link.outages = {Outage{0.0, 100.0}};
    c.plausibility = two_sn_plans();
    return c;
  }
};

TEST(WireValidation, GroundStationTakesOnlyWhatTheSnsPlanMakes) {
  Station s;
  const Vec3 p0{1.0, 1.0, 0.0};
  const StepOutput out = run(s.gs, 100,
                             {envelope("gateway", "ground_station", BundleTransfer{report("sn0", 0, p0, 10.0)}, 0),
                              // seq 1 is made at (3, 1), not here
                              envelope("gateway", "ground_station",
                                       BundleTransfer{report("sn0", 1, p0, 30.0)}, 1),
                              // the plan has 3 points: seq 3 is never made
                              envelope("gateway", "ground_station",
                                       BundleTransfer{report("sn0", 3, p0, 40.0)}, 2),
                              // near 2^64
                              envelope("gateway", "ground_station",
                                       BundleTransfer{report("sn1", ~std::uint64_t{0} - 1, p0, 40.0)}, 3)});
  EXPECT_EQ(s.gs.delivered(), 1u);
  EXPECT_EQ(s.gs.rejections(), (Rejections{{"implausible_seq", 2}, {"off_plan", 1}}));
  EXPECT_EQ(out.counters.rejected, 3u);
  EXPECT_EQ(acked_to(out, "gateway"), (std::vector<BundleId>{BundleId{"sn0", 0}}));
}

TEST(WireValidation, GroundStationRejectsAReportMadeBeforeItsSnCouldHave) {
  Station s;
  // sn0's third report needs 3 hovers of 10 s: not there at t = 5.
  const StepOutput out = run(s.gs, 10,
                             {envelope("gateway", "ground_station",
                                       BundleTransfer{report("sn0", 2, Vec3{3.0, 3.0, 0.0}, 5.0)})});
  EXPECT_EQ(s.gs.rejections(), (Rejections{{"implausible_seq", 1}}));
  EXPECT_TRUE(out.outbox.empty());
}

TEST(WireValidation, GroundStationNeverAcksMadeUpSendersOrOtherKinds) {
  Station s;
  Bundle camera = report("sn0", 0, Vec3{1.0, 1.0, 0.0}, 10.0);
  camera.observation = CameraObservation{};
  const StepOutput out =
      run(s.gs, 100,
          {envelope("made_up", "ground_station", BundleTransfer{report("sn0", 0, Vec3{1.0, 1.0, 0.0}, 10.0)}),
           envelope("gn0", "ground_station", BundleTransfer{report("sn0", 1, Vec3{3.0, 1.0, 0.0}, 30.0)}),
           envelope("gateway", "ground_station", BundleTransfer{camera}, 0),
           envelope("gateway", "ground_station", ScatterCommand{}, 1),
           envelope("gateway", "ground_station", CustodyAck{{BundleId{"sn0", 0}}}, kMaxPlausibleEnvelopeSeq)});
  EXPECT_TRUE(out.outbox.empty());
  EXPECT_EQ(s.gs.delivered(), 0u);
  EXPECT_EQ(s.gs.rejections(),
            (Rejections{{"implausible_seq", 1}, {"unknown_sender", 2}, {"wrong_kind", 2}}));
}

TEST(WireValidation, PlausibleDuplicateWithOtherContentIsAConflictAndTheFirstStays) {
  Station s;
  const Vec3 p0{1.0, 1.0, 0.0};
  run(s.gs, 100, {envelope("gateway", "ground_station", BundleTransfer{report("sn0", 0, p0, 12.0)})});
  const StepOutput out =
      run(s.gs, 101, {envelope("gateway", "ground_station", BundleTransfer{report("sn0", 0, p0, 10.0)})});
  EXPECT_EQ(s.gs.delivered(), 1u);
  EXPECT_DOUBLE_EQ(s.gs.accepted()[0].report.sensed_at, 12.0);
  EXPECT_EQ(s.gs.rejections(), (Rejections{{"conflict", 1}}));
  // Acked all the same, so that the hop holding the real one lets it go.
  EXPECT_EQ(acked_to(out, "gateway"), (std::vector<BundleId>{BundleId{"sn0", 0}}));
}

TEST(WireValidation, GnKeepsBundlesAForgedGatewayAckNamesDuringAnOutage) {
  Gn g;
  const Bundle b = report("sn0", 0, Vec3{1.0, 1.0, 0.0}, 10.0);
  run(g.gn, 40, {envelope("sn0", "gn0", BundleTransfer{b})});
  const StepOutput out = run(g.gn, 41, {envelope("gateway", "gn0", CustodyAck{{b.id}}, kForgedSeq)});
  EXPECT_EQ(out.counters.held, 1u);  // never sent to the gateway: the ack is forged
  EXPECT_EQ(out.counters.rejections, (Rejections{{"forged_ack", 1}}));
  EXPECT_FALSE(out.finished);
}

TEST(WireValidation, GnTakesTheGatewaysAckForWhatItSentIt) {
  GatewayUavConfig c = Gn::config();
  c.gateway_link.outages.clear();
  MemoryBundleStore store;
  ContactModel contacts{1};
  GatewayUavAgent gn(c, store, contacts);
  const Bundle b = report("sn0", 0, Vec3{1.0, 1.0, 0.0}, 10.0);
  const StepOutput sent = run(gn, 40, {envelope("sn0", "gn0", BundleTransfer{b})});
  ASSERT_EQ(sent.counters.transmissions, 1u);
  // sn0 is no hop of the GN's bundles: its ack is not taken.
  const StepOutput wrong = run(gn, 41, {envelope("sn0", "gn0", CustodyAck{{b.id}})});
  EXPECT_EQ(wrong.counters.held, 1u);
  const StepOutput right = run(gn, 42, {envelope("gateway", "gn0", CustodyAck{{b.id}})});
  EXPECT_EQ(right.counters.held, 0u);
  EXPECT_EQ(right.counters.rejections, (Rejections{{"unknown_sender", 1}}));
}

TEST(WireValidation, GnTakesBundlesOnlyFromItsSnsAndOnlyTheirOwn) {
  Gn g;
  const Vec3 p{1.0, 1.0, 0.0};
  const StepOutput out =
      run(g.gn, 40,
          {envelope("gateway", "gn0", BundleTransfer{report("sn0", 0, p, 10.0)}),
           envelope("intruder", "gn0", BundleTransfer{report("sn0", 0, p, 10.0)}),
           envelope("sn1", "gn0", BundleTransfer{report("sn0", 0, p, 10.0)}),
           envelope("sn0", "gn0", BundleTransfer{report("sn0", 0, Vec3{2.0, 1.0, 0.0}, 10.0)}),
           envelope("intruder", "gn0", Telemetry{"sn", MotionSegment{}, "flying"})});
  EXPECT_EQ(out.counters.held, 0u);
  EXPECT_TRUE(acked_to(out, "intruder").empty());
  EXPECT_TRUE(acked_to(out, "sn1").empty());
  EXPECT_EQ(out.counters.rejections, (Rejections{{"off_plan", 1}, {"unknown_sender", 4}}));
}

TEST(WireValidation, OutboxSendsAtMostOneStepsBoundAndKeepsTheRestInOrder) {
  Outbox out("ground_station");
  for (int i = 0; i < 5001; ++i) out.send("gateway", 0.0, CustodyAck{});
  const std::vector<Envelope> first = out.take();
  ASSERT_EQ(first.size(), kMaxEnvelopesPerStep);
  EXPECT_EQ(out.waiting(), 5001 - kMaxEnvelopesPerStep);
  const std::vector<Envelope> second = out.take();
  ASSERT_EQ(second.size(), 5001 - kMaxEnvelopesPerStep);
  EXPECT_EQ(second.front().seq, kMaxEnvelopesPerStep);
  EXPECT_EQ(second.back().seq, 5000u);
  EXPECT_TRUE(out.take().empty());
}

// --- mission level ---------------------------------------------------------

// A participant that is no scenario agent: at the given steps it publishes
// what it was given, under whatever sender names those envelopes claim.
class Rogue : public Agent {
 public:
  using Plan = std::map<std::uint64_t, std::vector<Envelope>>;
  explicit Rogue(Plan plan) : plan_(std::move(plan)) {}
  Rogue(std::uint64_t at, std::vector<Envelope> forged) : plan_{{at, std::move(forged)}} {}
  const std::string& id() const override { return id_; }
  std::optional<std::uint64_t> resumed_after() const override { return std::nullopt; }
  StepOutput step(const StepInput& input) override {
    StepOutput out;
    out.finished = true;
    if (const auto it = plan_.find(input.step); it != plan_.end()) out.outbox = std::move(it->second);
    const auto next = plan_.upper_bound(input.step);
    out.next_event_step = next == plan_.end() ? kNoEvent : next->first;
    return out;
  }

 private:
  std::string id_ = "rogue";
  Plan plan_;
};

std::unique_ptr<Rogue> rogue_of(Rogue::Plan plan) { return std::make_unique<Rogue>(std::move(plan)); }

struct MissionRun {
  RunResult result;
  MissionSummary summary;
  const AgentCounters& counters_of(const std::string& id) const { return result.counters.at(id); }
};

MissionRun run_mission(const AreaScenario& scenario, std::unique_ptr<Rogue> rogue) {
  std::vector<Agent*> extra;
  if (rogue) extra.push_back(rogue.get());
  area_test::InProcessAreaRun in_process = area_test::run_area_in_process(scenario, true, extra);
  MissionRun run;
  run.result = std::move(in_process.result);
  run.result.counters.erase("rogue");
  run.summary = summarize(run.result.counters, in_process.timeline);
  return run;
}

// Two SNs in full-fixed mode (every report flows at once), one GN; the
// GN-gateway link is down from t = 40 to t = 400.
AreaScenario small_mission() {
  AreaScenario s;
  s.side = 256;
  s.depth = 3;
  s.split = 2;
  s.policy = SensingPolicy::bfs;
  s.mode = ConnectionMode::full_fixed;
  s.gn_gateway.outages = {Outage{40.0, 400.0}};
  return s;
}

// The mission as it should end: MSCR 1, every report delivered once.
void expect_complete(const MissionRun& run) {
  EXPECT_DOUBLE_EQ(run.summary.final_mscr, 1.0);
  EXPECT_GT(run.summary.generated, 0u);
  EXPECT_EQ(run.summary.delivered, run.summary.generated);
  EXPECT_FALSE(run.result.reached_limit);
  EXPECT_EQ(run.result.undeliverable, 0u);  // nothing addressed to a made-up sender
}

std::uint64_t step_at(const AreaScenario& s, double t) { return static_cast<std::uint64_t>(t / s.dt); }

TEST(WireValidationMission, UnattackedMissionRejectsNothing) {
  const MissionRun run = run_mission(small_mission(), nullptr);
  expect_complete(run);
  EXPECT_TRUE(run.summary.rejections.empty());
  EXPECT_EQ(run.summary.rejected, 0u);
}

TEST(WireValidationMission, ForgedReportWithAnUnusedSeqIsNotCounted) {
  const AreaScenario s = small_mission();
  Bundle b = report("sn0", 1000, Vec3{1.0, 1.0, 0.0}, 5.0);
  auto rogue = std::make_unique<Rogue>(
      step_at(s, 20.0), std::vector<Envelope>{envelope("sn0", "gn0", BundleTransfer{b}, kForgedSeq),
                                              envelope("gateway", "ground_station", BundleTransfer{b}, kForgedSeq)});
  const MissionRun run = run_mission(s, std::move(rogue));
  expect_complete(run);
  EXPECT_EQ(run.summary.rejections, (Rejections{{"implausible_seq", 2}}));
}

TEST(WireValidationMission, ForgedReportTakingARealIdFirstDoesNotBlockTheRealOne) {
  const AreaScenario s = small_mission();
  const AreaMission mission(s);
  const Vec3 last = mission.sn_plan(0).back();
  const std::uint64_t last_seq = mission.sn_plan(0).size() - 1;
  const Vec3 first = mission.sn_plan(0).front();
  // At t = 1, before sn0 made anything: its last id, at its true position and
  // at a wrong one, straight to the station under the gateway's name. At
  // t = 10, as sn0 makes its first report (sensed at t = 10), a plausible
  // copy that arrives first, sensed a little later.
  Rogue::Plan plan;
  plan[step_at(s, 1.0)] = {
      envelope("gateway", "ground_station", BundleTransfer{report("sn0", last_seq, last, 1.0)}, kForgedSeq),
      envelope("gateway", "ground_station", BundleTransfer{report("sn0", 0, last + Vec3{1.0, 0.0, 0.0}, 1.0)},
               kForgedSeq + 1)};
  plan[step_at(s, 10.0)] = {
      envelope("gateway", "ground_station", BundleTransfer{report("sn0", 0, first, 10.25)}, kForgedSeq)};
  const MissionRun run = run_mission(s, rogue_of(std::move(plan)));
  expect_complete(run);
  // The station keeps the first copy and counts the real one as a conflict;
  // its ack for the forged copy reaches the gateway as the real bundle does,
  // before the gateway sent it on: a forged_ack there, which releases nothing.
  EXPECT_EQ(run.summary.rejections,
            (Rejections{{"conflict", 1}, {"forged_ack", 1}, {"implausible_seq", 2}}));
  EXPECT_EQ(run.counters_of("gateway").rejections, (Rejections{{"forged_ack", 1}}));
}

TEST(WireValidationMission, SenderNamesKindsAndSeqsThatCannotBeAreRejected) {
  const AreaScenario s = small_mission();
  const Bundle b = report("sn0", 0, Vec3{1.0, 1.0, 0.0}, 10.0);
  auto rogue = std::make_unique<Rogue>(
      step_at(s, 20.0),
      std::vector<Envelope>{envelope("gateway", "gn0", BundleTransfer{b}, kForgedSeq),
                            envelope("gateway", "ground_station", ScatterCommand{}, kForgedSeq),
                            envelope("gateway", "ground_station", DropReport{}, kForgedSeq + 1),
                            envelope("sn0", "gn0", Telemetry{"sn", MotionSegment{}, "flying"},
                                     ~std::uint64_t{0} - 3)});
  const MissionRun run = run_mission(s, std::move(rogue));
  expect_complete(run);
  EXPECT_EQ(run.summary.rejections,
            (Rejections{{"implausible_seq", 1}, {"unknown_sender", 1}, {"wrong_kind", 2}}));
}

TEST(WireValidationMission, ForgedGatewayAckDuringAnOutageLosesNothing) {
  const AreaScenario s = small_mission();
  const AreaMission mission(s);
  std::vector<BundleId> every_id;
  for (int i = 0; i < s.sn_count(); ++i) {
    for (std::uint64_t k = 0; k < mission.sn_plan(i).size(); ++k) every_id.push_back(BundleId{sn_id(i), k});
  }
  // Three acks naming every id, at three times within the outage.
  Rogue::Plan plan;
  for (double t : {100.0, 200.0, 300.0}) {
    plan[step_at(s, t)] = {envelope("gateway", "gn0", CustodyAck{every_id}, kForgedSeq)};
  }
  auto rogue = std::make_unique<Rogue>(std::move(plan));
  const MissionRun run = run_mission(s, std::move(rogue));
  expect_complete(run);
  EXPECT_EQ(run.summary.expired, 0u);
  EXPECT_EQ(run.summary.rejections, (Rejections{{"forged_ack", 3}}));
}

TEST(WireValidationMission, FloodOfFiveThousandEnvelopesStopsNothing) {
  const AreaScenario s = small_mission();
  std::vector<Envelope> flood;
  for (int i = 0; i < 5001; ++i) {
    flood.push_back(envelope("made_up_" + std::to_string(i), "ground_station",
                             BundleTransfer{report("sn0", 0, Vec3{1.0, 1.0, 0.0}, 10.0)}));
  }
  auto rogue = std::make_unique<Rogue>(step_at(s, 20.0), std::move(flood));
  const MissionRun run = run_mission(s, std::move(rogue));
  expect_complete(run);
  EXPECT_EQ(run.summary.rejections, (Rejections{{"unknown_sender", 5001}}));
}

}  // namespace
