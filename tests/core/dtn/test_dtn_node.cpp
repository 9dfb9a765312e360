// One hop's store-and-forward: custody, duplicate suppression, custody acks,
// retransmission timing and the emulated link's losses.
#include "core/dtn/dtn_node.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/dtn/memory_bundle_store.hpp"

using namespace covernet::core;

namespace {

Bundle make_bundle(const std::string& origin, std::uint64_t seq) {
  Bundle b;
  b.id = BundleId{origin, seq};
  b.destination = "ground_station";
  b.created = 10.0 + static_cast<double>(seq);
  b.report = SensingReport{Vec3{16.0 + static_cast<double>(seq), 16.0, 0.0}, b.created};
  return b;
}

Envelope transfer(const std::string& from, const std::string& to, const Bundle& b, std::uint64_t seq = 0) {
  return Envelope{from, to, seq, 0.0, BundleTransfer{b}};
}

Envelope ack(const std::string& from, const std::string& to, std::vector<BundleId> ids) {
  return Envelope{from, to, 0, 0.0, CustodyAck{std::move(ids)}};
}

DtnNode::LinkLookup always_up() {
  return [](const std::string&) -> std::optional<LinkSpec> { return LinkSpec{}; };
}

std::vector<BundleId> transferred_ids(const std::vector<Envelope>& out) {
  std::vector<BundleId> ids;
  for (const Envelope& e : out) {
    if (const auto* t = std::get_if<BundleTransfer>(&e.payload)) ids.push_back(t->bundle.id);
  }
  return ids;
}

struct Hop {
  MemoryBundleStore store;
  ContactModel contacts{1};
  DtnNode node{store, contacts, 2};
  Outbox out{"gn0"};
};

}  // namespace

TEST(DtnNode, ReceiveTakesCustodyAndOwesAnAck) {
  Hop hop;
  const Bundle b = make_bundle("sn0", 3);
  const std::optional<Bundle> got = hop.node.receive(transfer("sn0", "gn0", b));
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(*got, b);
  EXPECT_EQ(hop.node.held(), 1u);
  EXPECT_TRUE(hop.store.contains(b.id));
  EXPECT_EQ(hop.node.held_bundles().at(b.id), b);

  hop.node.send_acks(hop.out, 5, 2.5, always_up());
  const std::vector<Envelope> sent = hop.out.take();
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].from, "gn0");
  EXPECT_EQ(sent[0].to, "sn0");
  EXPECT_DOUBLE_EQ(sent[0].sent_at, 2.5);
  EXPECT_EQ(std::get<CustodyAck>(sent[0].payload).ids, std::vector<BundleId>{b.id});

  // Acks are owed once: the next step sends none.
  hop.node.send_acks(hop.out, 6, 3.0, always_up());
  EXPECT_TRUE(hop.out.take().empty());
}

TEST(DtnNode, AcksAreGroupedPerPreviousHop) {
  Hop hop;
  hop.node.receive(transfer("sn1", "gn0", make_bundle("sn1", 0)));
  hop.node.receive(transfer("sn0", "gn0", make_bundle("sn0", 0)));
  hop.node.receive(transfer("sn1", "gn0", make_bundle("sn1", 1)));
  hop.node.send_acks(hop.out, 0, 0.0, always_up());
  const std::vector<Envelope> sent = hop.out.take();
  ASSERT_EQ(sent.size(), 2u);
  EXPECT_EQ(sent[0].to, "sn0");
  EXPECT_EQ(std::get<CustodyAck>(sent[0].payload).ids, (std::vector<BundleId>{{"sn0", 0}}));
  EXPECT_EQ(sent[1].to, "sn1");
  EXPECT_EQ(std::get<CustodyAck>(sent[1].payload).ids, (std::vector<BundleId>{{"sn1", 0}, {"sn1", 1}}));
}

TEST(DtnNode, DuplicatesAreRefusedButStillAcked) {
  Hop hop;
  const Bundle b = make_bundle("sn0", 0);
  ASSERT_TRUE(hop.node.receive(transfer("sn0", "gn0", b)));
  EXPECT_FALSE(hop.node.receive(transfer("sn0", "gn0", b, 1)).has_value());
  EXPECT_EQ(hop.node.held(), 1u);
  hop.node.send_acks(hop.out, 0, 0.0, always_up());
  const std::vector<Envelope> sent = hop.out.take();
  ASSERT_EQ(sent.size(), 1u);
  const std::vector<BundleId>& ids = std::get<CustodyAck>(sent[0].payload).ids;
  ASSERT_FALSE(ids.empty());
  for (const BundleId& id : ids) EXPECT_EQ(id, b.id);
  AgentCounters c;
  hop.node.add_counters(c);
  EXPECT_EQ(c.duplicates_dropped, 1u);
}

TEST(DtnNode, DuplicateAfterReleaseIsRefusedAndAcked) {
  Hop hop;
  const Bundle b = make_bundle("sn0", 0);
  ASSERT_TRUE(hop.node.receive(transfer("sn0", "gn0", b)));
  hop.node.send_acks(hop.out, 0, 0.0, always_up());
  hop.node.forward(hop.out, "gateway", LinkSpec{}, 0, 0.0);
  hop.out.take();
  hop.node.receive(ack("gateway", "gn0", {b.id}));  // released downstream
  ASSERT_EQ(hop.node.held(), 0u);
  ASSERT_FALSE(hop.store.contains(b.id));

  // The SN missed our ack and sends the bundle again.
  EXPECT_FALSE(hop.node.receive(transfer("sn0", "gn0", b, 7)).has_value());
  EXPECT_EQ(hop.node.held(), 0u);
  EXPECT_FALSE(hop.node.has_due(100));
  hop.node.send_acks(hop.out, 3, 1.5, always_up());
  const std::vector<Envelope> sent = hop.out.take();
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].to, "sn0");
  EXPECT_EQ(std::get<CustodyAck>(sent[0].payload).ids, std::vector<BundleId>{b.id});
  // Nothing is forwarded again.
  hop.node.forward(hop.out, "gateway", LinkSpec{}, 10, 5.0);
  EXPECT_TRUE(hop.out.take().empty());
}

TEST(DtnNode, AckReleasesOnlyTheNamedBundles) {
  Hop hop;
  for (std::uint64_t s = 0; s < 3; ++s) hop.node.originate(make_bundle("gn0", s));
  hop.node.forward(hop.out, "gateway", LinkSpec{}, 0, 0.0);
  EXPECT_EQ(transferred_ids(hop.out.take()).size(), 3u);
  hop.node.receive(ack("gateway", "gn0", {{"gn0", 0}, {"gn0", 2}, {"other", 9}}));
  EXPECT_EQ(hop.node.held(), 1u);
  EXPECT_FALSE(hop.store.contains(BundleId{"gn0", 0}));
  EXPECT_TRUE(hop.store.seen(BundleId{"gn0", 0}));
  EXPECT_TRUE(hop.store.contains(BundleId{"gn0", 1}));
  EXPECT_EQ(hop.node.next_timeout_step(), 2u);  // only gn0/1 still waits
  hop.node.receive(ack("gateway", "gn0", {{"gn0", 1}}));
  EXPECT_EQ(hop.node.held(), 0u);
  EXPECT_EQ(hop.store.size(), 0u);
  EXPECT_EQ(hop.node.next_timeout_step(), kNoEvent);
  EXPECT_FALSE(hop.node.has_due(1000));
}

TEST(DtnNode, RetransmitsOnlyAfterTheAckTimeout) {
  MemoryBundleStore store;
  const ContactModel contacts(1);
  DtnNode node(store, contacts, 3);
  Outbox out("sn0");
  node.originate(make_bundle("sn0", 0));
  EXPECT_TRUE(node.has_due(0));  // held, never sent
  EXPECT_EQ(node.next_timeout_step(), kNoEvent);

  node.forward(out, "gn0", LinkSpec{}, 10, 5.0);
  ASSERT_EQ(transferred_ids(out.take()), (std::vector<BundleId>{BundleId{"sn0", 0}}));
  EXPECT_EQ(node.next_timeout_step(), 13u);
  EXPECT_FALSE(node.has_due(11));
  EXPECT_FALSE(node.has_due(12));
  EXPECT_TRUE(node.has_due(13));

  node.forward(out, "gn0", LinkSpec{}, 11, 5.5);
  node.forward(out, "gn0", LinkSpec{}, 12, 6.0);
  EXPECT_TRUE(out.take().empty());

  // A new bundle is due at once, the old one is not.
  node.originate(make_bundle("sn0", 1));
  EXPECT_TRUE(node.has_due(12));
  node.forward(out, "gn0", LinkSpec{}, 12, 6.0);
  EXPECT_EQ(transferred_ids(out.take()), (std::vector<BundleId>{BundleId{"sn0", 1}}));

  node.forward(out, "gn0", LinkSpec{}, 13, 6.5);
  EXPECT_EQ(transferred_ids(out.take()), (std::vector<BundleId>{BundleId{"sn0", 0}}));
  EXPECT_EQ(node.next_timeout_step(), 15u);  // sn0/1 sent at 12

  AgentCounters c;
  node.add_counters(c);
  EXPECT_EQ(c.transmissions, 3u);
  EXPECT_EQ(c.retransmissions, 1u);
  EXPECT_EQ(c.lost_transmissions, 0u);
  EXPECT_EQ(c.held, 2u);
  EXPECT_EQ(c.peak_held, 2u);
}

TEST(DtnNode, AckTimeoutIsAtLeastOneStep) {
  MemoryBundleStore store;
  const ContactModel contacts(1);
  DtnNode node(store, contacts, 0);
  Outbox out("sn0");
  node.originate(make_bundle("sn0", 0));
  node.forward(out, "gn0", LinkSpec{}, 4, 2.0);
  node.forward(out, "gn0", LinkSpec{}, 4, 2.0);  // same step: not again
  EXPECT_EQ(out.take().size(), 1u);
  EXPECT_EQ(node.next_timeout_step(), 5u);
}

TEST(DtnNode, LostTransmissionsAreCountedAndRetried) {
  MemoryBundleStore store;
  const ContactModel contacts(1);
  DtnNode node(store, contacts, 2);
  Outbox out("sn0");
  LinkSpec dead;
  dead.loss = 1.0;
  node.originate(make_bundle("sn0", 0));
  node.originate(make_bundle("sn0", 1));
  node.forward(out, "gn0", dead, 0, 0.0);
  EXPECT_TRUE(out.take().empty());
  AgentCounters c;
  node.add_counters(c);
  EXPECT_EQ(c.transmissions, 2u);
  EXPECT_EQ(c.lost_transmissions, 2u);
  // A lost transmission still waits for the timeout like any other.
  EXPECT_FALSE(node.has_due(1));
  EXPECT_EQ(node.next_timeout_step(), 2u);
  node.forward(out, "gn0", LinkSpec{}, 2, 1.0);
  EXPECT_EQ(transferred_ids(out.take()).size(), 2u);
  node.add_counters(c);
  EXPECT_EQ(c.transmissions, 4u);
  EXPECT_EQ(c.retransmissions, 2u);
  EXPECT_EQ(c.lost_transmissions, 2u);
}

TEST(DtnNode, PartialLossMatchesTheContactModel) {
  MemoryBundleStore store;
  const ContactModel contacts(99);
  DtnNode node(store, contacts, 2);
  Outbox out("sn0");
  LinkSpec lossy;
  lossy.loss = 0.5;
  for (std::uint64_t s = 0; s < 64; ++s) node.originate(make_bundle("sn0", s));
  node.forward(out, "gn0", lossy, 0, 0.0);
  const std::size_t delivered = transferred_ids(out.take()).size();
  AgentCounters c;
  node.add_counters(c);
  EXPECT_EQ(c.transmissions, 64u);
  EXPECT_EQ(c.lost_transmissions + delivered, 64u);
  EXPECT_GT(delivered, 10u);
  EXPECT_LT(delivered, 54u);
}

TEST(DtnNode, DownLinkDropsTheOwedAck) {
  Hop hop;
  const Bundle b = make_bundle("sn0", 0);
  hop.node.receive(transfer("sn0", "gn0", b));
  std::vector<std::string> asked;
  hop.node.send_acks(hop.out, 0, 0.0, [&](const std::string& peer) -> std::optional<LinkSpec> {
    asked.push_back(peer);
    return std::nullopt;
  });
  EXPECT_EQ(asked, std::vector<std::string>{"sn0"});
  EXPECT_TRUE(hop.out.take().empty());
  // Dropped, not deferred: the peer's retransmission earns the ack later.
  hop.node.send_acks(hop.out, 1, 0.5, always_up());
  EXPECT_TRUE(hop.out.take().empty());
  EXPECT_EQ(hop.node.held(), 1u);  // custody was taken regardless
  hop.node.receive(transfer("sn0", "gn0", b, 1));
  hop.node.send_acks(hop.out, 2, 1.0, always_up());
  EXPECT_EQ(hop.out.take().size(), 1u);
}

TEST(DtnNode, LossyAckLinkDropsTheAck) {
  Hop hop;
  hop.node.receive(transfer("sn0", "gn0", make_bundle("sn0", 0)));
  hop.node.send_acks(hop.out, 0, 0.0, [](const std::string&) -> std::optional<LinkSpec> {
    LinkSpec l;
    l.loss = 1.0;
    return l;
  });
  EXPECT_TRUE(hop.out.take().empty());
}

TEST(DtnNode, ConsumeReleasesWithoutForwarding) {
  Hop hop;
  const Bundle b = make_bundle("sn0", 0);
  hop.node.receive(transfer("gateway", "ground_station", b));
  hop.node.consume(b.id);
  EXPECT_EQ(hop.node.held(), 0u);
  EXPECT_TRUE(hop.store.seen(b.id));
  EXPECT_FALSE(hop.node.receive(transfer("gateway", "ground_station", b, 1)).has_value());
  EXPECT_FALSE(hop.node.has_due(0));
}

TEST(DtnNode, ResumesCustodyOfWhatTheStoreHolds) {
  MemoryBundleStore store({make_bundle("sn0", 0), make_bundle("sn0", 1)}, {BundleId{"sn0", 9}});
  const ContactModel contacts(1);
  DtnNode node(store, contacts, 2);
  EXPECT_EQ(node.held(), 2u);
  EXPECT_TRUE(node.has_due(0));  // nothing in flight after a restart: send again
  Outbox out("gn0");
  node.forward(out, "gateway", LinkSpec{}, 0, 0.0);
  EXPECT_EQ(transferred_ids(out.take()), (std::vector<BundleId>{{"sn0", 0}, {"sn0", 1}}));
  EXPECT_FALSE(node.receive(transfer("sn0", "gn0", make_bundle("sn0", 9))).has_value());
}

TEST(DtnNode, StepBatchCommitsReceipts) {
  Hop hop;
  hop.node.begin_step(0, 0.0);
  EXPECT_TRUE(hop.store.in_batch());
  hop.node.receive(transfer("sn0", "gn0", make_bundle("sn0", 0)));
  hop.node.end_step();
  EXPECT_FALSE(hop.store.in_batch());
  EXPECT_TRUE(hop.store.contains(BundleId{"sn0", 0}));
}

TEST(DtnNode, ExpiredBundlesAreDroppedCountedAndNeverForwarded) {
  Hop hop;
  Bundle short_lived = make_bundle("sn0", 1);  // created at 11
  short_lived.lifetime = 5.0;                  // expires after 16
  const Bundle forever = make_bundle("sn0", 2);
  hop.node.originate(short_lived);
  hop.node.originate(forever);

  hop.node.begin_step(32, 16.0);  // exactly at the end of its lifetime: still alive
  hop.node.end_step();
  EXPECT_EQ(hop.node.held(), 2u);

  hop.node.begin_step(33, 16.5);
  hop.node.forward(hop.out, "gateway", LinkSpec{}, 33, 16.5);
  hop.node.end_step();
  EXPECT_EQ(transferred_ids(hop.out.take()), std::vector<BundleId>{forever.id});
  EXPECT_EQ(hop.node.held(), 1u);
  EXPECT_FALSE(hop.store.contains(short_lived.id));
  EXPECT_TRUE(hop.store.seen(short_lived.id));  // a late copy is still a duplicate
  AgentCounters c;
  hop.node.add_counters(c);
  EXPECT_EQ(c.expired, 1u);
}

namespace {
AckTimeout measured_timeout(double initial_steps) {
  AckTimeout t(2);
  t.measured = MeasuredAckTimeout{initial_steps, 6};
  return t;
}
}  // namespace

TEST(DtnNode, AMeasuredTimeoutWaitsWhatTheLinksRoundTripNeeds) {
  MemoryBundleStore store;
  const ContactModel contacts(1);
  DtnNode node(store, contacts, measured_timeout(30));
  Outbox out("sn0");
  node.originate(make_bundle("sn0", 0));
  node.originate(make_bundle("sn0", 1));
  node.begin_step(0, 0.0);
  node.forward(out, "gn0", LinkSpec{}, 0, 0.0);
  node.end_step();
  EXPECT_EQ(out.take().size(), 2u);
  EXPECT_EQ(node.next_timeout_step(), 30u);  // nothing measured yet

  // The ack of sn0/0 comes back 6 steps later (a slow DDS round trip in real time).
  node.begin_step(6, 3.0);
  node.receive(ack("gn0", "sn0", {BundleId{"sn0", 0}}));
  node.end_step();
  ASSERT_EQ(node.round_trips().count("gn0"), 1u);
  EXPECT_DOUBLE_EQ(node.round_trips().at("gn0").smoothed(), 6.0);
  EXPECT_EQ(node.next_timeout_step(), 18u);  // 6 + 4 x 3
  EXPECT_FALSE(node.has_due(17));
  EXPECT_TRUE(node.has_due(18));
  node.forward(out, "gn0", LinkSpec{}, 17, 8.5);
  EXPECT_TRUE(out.take().empty());

  // A restarted hop keeps its estimate and its timers.
  node.save_agent_state("{}");
  DtnNode restarted(store, contacts, measured_timeout(30));
  EXPECT_EQ(restarted.next_timeout_step(), 18u);
  EXPECT_EQ(restarted.round_trips().at("gn0").samples(), 1u);
}

TEST(DtnNode, AFixedTimeoutSavesTheStateItAlwaysDid) {
  MemoryBundleStore store;
  const ContactModel contacts(1);
  DtnNode node(store, contacts, 2);
  Outbox out("sn0");
  node.originate(make_bundle("sn0", 0));
  node.forward(out, "gn0", LinkSpec{}, 10, 5.0);
  node.save_agent_state("{\"step\":10}");
  EXPECT_EQ(store.agent_state().value(),
            "{\"agent\":{\"step\":10},\"dtn\":{\"duplicates\":0,\"expired\":0,\"in_flight\":[[\"sn0\",0,10]],"
            "\"lost\":0,\"peak_held\":1,\"retransmissions\":0,\"transmissions\":1}}");
  EXPECT_TRUE(node.round_trips().empty());
}
