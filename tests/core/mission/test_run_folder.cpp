// Run folders: an existing one is refused unless --force, then replaced whole;
// names from input never lead out of the folder.
#include "core/mission/run_folder.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "store_test_support.hpp"

namespace covernet::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string prepare_error(const fs::path& dir, bool force) {
  try {
    core::prepare_run_folder(dir, force);
  } catch (const core::RunFolderError& e) {
    return e.what();
  }
  return "";
}

TEST(RunFolder, ANewFolderIsCreatedAndMarked) {
  const TempDir dir;
  core::prepare_run_folder(dir.file("a/b"), false);
  EXPECT_TRUE(fs::exists(dir.file("a/b") / core::kRunFolderMarker));
  fs::create_directories(dir.file("empty-before"));
  core::prepare_run_folder(dir.file("empty-before"), false);  // an empty folder counts as new
}

// Why #2: `sim/run --out DIR` silently deleted an existing DIR/logs.
TEST(RunFolder, AnEarlierRunIsRefusedWithoutForceAndReplacedWholeWithIt) {
  const TempDir dir;
  const auto run = dir.file("run");
  core::prepare_run_folder(run, false);
  std::ofstream(run / "summary.json") << "{}";
  EXPECT_THAT(prepare_error(run, false), HasSubstr("pass --force"));
  EXPECT_TRUE(fs::exists(run / "summary.json"));
  core::prepare_run_folder(run, true);
  EXPECT_FALSE(fs::exists(run / "summary.json"));
  EXPECT_TRUE(fs::exists(run / core::kRunFolderMarker));
}

TEST(RunFolder, ForceNeverDeletesAFolderCovernetDidNotMake) {
  const TempDir dir;
  fs::create_directories(dir.file("home"));
  std::ofstream(dir.file("home/thesis.tex")) << "years of work";
  EXPECT_THAT(prepare_error(dir.file("home"), true), HasSubstr("not a covernet run folder"));
  EXPECT_TRUE(fs::exists(dir.file("home/thesis.tex")));
  std::ofstream(dir.file("plain")) << "x";
  EXPECT_THAT(prepare_error(dir.file("plain"), true), HasSubstr("not a folder"));
}

// Why #2: `--sweep 'description=x/../../../../victim'` wrote beside --out.
TEST(RunFolder, SafeFileNamesStayOneComponent) {
  EXPECT_EQ(core::safe_file_name("links.sn_gn.loss=0.3"), "links.sn_gn.loss=0.3");
  EXPECT_EQ(core::safe_file_name("description=x/../../../../victim"), "description=x_.._.._.._.._victim");
  EXPECT_EQ(core::safe_file_name(".."), "_..");
  EXPECT_EQ(core::safe_file_name(""), "_");
  EXPECT_EQ(core::safe_file_name(std::string("a\0b", 3)), "a_b");
  EXPECT_EQ(core::safe_file_name(std::string(1000, 'a')).size(), 200u);
  EXPECT_FALSE(core::is_safe_file_name("../x"));
  EXPECT_TRUE(core::is_safe_file_name("gn0"));
}

}  // namespace
}  // namespace covernet::test
