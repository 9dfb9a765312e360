// `covernet plan-ropes` and `covernet figure ropes` end to end: plan.json has
// the documented fields and a legal plan, the SVG is drawn; bad rows name
// their line, bad flags name the flag and its range, all with exit 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "covernet_runner.hpp"

using ::testing::HasSubstr;

namespace {

using covernet::testing::CommandResult;

std::filesystem::path scratch() { return covernet::testing::scratch_dir("plan-ropes-tests"); }

CommandResult run_cli(const std::string& args) { return covernet::testing::run_covernet(args, scratch()); }

[[maybe_unused]] const auto* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new covernet::testing::ScratchCleanup(scratch()));

std::string write_points(const std::string& name, const std::string& text) {
  const auto path = scratch() / name;
  std::ofstream(path) << text;
  return path.string();
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

// A 2-D line of 6 points 4 m apart and a 3-D cluster, no header.
const char* kPoints = "0,0\n4,0\n8,0\n12,0\n16,0\n20,0\n";

TEST(PlanRopesCommand, WritesALegalPlanWithTheDocumentedFields) {
  const std::string csv = write_points("line.csv", kPoints);
  for (const std::string method : {"proposed", "kmeans"}) {
    const auto out = scratch() / (method + ".json");
    const auto svg = scratch() / (method + ".svg");
    const auto r = run_cli("plan-ropes '" + csv + "' --rd 10 --lmax 10 --theta-deg 90 --q 0.5 --method " +
                           method + " --out '" + out.string() + "' --svg '" + svg.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_THAT(r.out, HasSubstr("constraints ok"));
    const auto plan = nlohmann::json::parse(read_text(out));
    ASSERT_TRUE(plan["metrics"]["constraints_ok"].get<bool>());
    std::vector<int> owner(6, 0);
    for (const auto& m : plan["merged_points"]) {
      EXPECT_EQ(m["position"].size(), 3u);
      for (const auto& s : m["members"]) ++owner.at(s.get<std::size_t>());
    }
    EXPECT_EQ(owner, std::vector<int>(6, 1));
    for (const auto& rope : plan["ropes"]) {
      EXPECT_EQ(rope["endpoints"].size(), 2u);
      EXPECT_LE(rope["length"].get<double>(), 10.0 + 1e-9);
    }
    const auto& m = plan["metrics"];
    EXPECT_EQ(m["n_ropes"], plan["ropes"].size());
    EXPECT_EQ(m["n_merged"], plan["merged_points"].size());
    EXPECT_EQ(m["n_cameras"], m["n_ropes"]);
    EXPECT_GE(m["movable_min"].get<double>(), 5.0 - 1e-9);
    for (const char* key : {"angle_rate", "movable_mean"}) EXPECT_TRUE(m.contains(key)) << key;
    EXPECT_THAT(read_text(svg), HasSubstr("<svg"));
  }
}

TEST(PlanRopesCommand, ABadRowIsNamedByItsLine) {
  const std::string csv = write_points("bad.csv", "x,y,z\n0,0,0\n4,0,zero\n");
  const auto r = run_cli("plan-ropes '" + csv + "' --out '" + (scratch() / "x.json").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("line 3"));
  EXPECT_THAT(r.err, HasSubstr("'zero'"));
  const auto missing = run_cli("plan-ropes '" + (scratch() / "none.csv").string() + "' --out x.json");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err,
              HasSubstr("cannot read " + (scratch() / "none.csv").string() + ": no such file or directory"));
}

TEST(PlanRopesCommand, BadFlagsNameTheFlagAndItsRange) {
  const std::string csv = write_points("ok.csv", kPoints);
  const std::string tail = " --out '" + (scratch() / "y.json").string() + "'";
  struct Case {
    std::string flags, says;
  };
  for (const Case& c :
       {Case{"--q 1.5", "--q must be in [0, 1], got 1.5"}, Case{"--q -0.1", "--q must be in [0, 1]"},
        Case{"--rd -1", "--rd must be > 0"}, Case{"--lmax 0", "--lmax must be > 0"},
        Case{"--theta-deg 0", "--theta-deg must be in (0, 180]"},
        Case{"--theta-deg 181", "--theta-deg must be in (0, 180]"}, Case{"--method greedy", "--method"},
        Case{"--q abc", "--q"}}) {
    const auto r = run_cli("plan-ropes '" + csv + "' " + c.flags + tail);
    EXPECT_EQ(r.exit_code, 2) << c.flags;
    EXPECT_THAT(r.err, HasSubstr(c.says)) << c.flags << ": " << r.err;
  }
}

TEST(FigureRopesCommand, WritesBothTablesPlansAndMaps) {
  const auto dir = scratch() / "fig";
  const auto r = run_cli("figure ropes --out '" + dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("Map 1 (grid, paper Table 2)"));
  EXPECT_THAT(r.out, HasSubstr("Map 2 (game trail, paper Table 3)"));
  std::ifstream csv(dir / "ropes-tables.csv");
  std::vector<std::string> lines;
  for (std::string line; std::getline(csv, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 1u + 2u * 4u * 2u);
  EXPECT_THAT(lines[0], ::testing::StartsWith("map,method,q,n_merged,n_ropes"));
  for (std::size_t i = 1; i < lines.size(); ++i) EXPECT_THAT(lines[i], HasSubstr(",true,")) << lines[i];
  for (const char* f : {"ropes-tables.md", "map1-grid.csv", "map2-trail.csv",
                        "ropes-map1-grid-proposed-q0.75.svg", "ropes-map2-trail-kmeans-q0.25.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  }
}

}  // namespace
