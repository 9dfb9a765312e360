// A sensing UAV driven on its own: the test plays the GN (a hover telemetry
// segment at a known point, custody acks two steps after each transfer, as the
// real GN's round trip takes) and checks what the SN sends and where it flies.
#include "area/sensing_uav_agent.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/dtn/memory_bundle_store.hpp"

using namespace covernet::core;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The motion docs/model.md#sensing-plans prescribes, built with the same arithmetic the agent
// uses (t + distance / speed), for comparing positions at step boundaries.
struct Path {
  std::vector<MotionSegment> segments;
  double t = 0.0;
  Vec3 at;
  explicit Path(Vec3 start) : at(start) {}
  double hover(double duration) {
    segments.push_back({t, t + duration, at, at});
    t += duration;
    return t;
  }
  double fly(Vec3 to, double speed) {
    const double d = distance(at, to) / speed;
    segments.push_back({t, t + d, at, to});
    t += d;
    at = to;
    return t;
  }
  Vec3 position(double q) const {
    for (const MotionSegment& s : segments) {
      if (q < s.t_end) return s.position_at(q);
    }
    return at;
  }
};

Vec3 approach(Vec3 gn, Vec3 from, double range) {
  const double d = distance(from, gn);
  return gn + ((0.9 * range) / d) * (from - gn);
}

struct Transfer {
  std::uint64_t step = 0;
  Bundle bundle;
  std::optional<Vec3> position;  // the SN at t_step (every-step drives only)
};

struct Drive {
  std::vector<Transfer> transfers;
  std::vector<std::pair<std::uint64_t, Telemetry>> telemetry;
  std::map<std::uint64_t, Vec3> position;  // at t_k, from the look-ahead of step k-1
  std::uint64_t steps_executed = 0;
  std::uint64_t last_step = 0;
  bool finished = false;
  AgentCounters counters;
};

Envelope gn_hover(Vec3 at, const std::string& to = "sn0") {
  return Envelope{"gn0", to, 0, 0.0, Telemetry{"gn", MotionSegment{0.0, kInf, at, at}, "hover"}};
}

// Steps the SN until it is finished with nothing left to ack (or max_steps).
// skip = true runs it only at its next_event_step or when mail is due, the
// way the lockstep clock does; false runs every step.
Drive drive(const SensingUavConfig& config, Vec3 gn, std::uint64_t max_steps, bool skip = false,
            bool ack = true) {
  MemoryBundleStore store;
  const ContactModel contacts(1);
  SensingUavAgent sn(config, store, contacts);
  std::map<std::uint64_t, std::vector<Envelope>> mail;
  mail[0].push_back(gn_hover(gn, config.id));
  std::uint64_t ack_seq = 1;
  Drive d;
  d.position[0] = sn.position_at(0.0);
  std::uint64_t k = 0;
  for (;;) {
    StepInput input;
    input.step = k;
    input.time = static_cast<double>(k) * config.dt;
    if (auto it = mail.find(k); it != mail.end()) {
      input.inbox = std::move(it->second);
      mail.erase(it);
    }
    const bool exact_position = d.position.count(k) != 0;
    StepOutput out = sn.step(input);
    ++d.steps_executed;
    d.last_step = k;
    for (const Envelope& e : out.outbox) {
      EXPECT_EQ(e.from, config.id);
      if (const auto* t = std::get_if<BundleTransfer>(&e.payload)) {
        EXPECT_EQ(e.to, "gn0");
        d.transfers.push_back(
            {k, t->bundle, exact_position ? std::optional<Vec3>(d.position[k]) : std::nullopt});
        if (ack) {
          mail[k + 2].push_back(Envelope{"gn0", config.id, ack_seq++, 0.0, CustodyAck{{t->bundle.id}}});
        }
      } else if (const auto* tel = std::get_if<Telemetry>(&e.payload)) {
        d.telemetry.emplace_back(k, *tel);
      }
    }
    if (!skip) d.position[k + 1] = sn.position_at(static_cast<double>(k + 1) * config.dt);
    d.finished = out.finished;
    d.counters = out.counters;
    if ((out.finished && mail.empty()) || k >= max_steps) break;
    std::uint64_t next = k + 1;
    if (skip) {
      next = std::max(next, out.next_event_step);
      if (!mail.empty()) next = std::min(next, mail.begin()->first);
      if (next > max_steps) break;
    }
    k = next;
  }
  return d;
}

SensingUavConfig base_config(ConnectionMode mode, double range, double dt) {
  SensingUavConfig c;
  c.id = "sn0";
  // Legs of 7, 3.5, 13, 16.5 and 13.3 m: most arrivals fall inside a step.
  c.plan = {{0, 0, 0}, {7, 0, 0}, {7, 3.5, 0}, {20, 3.5, 0}, {20, 20, 0}, {33.3, 20, 0}};
  c.speed = 5.0;
  c.sensing_time = 10.0;
  c.mode = mode;
  c.batch = 5;
  c.gns = {"gn0"};
  c.link.range = range;
  c.dt = dt;
  return c;
}

// Report creation times the model prescribes (docs/model.md#time): arrival + sensing time.
std::vector<double> expected_report_times(const SensingUavConfig& c) {
  Path p(c.plan.front());
  std::vector<double> times{p.hover(c.sensing_time)};
  for (std::size_t i = 1; i < c.plan.size(); ++i) {
    p.fly(c.plan[i], c.speed);
    times.push_back(p.hover(c.sensing_time));
  }
  return times;
}

std::uint64_t first_step_at_or_after(double t, double dt) {
  std::uint64_t k = 0;
  while (static_cast<double>(k) * dt < t) ++k;
  return k;
}

std::map<std::uint64_t, int> sends_per_seq(const Drive& d) {
  std::map<std::uint64_t, int> n;
  for (const Transfer& t : d.transfers) ++n[t.bundle.id.seq];
  return n;
}

}  // namespace

TEST(SensingUavAgent, ReportTimesAreExactAndIndependentOfDt) {
  const Vec3 gn{200, 200, 0};
  std::vector<std::vector<Bundle>> reports;
  for (double dt : {0.5, 0.1}) {
    const SensingUavConfig c = base_config(ConnectionMode::full_fixed, 724.0, dt);
    const Drive d = drive(c, gn, 100000);
    ASSERT_TRUE(d.finished) << "dt " << dt;
    ASSERT_EQ(d.transfers.size(), c.plan.size()) << "dt " << dt;
    const std::vector<double> expected = expected_report_times(c);
    std::vector<Bundle> bundles;
    for (std::size_t i = 0; i < d.transfers.size(); ++i) {
      const Bundle& b = d.transfers[i].bundle;
      EXPECT_EQ(b.id, (BundleId{"sn0", i}));
      EXPECT_EQ(b.destination, "ground_station");
      EXPECT_EQ(b.created, expected[i]) << "dt " << dt << " report " << i;
      EXPECT_EQ(b.report.sensed_at, expected[i]);
      EXPECT_EQ(b.report.position, c.plan[i]);
      // Sent at the first step boundary at or after its creation.
      EXPECT_EQ(d.transfers[i].step, first_step_at_or_after(expected[i], dt))
          << "dt " << dt << " report " << i;
      bundles.push_back(b);
    }
    reports.push_back(bundles);
  }
  EXPECT_EQ(reports[0], reports[1]);
  EXPECT_NEAR(reports[0][1].created, 21.4, 1e-12);
  EXPECT_NEAR(reports[0][2].created, 32.1, 1e-12);
}

TEST(SensingUavAgent, FullFixedSendsEachReportOnceAndStaysOnPlan) {
  const SensingUavConfig c = base_config(ConnectionMode::full_fixed, 724.0, 0.5);
  const Drive d = drive(c, {200, 200, 0}, 100000);
  ASSERT_TRUE(d.finished);
  const std::map<std::uint64_t, int> sends = sends_per_seq(d);
  ASSERT_EQ(sends.size(), c.plan.size());
  for (const auto& [seq, n] : sends) EXPECT_EQ(n, 1) << "report " << seq;
  EXPECT_EQ(d.counters.generated, c.plan.size());
  EXPECT_EQ(d.counters.transmissions, c.plan.size());
  EXPECT_EQ(d.counters.retransmissions, 0u);
  EXPECT_EQ(d.counters.held, 0u);

  // The trajectory is the plan: hover, fly, hover, ..., then stay at the last point.
  Path p(c.plan.front());
  p.hover(c.sensing_time);
  for (std::size_t i = 1; i < c.plan.size(); ++i) {
    p.fly(c.plan[i], c.speed);
    p.hover(c.sensing_time);
  }
  for (const auto& [k, pos] : d.position) {
    const Vec3 want = p.position(static_cast<double>(k) * c.dt);
    ASSERT_NEAR(distance(pos, want), 0.0, 1e-9) << "step " << k;
  }
}

TEST(SensingUavAgent, WithoutAcksItRetransmitsAfterTheTimeout) {
  const SensingUavConfig c = base_config(ConnectionMode::full_fixed, 724.0, 0.5);
  const Drive d = drive(c, {200, 200, 0}, 200, false, /*ack=*/false);
  EXPECT_FALSE(d.finished);
  std::vector<std::uint64_t> steps;
  for (const Transfer& t : d.transfers) {
    if (t.bundle.id.seq == 0) steps.push_back(t.step);
  }
  ASSERT_GE(steps.size(), 3u);
  EXPECT_EQ(steps[0], 20u);  // created at t = 10
  for (std::size_t i = 1; i < steps.size(); ++i) EXPECT_EQ(steps[i] - steps[i - 1], 2u);
}

TEST(SensingUavAgent, FixedIntermittentFliesToTheGnWithABatchAndBack) {
  const Vec3 gn{200, 200, 0};
  const double range = 100.0;
  const SensingUavConfig c = base_config(ConnectionMode::fixed_intermittent, range, 0.5);
  const Drive d = drive(c, gn, 100000);
  ASSERT_TRUE(d.finished);

  // Expected: plan points 0..4, to the 0.9 x range point, back to point 4,
  // on to point 5, then park at the 0.9 x range point seen from point 5.
  const Vec3 a4 = approach(gn, c.plan[4], range);
  const Vec3 a5 = approach(gn, c.plan[5], range);
  EXPECT_NEAR(distance(a4, gn), 90.0, 1e-9);
  Path p(c.plan.front());
  p.hover(c.sensing_time);
  for (std::size_t i = 1; i <= 4; ++i) {
    p.fly(c.plan[i], c.speed);
    p.hover(c.sensing_time);
  }
  const double left_plan = p.t;
  const double at_gn = p.fly(a4, c.speed);
  const double back = p.fly(c.plan[4], c.speed);
  p.fly(c.plan[5], c.speed);
  p.hover(c.sensing_time);
  const double parked = p.fly(a5, c.speed);
  for (const auto& [k, pos] : d.position) {
    const Vec3 want = p.position(static_cast<double>(k) * c.dt);
    ASSERT_NEAR(distance(pos, want), 0.0, 1e-9) << "step " << k << " t " << static_cast<double>(k) * c.dt;
  }
  EXPECT_GE(static_cast<double>(d.last_step + 1) * c.dt, parked);
  EXPECT_NEAR(distance(d.position.rbegin()->second, a5), 0.0, 1e-9);

  // The published segments tell the same story.
  auto has_segment = [&](Vec3 from, Vec3 to, double t0, double t1, const std::string& activity) {
    for (const auto& [k, tel] : d.telemetry) {
      const MotionSegment& m = tel.motion;
      if (distance(m.from, from) < 1e-9 && distance(m.to, to) < 1e-9 && std::abs(m.t_begin - t0) < 1e-9 &&
          (t1 == kInf ? m.t_end == kInf : std::abs(m.t_end - t1) < 1e-9)) {
        EXPECT_EQ(tel.activity, activity);
        EXPECT_EQ(tel.role, "sn");
        return true;
      }
    }
    return false;
  };
  EXPECT_TRUE(has_segment(c.plan[4], a4, left_plan, at_gn, "to_gn"));
  EXPECT_TRUE(has_segment(a4, c.plan[4], at_gn, back, "from_gn"));
  EXPECT_TRUE(has_segment(a5, a5, parked, kInf, "done"));

  // The batch went over on the way in, inside range; report 5 on the way to park.
  const std::map<std::uint64_t, int> sends = sends_per_seq(d);
  ASSERT_EQ(sends.size(), 6u);
  for (const auto& [seq, n] : sends) EXPECT_EQ(n, 1) << "report " << seq;
  for (const Transfer& t : d.transfers) {
    ASSERT_TRUE(t.position.has_value());
    const double td = static_cast<double>(t.step) * c.dt;
    EXPECT_LE(distance(*t.position, gn), range) << "report " << t.bundle.id.seq << " at " << td;
    if (t.bundle.id.seq < 5) {
      EXPECT_GT(td, left_plan);
      EXPECT_LE(td, at_gn);  // before turning back
    } else {
      EXPECT_LE(td, parked);
    }
  }
  // All five at the first boundary in range: nothing is held back.
  for (std::uint64_t s = 1; s < 5; ++s) EXPECT_EQ(d.transfers[s].step, d.transfers[0].step);
  // The first boundary in range, not later.
  const std::uint64_t k0 = d.transfers[0].step;
  EXPECT_GT(distance(d.position.at(k0 - 1), gn), range);
}

TEST(SensingUavAgent, FixedIntermittentInRangeNeverLeavesThePlan) {
  // GN within range of every plan point: reports go as they are made, no trip,
  // and at the end of the plan it is already close enough to stay put.
  const Vec3 gn{15, 10, 0};
  const SensingUavConfig c = base_config(ConnectionMode::fixed_intermittent, 100.0, 0.5);
  const Drive d = drive(c, gn, 100000);
  ASSERT_TRUE(d.finished);
  const std::vector<double> created = expected_report_times(c);
  ASSERT_EQ(d.transfers.size(), created.size());
  for (std::size_t i = 0; i < created.size(); ++i) {
    EXPECT_EQ(d.transfers[i].step, first_step_at_or_after(created[i], c.dt));
  }
  for (const auto& [k, tel] : d.telemetry) {
    EXPECT_NE(tel.activity, "to_gn") << "step " << k;
    EXPECT_NE(tel.activity, "from_gn") << "step " << k;
  }
  EXPECT_NEAR(distance(d.position.rbegin()->second, c.plan.back()), 0.0, 1e-9);
}

TEST(SensingUavAgent, NeverTransmitsOutOfRange) {
  // A GN the plan never comes near: nothing is sent in full/mobile style
  // operation, and the reports stay held.
  SensingUavConfig c = base_config(ConnectionMode::mobile_intermittent, 50.0, 0.5);
  const Drive d = drive(c, {500, 500, 0}, 400);
  EXPECT_TRUE(d.transfers.empty());
  EXPECT_FALSE(d.finished);
  EXPECT_EQ(d.counters.held, c.plan.size());
  EXPECT_EQ(d.counters.transmissions, 0u);
  // And the outage rule: in range, but the link is down until t = 40.
  c.link.range = 724.0;
  c.link.outages = {{0.0, 40.0}};
  const Drive late = drive(c, {200, 200, 0}, 100000);
  ASSERT_TRUE(late.finished);
  for (const Transfer& t : late.transfers) EXPECT_GE(t.step, 80u);
  EXPECT_EQ(late.transfers.front().step, 80u);
}

TEST(SensingUavAgent, SkippingIdleStepsSendsTheSame) {
  for (ConnectionMode mode : {ConnectionMode::full_fixed, ConnectionMode::fixed_intermittent}) {
    const double range = mode == ConnectionMode::full_fixed ? 724.0 : 100.0;
    const SensingUavConfig c = base_config(mode, range, 0.5);
    const Drive every = drive(c, {200, 200, 0}, 100000, false);
    const Drive skipping = drive(c, {200, 200, 0}, 100000, true);
    ASSERT_EQ(every.transfers.size(), skipping.transfers.size()) << to_string(mode);
    for (std::size_t i = 0; i < every.transfers.size(); ++i) {
      EXPECT_EQ(every.transfers[i].step, skipping.transfers[i].step) << to_string(mode) << " " << i;
      EXPECT_EQ(every.transfers[i].bundle, skipping.transfers[i].bundle);
    }
    ASSERT_EQ(every.telemetry.size(), skipping.telemetry.size()) << to_string(mode);
    for (std::size_t i = 0; i < every.telemetry.size(); ++i) {
      EXPECT_EQ(every.telemetry[i], skipping.telemetry[i]) << to_string(mode) << " " << i;
    }
    EXPECT_LT(skipping.steps_executed, every.steps_executed / 4) << to_string(mode);
  }
}

TEST(SensingUavAgent, SaysItIsDoneOnlyOnceEveryReportIsHandedOver) {
  // The GNs stop sending a done SN their segments, so "done" must wait for
  // the last custody ack: before it, the SN idles at its last point.
  const SensingUavConfig c = base_config(ConnectionMode::full_fixed, 724.0, 0.5);
  const Drive d = drive(c, {200, 200, 0}, 100000);
  ASSERT_TRUE(d.finished);
  ASSERT_GE(d.telemetry.size(), 2u);
  const auto& [done_step, done] = d.telemetry.back();
  EXPECT_EQ(done.activity, kSnDoneActivity);
  EXPECT_EQ(done_step, d.last_step);  // the step whose ack emptied its store
  const auto& [idle_step, idle] = d.telemetry[d.telemetry.size() - 2];
  EXPECT_EQ(idle.activity, "idle");
  EXPECT_EQ(idle.motion, done.motion);
  EXPECT_LE(idle_step, d.transfers.back().step);  // before the last report left
  for (std::size_t i = 0; i + 1 < d.telemetry.size(); ++i) EXPECT_NE(d.telemetry[i].second.activity, "done");

  // Without acks it holds its reports and never says it is done.
  const Drive unacked = drive(c, {200, 200, 0}, 400, false, false);
  EXPECT_FALSE(unacked.finished);
  for (const auto& [k, tel] : unacked.telemetry) EXPECT_NE(tel.activity, kSnDoneActivity) << "step " << k;
}

TEST(SensingUavAgent, RejectsBadConfig) {
  MemoryBundleStore store;
  const ContactModel contacts(1);
  SensingUavConfig c = base_config(ConnectionMode::full_fixed, 724.0, 0.5);
  c.plan.clear();
  EXPECT_THROW(SensingUavAgent(c, store, contacts), std::invalid_argument);
  c = base_config(ConnectionMode::full_fixed, 724.0, 0.5);
  c.speed = 0.0;
  EXPECT_THROW(SensingUavAgent(c, store, contacts), std::invalid_argument);
  c.speed = 5.0;
  c.sensing_time = -1.0;
  EXPECT_THROW(SensingUavAgent(c, store, contacts), std::invalid_argument);
}
