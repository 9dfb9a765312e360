#include "netns/packet_loss_rules.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "area/area_host_links.hpp"
#include "area/area_mission.hpp"
#include "core/scenario/yaml_reader.hpp"
#include "netns/netns_fastdds_profile.hpp"

namespace covernet::cli {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(NftRuleset, ReplacesTheTableAtomicallyAndDropsAtRandomPerPeer) {
  const std::string s = nft_ruleset({PeerRule{"10.77.0.3", 0.3, 0, false}});
  // Declare, delete, recreate: one transaction that also works the first time.
  EXPECT_EQ(s.find("table inet covernet {}\ndelete table inet covernet\ntable inet covernet {"), 0u) << s;
  EXPECT_TRUE(contains(s, "type filter hook output priority 0; policy accept;")) << s;
  EXPECT_TRUE(contains(s, "ip daddr 10.77.0.3 numgen random mod 1000 < 300 counter drop")) << s;
  EXPECT_FALSE(contains(s, "limit rate")) << s;
}

TEST(NftRuleset, OutageDropsEverythingAndBandwidthCapsBytes) {
  const std::string s =
      nft_ruleset({PeerRule{"10.77.0.4", 0.3, 0, true}, PeerRule{"10.77.0.5", 0.0, 125000, false}});
  EXPECT_TRUE(contains(s, "ip daddr 10.77.0.4 counter drop\n")) << s;
  EXPECT_FALSE(contains(s, "10.77.0.4 numgen")) << s;
  EXPECT_TRUE(contains(s, "ip daddr 10.77.0.5 limit rate over 125000 bytes/second counter drop")) << s;
  EXPECT_FALSE(contains(s, "10.77.0.5 numgen")) << s;
}

TEST(NftRuleset, EmptyRulesLeaveAnEmptyChainAndBadLossIsRefused) {
  const std::string s = nft_ruleset({});
  EXPECT_FALSE(contains(s, "ip daddr")) << s;
  EXPECT_TRUE(contains(s, "chain output")) << s;
  EXPECT_THROW(nft_ruleset({PeerRule{"10.77.0.3", 1.0, 0, false}}), std::invalid_argument);
  EXPECT_THROW(nft_ruleset({PeerRule{"10.77.0.3", -0.1, 0, false}}), std::invalid_argument);
}

TEST(NftRuleset, DroppedPacketsSumTheCounters) {
  EXPECT_EQ(
      dropped_packets("ip daddr 10.77.0.3 numgen random mod 1000 < 300 counter packets 12 bytes 3400 drop\n"
                      "ip daddr 10.77.0.4 counter packets 5 bytes 1 drop\n"),
      17u);
  EXPECT_EQ(dropped_packets("table inet covernet {}"), 0u);
}

TEST(NftRuleset, CountedPeersComeFirstWithoutAVerdict) {
  const std::string s = nft_ruleset({PeerRule{"10.77.0.3", 0.3, 0, false}}, {"10.77.0.3", "10.77.0.4"});
  const std::size_t count = s.find("    ip daddr 10.77.0.3 counter\n");
  ASSERT_NE(count, std::string::npos) << s;
  EXPECT_LT(count, s.find("numgen")) << s;  // counted before any drop
  EXPECT_TRUE(contains(s, "    ip daddr 10.77.0.4 counter\n")) << s;
}

TEST(NftRuleset, PeerPacketsSplitSentFromDropped) {
  // As `nft list table inet covernet` prints nft_ruleset's rules.
  const std::string listing =
      "table inet covernet {\n"
      "\tchain output {\n"
      "\t\ttype filter hook output priority filter; policy accept;\n"
      "\t\tip daddr 10.77.0.3 counter packets 40 bytes 4000\n"
      "\t\tip daddr 10.77.0.4 counter packets 7 bytes 700\n"
      "\t\tip daddr 10.77.0.3 numgen random mod 1000 < 300 counter packets 12 bytes 1200 drop\n"
      "\t\tip daddr 10.77.0.3 limit rate over 125000 bytes/second counter packets 3 bytes 300 drop\n"
      "\t}\n}\n";
  const auto p = peer_packets(listing);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p.at("10.77.0.3").sent, 40u);
  EXPECT_EQ(p.at("10.77.0.3").dropped, 15u);
  EXPECT_EQ(p.at("10.77.0.4").sent, 7u);
  EXPECT_EQ(p.at("10.77.0.4").dropped, 0u);
  EXPECT_EQ(dropped_packets(listing), 15u);  // the counting rules are not drops
  EXPECT_TRUE(peer_packets("").empty());
}

TEST(HostLinks, BothEndsOfEveryLinkCountTheirPackets) {
  const std::vector<HostLink> links{{"sn_gn", "sn0", "gn0", {}}, {"sn_gn", "sn1", "gn0", {}}};
  const std::map<std::string, std::string> address{
      {"sn0", "10.0.0.2"}, {"sn1", "10.0.0.3"}, {"gn0", "10.0.0.4"}};
  const auto peers = counted_peers(links, address);
  EXPECT_EQ(peers.at("sn0"), (std::vector<std::string>{"10.0.0.4"}));
  EXPECT_EQ(peers.at("gn0"), (std::vector<std::string>{"10.0.0.2", "10.0.0.3"}));
}

// A small valid mission plus `links` (the YAML after the base).
core::AreaScenario scenario_from(const std::string& links) {
  return core::load_area_scenario(
      core::YamlReader::parse("area: {side: 256, depth: 3, split: 2}\n"
                              "sn: {policy: xy_sweep}\n"
                              "gn: {mode: mobile_intermittent, range: 90.5}\n" +
                              links));
}

TEST(HostLinks, WithSeveralGnsEachSnPairsWithItsOwnGnAndEveryGnWithTheGateway) {
  core::AreaScenario s = scenario_from("links:\n  sn_gn: {packet_loss: 0.3}\n");
  s.gn_count = 2;
  const core::AreaMission mission(s);
  const std::vector<HostLink> links = core::area_host_links(mission.agents(), s);
  ASSERT_EQ(links.size(), 4u + 2u + 1u);
  EXPECT_EQ(links[0].b, "gn0");
  EXPECT_EQ(links[1].b, "gn0");
  EXPECT_EQ(links[2].b, "gn1");
  EXPECT_EQ(links[3].b, "gn1");
  EXPECT_EQ(links[4].a, "gn0");
  EXPECT_EQ(links[5].a, "gn1");
  EXPECT_EQ(links[5].b, "gateway");
  std::map<std::string, std::string> address;
  int i = 2;
  for (const core::AgentSpec& a : mission.agents()) address[a.id] = "10.77.0." + std::to_string(i++);
  const auto rules = host_rules(links, address, std::vector<bool>(links.size(), false));
  // Each GN drops only towards its own two SNs.
  ASSERT_EQ(rules.at("gn1").size(), 2u);
  EXPECT_EQ(rules.at("gn1")[0].peer_address, address.at("sn2"));
  EXPECT_EQ(rules.at("sn3")[0].peer_address, address.at("gn1"));
}

TEST(HostLinks, EverySnPairsWithTheGnAndTheChainContinuesToTheGroundStation) {
  const core::AreaScenario s = scenario_from(
      "links:\n  sn_gn: {packet_loss: 0.3}\n  gn_gateway: {packet_loss: 0.2, bandwidth: 125000}\n");
  const core::AreaMission mission(s);
  const std::vector<HostLink> links = core::area_host_links(mission.agents(), s);
  ASSERT_EQ(links.size(), 6u);  // 4 SNs + GN-gateway + gateway-ground station
  EXPECT_EQ(links[0].link, "sn_gn");
  EXPECT_EQ(links[0].b, "gn0");
  EXPECT_DOUBLE_EQ(links[0].spec.packet_loss, 0.3);
  EXPECT_EQ(links[4].link, "gn_gateway");
  EXPECT_EQ(links[5].link, "gateway_ground");
  EXPECT_EQ(links[5].b, "ground_station");

  std::map<std::string, std::string> address;
  int i = 2;
  for (const core::AgentSpec& a : mission.agents()) address[a.id] = "10.77.0." + std::to_string(i++);
  const auto rules = host_rules(links, address, std::vector<bool>(links.size(), false));
  // Loss on both ends of each lossy link; the loss-free gateway-ground link adds nothing.
  ASSERT_EQ(rules.at("gn0").size(), 5u);
  ASSERT_EQ(rules.at("gateway").size(), 1u);
  EXPECT_EQ(rules.at("gateway")[0].peer_address, address.at("gn0"));
  EXPECT_EQ(rules.at("gateway")[0].bytes_per_second, 125000u);
  EXPECT_EQ(rules.count("ground_station"), 0u);
  EXPECT_EQ(rules.at("sn0")[0].peer_address, address.at("gn0"));

  std::vector<bool> down(links.size(), false);
  down[5] = true;
  const auto with_outage = host_rules(links, address, down);
  ASSERT_EQ(with_outage.at("ground_station").size(), 1u);
  EXPECT_TRUE(with_outage.at("ground_station")[0].down);
}

TEST(ScenarioPacketLoss, IsValidatedWithItsRange) {
  EXPECT_THROW(scenario_from("links:\n  sn_gn: {packet_loss: 0.95}\n"), core::ScenarioError);
  EXPECT_THROW(scenario_from("links:\n  sn_gn: {packet_loss: -0.1}\n"), core::ScenarioError);
  EXPECT_THROW(scenario_from("links:\n  gn_gateway: {bandwidth: 10}\n"), core::ScenarioError);
  try {
    scenario_from("links:\n  sn_gn: {packet_loss: 2}\n");
    FAIL() << "accepted packet_loss 2";
  } catch (const core::ScenarioError& e) {
    EXPECT_TRUE(contains(e.what(), "packet_loss")) << e.what();
  }
  EXPECT_DOUBLE_EQ(scenario_from("links:\n  gateway_ground: {packet_loss: 0.9}\n").gateway_ground.packet_loss,
                   0.9);
}

TEST(NetnsFastddsProfile, UdpOnlyOnTheHostAddressWithPeersOrServer) {
  NetnsProfileOptions o;
  o.own_address = "10.77.0.2";
  o.peer_addresses = {"10.77.0.1", "10.77.0.2", "10.77.0.3"};
  const std::string peers = netns_fastdds_profile(o);
  EXPECT_TRUE(contains(peers, "<useBuiltinTransports>false</useBuiltinTransports>"));
  EXPECT_FALSE(contains(peers, "SHM"));
  EXPECT_TRUE(contains(peers, "<interfaceWhiteList><address>10.77.0.2</address>"));
  EXPECT_TRUE(contains(peers, "<initialPeersList>"));
  EXPECT_TRUE(contains(peers, "<address>10.77.0.3</address>"));
  EXPECT_FALSE(contains(peers, "CLIENT"));
  EXPECT_FALSE(contains(peers, "239.255"));

  o.discovery = NetnsDiscovery::server;
  o.server_address = "10.77.0.8";
  const std::string server = netns_fastdds_profile(o);
  EXPECT_TRUE(contains(server, "<discoveryProtocol>CLIENT</discoveryProtocol>"));
  EXPECT_TRUE(contains(server, "<address>10.77.0.8</address><port>11811</port>"));
  EXPECT_TRUE(contains(server, kDiscoveryServerPrefix));
  EXPECT_FALSE(contains(server, "<initialPeersList>"));
  o.server_address.clear();
  EXPECT_THROW(netns_fastdds_profile(o), std::invalid_argument);

  const std::string ds = netns_discovery_server_profile("10.77.0.8");
  EXPECT_TRUE(contains(ds, "<discoveryProtocol>SERVER</discoveryProtocol>"));
  EXPECT_TRUE(contains(ds, std::string("<prefix>") + kDiscoveryServerPrefix + "</prefix>"));
  EXPECT_TRUE(contains(ds, "<interfaceWhiteList><address>10.77.0.8</address>"));
  EXPECT_TRUE(contains(ds, "<address>10.77.0.8</address><port>11811</port>"));
  EXPECT_FALSE(contains(ds, "SHM"));
}

}  // namespace
}  // namespace covernet::cli
