// LivelinessMonitor: an agent process that dies without a goodbye (SIGKILL)
// is reported lost through DDS liveliness within a few leases, by the agent
// id its beacon announced, and agents whose beacons keep asserting are not.
// The dying agent is this very binary, started again as `--beacon ID`.
#include "dds/agent_liveliness.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

#include "covernet.h"
#include "dds/participant.hpp"
#include "dds/qos.hpp"
#include "dds/topic_names.hpp"
#include "dds/typed_reader.hpp"
#include "liveliness_beacon_child.hpp"

namespace dds = covernet::dds;
using namespace std::chrono_literals;

namespace {

// A child process running run_beacon_child(agent); its "ready" line says the beacon is up.
class BeaconProcess {
 public:
  explicit BeaconProcess(const std::string& agent) {
    int out[2];
    if (pipe(out) != 0) throw std::runtime_error("pipe failed");
    char self[4096];
    const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n <= 0) throw std::runtime_error("cannot read /proc/self/exe");
    self[n] = '\0';
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out[1], STDOUT_FILENO);
      close(out[0]);
      execl(self, self, dds::test::kBeaconFlag, agent.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    close(out[1]);
    from_child_ = fdopen(out[0], "r");
  }
  ~BeaconProcess() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (from_child_ != nullptr) fclose(from_child_);
  }
  // Blocks until the child says its beacon is written (or it ends).
  bool ready() {
    char line[64];
    return fgets(line, sizeof line, from_child_) != nullptr && std::string(line) == "ready\n";
  }
  void kill_hard() {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

 private:
  pid_t pid_ = -1;
  FILE* from_child_ = nullptr;
};

// Waits until `participant` has read `agent`'s beacon sample: from then on the
// monitor in the same participant has discovered that beacon's writer.
bool beacon_seen(dds::Reader<covernet::msg::Header>& reader, const std::string& agent) {
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (std::chrono::steady_clock::now() < deadline) {
    if (!reader.wait(20ms)) continue;
    for (const covernet::msg::Header& h : reader.take()) {
      if (h.source() == agent) return true;
    }
  }
  return false;
}

}  // namespace

TEST(LivelinessMonitor, AKilledAgentIsLostByItsIdAndALiveOneIsNot) {
  dds::Participant clock({.name = "liveliness-clock"});
  dds::LivelinessMonitor monitor(clock);
  dds::Reader<covernet::msg::Header> beacons(clock, dds::topic::agent_alive, dds::reliable_stream());
  dds::Participant alive_host({.name = dds::participant_name_for("cam4")});
  dds::AgentAliveBeacon alive(alive_host, "cam4");
  BeaconProcess doomed("cam3");
  ASSERT_TRUE(doomed.ready());
  ASSERT_TRUE(beacon_seen(beacons, "cam3"));
  // Fast DDS reports a beacon lost only once it saw it alive (killed before,
  // it is only dropped when its participant's lease ends).
  ASSERT_TRUE(monitor.wait_alive("cam3", 30s));
  monitor.watch("cam3");
  monitor.watch("cam4");
  EXPECT_TRUE(monitor.lost().empty());
  doomed.kill_hard();
  // Within a few leases; generous for a loaded machine, and below the test
  // binary's ctest timeout so that a slow detection fails this test, not the run.
  ASSERT_TRUE(monitor.wait_lost("cam3", std::chrono::milliseconds(30 * dds::kAgentLeaseMs)));
  EXPECT_EQ(monitor.lost(), (std::set<std::string>{"cam3"}));
  EXPECT_FALSE(monitor.wait_lost("cam4", 0ms));
}

TEST(LivelinessMonitor, WaitLostTimesOutForAnAgentThatStaysAlive) {
  dds::Participant clock({.name = "liveliness-clock"});
  dds::LivelinessMonitor monitor(clock);
  dds::Participant host({.name = dds::participant_name_for("gn0")});
  dds::AgentAliveBeacon beacon(host, "gn0");
  monitor.watch("gn0");
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(monitor.wait_lost("gn0", 300ms));
  EXPECT_GE(std::chrono::steady_clock::now() - start, 300ms);
  EXPECT_TRUE(monitor.lost().empty());
}

// The clock watches an agent from its ready report on; a beacon that died
// before (its loss not counted then) is lost as soon as it is watched.
TEST(LivelinessMonitor, AnAgentKilledBeforeItIsWatchedIsLostOnceWatched) {
  dds::Participant clock({.name = "liveliness-clock"});
  dds::LivelinessMonitor monitor(clock);
  dds::Reader<covernet::msg::Header> beacons(clock, dds::topic::agent_alive, dds::reliable_stream());
  BeaconProcess doomed("sn7");
  ASSERT_TRUE(doomed.ready());
  ASSERT_TRUE(beacon_seen(beacons, "sn7"));
  ASSERT_TRUE(monitor.wait_alive("sn7", 30s));
  doomed.kill_hard();
  // Long enough for Fast DDS to report the loss: it must not count yet.
  EXPECT_FALSE(monitor.wait_lost("sn7", std::chrono::milliseconds(3 * dds::kAgentLeaseMs)));
  monitor.watch("sn7");
  ASSERT_TRUE(monitor.wait_lost("sn7", std::chrono::milliseconds(30 * dds::kAgentLeaseMs)));
  EXPECT_EQ(monitor.lost(), (std::set<std::string>{"sn7"}));
}

// Told to stop, agents end their beacons: those losses are not counted.
TEST(LivelinessMonitor, NoLossCountsAfterStopWatching) {
  dds::Participant clock({.name = "liveliness-clock"});
  dds::LivelinessMonitor monitor(clock);
  dds::Reader<covernet::msg::Header> beacons(clock, dds::topic::agent_alive, dds::reliable_stream());
  BeaconProcess doomed("sn8");
  ASSERT_TRUE(doomed.ready());
  ASSERT_TRUE(beacon_seen(beacons, "sn8"));
  ASSERT_TRUE(monitor.wait_alive("sn8", 30s));
  monitor.watch("sn8");
  monitor.stop_watching();
  doomed.kill_hard();
  EXPECT_FALSE(monitor.wait_lost("sn8", std::chrono::milliseconds(3 * dds::kAgentLeaseMs)));
  EXPECT_TRUE(monitor.lost().empty());
}

// A beacon whose writer leaves while Fast DDS still counts it alive (here:
// its participant deleted, as Fast DDS removes a killed process's
// participant before its liveliness lease runs out on a loaded machine)
// never lapses in Fast DDS's count; its leaving is the loss.
TEST(LivelinessMonitor, ABeaconWhoseWriterLeavesWhileAliveIsLost) {
  dds::Participant clock({.name = "liveliness-clock"});
  dds::LivelinessMonitor monitor(clock);
  dds::Reader<covernet::msg::Header> beacons(clock, dds::topic::agent_alive, dds::reliable_stream());
  auto host =
      std::make_unique<dds::Participant>(dds::ParticipantOptions{.name = dds::participant_name_for("cam9")});
  auto beacon = std::make_unique<dds::AgentAliveBeacon>(*host, "cam9");
  ASSERT_TRUE(beacon_seen(beacons, "cam9"));
  ASSERT_TRUE(monitor.wait_alive("cam9", 30s));
  monitor.watch("cam9");
  beacon.reset();
  host.reset();
  ASSERT_TRUE(
      monitor.wait_lost("cam9", std::chrono::milliseconds(dds::kAgentLossGraceMs + 10 * dds::kAgentLeaseMs)));
  EXPECT_EQ(monitor.lost(), (std::set<std::string>{"cam9"}));
}
