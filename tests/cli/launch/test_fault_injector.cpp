// FaultInjector on real child processes: kills, restarts, freezes and thaws
// them at the steps the schedule says, ends a fault early in lockstep when
// its target is needed, reports kills for good once, and refuses kills in
// real time.
#include "launch/fault_injector.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <thread>
#include <vector>

namespace covernet::cli {
namespace {

namespace fs = std::filesystem;
using std::chrono::steady_clock;

class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "covernet-fault-injector-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() { fs::remove_all(path_); }
  fs::path log(const std::string& name) const { return path_ / (name + ".log"); }

 private:
  fs::path path_;
};

// Each life of a child writes its pid as one line of its log, then sleeps.
void start_sleeper(ProcessGroup& group, const std::string& name, const TempDir& dir) {
  group.start(name, {"/bin/sh", "-c", "echo $$; exec sleep 60"}, dir.log(name).string());
}

// The pid of life `life` (0-based), once the child has written it.
pid_t pid_of_life(const TempDir& dir, const std::string& name, std::size_t life) {
  const auto deadline = steady_clock::now() + std::chrono::seconds(20);
  while (steady_clock::now() < deadline) {
    std::ifstream in(dir.log(name));
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    if (lines.size() > life) return static_cast<pid_t>(std::stol(lines[life]));
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ADD_FAILURE() << name << " never wrote the pid of life " << life;
  return -1;
}

bool exists(pid_t pid) { return ::kill(pid, 0) == 0 || errno != ESRCH; }

// The scheduler state letter of /proc/<pid>/stat ('T' when stopped).
char state_of(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t close = text.rfind(')');
  return close == std::string::npos || close + 2 >= text.size() ? '?' : text[close + 2];
}

// Waits until the process is stopped (true) or running again (false).
bool await_stopped(pid_t pid, bool stopped) {
  const auto deadline = steady_clock::now() + std::chrono::seconds(20);
  while (steady_clock::now() < deadline) {
    if ((state_of(pid) == 'T') == stopped) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

core::Fault fault(core::FaultAction action, const std::string& target, double at, double duration) {
  return core::Fault{action, target, at, duration};
}

constexpr double kForever = std::numeric_limits<double>::infinity();

}  // namespace

TEST(FaultInjector, KillsAndRestartsAtTheScheduledSteps) {
  TempDir dir;
  ProcessGroup group;
  start_sleeper(group, "gn0", dir);
  start_sleeper(group, "sn0", dir);
  const pid_t first = pid_of_life(dir, "gn0", 0);
  const pid_t bystander = pid_of_life(dir, "sn0", 0);
  // dt 0.5: the kill is due before step 2, the restart (2 s later) before step 6.
  FaultInjector faults({fault(core::FaultAction::kill, "gn0", 1.0, 2.0)}, 0.5, true, group);
  EXPECT_TRUE(faults.before_step(0, {}).empty());
  EXPECT_TRUE(faults.before_step(1, {}).empty());
  EXPECT_EQ(faults.applied(), 0u);
  EXPECT_TRUE(exists(first));
  EXPECT_TRUE(faults.before_step(2, {}).empty());
  EXPECT_EQ(faults.applied(), 1u);
  EXPECT_TRUE(faults.killed_any());
  EXPECT_FALSE(exists(first)) << "killed and reaped before before_step returns";
  EXPECT_FALSE(group.first_failure().has_value()) << "a kill on purpose is no failure";
  for (std::uint64_t k = 3; k < 6; ++k) EXPECT_TRUE(faults.before_step(k, {}).empty()) << k;
  EXPECT_EQ(faults.before_step(6, {}), (std::vector<std::string>{"gn0"}));
  const pid_t second = pid_of_life(dir, "gn0", 1);
  EXPECT_NE(second, first);
  EXPECT_TRUE(exists(second));
  EXPECT_TRUE(exists(bystander));
  EXPECT_EQ(faults.applied(), 2u);
  EXPECT_TRUE(faults.take_killed_for_good().empty());
}

TEST(FaultInjector, AKillForGoodIsReportedOnceAndNeverRestarted) {
  TempDir dir;
  ProcessGroup group;
  start_sleeper(group, "cam0", dir);
  const pid_t pid = pid_of_life(dir, "cam0", 0);
  FaultInjector faults({fault(core::FaultAction::kill, "cam0", 0.5, kForever)}, 0.5, true, group);
  faults.before_step(1, {});
  EXPECT_FALSE(exists(pid));
  EXPECT_EQ(faults.take_killed_for_good(), (std::vector<std::string>{"cam0"}));
  EXPECT_TRUE(faults.take_killed_for_good().empty());
  for (std::uint64_t k = 2; k < 50; ++k) EXPECT_TRUE(faults.before_step(k, {"cam0"}).empty()) << k;
  faults.finish();
  EXPECT_EQ(faults.applied(), 1u);
}

TEST(FaultInjector, FreezesAndThawsAndInLockstepThawsEarlyForAStepThatNeedsTheTarget) {
  TempDir dir;
  ProcessGroup group;
  start_sleeper(group, "gn0", dir);
  const pid_t pid = pid_of_life(dir, "gn0", 0);
  FaultInjector faults({fault(core::FaultAction::freeze, "gn0", 1.0, 100.0)}, 0.5, true, group);
  faults.before_step(2, {});
  EXPECT_TRUE(await_stopped(pid, true));
  faults.before_step(3, {"sn0"});  // another agent's step: the freeze goes on
  EXPECT_EQ(state_of(pid), 'T');
  faults.before_step(4, {"gn0"});  // gn0 takes part: it must run
  EXPECT_TRUE(await_stopped(pid, false));
  EXPECT_EQ(faults.applied(), 2u);
}

TEST(FaultInjector, InRealTimeAFreezeLastsItsFullTimeAndFinishThawsIt) {
  TempDir dir;
  ProcessGroup group;
  start_sleeper(group, "gn0", dir);
  const pid_t pid = pid_of_life(dir, "gn0", 0);
  FaultInjector faults({fault(core::FaultAction::freeze, "gn0", 1.0, 100.0)}, 0.5, false, group);
  faults.before_step(2, {});
  EXPECT_TRUE(await_stopped(pid, true));
  faults.before_step(4, {"gn0"});  // real time never waits for anybody
  EXPECT_EQ(state_of(pid), 'T');
  EXPECT_EQ(faults.applied(), 1u);
  faults.finish();  // the mission is over: a frozen process must run again to stop cleanly
  EXPECT_TRUE(await_stopped(pid, false));
}

TEST(FaultInjector, RealTimeRefusesOnlyAKillForGood) {
  const std::vector<core::Fault> restarted = {fault(core::FaultAction::freeze, "sn0", 1.0, 2.0),
                                              fault(core::FaultAction::kill, "gn0", 5.0, 2.0)};
  const std::vector<core::Fault> for_good = {fault(core::FaultAction::kill, "gn0", 5.0, kForever)};
  EXPECT_EQ(FaultInjector::unsupported(restarted, false),
            "");  // kill and restart, freeze: real time takes them
  EXPECT_EQ(FaultInjector::unsupported(for_good, true), "");
  const std::string why = FaultInjector::unsupported(for_good, false);
  EXPECT_NE(why.find("'gn0'"), std::string::npos) << why;
  EXPECT_NE(why.find("--mode lockstep"), std::string::npos) << why;
}

TEST(FaultInjector, RetriesARestartAtMostThreeTimes) {
  TempDir dir;
  ProcessGroup group;
  start_sleeper(group, "gw", dir);
  FaultInjector faults({}, 0.5, true, group);
  pid_t previous = pid_of_life(dir, "gw", 0);
  for (std::size_t retry = 1; retry <= 3; ++retry) {
    ASSERT_TRUE(faults.retry_restart("gw")) << retry;
    const pid_t now = pid_of_life(dir, "gw", retry);
    EXPECT_NE(now, previous);
    EXPECT_FALSE(exists(previous));
    previous = now;
  }
  EXPECT_FALSE(faults.retry_restart("gw"));
  EXPECT_TRUE(exists(previous)) << "a refused retry leaves the process alone";
}

}  // namespace covernet::cli
