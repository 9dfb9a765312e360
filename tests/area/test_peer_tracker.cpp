// PeerTracker: where each peer is, from its latest telemetry segment, and
// that a restarted agent gets the same knowledge back from its saved state.
#include "area/peer_tracker.hpp"

#include <gtest/gtest.h>

#include <limits>

using namespace covernet::core;

namespace {

Telemetry leg(double t0, double t1, Vec3 from, Vec3 to) {
  return Telemetry{"gn", MotionSegment{t0, t1, from, to}, "patrol"};
}

}  // namespace

TEST(PeerTracker, UnknownPeerHasNoPosition) {
  PeerTracker peers;
  EXPECT_FALSE(peers.knows("gn0"));
  EXPECT_FALSE(peers.position_at("gn0", 0.0).has_value());
  EXPECT_EQ(peers.known_until("gn0"), 0.0);
}

TEST(PeerTracker, InterpolatesTheLatestSegmentAndClampsOutsideIt) {
  PeerTracker peers;
  peers.update("gn0", leg(10.0, 20.0, {0, 0, 0}, {100, 50, 0}));
  ASSERT_TRUE(peers.knows("gn0"));
  EXPECT_EQ(*peers.position_at("gn0", 15.0), (Vec3{50, 25, 0}));
  EXPECT_EQ(*peers.position_at("gn0", 20.0), (Vec3{100, 50, 0}));
  EXPECT_EQ(*peers.position_at("gn0", 5.0), (Vec3{0, 0, 0}));      // before: its start
  EXPECT_EQ(*peers.position_at("gn0", 99.0), (Vec3{100, 50, 0}));  // after: its end
  EXPECT_EQ(peers.known_until("gn0"), 20.0);
}

TEST(PeerTracker, ANewSegmentReplacesTheOldOnePerPeer) {
  PeerTracker peers;
  peers.update("gn0", leg(0.0, 10.0, {0, 0, 0}, {10, 0, 0}));
  peers.update("sn1", leg(0.0, 10.0, {5, 5, 0}, {5, 5, 0}));
  peers.update("gn0", leg(10.0, 30.0, {10, 0, 0}, {10, 20, 0}));
  EXPECT_EQ(*peers.position_at("gn0", 20.0), (Vec3{10, 10, 0}));
  EXPECT_EQ(*peers.position_at("gn0", 5.0), (Vec3{10, 0, 0}));  // the old leg is gone
  EXPECT_EQ(peers.known_until("gn0"), 30.0);
  EXPECT_EQ(*peers.position_at("sn1", 20.0), (Vec3{5, 5, 0}));
}

TEST(PeerTracker, SavedStateRestoresEveryPeerExactly) {
  const double inf = std::numeric_limits<double>::infinity();
  PeerTracker peers;
  peers.update("gn0", leg(0.0, inf, {512, 512, 0}, {512, 512, 0}));  // a hovering GN: no further segment
  peers.update("sn2", leg(3.25, 7.75, {1.0 / 3.0, 2, 0}, {9, 8.5, 1}));
  PeerTracker restored;
  restored.update("stale", leg(0.0, 1.0, {1, 1, 1}, {1, 1, 1}));
  restored.restore(nlohmann::json::parse(peers.to_json().dump()));
  EXPECT_FALSE(restored.knows("stale"));
  for (const char* id : {"gn0", "sn2"}) {
    ASSERT_TRUE(restored.knows(id)) << id;
    EXPECT_EQ(restored.known_until(id), peers.known_until(id)) << id;
    for (double t : {0.0, 3.25, 5.0, 7.75, 1e6}) {
      EXPECT_EQ(*restored.position_at(id, t), *peers.position_at(id, t)) << id << " t " << t;
    }
  }
}
