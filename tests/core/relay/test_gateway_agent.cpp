// GatewayAgent: takes custody of what a GN delivers, acknowledges it, relays
// it to the ground station at once, retransmits until the ground station
// acknowledges, respects outages on both links, and resumes from its store.
#include "core/relay/gateway_agent.hpp"

#include <gtest/gtest.h>

#include <string>
#include <variant>
#include <vector>

#include "core/dtn/memory_bundle_store.hpp"
#include "core/dtn/sqlite_bundle_store.hpp"
#include "store_test_support.hpp"

using namespace covernet::core;

namespace {

Bundle report(std::uint64_t seq) {
  Bundle b;
  b.id = BundleId{"sn0", seq};
  b.destination = kGroundStationId;
  b.created = 10.0;
  b.report = SensingReport{Vec3{100, 100, 0}, 10.0};
  return b;
}

Envelope from_gn(const Bundle& b, std::uint64_t seq) {
  return Envelope{"gn0", kGatewayId, seq, 0.0, BundleTransfer{b}};
}

Envelope ack_from_ground(std::vector<BundleId> ids, std::uint64_t seq) {
  return Envelope{kGroundStationId, kGatewayId, seq, 0.0, CustodyAck{std::move(ids)}};
}

StepOutput run_step(GatewayAgent& g, std::uint64_t k, std::vector<Envelope> inbox = {}) {
  StepInput in;
  in.step = k;
  in.time = static_cast<double>(k) * 0.5;
  in.inbox = std::move(inbox);
  return g.step(in);
}

template <class T>
std::vector<Envelope> sent(const StepOutput& out, const std::string& to) {
  std::vector<Envelope> r;
  for (const Envelope& e : out.outbox) {
    if (e.to == to && std::holds_alternative<T>(e.payload)) r.push_back(e);
  }
  return r;
}

}  // namespace

TEST(GatewayAgent, AcknowledgesTheGnAndRelaysToTheGroundStationInTheSameStep) {
  MemoryBundleStore store;
  const ContactModel contacts(1);
  GatewayAgent g(GatewayConfig{}, store, contacts);
  EXPECT_TRUE(run_step(g, 0).finished);  // nothing held
  const StepOutput out = run_step(g, 1, {from_gn(report(1), 0), from_gn(report(2), 1)});
  const std::vector<Envelope> acks = sent<CustodyAck>(out, "gn0");
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(std::get<CustodyAck>(acks[0].payload).ids, (std::vector<BundleId>{{"sn0", 1}, {"sn0", 2}}));
  const std::vector<Envelope> relayed = sent<BundleTransfer>(out, kGroundStationId);
  ASSERT_EQ(relayed.size(), 2u);
  EXPECT_EQ(std::get<BundleTransfer>(relayed[0].payload).bundle.id, (BundleId{"sn0", 1}));
  EXPECT_EQ(std::get<BundleTransfer>(relayed[1].payload).bundle.id, (BundleId{"sn0", 2}));
  EXPECT_FALSE(out.finished);
  EXPECT_EQ(store.size(), 2u);
}

TEST(GatewayAgent, RetransmitsAfterTheAckTimeoutAndReleasesOnTheGroundStationsAck) {
  MemoryBundleStore store;
  const ContactModel contacts(1);
  GatewayConfig c;
  c.ack_timeout = 3;
  GatewayAgent g(c, store, contacts);
  const StepOutput first = run_step(g, 1, {from_gn(report(1), 0)});
  ASSERT_EQ(sent<BundleTransfer>(first, kGroundStationId).size(), 1u);
  EXPECT_EQ(first.next_event_step, 4u);  // the retransmission timer
  EXPECT_TRUE(sent<BundleTransfer>(run_step(g, 2), kGroundStationId).empty());
  EXPECT_TRUE(sent<BundleTransfer>(run_step(g, 3), kGroundStationId).empty());
  const StepOutput again = run_step(g, 4);
  ASSERT_EQ(sent<BundleTransfer>(again, kGroundStationId).size(), 1u);
  EXPECT_EQ(again.counters.retransmissions, 1u);
  const StepOutput acked = run_step(g, 5, {ack_from_ground({{"sn0", 1}}, 0)});
  EXPECT_TRUE(acked.outbox.empty());
  EXPECT_TRUE(acked.finished);
  EXPECT_EQ(acked.next_event_step, kNoEvent);
  EXPECT_EQ(store.size(), 0u);
  EXPECT_TRUE(store.seen({"sn0", 1}));
}

TEST(GatewayAgent, ADuplicateIsAcknowledgedAgainButNotRelayedAgain) {
  MemoryBundleStore store;
  const ContactModel contacts(1);
  GatewayAgent g(GatewayConfig{}, store, contacts);
  run_step(g, 1, {from_gn(report(1), 0)});
  const StepOutput dup = run_step(g, 2, {from_gn(report(1), 1)});
  EXPECT_EQ(sent<CustodyAck>(dup, "gn0").size(), 1u);
  EXPECT_TRUE(sent<BundleTransfer>(dup, kGroundStationId).empty());
  EXPECT_EQ(dup.counters.duplicates_dropped, 1u);
}

TEST(GatewayAgent, HoldsBundlesThroughAGroundLinkOutageAndWakesWhenItEnds) {
  MemoryBundleStore store;
  const ContactModel contacts(1);
  GatewayConfig c;
  c.ground_link.outages = {Outage{0.0, 5.0}};  // steps 0..9 at dt 0.5
  GatewayAgent g(c, store, contacts);
  const StepOutput held = run_step(g, 2, {from_gn(report(1), 0)});
  EXPECT_EQ(sent<CustodyAck>(held, "gn0").size(), 1u);  // the GN link is up
  EXPECT_TRUE(sent<BundleTransfer>(held, kGroundStationId).empty());
  EXPECT_EQ(held.next_event_step, 10u);
  EXPECT_FALSE(held.finished);
  EXPECT_EQ(sent<BundleTransfer>(run_step(g, 10), kGroundStationId).size(), 1u);
}

TEST(GatewayAgent, AGnLinkOutageDropsTheAckButNotTheBundle) {
  MemoryBundleStore store;
  const ContactModel contacts(1);
  GatewayConfig c;
  c.gn_link.outages = {Outage{0.0, 5.0}};
  GatewayAgent g(c, store, contacts);
  const StepOutput out = run_step(g, 2, {from_gn(report(1), 0)});
  EXPECT_TRUE(sent<CustodyAck>(out, "gn0").empty());
  EXPECT_EQ(sent<BundleTransfer>(out, kGroundStationId).size(), 1u);
}

TEST(GatewayAgent, ARestartResumesAfterTheLastStepWithItsBundles) {
  covernet::test::TempDir dir;
  const ContactModel contacts(1);
  GatewayConfig c;
  c.ack_timeout = 4;
  {
    SqliteBundleStore store(dir.file("gateway.db"));
    GatewayAgent g(c, store, contacts);
    EXPECT_FALSE(g.resumed_after().has_value());
    run_step(g, 1, {from_gn(report(1), 0)});
    run_step(g, 2);
  }
  SqliteBundleStore store(dir.file("gateway.db"));
  GatewayAgent g(c, store, contacts);
  ASSERT_TRUE(g.resumed_after().has_value());
  EXPECT_EQ(*g.resumed_after(), 2u);
  EXPECT_EQ(store.size(), 1u);
  // The transmission of step 1 is still in flight: resent when its timer runs out (step 5), not before.
  EXPECT_TRUE(sent<BundleTransfer>(run_step(g, 3), kGroundStationId).empty());
  EXPECT_TRUE(sent<BundleTransfer>(run_step(g, 4), kGroundStationId).empty());
  EXPECT_EQ(sent<BundleTransfer>(run_step(g, 5), kGroundStationId).size(), 1u);
}
