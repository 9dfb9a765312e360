#include "netns/netns_plan.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

namespace covernet::cli {
namespace {

TEST(NetnsPlan, ClockFirstThenAgentsWithConsecutiveAddresses) {
  const NetnsPlan p = plan_netns(4242, {"sn0", "gn0", "ground_station"});
  ASSERT_EQ(p.hosts.size(), 4u);
  EXPECT_EQ(p.hosts[0].name, kClockHost);
  EXPECT_EQ(p.hosts[0].address, "10.77.0.1");
  EXPECT_EQ(p.host("gn0").address, "10.77.0.3");
  EXPECT_EQ(p.host("ground_station").netns, "covernet-4242-ground_station");
  EXPECT_EQ(p.switch_netns, "covernet-4242-switch");
  EXPECT_EQ(p.cidr(p.host("sn0")), "10.77.0.2/24");
  EXPECT_THROW(p.host("nobody"), std::out_of_range);
}

TEST(NetnsPlan, InterfaceNamesFitTheKernelLimitAndAreUnique) {
  std::vector<std::string> agents;
  for (int i = 0; i < 40; ++i) agents.push_back("sn" + std::to_string(i));
  const NetnsPlan p = plan_netns(4194304, agents);  // the largest Linux pid
  std::set<std::string> names;
  for (const NetnsHost& h : p.hosts) {
    EXPECT_LE(h.veth.size(), 15u) << h.veth;
    EXPECT_TRUE(names.insert(h.veth).second) << h.veth;
  }
}

TEST(NetnsPlan, RefusesTooSmallSubnetsAndRepeatedNames) {
  EXPECT_THROW(plan_netns(1, {"a", "b", "c"}, "10.77.0.0/30"), std::invalid_argument);
  EXPECT_NO_THROW(plan_netns(1, {"a"}, "10.77.0.0/30"));
  EXPECT_THROW(plan_netns(1, {"a", "a"}), std::invalid_argument);
  EXPECT_THROW(plan_netns(1, {"clock"}), std::invalid_argument);
  EXPECT_THROW(plan_netns(1, {"switch"}), std::invalid_argument);
}

TEST(NetnsPlan, AHostPlanGetsOneNamespacePerHostAndFindsHostsByTheirAgents) {
  const NetnsPlan p = plan_netns_hosts(42, {"m0", "m1"}, {{"sn0", "m1"}, {"ground_station", "m0"}, {"clock", "m0"}});
  ASSERT_EQ(p.hosts.size(), 2u);
  EXPECT_EQ(p.hosts[0].netns, "covernet-42-m0");
  EXPECT_EQ(p.hosts[1].address, "10.77.0.2");
  EXPECT_EQ(p.host("sn0").name, "m1");
  EXPECT_EQ(p.host(kClockHost).netns, "covernet-42-m0");
  EXPECT_THROW(p.host("sn1"), std::out_of_range);
  EXPECT_THROW(plan_netns_hosts(42, {"m0"}, {{"sn0", "m9"}}), std::invalid_argument);
}

TEST(NetnsPlan, ParsesSubnetsAndRejectsBadOnes) {
  const Ipv4Subnet s = parse_subnet("10.77.0.0/24");
  EXPECT_TRUE(s.contains(0x0A4D0005));   // 10.77.0.5
  EXPECT_FALSE(s.contains(0x0A4D0105));  // 10.77.1.5
  EXPECT_EQ(s.size(), 256u);
  for (const char* bad : {"10.77.0.0", "10.77.0/24", "10.77.0.300/24", "10.77.0.1/24", "10.77.0.0/33",
                          "10.77.0.0/24x", "a.b.c.d/24", "10.77.0.0/"}) {
    EXPECT_THROW(parse_subnet(bad), std::invalid_argument) << bad;
  }
}

TEST(NetnsPlan, RunIdIsReadBackOnlyFromOurNames) {
  EXPECT_EQ(netns_run_id("covernet-4242-gn0"), 4242);
  EXPECT_EQ(netns_run_id(plan_netns(77, {"sn0"}).switch_netns), 77);
  EXPECT_EQ(netns_run_id("covernet-abc-gn0"), std::nullopt);
  EXPECT_EQ(netns_run_id("covernet--gn0"), std::nullopt);
  EXPECT_EQ(netns_run_id("covernet-12"), std::nullopt);
  EXPECT_EQ(netns_run_id("other-12-gn0"), std::nullopt);
}

}  // namespace
}  // namespace covernet::cli
