// The run folder: what a new run clears of the previous one.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "area/mission_summary.hpp"

namespace fs = std::filesystem;

TEST(RunFolder, AResetClearsEveryKindsOutputsAndStoresButNothingElse) {
  const fs::path dir = fs::temp_directory_path() / ("covernet-run-folder-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "stores");
  fs::create_directories(dir / "netns");
  const char* outputs[] = {"mscr.csv", "summary.json", "scatter_run.csv", "coverage.csv", "coverage.json"};
  for (const char* f : outputs) std::ofstream(dir / f) << "old\n";
  std::ofstream(dir / "stores" / "gn0.db") << "old\n";
  std::ofstream(dir / "notes.txt") << "the user's own\n";
  covernet::core::reset_run_folder(dir.string());
  for (const char* f : outputs) EXPECT_FALSE(fs::exists(dir / f)) << f << " survived the reset";
  EXPECT_FALSE(fs::exists(dir / "stores")) << "old stores would be resumed";
  EXPECT_FALSE(fs::exists(dir / "netns"));
  EXPECT_TRUE(fs::exists(dir / "notes.txt")) << "a reset removes only what runs write";
  fs::remove_all(dir);
}
