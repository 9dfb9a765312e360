#pragma once
// The behaviour every BundleStore must have, as a type-parameterised suite.
// Instantiate it with a factory type:
//
//   struct Factory {
//     static constexpr bool kPersistent = ...;  // reopen() reloads from storage
//     std::unique_ptr<BundleStore> open();      // the same store every call
//   };
//   INSTANTIATE_TYPED_TEST_SUITE_P(Name, BundleStoreContract, Factory);
//
// For a persistent factory every test also checks its end state after closing
// and reopening the store; for an in-memory one reopen() does nothing.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

#include "core/dtn/bundle_store.hpp"
#include "store_test_support.hpp"

namespace covernet::test {

template <class Factory>
class BundleStoreContract : public ::testing::Test {
 protected:
  using Bundle = core::Bundle;
  using BundleId = core::BundleId;
  using BundleStore = core::BundleStore;

  void reopen() {
    if constexpr (Factory::kPersistent) {
      store.reset();
      store = factory.open();
    }
  }

  // Held exactly `held` (in this order), and seen exactly their ids plus `released`.
  void expect_state(const std::vector<Bundle>& held, const std::vector<BundleId>& released,
                    const std::vector<BundleId>& unseen = {}) {
    EXPECT_TRUE(same_bundles(store->held(), held));
    EXPECT_EQ(store->size(), held.size());
    for (const Bundle& b : held) {
      EXPECT_TRUE(store->contains(b.id)) << core::to_string(b.id);
      EXPECT_TRUE(store->seen(b.id)) << core::to_string(b.id);
    }
    for (const BundleId& id : released) {
      EXPECT_FALSE(store->contains(id)) << core::to_string(id);
      EXPECT_TRUE(store->seen(id)) << core::to_string(id);
    }
    for (const BundleId& id : unseen) {
      EXPECT_FALSE(store->contains(id)) << core::to_string(id);
      EXPECT_FALSE(store->seen(id)) << core::to_string(id);
    }
  }

  // Checks now, and again after reopening.
  void expect_state_durable(const std::vector<Bundle>& held, const std::vector<BundleId>& released,
                            const std::vector<BundleId>& unseen = {}) {
    expect_state(held, released, unseen);
    reopen();
    expect_state(held, released, unseen);
  }

  Factory factory;
  std::unique_ptr<BundleStore> store = factory.open();
};

TYPED_TEST_SUITE_P(BundleStoreContract);

TYPED_TEST_P(BundleStoreContract, StartsEmpty) {
  this->expect_state_durable({}, {}, {{"sn0", 0}});
  EXPECT_EQ(this->store->stats(), core::BundleStoreStats{});
  EXPECT_FALSE(this->store->in_batch());
}

TYPED_TEST_P(BundleStoreContract, PutTakesCustody) {
  const auto b = make_bundle("sn0", 1);
  EXPECT_TRUE(this->store->put(b));
  EXPECT_EQ(this->store->stats().accepted, 1u);
  this->expect_state_durable({b}, {}, {{"sn0", 2}, {"sn1", 1}});
}

TYPED_TEST_P(BundleStoreContract, PutRefusesAHeldId) {
  const auto b = make_bundle("sn0", 1);
  ASSERT_TRUE(this->store->put(b));
  auto other = make_bundle("sn0", 1, 5.0, 10.0);
  other.destination = "elsewhere";
  EXPECT_FALSE(this->store->put(other));
  EXPECT_EQ(this->store->stats().duplicates, 1u);
  EXPECT_EQ(this->store->stats().accepted, 1u);
  this->expect_state_durable({b}, {});
}

TYPED_TEST_P(BundleStoreContract, ReleaseKeepsTheIdSeen) {
  const auto a = make_bundle("sn0", 1);
  const auto b = make_bundle("sn0", 2);
  ASSERT_TRUE(this->store->put(a));
  ASSERT_TRUE(this->store->put(b));
  EXPECT_TRUE(this->store->release(a.id));
  EXPECT_FALSE(this->store->release(a.id));  // a second ack changes nothing
  EXPECT_EQ(this->store->stats().released, 1u);
  this->expect_state_durable({b}, {a.id});
}

TYPED_TEST_P(BundleStoreContract, RefusesADuplicateAfterRelease) {
  const auto a = make_bundle("sn0", 1);
  ASSERT_TRUE(this->store->put(a));
  ASSERT_TRUE(this->store->release(a.id));
  this->reopen();
  EXPECT_FALSE(this->store->put(a));  // a retransmission that crossed the ack
  this->expect_state_durable({}, {a.id});
}

TYPED_TEST_P(BundleStoreContract, ReleaseOfAnUnknownIdIsANoOp) {
  EXPECT_FALSE(this->store->release({"sn3", 9}));
  EXPECT_EQ(this->store->stats(), core::BundleStoreStats{});
  this->expect_state_durable({}, {}, {{"sn3", 9}});
}

TYPED_TEST_P(BundleStoreContract, HeldIsOrderedByOriginThenSeq) {
  constexpr std::uint64_t kTop = std::numeric_limits<std::uint64_t>::max();
  constexpr std::uint64_t kHigh = std::uint64_t{1} << 63;  // negative as a SQLite INTEGER
  const std::vector<typename TestFixture::Bundle> expected = {
      make_bundle("gn", 7),      make_bundle("sn0", 3),    make_bundle("sn1", 0),
      make_bundle("sn1", 2),     make_bundle("sn1", 10),   make_bundle("sn1", kHigh - 1),
      make_bundle("sn1", kHigh), make_bundle("sn1", kTop), make_bundle("sn10", 1),
  };
  for (std::size_t i : {4u, 8u, 1u, 6u, 0u, 3u, 7u, 2u, 5u}) {
    ASSERT_TRUE(this->store->put(expected[i]));
  }
  this->expect_state_durable(expected, {});
}

TYPED_TEST_P(BundleStoreContract, KeepsEveryFieldBitForBit) {
  core::Bundle b;
  b.id = {std::string("odd\0origin \xc3\xa9", 13), std::numeric_limits<std::uint64_t>::max()};
  b.destination = "";
  b.created = -0.0;
  b.lifetime = std::numeric_limits<double>::infinity();
  b.report.position = {std::numeric_limits<double>::denorm_min(), std::nextafter(1.0, 2.0),
                       -std::numeric_limits<double>::max()};
  b.report.sensed_at = std::bit_cast<double>(std::uint64_t{0x7ff8'0000'dead'beef});  // a NaN
  core::Bundle c = make_bundle("sn0", 0, 0.1 + 0.2, 1e-300);
  c.report.sensed_at = -std::numeric_limits<double>::infinity();
  ASSERT_TRUE(this->store->put(b));
  ASSERT_TRUE(this->store->put(c));
  this->expect_state_durable({b, c}, {});
}

TYPED_TEST_P(BundleStoreContract, ExpireDropsOnlyBundlesPastTheirLifetime) {
  const auto a = make_bundle("sn0", 1, 0.0, 10.0);  // expires after t = 10
  const auto b = make_bundle("sn0", 2, 5.0, 10.0);  // after t = 15
  const auto c = make_bundle("sn0", 3, 0.0);        // never
  const auto d = make_bundle("sn0", 0, 1.0, 9.0);   // after t = 10, sorts first
  for (const auto& x : {a, b, c, d}) ASSERT_TRUE(this->store->put(x));

  EXPECT_TRUE(this->store->expire(10.0).empty());  // exactly at the end is still alive
  EXPECT_TRUE(same_bundles(this->store->expire(10.5), {d, a}));
  EXPECT_TRUE(this->store->expire(10.5).empty());
  this->expect_state_durable({b, c}, {d.id, a.id});
  EXPECT_TRUE(same_bundles(this->store->expire(1e300), {b}));
  EXPECT_TRUE(this->store->expire(std::numeric_limits<double>::infinity()).empty());
  EXPECT_EQ(this->store->stats().expired, 1u + (TypeParam::kPersistent ? 0u : 2u));
  EXPECT_FALSE(this->store->put(a));  // an expired id stays seen
  this->expect_state_durable({c}, {a.id, b.id, d.id});
}

TYPED_TEST_P(BundleStoreContract, PeakCountsTheLargestHeldSize) {
  for (std::uint64_t s = 0; s < 3; ++s) ASSERT_TRUE(this->store->put(make_bundle("sn0", s)));
  ASSERT_TRUE(this->store->release({"sn0", 0}));
  ASSERT_TRUE(this->store->release({"sn0", 1}));
  ASSERT_TRUE(this->store->put(make_bundle("sn0", 3)));
  EXPECT_EQ(this->store->stats().peak_held, 3u);
  EXPECT_EQ(this->store->size(), 2u);
  this->reopen();
  // Counters are per session; a reopened store starts its peak at what it holds.
  EXPECT_EQ(this->store->stats().peak_held, TypeParam::kPersistent ? 2u : 3u);
}

TYPED_TEST_P(BundleStoreContract, CommittedBatchKeepsAllItsChanges) {
  const auto x = make_bundle("sn0", 0, 0.0, 1.0);
  ASSERT_TRUE(this->store->put(x));
  const auto a = make_bundle("sn1", 1);
  const auto b = make_bundle("sn1", 2);
  {
    core::BundleStore::Batch batch(*this->store);
    EXPECT_TRUE(this->store->in_batch());
    EXPECT_TRUE(this->store->put(a));
    EXPECT_TRUE(this->store->put(b));
    EXPECT_FALSE(this->store->put(b));
    EXPECT_TRUE(this->store->release(a.id));
    EXPECT_TRUE(same_bundles(this->store->expire(2.0), {x}));
    // Reads inside the batch see its changes.
    this->expect_state({b}, {a.id, x.id});
    batch.commit();
    EXPECT_TRUE(batch.committed());
    EXPECT_FALSE(this->store->in_batch());
  }
  EXPECT_EQ(this->store->stats().accepted, 3u);
  EXPECT_EQ(this->store->stats().duplicates, 1u);
  this->expect_state_durable({b}, {a.id, x.id});
}

TYPED_TEST_P(BundleStoreContract, BatchDestroyedUncommittedUndoesEverything) {
  const auto held = make_bundle("sn0", 1);
  const auto released = make_bundle("sn0", 2);
  const auto old = make_bundle("sn0", 3, 0.0, 1.0);
  for (const auto& x : {held, released, old}) ASSERT_TRUE(this->store->put(x));
  ASSERT_TRUE(this->store->release(released.id));
  const auto stats_before = this->store->stats();
  const auto fresh = make_bundle("sn1", 1);
  const auto fresh_released = make_bundle("sn1", 2);
  {
    core::BundleStore::Batch batch(*this->store);
    EXPECT_TRUE(this->store->put(fresh));
    EXPECT_TRUE(this->store->put(fresh_released));
    EXPECT_TRUE(this->store->release(fresh_released.id));
    EXPECT_TRUE(this->store->release(held.id));
    EXPECT_FALSE(this->store->put(released));
    EXPECT_EQ(this->store->expire(5.0).size(), 1u);
    this->expect_state({fresh}, {fresh_released.id, held.id, old.id, released.id});
  }  // no commit
  EXPECT_FALSE(this->store->in_batch());
  EXPECT_EQ(this->store->stats(), stats_before);
  this->expect_state_durable({held, old}, {released.id}, {fresh.id, fresh_released.id});
  // The undone puts left no trace: the ids are new again.
  EXPECT_TRUE(this->store->put(fresh));
  this->expect_state_durable({held, old, fresh}, {released.id});
}

TYPED_TEST_P(BundleStoreContract, OneBatchAtATime) {
  core::BundleStore::Batch batch(*this->store);
  EXPECT_THROW(core::BundleStore::Batch second(*this->store), std::logic_error);
  EXPECT_TRUE(this->store->in_batch());  // the first one is unharmed
  ASSERT_TRUE(this->store->put(make_bundle("sn0", 1)));
  batch.commit();
  EXPECT_THROW(batch.commit(), std::logic_error);
  core::BundleStore::Batch next(*this->store);  // fine once the first is committed
  next.commit();
  this->expect_state_durable({make_bundle("sn0", 1)}, {});
}

TYPED_TEST_P(BundleStoreContract, ManySmallBatchesInARow) {
  // Step s takes custody of 4 bundles and releases step s-1's; every step with
  // s % 7 == 3 is abandoned, so it neither takes its own bundles nor releases
  // the previous step's, which therefore stay held for good.
  auto abandoned = [](std::uint64_t step) { return step % 7 == 3; };
  std::vector<core::Bundle> held;
  for (std::uint64_t step = 0; step < 50; ++step) {
    core::BundleStore::Batch batch(*this->store);
    for (std::uint64_t i = 0; i < 4; ++i) {
      ASSERT_TRUE(this->store->put(make_bundle("sn0", 4 * step + i)));
    }
    for (std::uint64_t i = 0; step > 0 && i < 4; ++i) {
      ASSERT_EQ(this->store->release({"sn0", 4 * (step - 1) + i}), !abandoned(step - 1));
    }
    if (abandoned(step)) continue;
    batch.commit();
    if (abandoned(step + 1) || step == 49) {
      for (std::uint64_t i = 0; i < 4; ++i) held.push_back(make_bundle("sn0", 4 * step + i));
    }
  }
  ASSERT_EQ(held.size(), 4u * 8);  // steps 2, 9, 16, 23, 30, 37, 44 and 49
  this->expect_state_durable(held, {{"sn0", 0}, {"sn0", 4 * 48}}, {{"sn0", 4 * 45}, {"sn0", 4 * 45 + 3}});
}

// Random operations, batches, rollbacks and reopens against a plain model.
TYPED_TEST_P(BundleStoreContract, MatchesAModelUnderRandomOperations) {
  struct Model {
    std::map<core::BundleId, core::Bundle> held;
    std::set<core::BundleId> seen;
  };
  Model model;
  std::optional<Model> at_batch_start;
  std::optional<core::BundleStore::Batch> batch;
  std::mt19937_64 rng(20240611);
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<std::uint64_t>(n)); };
  const std::vector<std::string> origins = {"gn", "sn0", "sn1"};
  constexpr int kSeqs = 300;  // 900 ids: most puts are new, some are duplicates
  auto random_id = [&]() -> core::BundleId {
    return {origins[static_cast<std::size_t>(pick(3))], static_cast<std::uint64_t>(pick(kSeqs))};
  };
  double now = 0.0;
  for (int op = 0; op < 2500; ++op) {
    const int r = pick(100);
    if (r < 45) {
      const auto id = random_id();
      const double lifetime = pick(4) == 0 ? std::numeric_limits<double>::infinity() : 1.0 + pick(30);
      const auto b = make_bundle(id.origin, id.seq, now, lifetime);
      const bool expected = !model.seen.contains(id);
      if (expected) {
        model.held.emplace(id, b);
        model.seen.insert(id);
      }
      ASSERT_EQ(this->store->put(b), expected) << "op " << op;
    } else if (r < 70) {
      const auto id = random_id();
      ASSERT_EQ(this->store->release(id), model.held.erase(id) == 1) << "op " << op;
    } else if (r < 80) {
      now += 0.5 * pick(8);
      std::vector<core::Bundle> expected;
      for (auto it = model.held.begin(); it != model.held.end();) {
        if (it->second.expired_at(now)) {
          expected.push_back(it->second);
          it = model.held.erase(it);
        } else {
          ++it;
        }
      }
      ASSERT_TRUE(same_bundles(this->store->expire(now), expected)) << "op " << op;
    } else if (r < 88) {
      if (!batch) {
        batch.emplace(*this->store);
        at_batch_start = model;
      }
    } else if (r < 94) {
      if (batch) {
        batch->commit();
        batch.reset();
      }
    } else if (r < 98) {
      if (batch) {
        batch.reset();
        model = *at_batch_start;
      }
    } else if (!batch) {
      this->reopen();
    }
    std::vector<core::Bundle> expected_held;
    for (const auto& [id, b] : model.held) expected_held.push_back(b);
    ASSERT_TRUE(same_bundles(this->store->held(), expected_held)) << "op " << op;
    ASSERT_EQ(this->store->in_batch(), batch.has_value());
  }
  if (batch) {
    batch->commit();
    batch.reset();
  }
  this->reopen();
  for (const auto& origin : origins) {
    for (std::uint64_t seq = 0; seq < kSeqs; ++seq) {
      const core::BundleId id{origin, seq};
      EXPECT_EQ(this->store->seen(id), model.seen.contains(id)) << core::to_string(id);
      EXPECT_EQ(this->store->contains(id), model.held.contains(id)) << core::to_string(id);
    }
  }
}

TYPED_TEST_P(BundleStoreContract, AgentStateCommitsWithTheBatch) {
  EXPECT_FALSE(this->store->agent_state().has_value());
  {
    core::BundleStore::Batch batch(*this->store);
    this->store->save_agent_state("{\"step\":1}");
    batch.commit();
  }
  {
    core::BundleStore::Batch batch(*this->store);
    this->store->save_agent_state("{\"step\":2}");
  }  // not committed: the step never happened
  EXPECT_EQ(this->store->agent_state(), std::optional<std::string>("{\"step\":1}"));
  this->reopen();
  EXPECT_EQ(this->store->agent_state(), std::optional<std::string>("{\"step\":1}"));
}

REGISTER_TYPED_TEST_SUITE_P(BundleStoreContract, AgentStateCommitsWithTheBatch, StartsEmpty, PutTakesCustody,
                            PutRefusesAHeldId, ReleaseKeepsTheIdSeen, RefusesADuplicateAfterRelease,
                            ReleaseOfAnUnknownIdIsANoOp, HeldIsOrderedByOriginThenSeq,
                            KeepsEveryFieldBitForBit, ExpireDropsOnlyBundlesPastTheirLifetime,
                            PeakCountsTheLargestHeldSize, CommittedBatchKeepsAllItsChanges,
                            BatchDestroyedUncommittedUndoesEverything, OneBatchAtATime,
                            ManySmallBatchesInARow, MatchesAModelUnderRandomOperations);

}  // namespace covernet::test
