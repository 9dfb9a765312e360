#include "core/dtn/sqlite_bundle_store.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include "bundle_store_contract.hpp"
#include "core/dtn/memory_bundle_store.hpp"
#include "core/dtn/report_log.hpp"
#include "store_test_support.hpp"

namespace covernet::test {
namespace {

struct SqliteStoreFactory {
  static constexpr bool kPersistent = true;
  TempDir dir;
  std::unique_ptr<core::BundleStore> open() {
    return std::make_unique<core::SqliteBundleStore>(dir.file("hop.db"));
  }
};

}  // namespace

INSTANTIATE_TYPED_TEST_SUITE_P(Sqlite, BundleStoreContract, SqliteStoreFactory);

namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

// What opening `path` as a bundle store throws, or "" if it opens.
std::string open_error(const fs::path& path) {
  try {
    const core::SqliteBundleStore store(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// Plain SQLite on the file, outside covernet's wrapper.
class RawDb {
 public:
  explicit RawDb(const fs::path& path) {
    if (sqlite3_open(path.c_str(), &db_) != SQLITE_OK) throw std::runtime_error("raw open");
  }
  ~RawDb() { sqlite3_close(db_); }
  void exec(const std::string& sql) {
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr) != SQLITE_OK) {
      throw std::runtime_error(sqlite3_errmsg(db_));
    }
  }
  std::string text(const std::string& sql) {
    sqlite3_stmt* stmt = nullptr;
    sqlite3_prepare_v2(db_, sql.c_str(), -1, &stmt, nullptr);
    std::string out;
    if (sqlite3_step(stmt) == SQLITE_ROW) {
      out = reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0));
    }
    sqlite3_finalize(stmt);
    return out;
  }

 private:
  sqlite3* db_ = nullptr;
};

std::string file_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

TEST(SqliteBundleStore, UsesWalAndMarksTheFileAsABundleStore) {
  const TempDir dir;
  const auto path = dir.file("hop.db");
  {
    core::SqliteBundleStore store(path);
    ASSERT_TRUE(store.put(make_bundle("sn0", 1)));
    EXPECT_EQ(store.path(), path);
    EXPECT_TRUE(fs::exists(path.string() + "-wal"));   // the commit is in the log
    EXPECT_FALSE(fs::exists(path.string() + "-shm"));  // exclusive mode: no shared memory
  }
  EXPECT_FALSE(fs::exists(path.string() + "-wal"));  // checkpointed on close
  RawDb raw(path);
  EXPECT_EQ(raw.text("PRAGMA journal_mode"), "wal");
  EXPECT_EQ(raw.text("PRAGMA application_id"), std::to_string(0x434e4253));
  EXPECT_EQ(raw.text("PRAGMA user_version"), std::to_string(core::SqliteBundleStore::kSchemaVersion));
  EXPECT_EQ(raw.text("SELECT count(*) FROM held"), "1");
}

TEST(SqliteBundleStore, AnEmptyFileBecomesANewStore) {
  const TempDir dir;
  const auto path = dir.file("hop.db");
  write_bytes(path, "");
  {
    core::SqliteBundleStore store(path);
    EXPECT_EQ(store.size(), 0u);
    ASSERT_TRUE(store.put(make_bundle("sn0", 1)));
  }
  const core::SqliteBundleStore store(path);
  EXPECT_TRUE(store.contains({"sn0", 1}));
}

TEST(SqliteBundleStore, OneOwnerAtATime) {
  const TempDir dir;
  const auto path = dir.file("hop.db");
  {
    core::SqliteBundleStore owner(path);
    const std::string error = open_error(path);
    EXPECT_THAT(error, HasSubstr(path.string()));
    EXPECT_THAT(error, HasSubstr("database is locked"));
    ASSERT_TRUE(owner.put(make_bundle("sn0", 1)));  // the owner is unaffected
  }
  EXPECT_EQ(open_error(path), "");
}

TEST(SqliteBundleStore, GarbageFileIsRejectedAndLeftAlone) {
  const TempDir dir;
  const auto path = dir.file("hop.db");
  std::mt19937 rng(7);
  std::string garbage(8192, '\0');
  for (char& c : garbage) c = static_cast<char>(rng());
  write_bytes(path, garbage);
  const std::string error = open_error(path);
  EXPECT_THAT(error, HasSubstr(path.string()));
  EXPECT_THAT(error, HasSubstr("file is not a database"));
  EXPECT_EQ(file_bytes(path), garbage);
}

TEST(SqliteBundleStore, CorruptTablesAreRejected) {
  const TempDir dir;
  const auto path = dir.file("hop.db");
  {
    core::SqliteBundleStore store(path);
    for (std::uint64_t s = 0; s < 300; ++s) ASSERT_TRUE(store.put(make_bundle("sn0", s)));
  }
  std::string bytes = file_bytes(path);
  ASSERT_GT(bytes.size(), 3 * 4096u);
  // Keep page 1 (header and schema), overwrite every table page.
  for (std::size_t i = 4096; i < bytes.size(); ++i) bytes[i] = static_cast<char>(0xa5);
  write_bytes(path, bytes);
  const std::string error = open_error(path);
  EXPECT_THAT(error, HasSubstr(path.string()));
  EXPECT_THAT(error, HasSubstr("fails SQLite's integrity check"));
}

TEST(SqliteBundleStore, ForeignDatabaseIsRejectedAndLeftAlone) {
  const TempDir dir;
  const auto path = dir.file("other.db");
  RawDb(path).exec("CREATE TABLE customers (name TEXT); INSERT INTO customers VALUES ('x');");
  const std::string error = open_error(path);
  EXPECT_THAT(error, HasSubstr(path.string()));
  EXPECT_THAT(error, HasSubstr("not a covernet bundle store"));
  RawDb raw(path);
  EXPECT_EQ(raw.text("PRAGMA journal_mode"), "delete");  // not switched to WAL
  EXPECT_EQ(raw.text("SELECT name FROM customers"), "x");
}

TEST(SqliteBundleStore, ReportLogIsNotABundleStore) {
  const TempDir dir;
  const auto path = dir.file("reports.db");
  { const core::ReportLog log(path); }
  EXPECT_THAT(open_error(path), HasSubstr("not a covernet bundle store (SQLite application_id 0x434e524c, "
                                          "expected 0x434e4253)"));
}

TEST(SqliteBundleStore, OtherSchemaVersionIsRejected) {
  const TempDir dir;
  const auto path = dir.file("hop.db");
  { const core::SqliteBundleStore store(path); }
  RawDb(path).exec("PRAGMA user_version = 7");
  EXPECT_THAT(open_error(path), HasSubstr("bundle store has schema version 7; this build reads version " +
                                          std::to_string(core::SqliteBundleStore::kSchemaVersion)));
}

TEST(SqliteBundleStore, MissingDirectoryIsRejected) {
  const TempDir dir;
  const auto path = dir.file("no/such/dir/hop.db");
  const std::string error = open_error(path);
  EXPECT_THAT(error, HasSubstr(path.string()));
  EXPECT_THAT(error, HasSubstr("unable to open database file"));
}

// While alive, no file of this process may grow past `bytes` (writes beyond
// fail with EFBIG instead of raising SIGXFSZ): a disk that is suddenly full.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(std::uintmax_t bytes) {
    ::getrlimit(RLIMIT_FSIZE, &saved_);
    const rlimit limit{static_cast<rlim_t>(bytes), saved_.rlim_max};
    old_handler_ = ::signal(SIGXFSZ, SIG_IGN);
    ::setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &saved_);
    ::signal(SIGXFSZ, old_handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit saved_{};
  void (*old_handler_)(int) = nullptr;
};

TEST(SqliteBundleStore, FailedWritesLeaveTheStoreConsistent) {
  const TempDir dir;
  const auto path = dir.file("hop.db");
  auto big = [](std::uint64_t s) {
    auto b = make_bundle("big", s);
    b.destination = std::string(100'000, 'x');
    return b;
  };
  const auto small = make_bundle("sn0", 1);
  auto store = std::make_unique<core::SqliteBundleStore>(path);
  ASSERT_TRUE(store->put(small));
  {
    const FileSizeLimit full(fs::file_size(path.string() + "-wal") + 8192);
    // Outside a batch the failing call throws and changes nothing.
    EXPECT_THROW(store->put(big(0)), std::runtime_error);
    EXPECT_FALSE(store->seen(big(0).id));
    EXPECT_EQ(store->stats().accepted, 1u);
    // A failed commit throws and leaves the batch open; destroying it rolls back.
    {
      core::BundleStore::Batch batch(*store);
      EXPECT_TRUE(store->release(small.id));
      EXPECT_TRUE(store->put(big(1)));  // still only in the page cache
      EXPECT_THROW(batch.commit(), std::runtime_error);
      EXPECT_FALSE(batch.committed());
    }
    EXPECT_TRUE(store->contains(small.id));
    EXPECT_FALSE(store->seen(big(1).id));
    // An operation that fails inside a batch (the page cache spilling into
    // the WAL) poisons the batch: it can only be rolled back.
    {
      core::BundleStore::Batch batch(*store);
      bool failed = false;
      for (std::uint64_t s = 2; s < 300 && !failed; ++s) {
        try {
          store->put(big(s));
        } catch (const std::runtime_error&) {
          failed = true;
        }
      }
      ASSERT_TRUE(failed);
      EXPECT_THROW(store->put(make_bundle("sn0", 2)), std::logic_error);
      EXPECT_THROW(batch.commit(), std::logic_error);
    }
    EXPECT_TRUE(same_bundles(store->held(), {small}));
  }
  // With room again the same store works, and no trace of the failures is on disk.
  EXPECT_TRUE(store->put(big(0)));
  store.reset();
  store = std::make_unique<core::SqliteBundleStore>(path);
  EXPECT_TRUE(same_bundles(store->held(), {big(0), small}));
  EXPECT_FALSE(store->seen(big(1).id));
  EXPECT_FALSE(store->seen(big(2).id));
}

// Done the same way by the crashing child (on disk) and the parent (in memory).
void committed_work(core::BundleStore& store) {
  for (std::uint64_t s = 0; s < 30; ++s) {  // one durable transaction each
    store.put(make_bundle("sn0", s, 0.0, s < 5 ? 1.0 : std::numeric_limits<double>::infinity()));
  }
  for (std::uint64_t s = 5; s < 15; ++s) store.release({"sn0", s});
  store.expire(2.0);  // sn0 #0..#4
  {
    core::BundleStore::Batch batch(store);
    for (std::uint64_t s = 30; s < 50; ++s) store.put(make_bundle("sn0", s));
    for (std::uint64_t s = 15; s < 20; ++s) store.release({"sn0", s});
    batch.commit();
  }
  store.put(make_bundle("sn1", 0));
}

TEST(SqliteBundleStore, SigkillLosesNothingCommittedAndNoPartOfAnOpenBatch) {
  const TempDir dir;
  const auto path = dir.file("hop.db");
  constexpr std::uint64_t kUncommitted = 4000;
  run_child_then_sigkill([&] {
    core::SqliteBundleStore store(path);
    committed_work(store);
    core::BundleStore::Batch open_batch(store);
    // Large enough (~4 MB) to spill pages into the WAL before any commit.
    for (std::uint64_t s = 0; s < kUncommitted; ++s) {
      auto b = make_bundle("gn", s);
      b.destination = std::string(1000, 'd');
      store.put(b);
    }
    for (std::uint64_t s = 20; s < 50; ++s) store.release({"sn0", s});
    store.put(make_bundle("sn1", 1));
    ::raise(SIGKILL);  // the batch is still open
  });
  ASSERT_TRUE(fs::exists(path.string() + "-wal"));  // recovery has work to do
  EXPECT_GT(fs::file_size(path.string() + "-wal"), 1'000'000u);

  core::MemoryBundleStore expected;
  committed_work(expected);
  const core::SqliteBundleStore store(path);
  EXPECT_TRUE(same_bundles(store.held(), expected.held()));
  for (std::uint64_t s = 0; s < 50; ++s) EXPECT_TRUE(store.seen({"sn0", s})) << s;
  EXPECT_TRUE(store.seen({"sn1", 0}));
  EXPECT_FALSE(store.seen({"sn1", 1}));
  for (std::uint64_t s = 0; s < kUncommitted; ++s) ASSERT_FALSE(store.seen({"gn", s})) << s;
}

// With commits held (the lockstep host logs the step in between), a batch's
// commit() is durable only at release_held(): a kill before it loses the
// whole batch, as a kill before commit() does; after it, nothing.
TEST(SqliteBundleStore, HeldCommitIsDurableOnlyOnceReleased) {
  const TempDir dir;
  const auto path = dir.file("hop.db");
  run_child_then_sigkill([&] {
    core::SqliteBundleStore store(path);
    store.hold_commits();
    {
      core::BundleStore::Batch batch(store);
      store.put(make_bundle("sn0", 1));
      batch.commit();
    }
    store.release_held();
    {
      core::BundleStore::Batch batch(store);
      store.put(make_bundle("sn0", 2));
      batch.commit();
    }
    if (!store.holding() || !store.in_batch()) ::_exit(3);
    ::raise(SIGKILL);  // held, not released
  });
  const core::SqliteBundleStore store(path);
  EXPECT_TRUE(store.seen({"sn0", 1}));
  EXPECT_FALSE(store.seen({"sn0", 2}));
}

TEST(SqliteBundleStore, NoBatchOpensWhileOneIsHeld) {
  const TempDir dir;
  core::SqliteBundleStore store(dir.file("hop.db"));
  store.hold_commits();
  {
    core::BundleStore::Batch batch(store);
    store.put(make_bundle("sn0", 1));
    batch.commit();
  }
  EXPECT_THROW(core::BundleStore::Batch again(store), std::logic_error);
  store.release_held();
  EXPECT_FALSE(store.holding());
  EXPECT_FALSE(store.in_batch());
  store.release_held();  // nothing held: a no-op
  EXPECT_TRUE(store.contains({"sn0", 1}));
  core::BundleStore::Batch next(store);
  next.commit();
}

// Batch k takes bundles sn0 #5k..#5k+4 and releases batch k-1's, so after
// batch k the store holds exactly batch k's bundles and has seen 5k+5 ids.
// The child runs batches as fast as it can and reports each commit through a
// pipe; the parent kills it at an arbitrary point; three rounds, each child
// carrying on from what the previous one left.
TEST(SqliteBundleStore, SigkillAtAnArbitraryMomentKeepsWholeBatches) {
  const TempDir dir;
  const auto path = dir.file("hop.db");
  for (int round = 0; round < 3; ++round) {
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const pid_t pid = ::fork();
    ASSERT_NE(pid, -1);
    if (pid == 0) {
      ::close(fds[0]);
      try {
        core::SqliteBundleStore store(path);
        std::uint64_t k = store.size() == 0 ? 0 : store.held().front().id.seq / 5 + 1;
        for (const std::uint64_t end = k + 1'000'000; k < end; ++k) {
          core::BundleStore::Batch batch(store);
          for (std::uint64_t i = 0; i < 5; ++i) store.put(make_bundle("sn0", 5 * k + i));
          for (std::uint64_t i = 0; k > 0 && i < 5; ++i) store.release({"sn0", 5 * (k - 1) + i});
          batch.commit();
          if (::write(fds[1], &k, sizeof k) != sizeof k) ::_exit(2);
        }
      } catch (...) {
        ::_exit(3);
      }
      ::_exit(4);
    }
    ::close(fds[1]);
    std::uint64_t k = 0;
    int reports = 0;
    while (reports < 20 + 25 * round && ::read(fds[0], &k, sizeof k) == sizeof k) ++reports;
    ::kill(pid, SIGKILL);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "round " << round;
    while (::read(fds[0], &k, sizeof k) == sizeof k) ++reports;  // sent before it died
    ::close(fds[0]);
    ASSERT_GT(reports, 0);

    // k is the last commit the child reported; it may have committed one more.
    const core::SqliteBundleStore store(path);
    const auto held = store.held();
    ASSERT_EQ(held.size(), 5u) << "round " << round;
    const std::uint64_t m = held.front().id.seq / 5;
    EXPECT_TRUE(m == k || m == k + 1) << "store at batch " << m << ", last reported " << k;
    for (std::uint64_t i = 0; i < 5; ++i) {
      EXPECT_TRUE(same_bits(held[i], make_bundle("sn0", 5 * m + i)));
    }
    for (std::uint64_t s = 0; s < 5 * m + 5; ++s) ASSERT_TRUE(store.seen({"sn0", s})) << s;
    for (std::uint64_t s = 5 * m + 5; s < 5 * m + 20; ++s) {
      ASSERT_FALSE(store.seen({"sn0", s})) << s;
    }
  }
}

}  // namespace
}  // namespace covernet::test
