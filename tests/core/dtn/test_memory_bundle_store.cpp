#include "core/dtn/memory_bundle_store.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "bundle_store_contract.hpp"

namespace covernet::test {
namespace {

struct MemoryStoreFactory {
  static constexpr bool kPersistent = false;
  std::unique_ptr<core::BundleStore> open() { return std::make_unique<core::MemoryBundleStore>(); }
};

}  // namespace

INSTANTIATE_TYPED_TEST_SUITE_P(Memory, BundleStoreContract, MemoryStoreFactory);

namespace {

TEST(MemoryBundleStore, StartsFromASavedState) {
  const auto a = make_bundle("sn0", 1);
  const auto b = make_bundle("sn0", 2);
  const core::MemoryBundleStore store({b, a, a}, {{"sn1", 7}});
  EXPECT_TRUE(same_bundles(store.held(), {a, b}));
  EXPECT_TRUE(store.seen(a.id));  // held ids count as seen without being listed
  EXPECT_TRUE(store.seen({"sn1", 7}));
  EXPECT_FALSE(store.contains({"sn1", 7}));
  EXPECT_EQ(store.stats().peak_held, 2u);
  EXPECT_EQ(store.stats().accepted, 0u);
}

}  // namespace
}  // namespace covernet::test
