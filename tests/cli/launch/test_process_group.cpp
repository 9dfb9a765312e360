#include "launch/process_group.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

namespace covernet::cli {
namespace {

namespace fs = std::filesystem;

// Waits until the group reports its first ended child.
std::optional<ProcessGroup::Failure> await_failure(ProcessGroup& group) {
  for (int i = 0; i < 500; ++i) {
    if (auto f = group.first_failure()) return f;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return std::nullopt;
}

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(ProcessGroup, ARestartTakesAFreshParticipantIdEachTime) {
  const fs::path dir = fs::temp_directory_path() / ("covernet-process-group-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path log = dir / "child.log";
  ProcessGroup group;
  group.start("child", {"/bin/sh", "-c", "echo \"id=${COVERNET_PARTICIPANT_ID:-none}\"; exit 3"},
              log.string());
  ASSERT_TRUE(await_failure(group).has_value());
  group.fresh_participant_ids_on_restart(20, 21);
  for (int life = 0; life < 3; ++life) {
    group.restart("child");
    ASSERT_TRUE(await_failure(group).has_value());
  }
  group.kill_all();
  EXPECT_EQ(lines_of(log), (std::vector<std::string>{"id=none", "id=20", "id=21", "id=none"}))
      << "first life: Fast DDS's choice; restarts: ids 20 and 21, then Fast DDS's choice again";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace covernet::cli
