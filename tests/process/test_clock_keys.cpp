// Where agents find their clock key: the environment, or a key folder written
// by `covernet run --no-spawn` (0600 files, reused across runs).
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <string>

#include "process/clock_keys.hpp"

namespace {
namespace fs = std::filesystem;
using covernet::dds::MacKey;
using namespace covernet::process;

struct ScratchDir {
  ScratchDir() {
    std::string pattern = (fs::temp_directory_path() / "covernet-keys-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp");
    path = pattern;
  }
  ~ScratchDir() {
    fs::remove_all(path);
    unsetenv(kClockKeyEnv);
    unsetenv(kClockKeyDirEnv);
  }
  fs::path path;
};

unsigned mode_of(const fs::path& p) {
  struct stat st {};
  stat(p.c_str(), &st);
  return st.st_mode & 0777;
}

TEST(ClockKeys, TheEnvironmentsKeyComesFirst) {
  ScratchDir dir;
  const MacKey k = MacKey::random();
  setenv(kClockKeyEnv, k.hex().c_str(), 1);
  setenv(kClockKeyDirEnv, dir.path.c_str(), 1);
  EXPECT_EQ(agent_clock_key("sn0").hex(), k.hex());
  setenv(kClockKeyEnv, "not-a-key", 1);
  EXPECT_THROW(agent_clock_key("sn0"), ClockKeyError);
}

TEST(ClockKeys, NoKeyAnywhereSaysWhereToPutOne) {
  ScratchDir dir;
  try {
    agent_clock_key("sn0");
    FAIL() << "no error";
  } catch (const ClockKeyError& e) {
    EXPECT_NE(std::string(e.what()).find(kClockKeyDirEnv), std::string::npos) << e.what();
  }
}

TEST(ClockKeys, TheFolderHoldsEachAgentsDerivedKeyPrivateAndKeepsTheRunKey) {
  ScratchDir dir;
  const fs::path keys = dir.path / "clock-keys";
  const MacKey run = load_or_create_run_key(keys);
  write_agent_key_files(keys, run, {"sn0", "gn0"});
  EXPECT_EQ(mode_of(keys / "run.key"), 0600u);
  EXPECT_EQ(mode_of(keys / "sn0.key"), 0600u);
  EXPECT_EQ(mode_of(keys), 0700u);
  EXPECT_EQ(load_or_create_run_key(keys).hex(), run.hex()) << "a second run of the folder reuses it";
  setenv(kClockKeyDirEnv, keys.c_str(), 1);
  EXPECT_EQ(agent_clock_key("gn0").hex(), run.derive("gn0").hex());
}

TEST(ClockKeys, AKeyFileOthersCanReadIsRefused) {
  ScratchDir dir;
  write_agent_key_files(dir.path, MacKey::random(), {"sn0"});
  fs::permissions(dir.path / "sn0.key", fs::perms(0644), fs::perm_options::replace);
  setenv(kClockKeyDirEnv, dir.path.c_str(), 1);
  try {
    agent_clock_key("sn0");
    FAIL() << "no error";
  } catch (const ClockKeyError& e) {
    EXPECT_NE(std::string(e.what()).find("chmod 600"), std::string::npos) << e.what();
  }
}

TEST(ClockKeys, AnAgentWaitsForItsKeyFileUntilStopped) {
  ScratchDir dir;
  setenv(kClockKeyDirEnv, dir.path.c_str(), 1);
  std::atomic<bool> stop{false};
  auto waiting = std::async(std::launch::async, [&] { return agent_clock_key("sn0", &stop).hex(); });
  const MacKey run = MacKey::random();
  write_agent_key_files(dir.path, run, {"sn0"});
  EXPECT_EQ(waiting.get(), run.derive("sn0").hex());
  stop = true;
  EXPECT_THROW(agent_clock_key("sn1", &stop), ClockKeyError);
}

}  // namespace
