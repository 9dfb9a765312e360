// A gateway UAV on its own: where it is (patrol or hover), what it publishes,
// and how it relays SN bundles to the gateway and acks the SN.
#include "area/gateway_uav_agent.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/dtn/memory_bundle_store.hpp"

using namespace covernet::core;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const std::vector<Vec3> kPatrol = {{256, 256, 0}, {768, 256, 0}, {768, 768, 0}, {256, 768, 0}};

GatewayUavConfig patrol_config() {
  GatewayUavConfig c;
  c.id = "gn0";
  c.route = kPatrol;
  c.speed = 5.0;
  c.sns = {"sn0", "sn1"};
  c.sn_link.range = 362.0;
  c.gateway = "gateway";
  c.dt = 0.5;
  return c;
}

GatewayUavConfig hover_config() {
  GatewayUavConfig c = patrol_config();
  c.route = {Vec3{512, 512, 0}};
  c.sn_link.range = 724.0;
  return c;
}

Envelope sn_hover(const std::string& sn, Vec3 at) {
  return Envelope{sn, "gn0", 0, 0.0, Telemetry{"sn", MotionSegment{0.0, kInf, at, at}, "sensing"}};
}

Bundle report(const std::string& origin, std::uint64_t seq) {
  Bundle b;
  b.id = BundleId{origin, seq};
  b.destination = "ground_station";
  b.created = 10.0;
  b.report = SensingReport{Vec3{100, 100, 0}, 10.0};
  return b;
}

Envelope transfer(const std::string& sn, const Bundle& b, std::uint64_t seq = 1) {
  return Envelope{sn, "gn0", seq, 0.0, BundleTransfer{b}};
}

StepOutput run_step(GatewayUavAgent& gn, std::uint64_t k, double dt, std::vector<Envelope> inbox = {}) {
  StepInput in;
  in.step = k;
  in.time = static_cast<double>(k) * dt;
  in.inbox = std::move(inbox);
  std::sort(in.inbox.begin(), in.inbox.end(), inbox_order);
  return gn.step(in);
}

template <class T>
std::vector<Envelope> of_type(const std::vector<Envelope>& out) {
  std::vector<Envelope> r;
  for (const Envelope& e : out) {
    if (std::holds_alternative<T>(e.payload)) r.push_back(e);
  }
  return r;
}

// Where the patrol says the GN is at t: (256,256) at 0, then each 512 m leg at 5 m/s.
Vec3 patrol_position(double t) {
  const double leg = 512.0 / 5.0;
  double rem = std::fmod(t, 4.0 * leg);
  const std::size_t i = static_cast<std::size_t>(rem / leg) % 4;
  const double f = (rem - static_cast<double>(i) * leg) / leg;
  const Vec3 a = kPatrol[i];
  const Vec3 b = kPatrol[(i + 1) % 4];
  return a + f * (b - a);
}

}  // namespace

TEST(GatewayUavAgent, PatrolsTheSubAreaCentres) {
  MemoryBundleStore store;
  const ContactModel contacts(1);
  const GatewayUavConfig c = patrol_config();
  GatewayUavAgent gn(c, store, contacts);
  EXPECT_EQ(gn.position_at(0.0), (Vec3{256, 256, 0}));
  std::vector<std::pair<std::uint64_t, Telemetry>> published;
  const std::uint64_t steps = 2000;  // 1000 s: more than two laps of 409.6 s
  for (std::uint64_t k = 0; k < steps; ++k) {
    const StepOutput out = run_step(gn, k, c.dt);
    for (const Envelope& e : of_type<Telemetry>(out.outbox)) {
      if (e.to == "sn0") published.emplace_back(k, std::get<Telemetry>(e.payload));
    }
    const double t1 = static_cast<double>(k + 1) * c.dt;
    ASSERT_NEAR(distance(gn.position_at(t1), patrol_position(t1)), 0.0, 1e-6) << "t " << t1;
    EXPECT_TRUE(out.finished);
  }
  // Landmarks at step boundaries, on a fresh GN stepped only there.
  MemoryBundleStore store2;
  GatewayUavAgent probe(patrol_config(), store2, contacts);
  auto at = [&](std::uint64_t k) {
    run_step(probe, k, c.dt);
    return probe.position_at(static_cast<double>(k) * c.dt);
  };
  EXPECT_NEAR(distance(at(0), {256, 256, 0}), 0.0, 1e-9);
  EXPECT_NEAR(distance(at(103), {513.5, 256, 0}), 0.0, 1e-9);          // t = 51.5 on leg 0
  EXPECT_NEAR(distance(at(205), {768, 256.5, 0}), 0.0, 1e-9);          // t = 102.5 on leg 1
  EXPECT_NEAR(distance(at(615), {256, 768 - 0.3 * 5, 0}), 0.0, 1e-6);  // t = 307.5 on leg 3
  EXPECT_NEAR(distance(at(820), {256 + 0.4 * 5, 256, 0}), 0.0, 1e-6);  // t = 410: lap 2
  EXPECT_NEAR(distance(at(1024), {768, 256, 0}), 0.0, 1e-6);           // t = 512: five legs
  // Every leg is published once, to every SN, at the step whose look-ahead enters it.
  ASSERT_GE(published.size(), 9u);
  for (std::size_t i = 0; i < published.size(); ++i) {
    const Telemetry& tel = published[i].second;
    EXPECT_EQ(tel.role, "gn");
    EXPECT_EQ(tel.activity, "patrol");
    EXPECT_EQ(tel.motion.from, kPatrol[i % 4]);
    EXPECT_EQ(tel.motion.to, kPatrol[(i + 1) % 4]);
    EXPECT_NEAR(tel.motion.t_begin, 102.4 * static_cast<double>(i), 1e-9);
    EXPECT_NEAR(tel.motion.t_end, 102.4 * static_cast<double>(i + 1), 1e-9);
    const double t_step = static_cast<double>(published[i].first) * c.dt;
    EXPECT_LE(t_step, tel.motion.t_begin);
    EXPECT_GT(t_step + c.dt, tel.motion.t_begin - 1e-9);
  }
}

TEST(GatewayUavAgent, HoversForeverAtASinglePoint) {
  MemoryBundleStore store;
  const ContactModel contacts(1);
  GatewayUavAgent gn(hover_config(), store, contacts);
  const StepOutput first = run_step(gn, 0, 0.5);
  const std::vector<Envelope> tel = of_type<Telemetry>(first.outbox);
  ASSERT_EQ(tel.size(), 2u);  // one per SN
  EXPECT_EQ(tel[0].to, "sn0");
  EXPECT_EQ(tel[1].to, "sn1");
  const Telemetry& t = std::get<Telemetry>(tel[0].payload);
  EXPECT_EQ(t.activity, "hover");
  EXPECT_EQ(t.motion.from, (Vec3{512, 512, 0}));
  EXPECT_EQ(t.motion.to, (Vec3{512, 512, 0}));
  EXPECT_EQ(t.motion.t_end, kInf);
  EXPECT_EQ(first.next_event_step, kNoEvent);
  EXPECT_TRUE(first.finished);
  const StepOutput later = run_step(gn, 50000, 0.5);
  EXPECT_TRUE(later.outbox.empty());  // nothing changed, nothing published
  EXPECT_EQ(gn.position_at(25000.0), (Vec3{512, 512, 0}));
}

TEST(GatewayUavAgent, PatrolWakesAtTheEndOfEachLeg) {
  MemoryBundleStore store;
  const ContactModel contacts(1);
  GatewayUavAgent gn(patrol_config(), store, contacts);
  const StepOutput out = run_step(gn, 0, 0.5);
  // Leg 0 ends at 102.4 s, inside the look-ahead of step 204 (102, 102.5].
  EXPECT_EQ(out.next_event_step, 204u);
}

TEST(GatewayUavAgent, RelaysAtOnceAndAcksTheSnInRange) {
  MemoryBundleStore store;
  const ContactModel contacts(1);
  GatewayUavAgent gn(hover_config(), store, contacts);
  run_step(gn, 0, 0.5, {sn_hover("sn0", {100, 100, 0})});
  const Bundle b = report("sn0", 0);
  const StepOutput out = run_step(gn, 1, 0.5, {transfer("sn0", b)});
  const std::vector<Envelope> acks = of_type<CustodyAck>(out.outbox);
  const std::vector<Envelope> relays = of_type<BundleTransfer>(out.outbox);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].to, "sn0");
  EXPECT_EQ(std::get<CustodyAck>(acks[0].payload).ids, std::vector<BundleId>{b.id});
  ASSERT_EQ(relays.size(), 1u);
  EXPECT_EQ(relays[0].to, "gateway");
  EXPECT_EQ(std::get<BundleTransfer>(relays[0].payload).bundle, b);
  EXPECT_DOUBLE_EQ(relays[0].sent_at, 0.5);
  EXPECT_FALSE(out.finished);
  EXPECT_EQ(out.counters.held, 1u);
  EXPECT_EQ(out.next_event_step, 3u);  // retry if the gateway has not acked by then

  // No ack from the gateway: retransmitted after the timeout, not before.
  EXPECT_TRUE(of_type<BundleTransfer>(run_step(gn, 2, 0.5).outbox).empty());
  EXPECT_EQ(of_type<BundleTransfer>(run_step(gn, 3, 0.5).outbox).size(), 1u);
  // The gateway's ack releases it.
  const StepOutput done = run_step(gn, 4, 0.5, {Envelope{"gateway", "gn0", 0, 2.0, CustodyAck{{b.id}}}});
  EXPECT_TRUE(done.finished);
  EXPECT_EQ(done.counters.held, 0u);
  EXPECT_EQ(done.counters.retransmissions, 1u);
  EXPECT_EQ(done.next_event_step, kNoEvent);
}

TEST(GatewayUavAgent, NoAckToAnSnOutOfRangeOrUnknown) {
  MemoryBundleStore store;
  const ContactModel contacts(1);
  GatewayUavConfig c = hover_config();
  c.sn_link.range = 100.0;
  GatewayUavAgent gn(c, store, contacts);
  run_step(gn, 0, 0.5, {sn_hover("sn0", {100, 100, 0})});  // 582 m away
  const StepOutput out =
      run_step(gn, 1, 0.5,
               {transfer("sn0", report("sn0", 0)), transfer("sn1", report("sn1", 0))});  // sn1 never heard of
  EXPECT_TRUE(of_type<CustodyAck>(out.outbox).empty());
  // Custody was taken all the same and the bundles move on.
  EXPECT_EQ(of_type<BundleTransfer>(out.outbox).size(), 2u);
  // The SN comes within range and retransmits: now it is acked (a duplicate here).
  run_step(gn, 2, 0.5, {sn_hover("sn0", {500, 450, 0})});
  const StepOutput again = run_step(gn, 3, 0.5, {transfer("sn0", report("sn0", 0), 2)});
  const std::vector<Envelope> acks = of_type<CustodyAck>(again.outbox);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].to, "sn0");
  EXPECT_EQ(again.counters.duplicates_dropped, 1u);
}

TEST(GatewayUavAgent, PatrollingGnAcksOnlyWhileTheSnIsInRange) {
  MemoryBundleStore store;
  const ContactModel contacts(1);
  GatewayUavAgent gn(patrol_config(), store, contacts);
  std::vector<Envelope> first{sn_hover("sn0", {256, 256, 0})};
  std::uint64_t seq = 0;
  std::vector<bool> acked;
  std::vector<bool> in_range;
  for (std::uint64_t k = 0; k <= 820; ++k) {
    std::vector<Envelope> inbox;
    if (k == 0) inbox = first;
    if (k % 20 == 1) inbox.push_back(transfer("sn0", report("sn0", seq++), 1000 + k));
    const StepOutput out = run_step(gn, k, 0.5, inbox);
    if (k % 20 == 1) {
      acked.push_back(!of_type<CustodyAck>(out.outbox).empty());
      const double t = static_cast<double>(k) * 0.5;
      in_range.push_back(distance(patrol_position(t), {256, 256, 0}) <= 362.0);
    }
  }
  EXPECT_EQ(acked, in_range);
  EXPECT_NE(std::count(in_range.begin(), in_range.end(), true), 0);
  EXPECT_NE(std::count(in_range.begin(), in_range.end(), false), 0);
}

TEST(GatewayUavAgent, GatewayOutageHoldsBundlesUntilTheLinkReturns) {
  MemoryBundleStore store;
  const ContactModel contacts(1);
  GatewayUavConfig c = hover_config();
  c.gateway_link.outages = {{0.0, 5.0}};
  GatewayUavAgent gn(c, store, contacts);
  run_step(gn, 0, 0.5, {sn_hover("sn0", {100, 100, 0})});
  const StepOutput out = run_step(gn, 1, 0.5, {transfer("sn0", report("sn0", 0))});
  EXPECT_EQ(of_type<CustodyAck>(out.outbox).size(), 1u);  // the SN link is fine
  EXPECT_TRUE(of_type<BundleTransfer>(out.outbox).empty());
  EXPECT_EQ(out.next_event_step, 10u);  // t = 5.0, the outage's end
  const StepOutput back = run_step(gn, 10, 0.5);
  EXPECT_EQ(of_type<BundleTransfer>(back.outbox).size(), 1u);
}

TEST(GatewayUavAgent, PatrolStopsTellingAnSnThatIsDone) {
  // Legs shorter than a step (a 1 m area): a new segment every step. Once an
  // SN says it is done it gets none; when all are done the GN sends nothing,
  // which is what lets the mission end (it used to run to time.limit). A
  // restarted GN still knows who is done.
  MemoryBundleStore store;
  const ContactModel contacts(1);
  GatewayUavConfig c = patrol_config();
  c.route = {{0.25, 0.25, 0}, {0.75, 0.25, 0}, {0.75, 0.75, 0}, {0.25, 0.75, 0}};
  auto telemetry_to = [](const StepOutput& out) {
    std::vector<std::string> to;
    for (const Envelope& e : of_type<Telemetry>(out.outbox)) to.push_back(e.to);
    return to;
  };
  auto done = [](const std::string& sn) {
    return Envelope{sn, "gn0", 0, 0.0, Telemetry{"sn", MotionSegment{0.0, kInf, {}, {}}, "done"}};
  };
  std::uint64_t k = 0;
  {
    GatewayUavAgent gn(c, store, contacts);
    for (; k < 3; ++k)
      EXPECT_EQ(telemetry_to(run_step(gn, k, c.dt)), (std::vector<std::string>{"sn0", "sn1"}));
    EXPECT_EQ(telemetry_to(run_step(gn, k++, c.dt, {done("sn0")})), std::vector<std::string>{"sn1"});
    EXPECT_EQ(telemetry_to(run_step(gn, k++, c.dt)), std::vector<std::string>{"sn1"});
    // Any other activity is not done.
    EXPECT_EQ(telemetry_to(run_step(gn, k++, c.dt, {sn_hover("sn1", {0.5, 0.5, 0})})),
              std::vector<std::string>{"sn1"});
  }
  GatewayUavAgent restarted(c, store, contacts);
  ASSERT_EQ(restarted.resumed_after(), k - 1);
  EXPECT_EQ(telemetry_to(run_step(restarted, k++, c.dt)), std::vector<std::string>{"sn1"});
  const StepOutput quiet = run_step(restarted, k++, c.dt, {done("sn1")});
  EXPECT_TRUE(quiet.outbox.empty());
  EXPECT_TRUE(quiet.finished);
  EXPECT_TRUE(run_step(restarted, k++, c.dt).outbox.empty());
}

TEST(GatewayUavAgent, RejectsBadConfig) {
  MemoryBundleStore store;
  const ContactModel contacts(1);
  GatewayUavConfig c = patrol_config();
  c.route.clear();
  EXPECT_THROW(GatewayUavAgent(c, store, contacts), std::invalid_argument);
  c = patrol_config();
  c.speed = 0.0;
  EXPECT_THROW(GatewayUavAgent(c, store, contacts), std::invalid_argument);
  c.route = {Vec3{1, 1, 0}};  // a hovering GN needs no speed
  EXPECT_NO_THROW(GatewayUavAgent(c, store, contacts));
}
