// The Discovery Server client profile `covernet run` writes for large missions.
#include <gtest/gtest.h>

#include <string>

#include "launch/local_discovery_server.hpp"

namespace covernet::cli {
namespace {

std::string discovery_config_of(const std::string& profile) {
  const auto begin = profile.find("<discovery_config>");
  const auto end = profile.find("</discovery_config>");
  if (begin == std::string::npos || end == std::string::npos || end < begin) return "";
  return profile.substr(begin, end - begin);
}

// Fast DDS 2.9 matches a client's endpoints with the server's only when this
// period's timer fires (450 ms by default), so it bounds every client's start.
TEST(LocalDiscoveryServer, ClientAnnouncesItselfEvery50msUntilMatched) {
  const std::string config = discovery_config_of(localhost_client_profile(11811));
  ASSERT_FALSE(config.empty());
  EXPECT_NE(config.find("<discoveryProtocol>CLIENT</discoveryProtocol>"), std::string::npos);
  EXPECT_NE(config.find("<clientAnnouncementPeriod><sec>0</sec><nanosec>50000000</nanosec>"
                        "</clientAnnouncementPeriod>"),
            std::string::npos)
      << config;
  EXPECT_NE(config.find("<port>11811</port>"), std::string::npos);
}

// The server keeps Fast DDS's routine period: a shorter one cost CPU per step.
TEST(LocalDiscoveryServer, ServerKeepsTheDefaultRoutinePeriod) {
  const std::string config = discovery_config_of(localhost_server_profile(11811));
  ASSERT_FALSE(config.empty());
  EXPECT_NE(config.find("<discoveryProtocol>SERVER</discoveryProtocol>"), std::string::npos);
  EXPECT_EQ(config.find("clientAnnouncementPeriod"), std::string::npos);
}

}  // namespace
}  // namespace covernet::cli
