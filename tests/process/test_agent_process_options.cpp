#include "process/agent_process_options.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "process/hosted_agent.hpp"

namespace covernet::process {
namespace {

// Parses `args` as argv of covernet-<role>.
std::optional<int> parse(std::vector<std::string> args, const char* role, AgentProcessOptions& out) {
  args.insert(args.begin(), std::string("covernet-") + role);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return parse_agent_process_options(static_cast<int>(argv.size()), argv.data(), role, out);
}

// --scenario must name a readable file (the options check it before anything starts).
std::string scenario_file() {
  static const std::string path = [] {
    const std::filesystem::path p =
        std::filesystem::temp_directory_path() / ("covernet-options-" + std::to_string(::getpid()) + ".yaml");
    std::ofstream(p) << "name: x\n";
    return p.string();
  }();
  return path;
}

TEST(AgentProcessOptions, ReadsTheCommonFlags) {
  AgentProcessOptions o;
  EXPECT_EQ(parse({"--scenario", scenario_file(), "--id", "sn1", "--run-dir", "/tmp/r", "--mode", "realtime"},
                  "sn", o),
            std::nullopt);
  EXPECT_EQ(o.role, "sn");
  EXPECT_EQ(o.scenario_path, scenario_file());
  EXPECT_EQ(o.id, "sn1");
  EXPECT_EQ(o.stores(), "/tmp/r/stores");
  EXPECT_EQ(o.clock_mode, dds::ClockMode::realtime);
  EXPECT_FALSE(o.http.has_value());
}

TEST(AgentProcessOptions, TheGroundStationTakesADashboardAddress) {
  AgentProcessOptions o;
  EXPECT_EQ(parse({"--scenario", scenario_file(), "--id", "ground_station", "--run-dir", "r", "--http",
                   "127.0.0.1:0", "--linger", "3"},
                  "ground_station", o),
            std::nullopt);
  ASSERT_TRUE(o.http.has_value());
  EXPECT_EQ(o.http->port, 0);
  EXPECT_DOUBLE_EQ(o.linger_s, 3.0);
  EXPECT_EQ(o.clock_mode, dds::ClockMode::lockstep);
}

TEST(AgentProcessOptions, BadFlagsExitTwo) {
  AgentProcessOptions o;
  EXPECT_EQ(parse({"--id", "sn0", "--run-dir", "r"}, "sn", o), 2);  // no --scenario
  EXPECT_EQ(
      parse({"--scenario", scenario_file(), "--id", "sn0", "--run-dir", "r", "--mode", "fast"}, "sn", o), 2);
  EXPECT_EQ(parse({"--scenario", scenario_file(), "--id", "sn0", "--run-dir", "r", "--http", "1.2.3.4:80"},
                  "sn", o),
            2)
      << "only the ground station serves a dashboard";
  EXPECT_EQ(
      parse({"--scenario", scenario_file(), "--id", "ground_station", "--run-dir", "r", "--http", "nonsense"},
            "ground_station", o),
      2);
  EXPECT_EQ(parse({"--help"}, "gn", o), 0);
}

TEST(RequireAgent, NamesTheIdAndTheRole) {
  const std::vector<core::AgentSpec> agents{{"sn0", "sn"}, {"gn0", "gn"}};
  AgentProcessOptions o;
  o.role = "sn";
  o.id = "sn0";
  EXPECT_NO_THROW(require_agent(agents, o));
  o.id = "gn0";
  try {
    require_agent(agents, o);
    FAIL() << "gn0 is not an sn";
  } catch (const WrongAgentError& e) {
    EXPECT_STREQ(e.what(), "'gn0' is not a sn of this mission");
  }
  o.id = "sn9";
  EXPECT_THROW(require_agent(agents, o), WrongAgentError);
}

}  // namespace
}  // namespace covernet::process
