#include "launch/one_host_limit.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "area/area_mission.hpp"
#include "area/area_scenario.hpp"
#include "netns/netns_plan.hpp"

namespace covernet::cli {
namespace {

using ::testing::HasSubstr;

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> agent_ids(std::size_t n) {
  std::vector<std::string> ids;
  for (std::size_t i = 0; i < n; ++i) ids.push_back("sn" + std::to_string(i));
  return ids;
}

TEST(OneHostLimit, TheLimitIsWhatTheDefaultProfilesDiscoveryReaches) {
  const std::string xml = text_of(COVERNET_SOURCE_DIR "/deploy/fastdds/covernet-localhost.xml");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(xml, m, std::regex("<maxInitialPeersRange>([0-9]+)</maxInitialPeersRange>")));
  EXPECT_EQ(std::stoul(m[1].str()), kParticipantsPerHost);
}

TEST(OneHostLimit, ARunHasOneProcessPerAgentAndTheClock) { EXPECT_EQ(run_processes(6), 7u); }

TEST(OneHostLimit, OneHostRunsUpToTheLimitAndRefusesOneMore) {
  EXPECT_EQ(too_large_for_one_host(kParticipantsPerHost - 1, false), "");
  const std::string why = too_large_for_one_host(kParticipantsPerHost, false);
  EXPECT_THAT(why, HasSubstr("needs 121 DDS participants on this host (120 agent processes and the "
                             "launcher's clock), more than the 120 one host runs in one domain"));
  EXPECT_THAT(why, HasSubstr("run it across several hosts"));
  EXPECT_THAT(why, HasSubstr("Discovery Server"));
  EXPECT_THAT(why, HasSubstr("covernet run --no-spawn"));
  EXPECT_THAT(why, HasSubstr("docs/deploy.md"));
}

TEST(OneHostLimit, WithNetnsTheLimitIsWhatTheNetworkPlanHasAddressesFor) {
  const std::size_t limit = one_host_limit(true);
  EXPECT_GT(limit, kParticipantsPerHost) << "one participant per namespace: ports are no limit there";
  EXPECT_NO_THROW(plan_netns(4242, agent_ids(limit - 1))) << "the clock takes one host";
  EXPECT_THROW(plan_netns(4242, agent_ids(limit)), std::invalid_argument);
  EXPECT_EQ(too_large_for_one_host(limit - 1, true), "");
  EXPECT_THAT(too_large_for_one_host(limit, true),
              HasSubstr("needs " + std::to_string(limit + 1) + " hosts (" + std::to_string(limit) +
                        " agent processes and the launcher's clock), more than the " + std::to_string(limit) +
                        " the --netns subnet 10.77.0.0/24 has addresses for"));
}

TEST(OneHostLimit, SixteenBySixteenSubAreasAreTooManyForOneHost) {
  const core::AreaMission mission(
      core::load_area_scenario_file(COVERNET_SOURCE_DIR "/tests/integration/scenarios/large-split16.yaml"));
  EXPECT_EQ(mission.agents().size(), 259u) << "256 SNs, GN, gateway, ground station";
  EXPECT_THAT(too_large_for_one_host(mission.agents().size(), false),
              HasSubstr("needs 260 DDS participants"));
  EXPECT_THAT(too_large_for_one_host(mission.agents().size(), true), HasSubstr("needs 260 hosts"));
}

}  // namespace
}  // namespace covernet::cli
