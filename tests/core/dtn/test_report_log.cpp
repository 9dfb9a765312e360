#include "core/dtn/report_log.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <bit>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/dtn/sqlite_bundle_store.hpp"
#include "store_test_support.hpp"

namespace covernet::test {
namespace {

using core::BundleId;
using core::LoggedReport;
using core::ReportLog;
using core::SensingReport;
using ::testing::HasSubstr;

LoggedReport record(const std::string& origin, std::uint64_t seq, double arrived) {
  const double s = static_cast<double>(seq);
  return {{origin, seq}, {{10.0 + s, 20.0 - s, 0.0}, arrived - 0.5}, arrived};
}

bool append(ReportLog& log, const LoggedReport& r) { return log.append(r.id, r.report, r.arrived); }

::testing::AssertionResult same_records(const std::vector<LoggedReport>& actual,
                                        const std::vector<LoggedReport>& expected) {
  if (actual.size() != expected.size()) {
    return ::testing::AssertionFailure() << actual.size() << " records, expected " << expected.size();
  }
  for (std::size_t i = 0; i < actual.size(); ++i) {
    const auto& a = actual[i];
    const auto& e = expected[i];
    if (a.id != e.id || !same_bits(a.report, e.report) || !same_bits(a.arrived, e.arrived)) {
      return ::testing::AssertionFailure()
             << "record " << i << " is " << core::to_string(a.id) << ", expected " << core::to_string(e.id)
             << " (or a field differs)";
    }
  }
  return ::testing::AssertionSuccess();
}

std::string open_error(const std::filesystem::path& path) {
  try {
    const ReportLog log(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

class ReportLogTest : public ::testing::Test {
 protected:
  void reopen() {
    log.reset();
    log = std::make_unique<ReportLog>(path);
  }
  TempDir dir;
  std::filesystem::path path = dir.file("reports.db");
  std::unique_ptr<ReportLog> log = std::make_unique<ReportLog>(path);
};

TEST_F(ReportLogTest, StartsEmpty) {
  EXPECT_EQ(log->size(), 0u);
  EXPECT_TRUE(log->records().empty());
  EXPECT_FALSE(log->contains({"sn0", 0}));
  EXPECT_EQ(log->path(), path);
}

TEST_F(ReportLogTest, KeepsArrivalOrderNotIdOrder) {
  const std::vector<LoggedReport> in = {record("sn2", 5, 3.0), record("sn0", 9, 3.0), record("sn1", 1, 3.5),
                                        record("sn0", 2, 4.0)};
  for (const auto& r : in) ASSERT_TRUE(append(*log, r));
  EXPECT_EQ(log->size(), 4u);
  EXPECT_TRUE(same_records(log->records(), in));
  reopen();
  EXPECT_EQ(log->size(), 4u);
  EXPECT_TRUE(same_records(log->records(), in));
}

TEST_F(ReportLogTest, CountsEachIdOnce) {
  const auto first = record("sn0", 1, 2.0);
  ASSERT_TRUE(append(*log, first));
  EXPECT_FALSE(append(*log, record("sn0", 1, 9.0)));  // a late duplicate
  reopen();
  EXPECT_FALSE(append(*log, first));
  EXPECT_TRUE(log->contains(first.id));
  EXPECT_EQ(log->size(), 1u);
  EXPECT_TRUE(same_records(log->records(), {first}));
}

TEST_F(ReportLogTest, KeepsEveryFieldBitForBit) {
  LoggedReport odd{{std::string("a\0b", 3), std::numeric_limits<std::uint64_t>::max()},
                   {{-0.0, std::numeric_limits<double>::denorm_min(), std::nextafter(5.0, 6.0)},
                    std::bit_cast<double>(std::uint64_t{0xfff0'0000'0000'0001})},  // a NaN
                   std::numeric_limits<double>::infinity()};
  ASSERT_TRUE(append(*log, odd));
  reopen();
  EXPECT_TRUE(same_records(log->records(), {odd}));
  EXPECT_TRUE(log->contains(odd.id));
}

TEST_F(ReportLogTest, CommittedBatchKeepsItsAppends) {
  {
    ReportLog::Batch batch(*log);
    ASSERT_TRUE(append(*log, record("sn0", 1, 1.0)));
    ASSERT_TRUE(append(*log, record("sn0", 2, 1.0)));
    EXPECT_FALSE(append(*log, record("sn0", 1, 1.0)));
    EXPECT_TRUE(log->contains({"sn0", 2}));  // visible inside the batch
    batch.commit();
    EXPECT_THROW(batch.commit(), std::logic_error);
  }
  reopen();
  EXPECT_TRUE(same_records(log->records(), {record("sn0", 1, 1.0), record("sn0", 2, 1.0)}));
}

TEST_F(ReportLogTest, BatchDestroyedUncommittedUndoesItsAppends) {
  ASSERT_TRUE(append(*log, record("sn0", 1, 1.0)));
  {
    ReportLog::Batch batch(*log);
    ASSERT_TRUE(append(*log, record("sn0", 2, 2.0)));
    EXPECT_EQ(log->size(), 2u);
    EXPECT_THROW(ReportLog::Batch second(*log), std::logic_error);
  }
  EXPECT_EQ(log->size(), 1u);
  EXPECT_FALSE(log->contains({"sn0", 2}));
  EXPECT_TRUE(append(*log, record("sn0", 2, 3.0)));  // the id is new again
  reopen();
  EXPECT_TRUE(same_records(log->records(), {record("sn0", 1, 1.0), record("sn0", 2, 3.0)}));
}

TEST_F(ReportLogTest, SigkillKeepsCommittedAppendsOnly) {
  log.reset();  // the child owns the file
  run_child_then_sigkill([&] {
    ReportLog child(path);
    for (std::uint64_t s = 0; s < 10; ++s) child.append({"sn0", s}, {{1, 2, 0}, 0.5}, 1.0);
    {
      ReportLog::Batch batch(child);
      for (std::uint64_t s = 10; s < 20; ++s) child.append({"sn0", s}, {{1, 2, 0}, 0.5}, 2.0);
      batch.commit();
    }
    ReportLog::Batch open_batch(child);
    for (std::uint64_t s = 20; s < 30; ++s) child.append({"sn0", s}, {{1, 2, 0}, 0.5}, 3.0);
    ::raise(SIGKILL);
  });
  reopen();
  EXPECT_EQ(log->size(), 20u);
  const auto records = log->records();
  ASSERT_EQ(records.size(), 20u);
  for (std::uint64_t s = 0; s < 20; ++s) {
    EXPECT_EQ(records[s].id, (BundleId{"sn0", s}));
    EXPECT_EQ(records[s].arrived, s < 10 ? 1.0 : 2.0);
  }
  EXPECT_FALSE(log->contains({"sn0", 20}));
}

TEST(ReportLog, GarbageFileIsRejected) {
  const TempDir dir;
  const auto path = dir.file("reports.db");
  std::ofstream(path, std::ios::binary) << std::string(4096, 'x');
  const std::string error = open_error(path);
  EXPECT_THAT(error, HasSubstr(path.string()));
  EXPECT_THAT(error, HasSubstr("file is not a database"));
}

TEST(ReportLog, BundleStoreIsNotAReportLog) {
  const TempDir dir;
  const auto path = dir.file("hop.db");
  { const core::SqliteBundleStore store(path); }
  EXPECT_THAT(open_error(path), HasSubstr("not a covernet report log"));
}

}  // namespace
}  // namespace covernet::test
