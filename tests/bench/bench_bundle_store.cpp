// Custody operations per second, in-memory against SQLite store, with every
// operation its own durable transaction (ops/txn = 1) or grouped in a Batch of
// 10 or 100 operations, as an agent step does. One item = one put plus one
// release (a bundle taken in and, 32 bundles later, acknowledged onward).
// SQLite files go to $TMPDIR (default /tmp): its filesystem is what is measured.
#include <benchmark/benchmark.h>
#include <stdlib.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/dtn/memory_bundle_store.hpp"
#include "core/dtn/sqlite_bundle_store.hpp"

namespace {
using covernet::core::Bundle;
using covernet::core::BundleStore;
using covernet::core::MemoryBundleStore;
using covernet::core::SqliteBundleStore;

class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "covernet-bench-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp " + pattern);
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  std::filesystem::path file(const char* name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

Bundle bundle(std::uint64_t seq) {
  Bundle b;
  b.id = {"sn0", seq};
  b.destination = "ground";
  b.created = 0.5 * static_cast<double>(seq);
  b.report = {{100.0, 200.0, 0.0}, b.created};
  return b;
}

void put_release(benchmark::State& state, BundleStore& store) {
  const std::int64_t ops_per_txn = state.range(0);
  constexpr std::uint64_t kWindow = 32;  // bundles held at any time
  std::uint64_t seq = 0;
  for (; seq < kWindow; ++seq) store.put(bundle(seq));
  std::optional<BundleStore::Batch> batch;
  std::int64_t ops = 0;
  for (auto _ : state) {
    if (ops_per_txn > 1 && !batch) batch.emplace(store);
    store.put(bundle(seq));
    store.release({"sn0", seq - kWindow});
    ++seq;
    ops += 2;
    if (batch && ops >= ops_per_txn) {
      batch->commit();
      batch.reset();
      ops = 0;
    }
  }
  if (batch) batch->commit();
  state.SetItemsProcessed(state.iterations());
  state.counters["ops/txn"] = static_cast<double>(ops_per_txn);
}

void BM_MemoryStorePutRelease(benchmark::State& state) {
  MemoryBundleStore store;
  put_release(state, store);
}

void BM_SqliteStorePutRelease(benchmark::State& state) {
  const ScratchDir dir;
  SqliteBundleStore store(dir.file("hop.db"));
  put_release(state, store);
}

// Restart cost: reopening a store that holds 100 bundles and has seen n ids.
void BM_SqliteStoreReopen(benchmark::State& state) {
  const ScratchDir dir;
  const auto path = dir.file("hop.db");
  const auto seen = static_cast<std::uint64_t>(state.range(0));
  {
    SqliteBundleStore store(path);
    BundleStore::Batch batch(store);
    for (std::uint64_t s = 0; s < seen; ++s) store.put(bundle(s));
    for (std::uint64_t s = 0; s + 100 < seen; ++s) store.release({"sn0", s});
    batch.commit();
  }
  for (auto _ : state) {
    SqliteBundleStore store(path);
    benchmark::DoNotOptimize(store.size());
  }
}
}  // namespace

BENCHMARK(BM_MemoryStorePutRelease)->Arg(1)->Arg(10)->Arg(100)->UseRealTime();
BENCHMARK(BM_SqliteStorePutRelease)->Arg(1)->Arg(10)->Arg(100)->UseRealTime();
BENCHMARK(BM_SqliteStoreReopen)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();
