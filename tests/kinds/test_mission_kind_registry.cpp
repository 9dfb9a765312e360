#include "kinds/mission_kind_registry.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "core/scenario/scenario_error.hpp"
#include "core/step/agent_roles.hpp"
#include "scenario_error_from.hpp"

namespace covernet::process {
namespace {

std::string shipped(const std::string& name) { return COVERNET_SOURCE_DIR "/deploy/scenarios/" + name; }

// A scenario file of this test's own, removed at the end.
class ScenarioFile {
 public:
  ScenarioFile(const std::string& stem, const std::string& text)
      : path_(std::filesystem::temp_directory_path() / (stem + "-" + std::to_string(::getpid()) + ".yaml")) {
    std::ofstream(path_) << text;
  }
  ~ScenarioFile() { std::filesystem::remove(path_); }
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

TEST(MissionKindRegistry, ListsEveryKindOnceWithAreaFirst) {
  ASSERT_EQ(mission_kinds().size(), 3u);
  EXPECT_EQ(mission_kinds()[0]->name(), "area");
  EXPECT_EQ(mission_kind_names(), "area, scatter or ropeway");
}

TEST(MissionKindRegistry, HandsEachShippedScenarioToTheKindItNames) {
  EXPECT_EQ(mission_kind_of_file(shipped("area-bfs-mobile.yaml")).name(), "area");
  EXPECT_EQ(mission_kind_of_file(shipped("scatter-paper.yaml")).name(), "scatter");
  EXPECT_EQ(mission_kind_of_file(shipped("ropeway-map1.yaml")).name(), "ropeway");
}

TEST(MissionKindRegistry, AScenarioWithoutKindIsAnArea) {
  const ScenarioFile file("covernet-no-kind", "area: {side: 256, depth: 3, split: 2}\n");
  EXPECT_EQ(mission_kind_of_file(file.path()).name(), "area");
}

TEST(MissionKindRegistry, AnUnknownKindNamesTheKeyAndTheKinds) {
  const ScenarioFile file("covernet-bad-kind", "kind: survey\n");
  const core::ScenarioError e = scenario_error_from([&] { mission_kind_of_file(file.path()); });
  const std::string message = e.located(file.path());
  EXPECT_NE(message.find("kind"), std::string::npos) << message;
  EXPECT_NE(message.find("ropeway"), std::string::npos) << message;
  EXPECT_THROW(load_mission(file.path()), core::ScenarioError);
}

TEST(MissionKindRegistry, AnAreaPlanHasItsAgentsAndTheLinksBetweenThem) {
  const std::unique_ptr<const LoadedMission> mission = load_mission(shipped("area-bfs-mobile.yaml"));
  const core::MissionPlan& plan = mission->plan();
  EXPECT_EQ(plan.name, "area-bfs-mobile");
  EXPECT_GT(plan.limit_step, 0u);
  ASSERT_FALSE(plan.agents.empty());
  EXPECT_EQ(plan.agents.back().role, core::kGroundStationRole);
  ASSERT_FALSE(plan.links.empty());
  EXPECT_EQ(plan.links.back().link, "gateway_ground");
  EXPECT_FALSE(mission->simulates_faults());
}

TEST(MissionKindRegistry, OtherKindsTalkOverCleanLinks) {
  for (const char* name : {"scatter-paper.yaml", "ropeway-map1.yaml"}) {
    const std::unique_ptr<const LoadedMission> mission = load_mission(shipped(name));
    EXPECT_FALSE(mission->plan().agents.empty()) << name;
    EXPECT_TRUE(mission->plan().links.empty()) << name;
  }
}

TEST(MissionKindRegistry, AScenarioWithoutANameIsNamedAfterItsFile) {
  const ScenarioFile file("covernet-unnamed",
                          "area: {side: 256, depth: 3, split: 2}\n"
                          "sn: {policy: xy_sweep}\n"
                          "gn: {mode: mobile_intermittent, range: 90.5}\n");
  const std::string stem = std::filesystem::path(file.path()).stem().string();
  EXPECT_EQ(load_mission(file.path())->plan().name, stem);
}

TEST(MissionKindRegistry, EachKindSaysItsOwnProgressFigures) {
  const auto figures = [](const char* name) {
    return load_mission(shipped(name))->progress_figures(0.25, 3, 7);
  };
  EXPECT_EQ(figures("area-bfs-mobile.yaml"), "MSCR 0.2500   delivered     3 /     7");
  EXPECT_EQ(figures("scatter-paper.yaml"), "drops recorded   3 / made   7");
  EXPECT_EQ(figures("ropeway-map1.yaml"), "observations delivered     3 / made     7");
}

// A finished run whose ground station wrote nothing: each kind names the file it could not read.
TEST(MissionKindRegistry, EachKindRefusesARunFolderWithoutItsStationsResult) {
  const std::filesystem::path empty =
      std::filesystem::temp_directory_path() / ("covernet-empty-run-" + std::to_string(::getpid()));
  std::filesystem::create_directories(empty);
  const std::pair<const char*, const char*> cases[] = {{"area-bfs-mobile.yaml", "timeline"},
                                                       {"scatter-paper.yaml", "drops"},
                                                       {"ropeway-map1.yaml", "coverage"}};
  for (const auto& [name, what] : cases) {
    try {
      load_mission(shipped(name))->write_run_results(empty.string(), core::RunEnd{});
      ADD_FAILURE() << name << ": no StationOutputError";
    } catch (const core::StationOutputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("cannot read the ground station's ") + what),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_TRUE(std::filesystem::is_empty(empty)) << "nothing written without the station's result";
  std::filesystem::remove_all(empty);
}

}  // namespace
}  // namespace covernet::process
