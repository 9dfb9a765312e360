// A restarting hop must tell its own store from a wiped, rolled back,
// truncated or replaced one (the store's seal, sqlite_database.hpp), and say
// which store lost what instead of resuming from it as if it were fresh.
#include "core/dtn/store_seal.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/dtn/report_log.hpp"
#include "core/dtn/sqlite_bundle_store.hpp"
#include "store_test_support.hpp"

namespace covernet::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

void append_reports(const fs::path& path, std::uint64_t first, std::uint64_t count) {
  core::ReportLog log(path);
  for (std::uint64_t s = first; s < first + count; ++s) {
    const double d = static_cast<double>(s);
    ASSERT_TRUE(log.append({"sn0", s}, {{1.0 * d, 2.0, 0.0}, 0.5 * d}, 1.0 * d));
  }
}

// The DamagedStoreError that opening `path` as a report log throws, or "".
std::string damage(const fs::path& path) {
  try {
    const core::ReportLog log(path);
  } catch (const core::DamagedStoreError& e) {
    return e.what();
  }
  return "";
}

TEST(StoreSeal, AReopenedStoreMatchesItsSeal) {
  const TempDir dir;
  const auto path = dir.file("reports.db");
  append_reports(path, 0, 3);
  ASSERT_TRUE(fs::exists(core::StoreSeal::path_for(path)));
  EXPECT_EQ(core::StoreSeal::read(core::StoreSeal::path_for(path))->commits, 3u);
  append_reports(path, 3, 2);
  EXPECT_EQ(core::ReportLog(path).size(), 5u);
  EXPECT_EQ(core::StoreSeal::read(core::StoreSeal::path_for(path))->commits, 5u);
}

// Why #1: the ground station's report log emptied (its -wal deleted), then a
// restart: it used to start afresh and the run ended "delivered 494 / 1364".
TEST(StoreSeal, AWipedStoreIsRefusedNamingWhatItHeld) {
  const TempDir dir;
  const auto path = dir.file("ground_station-reports.db");
  append_reports(path, 0, 4);
  fs::resize_file(path, 0);
  fs::remove(path.string() + "-wal");
  const std::string error = damage(path);
  EXPECT_THAT(error, HasSubstr(path.string()));
  EXPECT_THAT(error, HasSubstr("wiped or replaced"));
  EXPECT_THAT(error, HasSubstr("4 commit(s)"));
  EXPECT_EQ(fs::file_size(path), 0u) << "a refused store must be left as found";
}

TEST(StoreSeal, ADeletedStoreIsRefused) {
  const TempDir dir;
  const auto path = dir.file("gateway.db");
  { core::SqliteBundleStore store(path); }
  append_reports(dir.file("other.db"), 0, 1);
  fs::remove(path);
  try {
    const core::SqliteBundleStore store(path);
    ADD_FAILURE() << "a deleted store was taken for a new one";
  } catch (const core::DamagedStoreError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path.string()));
    EXPECT_THAT(e.what(), HasSubstr("is empty, but its seal"));
  }
}

TEST(StoreSeal, AnOlderCopyPutBackIsRefusedWithTheLostCommitCount) {
  const TempDir dir;
  const auto path = dir.file("reports.db");
  append_reports(path, 0, 2);
  fs::copy_file(path, dir.file("backup.db"));
  append_reports(path, 2, 3);
  fs::copy_file(dir.file("backup.db"), path, fs::copy_options::overwrite_existing);
  const std::string error = damage(path);
  EXPECT_THAT(error, HasSubstr("holds 2 commit(s)"));
  EXPECT_THAT(error, HasSubstr("says 5: the last 3 commit(s) were lost"));
}

// Why #1, "half a -wal": a killed station's log cut in the middle.
TEST(StoreSeal, AHalfTruncatedWalIsRefused) {
  const TempDir dir;
  const auto path = dir.file("reports.db");
  append_reports(path, 0, 1);  // closed: the store and its seal on disk
  run_child_then_sigkill([&] {
    auto* log = new core::ReportLog(path);  // never closed: kill -9 leaves the -wal
    for (std::uint64_t s = 1; s < 40; ++s) log->append({"sn0", s}, {{1.0, 2.0, 0.0}, 0.5}, 1.0);
  });
  const fs::path wal = path.string() + "-wal";
  ASSERT_TRUE(fs::exists(wal));
  fs::resize_file(wal, fs::file_size(wal) / 2);
  EXPECT_THAT(damage(path), HasSubstr("commit(s) were lost"));
}

TEST(StoreSeal, AnotherStoreCopiedInIsRefused) {
  const TempDir dir;
  const auto path = dir.file("reports.db");
  append_reports(path, 0, 2);
  append_reports(dir.file("elsewhere.db"), 0, 2);
  fs::copy_file(dir.file("elsewhere.db"), path, fs::copy_options::overwrite_existing);
  EXPECT_THAT(damage(path), HasSubstr("replaced by another store"));
}

TEST(StoreSeal, AStoreWithoutItsSealIsRefused) {
  const TempDir dir;
  const auto path = dir.file("reports.db");
  append_reports(path, 0, 2);
  fs::remove(core::StoreSeal::path_for(path));
  EXPECT_THAT(damage(path), HasSubstr("has no seal beside it"));
}

TEST(StoreSeal, ADamagedSealIsRefused) {
  const TempDir dir;
  const auto path = dir.file("reports.db");
  append_reports(path, 0, 1);
  std::ofstream(core::StoreSeal::path_for(path)) << "garbage\n";
  EXPECT_THAT(damage(path), HasSubstr("not a covernet store seal"));
}

}  // namespace
}  // namespace covernet::test
