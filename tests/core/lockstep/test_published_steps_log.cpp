#include "core/lockstep/published_steps_log.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "store_test_support.hpp"

namespace covernet::test {
namespace {

using core::LoggedStep;
using core::PublishedStepsLog;
using Steps = std::vector<LoggedStep>;

// Bytes as CDR has them: NULs and every other value.
std::string binary(std::uint8_t seed, std::size_t n) {
  std::string s(n, '\0');
  for (std::size_t i = 0; i < n; ++i) s[i] = static_cast<char>((seed * 31u + i * 7u) % 256u);
  return s;
}

TEST(PublishedStepsLog, NewFileHasNothing) {
  TempDir dir;
  const PublishedStepsLog log(dir.path() / "a.db");
  EXPECT_TRUE(log.load().empty());
}

TEST(PublishedStepsLog, KeepsTheLastTwoStepsBitForBitAcrossReopening) {
  TempDir dir;
  const LoggedStep s7{7, {binary(1, 40), binary(2, 3)}, binary(3, 64)};
  const LoggedStep s9{9, {binary(4, 300)}, std::string("\0\0report", 8)};
  const LoggedStep s12{12, {}, "r12"};
  {
    PublishedStepsLog log(dir.path() / "a.db");
    log.save(s7);
    ASSERT_EQ(log.load(), Steps{s7});
    log.save(s9);
    ASSERT_EQ(log.load(), (Steps{s7, s9}));
    log.save(s12);
    EXPECT_EQ(log.load(), (Steps{s9, s12}));
  }
  const PublishedStepsLog reopened(dir.path() / "a.db");
  EXPECT_EQ(reopened.load(), (Steps{s9, s12}));
}

// A step logged but never committed runs again after a restart: its new
// version replaces the logged one; an older step is a caller's error.
TEST(PublishedStepsLog, TheNewestStepAgainReplacesItAndAnOlderOneIsRefused) {
  TempDir dir;
  const LoggedStep s4{4, {binary(1, 10)}, "r4"};
  const LoggedStep s5{5, {binary(2, 10), binary(3, 4)}, "r5"};
  const LoggedStep s5_again{5, {binary(4, 7)}, "r5 again"};
  PublishedStepsLog log(dir.path() / "a.db");
  log.save(s4);
  log.save(s5);
  log.save(s5_again);
  EXPECT_EQ(log.load(), (Steps{s4, s5_again}));
  EXPECT_THROW(log.save(s4), std::logic_error);
  EXPECT_EQ(log.load(), (Steps{s4, s5_again}));
}

TEST(PublishedStepsLog, KeepsEnvelopeOrderPastTenEnvelopes) {
  TempDir dir;
  LoggedStep big{3, {}, "r"};
  for (std::uint8_t i = 0; i < 25; ++i) big.envelopes.push_back(binary(i, 5 + i));
  PublishedStepsLog log(dir.path() / "a.db");
  log.save(big);
  EXPECT_EQ(log.load(), Steps{big});
}

TEST(PublishedStepsLog, SurvivesSigkillAfterSave) {
  TempDir dir;
  const LoggedStep logged{11, {binary(5, 100), binary(6, 0)}, binary(7, 20)};
  // Left open (leaked) so the child dies holding it, as a killed process does.
  run_child_then_sigkill([&] { (new PublishedStepsLog(dir.path() / "a.db"))->save(logged); });
  EXPECT_EQ(PublishedStepsLog(dir.path() / "a.db").load(), Steps{logged});
}

TEST(PublishedStepsLog, RefusesAnotherKindOfFile) {
  TempDir dir;
  { std::ofstream(dir.path() / "x.db") << "not a database at all, just text"; }
  EXPECT_THROW(PublishedStepsLog(dir.path() / "x.db"), std::runtime_error);
}

}  // namespace
}  // namespace covernet::test
