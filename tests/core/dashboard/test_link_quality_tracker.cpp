// LinkQualityTracker: per link, duplicates and custody delays from the bus's
// transfers and acks (in any order), the sender's counters, the real packets.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/dashboard/link_quality_tracker.hpp"

using namespace covernet::core;

namespace {

LinkQuality ends(const std::string& link, const std::string& a, const std::string& b) {
  LinkQuality q;
  q.link = link;
  q.a = a;
  q.b = b;
  return q;
}

LinkQualityTracker chain() {
  return LinkQualityTracker({ends("sn_gn", "sn0", "gn0"), ends("gn_gateway", "gn0", "gateway")}, 4);
}

Bundle bundle(const std::string& origin, std::uint64_t seq, double created) {
  Bundle b;
  b.id = {origin, seq};
  b.created = created;
  return b;
}

}  // namespace

TEST(LinkQualityTracker, DelayRunsFromHavingTheBundleToTheNextHopsCustody) {
  LinkQualityTracker t = chain();
  t.on_transfer("sn0", "gn0", bundle("sn0", 1, 10.0));
  t.on_ack("gn0", "sn0", {{"sn0", 1}}, 25.0);  // 15 s at the SN
  t.on_transfer("gn0", "gateway", bundle("sn0", 1, 10.0));
  t.on_ack("gateway", "gn0", {{"sn0", 1}}, 65.0);  // 40 s at the GN since its custody at 25
  EXPECT_DOUBLE_EQ(*t.links()[0].delay_p50, 15.0);
  EXPECT_DOUBLE_EQ(*t.links()[1].delay_p95, 40.0);
  EXPECT_EQ(t.links()[0].custody_passed, 1u);
  EXPECT_EQ(t.take_changed(), (std::vector<std::size_t>{0, 1}));
  EXPECT_TRUE(t.take_changed().empty());
}

TEST(LinkQualityTracker, InputsInAnyOrderGiveTheSameDelay) {
  LinkQualityTracker t = chain();
  // The GN's ack to the gateway's hop and the gateway's ack arrive before the SN's transfer.
  t.on_ack("gateway", "gn0", {{"sn0", 1}}, 65.0);
  t.on_ack("gn0", "sn0", {{"sn0", 1}}, 25.0);
  EXPECT_FALSE(t.links()[0].delay_p50.has_value());  // the SN's creation time is not known yet
  EXPECT_DOUBLE_EQ(*t.links()[1].delay_p50, 40.0);
  t.on_transfer("sn0", "gn0", bundle("sn0", 1, 10.0));
  EXPECT_DOUBLE_EQ(*t.links()[0].delay_p50, 15.0);
}

TEST(LinkQualityTracker, PercentilesCoverTheLastBundlesOfTheWindow) {
  LinkQualityTracker t = chain();  // window 4
  const double delays[] = {100, 1, 2, 3, 4};
  for (std::uint64_t i = 0; i < 5; ++i) {
    t.on_transfer("sn0", "gn0", bundle("sn0", i, 0.0));
    t.on_ack("gn0", "sn0", {{"sn0", i}}, delays[i]);
  }
  EXPECT_DOUBLE_EQ(*t.links()[0].delay_p50, 2.0);  // of 1, 2, 3, 4: the 100 has left the window
  EXPECT_DOUBLE_EQ(*t.links()[0].delay_p95, 4.0);
}

TEST(LinkQualityTracker, AgainReceivedCopiesAreDuplicatesAndCountersComeFromTheSender) {
  LinkQualityTracker t = chain();
  t.on_transfer("sn0", "gn0", bundle("sn0", 1, 0.0));
  t.on_transfer("sn0", "gn0", bundle("sn0", 1, 0.0));
  t.on_ack("gn0", "sn0", {{"sn0", 1}}, 5.0);
  t.on_ack("gn0", "sn0", {{"sn0", 1}}, 9.0);               // the second copy's ack changes nothing
  t.on_transfer("sn0", "gateway", bundle("sn0", 1, 0.0));  // no such link: ignored
  EXPECT_EQ(t.links()[0].duplicates, 1u);
  EXPECT_EQ(t.links()[0].custody_passed, 1u);
  EXPECT_DOUBLE_EQ(*t.links()[0].delay_p95, 5.0);

  AgentCounters c;
  c.transmissions = 7;
  c.retransmissions = 2;
  c.held = 3;
  c.peak_held = 5;
  t.take_changed();
  t.on_counters("gn0", c);
  EXPECT_EQ(t.take_changed(), (std::vector<std::size_t>{1}));  // the GN sends on gn0 -> gateway
  EXPECT_EQ(t.links()[1].bundles_sent, 7u);
  EXPECT_EQ(t.links()[1].retransmissions, 2u);
  EXPECT_EQ(t.links()[1].held, 3u);
  EXPECT_EQ(t.links()[1].peak_held, 5u);
  t.on_counters("gn0", c);
  EXPECT_TRUE(t.take_changed().empty());
}

TEST(LinkQualityTracker, RealPacketsGiveTheLoss) {
  LinkQualityTracker t = chain();
  EXPECT_FALSE(t.links()[0].packet_loss().has_value());
  t.on_packets({{"sn_gn", "sn0", "gn0", 200, 50}, {"gn_gateway", "gateway", "gn0", 0, 0}});
  EXPECT_DOUBLE_EQ(*t.links()[0].packet_loss(), 0.25);
  EXPECT_FALSE(t.links()[1].packet_loss().has_value());  // nothing sent yet
  const nlohmann::json j = to_json(t.links()[0]);
  EXPECT_EQ(j["link"], "sn_gn");
  EXPECT_EQ(j["packets_sent"], 200);
  EXPECT_EQ(j["packets_dropped"], 50);
  EXPECT_DOUBLE_EQ(j["packet_loss"].get<double>(), 0.25);
  EXPECT_TRUE(j["delay_p50"].is_null());
}

TEST(LinkPackets, RoundTripThroughTheFileAndMergeIntoSummaryLinks) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("covernet-link-packets-" + std::to_string(getpid()));
  const auto path = dir / "dashboard" / "link_packets.json";
  EXPECT_TRUE(read_link_packets(path).empty());  // no --netns: no file
  const std::vector<LinkPackets> p{{"sn_gn", "sn0", "gn0", 10, 3}};
  write_link_packets(path, p);
  EXPECT_EQ(read_link_packets(path), p);
  const nlohmann::json merged = with_packets(nlohmann::json::array({{{"a", "gn0"}, {"b", "sn0"}}}), p);
  EXPECT_EQ(merged[0]["packets_sent"], 10);
  EXPECT_DOUBLE_EQ(merged[0]["packet_loss"].get<double>(), 0.3);
  std::ofstream(path) << "[{\"link\": 1}]";
  EXPECT_THROW(read_link_packets(path), std::runtime_error);
  std::filesystem::remove_all(dir);
}
