#include "netns/planned_host_links.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace covernet::cli {
namespace {

using ::testing::HasSubstr;

const std::map<std::string, std::string> kHostOf{
    {"sn0", "m1"}, {"sn1", "m1"}, {"sn2", "m2"}, {"gn0", "m0"}, {"gateway", "m0"}, {"ground_station", "m0"}};

core::LinkSpec lossy(double packet_loss) {
  core::LinkSpec s;
  s.packet_loss = packet_loss;
  return s;
}

std::string error_of(const std::vector<HostLink>& links) {
  try {
    links_between_hosts(links, kHostOf);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(PlannedHostLinks, LinksBetweenHostsBecomeOneLinkPerHostPair) {
  const auto out = links_between_hosts({{"sn_gn", "sn0", "gn0", lossy(0.1)},
                                        {"sn_gn", "sn1", "gn0", lossy(0.1)},
                                        {"sn_gn", "sn2", "gn0", lossy(0.1)}},
                                       kHostOf);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].a, "m0");
  EXPECT_EQ(out[0].b, "m1");
  EXPECT_EQ(out[1].b, "m2");
  EXPECT_DOUBLE_EQ(out[1].spec.packet_loss, 0.1);
}

TEST(PlannedHostLinks, AnUnimpairedLinkInsideOneHostIsDropped) {
  core::LinkSpec clean;
  clean.loss = 0.3;  // the contact model's loss is the agents' own, no real packet's
  EXPECT_TRUE(links_between_hosts({{"gn_gateway", "gn0", "gateway", clean}}, kHostOf).empty());
}

TEST(PlannedHostLinks, AnImpairedLinkInsideOneHostIsRefusedByName) {
  core::LinkSpec outage;
  outage.outages.push_back({10.0, 20.0});
  EXPECT_THAT(error_of({{"gn_gateway", "gn0", "gateway", outage}}),
              HasSubstr("link gn_gateway (gn0 - gateway) has packet_loss, bandwidth or outages, but both "
                        "agents run on host m0"));
  core::LinkSpec capped;
  capped.bandwidth = 20000;
  EXPECT_THAT(error_of({{"sn_gn", "sn0", "sn1", capped}}), HasSubstr("run on host m1"));
}

TEST(PlannedHostLinks, DifferentImpairmentsBetweenOneHostPairAreRefused) {
  EXPECT_THAT(error_of({{"sn_gn", "sn0", "gn0", lossy(0.1)}, {"sn_gn", "sn1", "gn0", lossy(0.2)}}),
              HasSubstr("links sn_gn (sn0 - gn0) and sn_gn (sn1 - gn0) both run between hosts m0 and m1"));
  EXPECT_EQ(error_of({{"sn_gn", "sn0", "gn0", lossy(0.1)}, {"sn_gn", "sn1", "gn0", lossy(0.1)}}), "");
}

}  // namespace
}  // namespace covernet::cli
