// Every output goes through write_file_atomically: whole or not at all, and a
// failure is an error naming the file, never a silent "wrote".
#include "core/io/atomic_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "store_test_support.hpp"

namespace covernet::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string text_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::string write_error(const fs::path& path, const std::string& text) {
  try {
    core::write_file_atomically(path, text);
  } catch (const core::FileWriteError& e) {
    return e.what();
  }
  return "";
}

TEST(AtomicFile, ReplacesTheFileWholeAndLeavesNoTemporary) {
  const TempDir dir;
  const auto path = dir.file("sub/plan.json");
  core::write_file_atomically(path, "first\n");
  core::write_file_atomically(path, std::string(100000, 'x'));
  EXPECT_EQ(text_of(path), std::string(100000, 'x'));
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(path.parent_path())) ++entries;
  EXPECT_EQ(entries, 1u) << "a temporary file was left behind";
}

// Why #3: `plan-ropes ... --out /dev/full` printed "wrote /dev/full".
TEST(AtomicFile, ADeviceIsRefusedAndLeftAlone) {
  const std::string error = write_error("/dev/full", "plan");
  EXPECT_THAT(error, HasSubstr("/dev/full"));
  EXPECT_THAT(error, HasSubstr("not a regular file"));
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST(AtomicFile, AFolderInTheWayIsAnErrorAndTheOldFileStays) {
  const TempDir dir;
  fs::create_directories(dir.file("taken"));
  EXPECT_THAT(write_error(dir.file("taken"), "x"), HasSubstr("not a regular file"));
  std::ofstream(dir.file("file")) << "old";
  EXPECT_THAT(write_error(dir.file("file/inside"), "x"), HasSubstr("cannot create its folder"));
  EXPECT_EQ(text_of(dir.file("file")), "old");
}

}  // namespace
}  // namespace covernet::test
