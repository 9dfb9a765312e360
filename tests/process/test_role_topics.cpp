// The role table of permissions: each process may publish and subscribe what
// its code creates, and the topics that carry authority (clock ticks, status)
// only where that authority lives. Patterns are matched as Fast DDS does (fnmatch).
#include <fnmatch.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "core/step/agent_roles.hpp"
#include "dds/topic_names.hpp"
#include "process/role_topics.hpp"

namespace covernet::process {
namespace {

namespace topic = dds::topic;
using ::testing::ElementsAre;

bool allows(const std::vector<std::string>& patterns, const std::string& name) {
  return std::any_of(patterns.begin(), patterns.end(), [&](const std::string& p) {
    return fnmatch(p.c_str(), name.c_str(), FNM_NOESCAPE) == 0;
  });
}

const std::vector<core::AgentSpec> kAgents{{"sn0", core::kSnRole},
                                           {"gn0", core::kGnRole},
                                           {"gateway", core::kGatewayRole},
                                           {"cam1", core::kRopeCameraRole},
                                           {"uav0", core::kScatterDroneRole},
                                           {"ground_station", core::kGroundStationRole}};

TEST(RoleTopics, EveryAgentMayWriteItsStepTrafficToAnyRecipient) {
  for (const core::AgentSpec& a : kAgents) {
    const RoleTopics t = agent_topics(a);
    for (const core::AgentSpec& to : kAgents)
      EXPECT_TRUE(allows(t.publish, topic::envelope_to(to.id))) << a.id;
    EXPECT_TRUE(allows(t.publish, std::string(topic::step_done))) << a.id;
    EXPECT_TRUE(allows(t.publish, std::string(topic::agent_alive))) << a.id;
    EXPECT_TRUE(allows(t.subscribe, topic::clock_tick_to(a.id))) << a.id;
    EXPECT_TRUE(allows(t.subscribe, topic::envelope_to(a.id))) << a.id;
  }
}

TEST(RoleTopics, OnlyTheClockMayTick) {
  for (const core::AgentSpec& a : kAgents) {
    EXPECT_FALSE(allows(agent_topics(a).publish, topic::clock_tick_to("sn0"))) << a.id;
  }
  EXPECT_TRUE(allows(clock_topics().publish, topic::clock_tick_to("sn0")));
  EXPECT_TRUE(allows(clock_topics().publish, topic::envelope_to("gn0"))) << "AgentLost notices";
  EXPECT_THAT(clock_topics().subscribe,
              ElementsAre(std::string(topic::step_done), std::string(topic::agent_alive)));
}

TEST(RoleTopics, AFieldAgentReadsOnlyItsOwnTicksAndEnvelopes) {
  const RoleTopics sn = agent_topics({"sn0", core::kSnRole});
  EXPECT_THAT(sn.subscribe, ElementsAre(topic::clock_tick_to("sn0"), topic::envelope_to("sn0")));
  EXPECT_FALSE(allows(sn.subscribe, topic::envelope_to("sn1")));
  EXPECT_FALSE(allows(sn.subscribe, std::string(topic::step_done)));
  EXPECT_FALSE(allows(sn.publish, std::string(topic::mscr_status)));
}

TEST(RoleTopics, OnlyTheGroundStationPublishesStatusAndWatchesEveryEnvelope) {
  for (const core::AgentSpec& a : kAgents) {
    const bool station = a.role == core::kGroundStationRole;
    const RoleTopics t = agent_topics(a);
    for (std::string_view status : {topic::mscr_status, topic::coverage_status, topic::link_status}) {
      EXPECT_EQ(allows(t.publish, std::string(status)), station) << a.id << " " << status;
    }
    EXPECT_EQ(allows(t.subscribe, topic::envelope_to("sn0")), station || a.id == "sn0") << a.id;
    EXPECT_EQ(allows(t.subscribe, std::string(topic::step_done)), station) << a.id;
  }
}

TEST(RoleTopics, AMissionHasItsAgentsThenTheClockAndTheDiscoveryServer) {
  const std::vector<MissionProcess> p = mission_processes(kAgents);
  ASSERT_EQ(p.size(), kAgents.size() + 2);
  EXPECT_EQ(p[0].id, "sn0");
  EXPECT_EQ(p[0].role, core::kSnRole);
  EXPECT_EQ(p[kAgents.size()].id, kClockProcessId);
  EXPECT_EQ(p[kAgents.size() + 1].id, kDiscoveryServerProcessId);
  EXPECT_TRUE(p.back().topics.publish.empty());
  EXPECT_TRUE(p.back().topics.subscribe.empty());
}

}  // namespace
}  // namespace covernet::process
