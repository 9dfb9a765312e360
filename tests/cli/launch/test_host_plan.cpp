#include "launch/host_plan.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace covernet::cli {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// An area mission's agents: n SNs, g GNs, the gateway and the ground station.
std::vector<core::AgentSpec> mission(int sns, int gns = 1) {
  std::vector<core::AgentSpec> agents;
  for (int i = 0; i < sns; ++i) agents.push_back({"sn" + std::to_string(i), "sn"});
  for (int i = 0; i < gns; ++i) agents.push_back({"gn" + std::to_string(i), "gn"});
  agents.push_back({"gateway", "gateway"});
  agents.push_back({"ground_station", "ground_station"});
  return agents;
}

HostPlan parse(const std::string& yaml, const std::vector<core::AgentSpec>& agents, bool server = true) {
  return parse_host_plan(yaml, "hosts.yaml", agents, server);
}

std::string error_of(const std::string& yaml, const std::vector<core::AgentSpec>& agents, bool server = true) {
  try {
    parse(yaml, agents, server);
  } catch (const HostPlanError& e) {
    return e.what();
  }
  return "";
}

TEST(HostPlan, PlacesIdsRangesAndRolesAndPutsTheClockWithTheGroundStation) {
  const HostPlan p = parse(
      "hosts:\n"
      "  - {name: m0, agents: [ground_station, gateway]}\n"
      "  - {name: m1, agents: [sn0-sn3, sn7]}\n"
      "  - {name: m2, agents: [sn4-sn6], roles: [gn]}\n",
      mission(8, 2));
  ASSERT_EQ(p.hosts.size(), 3u);
  EXPECT_EQ(p.hosts[0].name, "m0");
  EXPECT_THAT(p.hosts[1].agents, ElementsAre("sn0", "sn1", "sn2", "sn3", "sn7"));
  EXPECT_THAT(p.hosts[2].agents, ElementsAre("sn4", "sn5", "sn6", "gn0", "gn1"));
  EXPECT_EQ(p.host_of_agent("gn1"), "m2");
  EXPECT_EQ(p.clock_host, "m0");
}

TEST(HostPlan, TheClockGoesWhereThePlanSays) {
  const HostPlan p = parse("clock: b\nhosts:\n  - {name: a, roles: [sn, gn]}\n  - {name: b, roles: [gateway, ground_station]}\n",
                           mission(2));
  EXPECT_EQ(p.clock_host, "b");
  EXPECT_THAT(error_of("clock: c\nhosts:\n  - {name: a, roles: [sn, gn, gateway, ground_station]}\n", mission(2)),
              HasSubstr("hosts.yaml: clock: host 'c' is not one of the plan's hosts"));
}

TEST(HostPlan, AnUnknownAgentIsNamed) {
  EXPECT_THAT(error_of("hosts:\n  - {name: m0, agents: [sn9]}\n", mission(2)),
              HasSubstr("hosts.yaml: host m0: agent 'sn9' is not in the scenario"));
  EXPECT_THAT(error_of("hosts:\n  - {name: m0, agents: [sn0-sn4]}\n", mission(2)),
              HasSubstr("host m0: range 'sn0-sn4' names agent 'sn2', which is not in the scenario"));
  EXPECT_THAT(error_of("hosts:\n  - {name: m0, agents: [sn3-sn1]}\n", mission(4)),
              HasSubstr("'sn3-sn1' is neither an agent of the scenario nor a range like sn0-sn63"));
  EXPECT_THAT(error_of("hosts:\n  - {name: m0, roles: [camera]}\n", mission(1)),
              HasSubstr("host m0: role 'camera' matches no agent"));
}

TEST(HostPlan, AnAgentPlacedTwiceIsNamedWithBothHosts) {
  EXPECT_THAT(error_of("hosts:\n  - {name: m0, roles: [sn, gn, gateway, ground_station]}\n"
                       "  - {name: m1, agents: [sn1]}\n",
                       mission(2)),
              HasSubstr("hosts.yaml: agent sn1 is placed twice: on host m0 and on host m1"));
  EXPECT_THAT(error_of("hosts:\n  - {name: m0, agents: [sn0-sn1, sn1]}\n", mission(2)),
              HasSubstr("agent sn1 is placed twice: on host m0 (twice)"));
}

TEST(HostPlan, AgentsPlacedNowhereAreListed) {
  EXPECT_THAT(error_of("hosts:\n  - {name: m0, roles: [sn]}\n", mission(2)),
              HasSubstr("hosts.yaml: 3 agents are placed on no host: gn0, gateway, ground_station"));
  EXPECT_THAT(error_of("hosts:\n  - {name: m0, roles: [gn, gateway, ground_station]}\n", mission(20)),
              HasSubstr("20 agents are placed on no host: sn0, sn1, sn2, sn3, sn4, sn5, sn6, sn7 and 12 more"));
}

TEST(HostPlan, AHostOverTheOneHostLimitIsNamedWithItsCount) {
  // 119 SNs and the clock fit; the Discovery Server is with the ground station elsewhere.
  EXPECT_NO_THROW(parse("clock: big\nhosts:\n  - {name: big, roles: [sn]}\n"
                        "  - {name: rest, roles: [gn, gateway, ground_station]}\n",
                        mission(119)));
  EXPECT_THAT(error_of("clock: big\nhosts:\n  - {name: big, roles: [sn]}\n"
                       "  - {name: rest, roles: [gn, gateway, ground_station]}\n",
                       mission(120)),
              HasSubstr("host big runs 121 DDS participants (120 agents and the launcher's clock), more "
                        "than the 120 one host runs"));
  // The ground station's host also holds the Discovery Server and (by default) the clock.
  const std::string two_extra = "hosts:\n  - {name: m0, roles: [sn, gn, gateway, ground_station]}\n";
  EXPECT_NO_THROW(parse(two_extra, mission(115)));
  EXPECT_THAT(error_of(two_extra, mission(116)), HasSubstr("host m0 runs 121 DDS participants (119 agents, the launcher's clock and the "
                                                         "Discovery Server)"));
  EXPECT_NO_THROW(parse(two_extra, mission(116), /*server=*/false));
}

TEST(HostPlan, MalformedPlansSayWhatIsWrong) {
  EXPECT_THAT(error_of("hosts: []\n", mission(1)), HasSubstr("hosts.yaml: the plan has no hosts: list"));
  EXPECT_THAT(error_of("[1, 2]\n", mission(1)), HasSubstr("the plan must be a map"));
  EXPECT_THAT(error_of("hosts:\n  - {name: m0, agent: [sn0]}\n", mission(1)),
              HasSubstr("hosts[0]: unknown key 'agent'"));
  EXPECT_THAT(error_of("hosts:\n  - {agents: [sn0]}\n", mission(1)), HasSubstr("hosts[0]: no name"));
  EXPECT_THAT(error_of("hosts:\n  - {name: m/0, agents: [sn0]}\n", mission(1)),
              HasSubstr("host name 'm/0' must be 1-40 letters"));
  EXPECT_THAT(error_of("hosts:\n  - {name: a, roles: [sn]}\n  - {name: a, roles: [gn]}\n", mission(1)),
              HasSubstr("host a is listed twice"));
  EXPECT_THAT(error_of("hosts:\n  - {name: a}\n", mission(1)), HasSubstr("host a runs no agent"));
  EXPECT_THAT(error_of("hosts:\n  - {name: a, agents: sn0}\n", mission(1)), HasSubstr("host a: agents must be a list"));
  EXPECT_THAT(error_of("hosts: [\n", mission(1)), HasSubstr("hosts.yaml: not a valid host plan"));
  EXPECT_THAT(error_of("hosts:\n  - {name: a, roles: [sn]}\nswarm: 1\n", mission(1)),
              HasSubstr("the plan: unknown key 'swarm'"));
}

TEST(HostPlan, AMissingFileIsNamed) {
  EXPECT_THROW(load_host_plan("/nonexistent/hosts.yaml", mission(1), true), HostPlanError);
}

}  // namespace
}  // namespace covernet::cli
