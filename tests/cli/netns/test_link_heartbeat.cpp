#include "netns/link_heartbeat.hpp"

#include <gtest/gtest.h>

namespace covernet::cli {
namespace {

HostLink capped(double bytes_per_second) {
  HostLink l{"sn_gn", "sn0", "gn0", {}};
  l.spec.bandwidth = bytes_per_second;
  return l;
}

TEST(LinkHeartbeat, UncappedLinksKeepTheDefault) {
  EXPECT_EQ(heartbeat_ms_for_links({}, 10), 10u);
  HostLink lossy{"gn_gateway", "gn0", "gateway", {}};
  lossy.spec.packet_loss = 0.3;
  EXPECT_EQ(heartbeat_ms_for_links({lossy}, 10), 10u);
}

TEST(LinkHeartbeat, HeartbeatsAndAnswersStayWithinAQuarterOfTheSmallestCap) {
  // 200 bytes per heartbeat round trip, a quarter of 20 kB/s: one per 40 ms.
  EXPECT_EQ(heartbeat_ms_for_links({capped(20000)}, 10), 40u);
  EXPECT_EQ(heartbeat_ms_for_links({capped(125000), capped(20000), capped(1e6)}, 10), 40u);
  EXPECT_EQ(heartbeat_ms_for_links({capped(1000)}, 10), 800u);
  // Fast links never go below the default; odd caps round up.
  EXPECT_EQ(heartbeat_ms_for_links({capped(125000)}, 10), 10u);
  EXPECT_EQ(heartbeat_ms_for_links({capped(30000)}, 10), 27u);
}

}  // namespace
}  // namespace covernet::cli
