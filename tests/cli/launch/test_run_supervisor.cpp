#include "launch/run_supervisor.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

namespace covernet::cli {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// A child whose first life exits with code 4 (3 would say its store is damaged, which is never restarted) and
// whose later lives run until killed.
struct DiesOnce {
  DiesOnce() {
    fs::create_directories(dir);
    group.start("gn",
                {"/bin/sh", "-c", "test -e \"$0\" && exec sleep 60; touch \"$0\"; exit 4", flag.string()},
                (dir / "gn.log").string());
  }
  ~DiesOnce() {
    group.kill_all();
    fs::remove_all(dir);
  }
  // Polls as the clock does until the supervisor has dealt with the death.
  std::string check_until_death_handled(RunSupervisor& supervisor) {
    for (int i = 0; i < 1000; ++i) {
      std::string stop = supervisor.check();
      if (!stop.empty() || supervisor.restarted_any()) return stop;
      std::this_thread::sleep_for(10ms);
    }
    return "the child never died";
  }
  const fs::path dir = fs::temp_directory_path() / ("covernet-run-supervisor-" + std::to_string(getpid()));
  const fs::path flag = dir / "died-once";
  ProcessGroup group;
};

TEST(RunSupervisor, WithoutRestartsADeathStopsTheMissionNamingTheChild) {
  DiesOnce child;
  RunSupervisor supervisor(child.group, 0, 30s, 3, false);
  const std::string stop = child.check_until_death_handled(supervisor);
  EXPECT_NE(stop.find("gn exited with code 4"), std::string::npos) << stop;
  EXPECT_FALSE(supervisor.restarted_any());
}

TEST(RunSupervisor, ARestartedChildThatRejoinsKeepsTheMissionGoing) {
  DiesOnce child;
  RunSupervisor supervisor(child.group, 1, 30s, 0, false);
  EXPECT_EQ(child.check_until_death_handled(supervisor), "");
  EXPECT_TRUE(supervisor.restarted_any());
  supervisor.rejoined("gn");
  EXPECT_EQ(supervisor.check(), "") << "rejoined in time, and the second life runs";
}

TEST(RunSupervisor, ARestartedChildThatNeverRejoinsStopsTheMissionOnceTheRetriesAreSpent) {
  DiesOnce child;
  // With no time to rejoin, the poll that restarts it finds it late at once
  // and spends the one retry; the next poll gives up.
  RunSupervisor supervisor(child.group, 1, 0s, 1, false);
  EXPECT_EQ(child.check_until_death_handled(supervisor), "");
  EXPECT_EQ(supervisor.check(), "gn did not rejoin within 0 s after its restart");
}

}  // namespace
}  // namespace covernet::cli
