// `covernet experiment --engine sim` end to end on a tiny scenario: the grid's
// run folders, experiment.csv / .md / .svg with the documented columns, and
// clear errors for a bad --sweep.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "covernet_runner.hpp"

using ::testing::HasSubstr;

namespace {

using covernet::testing::CommandResult;

std::filesystem::path scratch_dir() { return covernet::testing::scratch_dir("experiment-tests"); }

CommandResult run_cli(const std::string& args) {
  return covernet::testing::run_covernet(args, scratch_dir());
}

const std::string kScenario = std::string(COVERNET_TEST_SCENARIO_DIR) + "/small-bfs-mobile.yaml";

std::vector<std::string> lines_of(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, ',');) out.push_back(f);
  return out;
}

std::string text_of(const std::filesystem::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

TEST(ExperimentCommand, SweepsWithSimAndWritesTheTables) {
  const auto out = scratch_dir() / "loss";
  const auto r =
      run_cli("experiment '" + kScenario +
              "' --engine sim --sweep links.sn_gn.loss=0,0.4 --repeat 2 --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("[4/4] links.sn_gn.loss=0.4, repeat 1"));
  for (const char* setting : {"links.sn_gn.loss=0", "links.sn_gn.loss=0.4"}) {
    for (const char* repeat : {"0", "1"}) {
      const auto dir = out / setting / repeat;
      EXPECT_TRUE(std::filesystem::exists(dir / "summary.json")) << dir;
      EXPECT_TRUE(std::filesystem::exists(dir / "mscr.csv")) << dir;
      EXPECT_THAT(text_of(out / setting / (std::string(repeat) + ".scenario.yaml")),
                  HasSubstr("loss: " + std::string(setting).substr(17)));
    }
  }
  // Repeats differ in their seed.
  EXPECT_THAT(text_of(out / "links.sn_gn.loss=0" / "1.scenario.yaml"), HasSubstr("seed: 8"));

  const std::vector<std::string> csv = lines_of(out / "experiment.csv");
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv[0],
            "setting,loss_kind,repeats,generated,delivered,duplicates_dropped,retransmissions,peak_held_sn,"
            "peak_held_gn,peak_held_gateway,t_mscr_0.5,t_mscr_1.0,delay_0.5,delay_1.0,wall_s,"
            "sn_gn_packet_loss,sn_gn_retransmissions,sn_gn_duplicates,sn_gn_delay_p95,"
            "gn_gateway_packet_loss,gn_gateway_retransmissions,gn_gateway_duplicates,gn_gateway_delay_p95,"
            "gateway_ground_packet_loss,gateway_ground_retransmissions,gateway_ground_duplicates,"
            "gateway_ground_delay_p95");
  EXPECT_THAT(csv[1], ::testing::StartsWith("\"links.sn_gn.loss=0\",emulated,2,"));
  EXPECT_THAT(csv[1], HasSubstr(",0,0,"));  // the baseline's delays
  EXPECT_THAT(csv[2], ::testing::StartsWith("\"links.sn_gn.loss=0.4\",emulated,2,"));
  // Everything arrives in both; loss costs retransmissions and never gains time.
  const std::vector<std::string> base = fields(csv[1]);
  const std::vector<std::string> lossy = fields(csv[2]);
  // The link columns stay empty with the sim engine (no measured links): 15
  // columns and 12 empty link columns, of which getline drops the trailing one.
  ASSERT_EQ(lossy.size(), 26u);
  EXPECT_THAT(csv[2], ::testing::EndsWith(",,,,,,,,,,,,"));
  EXPECT_EQ(lossy[3], lossy[4]);  // generated == delivered
  EXPECT_EQ(base[6], "0");        // no retransmissions without loss
  EXPECT_GT(std::stod(lossy[6]), 0.0);
  EXPECT_GE(std::stod(lossy[13]), 0.0);  // delay_1.0
  EXPECT_DOUBLE_EQ(std::stod(lossy[11]) - std::stod(base[11]), std::stod(lossy[13]));
  EXPECT_THAT(text_of(out / "experiment.md"), HasSubstr("| `links.sn_gn.loss=0.4` | emulated | 2 |"));
  const std::string svg = text_of(out / "experiment.svg");
  EXPECT_THAT(svg, HasSubstr("MSCR per setting"));
  EXPECT_THAT(svg, HasSubstr("Delay against"));
  std::filesystem::remove_all(scratch_dir());
}

TEST(ExperimentCommand, BadSweepKeyFailsWithTheScenarioMessage) {
  const auto out = scratch_dir() / "bad";
  const auto r = run_cli("experiment '" + kScenario +
                         "' --engine sim --sweep links.sn_gn.loos=0,0.1 --out '" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("unknown key 'loos'"));
  EXPECT_FALSE(std::filesystem::exists(out / "experiment.csv"));
  const auto value = run_cli("experiment '" + kScenario +
                             "' --engine sim --sweep links.sn_gn.loss=0,2 --out '" + out.string() + "'");
  EXPECT_EQ(value.exit_code, 2);
  EXPECT_THAT(value.err, HasSubstr("links.sn_gn.loss"));
  EXPECT_THAT(value.err, HasSubstr("links.sn_gn.loss=2"));  // which setting
  const auto syntax =
      run_cli("experiment '" + kScenario + "' --engine sim --sweep loss --out '" + out.string() + "'");
  EXPECT_EQ(syntax.exit_code, 2);
  EXPECT_THAT(syntax.err, HasSubstr("expected KEY=V1,V2"));
  std::filesystem::remove_all(scratch_dir());
}

// The swarm's size as an experiment axis: area.split (SNs) by gn.count (GNs).
TEST(ExperimentCommand, SweepsTheSplitAndTheGnCount) {
  const auto out = scratch_dir() / "swarm";
  const auto r =
      run_cli("experiment '" + kScenario +
              "' --engine sim --sweep area.split=2,4 --sweep gn.count=1,2 -q --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> csv = lines_of(out / "experiment.csv");
  ASSERT_EQ(csv.size(), 5u);
  const std::vector<std::pair<int, int>> settings{{2, 1}, {2, 2}, {4, 1}, {4, 2}};
  for (std::size_t i = 0; i < settings.size(); ++i) {
    const auto [split, gns] = settings[i];
    const std::string label = "area.split=" + std::to_string(split) + ",gn.count=" + std::to_string(gns);
    EXPECT_THAT(csv[i + 1], ::testing::StartsWith("\"" + label + "\",emulated,1,"));
    // After the quoted label (it holds a comma): loss_kind, repeats, generated, delivered.
    const std::vector<std::string> f = fields(csv[i + 1].substr(label.size() + 3));
    ASSERT_GE(f.size(), 4u);
    EXPECT_EQ(f[2], f[3]) << label << ": generated == delivered";
    const nlohmann::json summary = nlohmann::json::parse(text_of(out / label / "0" / "summary.json"));
    int sn_agents = 0;
    int gn_agents = 0;
    for (const auto& [id, counters] : summary.at("agents").items()) {
      if (id.rfind("sn", 0) == 0) ++sn_agents;
      if (id.rfind("gn", 0) == 0) ++gn_agents;
    }
    EXPECT_EQ(sn_agents, split * split) << label;
    EXPECT_EQ(gn_agents, gns) << label;
    EXPECT_EQ(summary.at("generated"), summary.at("delivered")) << label;
  }
  std::filesystem::remove_all(scratch_dir());
}

TEST(ExperimentCommand, ASwarmSettingWithMoreGnsThanSnsIsRefusedBeforeAnyRun) {
  const auto out = scratch_dir() / "too-many-gns";
  const auto r =
      run_cli("experiment '" + kScenario +
              "' --engine sim --sweep area.split=2,1 --sweep gn.count=1,2 --out '" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("area.split=1,gn.count=2"));  // which setting
  EXPECT_THAT(r.err, HasSubstr("gn.count"));
  EXPECT_THAT(r.err, HasSubstr("number of SNs (area.split² = 1)"));
  EXPECT_THAT(r.err, ::testing::Not(HasSubstr("[1/")));  // nothing ran
  EXPECT_FALSE(std::filesystem::exists(out / "experiment.csv"));
  const auto split = run_cli("experiment '" + kScenario + "' --engine sim --sweep area.split=2,3 --out '" +
                             out.string() + "'");
  EXPECT_EQ(split.exit_code, 2);
  EXPECT_THAT(split.err, HasSubstr("area.split=3"));
  EXPECT_THAT(split.err, HasSubstr("power of two"));
  std::filesystem::remove_all(scratch_dir());
}
