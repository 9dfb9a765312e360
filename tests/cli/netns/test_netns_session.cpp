// NetnsSession on a real (private) network: one namespace per host with its
// address and Fast DDS profile, commands wrapped to run there, the real-link
// rules loaded and changed as sim time crosses an outage, and nothing left
// when the session ends. Needs CAP_NET_ADMIN: the test binary runs inside
// tests/integration/netns_run.sh (private network, mount and /run/netns).
#include "netns/netns_session.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "core/step/agent_roles.hpp"
#include "launch/system_tool.hpp"

namespace covernet::cli {
namespace {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "covernet-netns-session-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

const std::vector<core::AgentSpec> kAgents = {{"sn0", core::kSnRole},
                                              {"gn0", core::kGnRole},
                                              {core::kGatewayId, core::kGatewayRole},
                                              {core::kGroundStationId, core::kGroundStationRole}};

std::vector<HostLink> links() {
  core::LinkSpec lossy;
  lossy.packet_loss = 0.25;
  lossy.outages = {core::Outage{10.0, 20.0}};
  core::LinkSpec ideal;
  return {{"sn_gn", "sn0", "gn0", lossy}, {"gn_gateway", "gn0", core::kGatewayId, ideal}};
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string netns_list() { return run_tool({"ip", "netns", "list"}).output; }

// The host's covernet nftables table, as nft lists it.
std::string rules_in(const NetnsSession& s, const std::string& host) {
  return run_tool(
             {"ip", "netns", "exec", s.plan().host(host).netns, "nft", "list", "table", "inet", "covernet"})
      .output;
}

// Whether a rule of `rules` (as `nft list` prints them) drops packets to `peer`.
bool drops_to(const std::string& rules, const std::string& peer) {
  std::istringstream lines(rules);
  for (std::string line; std::getline(lines, line);) {
    if (line.find("ip daddr " + peer + " ") != std::string::npos && line.find(" drop") != std::string::npos)
      return true;
  }
  return false;
}

NetnsSessionOptions options() {
  NetnsSessionOptions o;
  o.lockstep = false;  // outages follow sim time only, no wall-time cap
  return o;
}

}  // namespace

TEST(NetnsSession, GivesEveryHostANamespaceAnAddressAndAProfile) {
  TempDir dir;
  std::vector<std::string> namespaces;
  {
    NetnsSession s(kAgents, links(), dir.path(), options());
    const NetnsPlan& plan = s.plan();
    ASSERT_EQ(plan.hosts.size(), kAgents.size() + 1);
    EXPECT_EQ(plan.hosts[0].name, kClockHost);
    const std::string listed = netns_list();
    for (const NetnsHost& h : plan.hosts) {
      namespaces.push_back(h.netns);
      EXPECT_NE(listed.find(h.netns), std::string::npos) << h.netns << " in:\n" << listed;
      const fs::path profile = dir.path() / "netns" / (h.name + ".xml");
      ASSERT_TRUE(fs::exists(profile)) << profile;
      EXPECT_NE(read(profile).find(h.address), std::string::npos) << profile;
    }
    // A wrapped command runs in the agent's namespace, with its profile.
    const std::string env_tool = find_tool("env");
    ASSERT_FALSE(env_tool.empty());
    const ToolResult env = run_tool(s.command_for("gn0", {env_tool}));
    ASSERT_TRUE(env.ok()) << env.output;
    EXPECT_NE(env.output.find("COVERNET_FASTDDS_PROFILE=" +
                              fs::absolute(dir.path() / "netns" / "gn0.xml").string()),
              std::string::npos)
        << env.output;
    const ToolResult addr = run_tool(s.command_for("gn0", {find_tool("ip"), "-4", "-o", "addr", "show"}));
    ASSERT_TRUE(addr.ok()) << addr.output;
    EXPECT_NE(addr.output.find(plan.host("gn0").address + "/"), std::string::npos) << addr.output;
    EXPECT_EQ(addr.output.find(plan.host("sn0").address + "/"), std::string::npos) << addr.output;
    EXPECT_THROW(s.command_for("gn0", {(dir.path() / "no-such-program").string()}), NetnsError);
  }
  // Destroyed: every namespace is gone.
  const std::string listed = netns_list();
  for (const std::string& ns : namespaces)
    EXPECT_EQ(listed.find(ns), std::string::npos) << ns << " left behind";
}

TEST(NetnsSession, LoadsTheLossRulesBothWaysAndFollowsOutagesInSimTime) {
  TempDir dir;
  NetnsSession s(kAgents, links(), dir.path(), options());
  const std::string sn = s.plan().host("sn0").address;
  const std::string gn = s.plan().host("gn0").address;
  const std::string gateway = s.plan().host(core::kGatewayId).address;
  // 25 % loss on sn_gn, in both directions; the ideal gn_gateway link gets no drop rule
  // (only the counting rule every peer has, for the dashboard's packet figures).
  const std::string sn_rules = rules_in(s, "sn0");
  EXPECT_NE(sn_rules.find("ip daddr " + gn + " numgen random mod 1000 < 250"), std::string::npos) << sn_rules;
  const std::string gn_rules = rules_in(s, "gn0");
  EXPECT_NE(gn_rules.find("ip daddr " + sn + " numgen random mod 1000 < 250"), std::string::npos) << gn_rules;
  EXPECT_FALSE(drops_to(gn_rules, gateway)) << gn_rules;
  EXPECT_NE(gn_rules.find("ip daddr " + gateway + " counter"), std::string::npos) << gn_rules;

  s.at_sim_time(12.0);  // inside the outage [10, 20): everything between sn0 and gn0 is dropped
  EXPECT_TRUE(drops_to(rules_in(s, "sn0"), gn)) << rules_in(s, "sn0");
  EXPECT_EQ(rules_in(s, "sn0").find("numgen"), std::string::npos) << rules_in(s, "sn0");
  EXPECT_TRUE(drops_to(rules_in(s, "gn0"), sn)) << rules_in(s, "gn0");

  s.at_sim_time(20.0);  // the outage is over: back to the loss rules
  EXPECT_NE(rules_in(s, "sn0").find("numgen random mod 1000 < 250"), std::string::npos) << rules_in(s, "sn0");
  EXPECT_EQ(s.failure(), "");
}

}  // namespace covernet::cli
