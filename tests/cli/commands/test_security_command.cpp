// `covernet security init` and `covernet security check` through the real
// binary: what init writes for a scenario, what check reports per process,
// and the bad input both refuse (exit 2, naming what is wrong).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "covernet_runner.hpp"

using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace {
fs::path scratch() { return covernet::testing::scratch_dir("security tests"); }
// The folders hold private keys: none is left in the temp folder.
[[maybe_unused]] const auto* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new covernet::testing::ScratchCleanup(scratch()));
covernet::testing::CommandResult run_cli(const std::string& args) {
  return covernet::testing::run_covernet(args, scratch());
}
std::string q(const fs::path& p) { return covernet::testing::quoted(p.string()); }
const fs::path kScenario = fs::path(COVERNET_TEST_SCENARIO_DIR) / "small-bfs-mobile.yaml";
const std::vector<std::string> kProcesses{
    "sn0", "sn1", "sn2", "sn3", "gn0", "gateway", "ground_station", "clock", "discovery_server"};

// A fresh folder <scratch>/<name> written by `covernet security init`.
fs::path init(const std::string& name) {
  const fs::path dir = scratch() / name;
  fs::remove_all(dir);
  const auto r = run_cli("security init " + q(dir) + " --scenario " + q(kScenario));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return dir;
}

unsigned mode_of(const fs::path& file) {
  struct stat st {};
  EXPECT_EQ(::stat(file.c_str(), &st), 0) << file;
  return st.st_mode & 07777;
}
}  // namespace

TEST(SecurityCommand, InitWritesEveryProcessOfTheScenarioAndSaysUntilWhen) {
  const fs::path dir = scratch() / "init";
  fs::remove_all(dir);
  const auto r = run_cli("security init " + q(dir) + " --scenario " + q(kScenario) + " --days 3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("covernet security init: wrote 43 files to " + dir.string()));
  EXPECT_THAT(r.out, HasSubstr("  sn2/ identity.key (0600) identity.pem permissions.xml permissions.p7s\n"));
  EXPECT_THAT(r.out, ::testing::ContainsRegex("valid from [0-9T:-]+Z until [0-9T:-]+Z \\(expiry\\)"));
  EXPECT_EQ(mode_of(dir / "ca" / "identity_ca.key"), 0600u);
  EXPECT_EQ(mode_of(dir / "ca" / "permissions_ca.key"), 0600u);
  for (const std::string& id : kProcesses) {
    EXPECT_EQ(mode_of(dir / id / "identity.key"), 0600u) << id;
    EXPECT_TRUE(fs::exists(dir / id / "permissions.p7s")) << id;
  }
  std::ifstream manifest(dir / "manifest.json");
  std::string text((std::istreambuf_iterator<char>(manifest)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, HasSubstr("\"scenario\": \"small-bfs-mobile\""));
  EXPECT_THAT(text, HasSubstr("\"subject\": \"CN=ground_station,O=covernet\""));
}

TEST(SecurityCommand, CheckPassesOnAFreshFolderOneLinePerProcess) {
  const fs::path dir = init("fresh");
  for (const std::string& args :
       {"security check " + q(dir), "security check " + q(dir) + " --scenario " + q(kScenario)}) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    for (const std::string& id : kProcesses) {
      EXPECT_THAT(r.out, HasSubstr(id + ": ok (CN=" + id + ",O=covernet, valid until ")) << args;
    }
  }
}

TEST(SecurityCommand, CheckNamesTheFaultyProcessAndExitsTwo) {
  const fs::path dir = init("faulty");
  fs::permissions(dir / "gn0" / "identity.key", fs::perms(0640));
  const auto r = run_cli("security check " + q(dir));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.out, HasSubstr("gn0: " + (dir / "gn0" / "identity.key").string() +
                               " is readable by group/others (mode 0640); chmod 600 it\n"));
  EXPECT_THAT(r.out, HasSubstr("sn0: ok"));
  EXPECT_THAT(r.err, HasSubstr("1 of 9 processes have faults"));
}

TEST(SecurityCommand, CheckOfAScenarioWithMoreAgentsNamesTheMissingOnes) {
  const fs::path dir = init("fewer");
  const auto r = run_cli("security check " + q(dir) + " --scenario " +
                         q(fs::path(COVERNET_TEST_SCENARIO_DIR) / "swarm-64sn.yaml"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.out, HasSubstr("sn3: ok"));
  EXPECT_THAT(r.out, HasSubstr("sn40: " + (dir / "sn40" / "identity.pem").string() + " is missing"));
}

TEST(SecurityCommand, InitWithoutAScenarioIsBadInput) {
  const auto r = run_cli("security init " + q(scratch() / "noscenario"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--scenario is required"));
}

TEST(SecurityCommand, InitIntoAMissingParentIsBadInput) {
  const auto r =
      run_cli("security init " + q(scratch() / "no" / "such" / "keys") + " --scenario " + q(kScenario));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err,
              HasSubstr("its parent folder " + (scratch() / "no" / "such").string() + " does not exist"));
}

TEST(SecurityCommand, InitIntoAFolderThatHoldsAnythingIsBadInput) {
  const fs::path dir = init("used");
  const auto r = run_cli("security init " + q(dir) + " --scenario " + q(kScenario));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(dir.string() + " is not empty"));
  const auto check = run_cli("security check " + q(dir));
  EXPECT_EQ(check.exit_code, 0) << "the first init's files are untouched";
}

TEST(SecurityCommand, DaysOutsideOneToTenYearsAreBadInput) {
  for (const char* days : {"0", "3651", "100000000000", "-5", "x"}) {
    const auto r =
        run_cli("security init " + q(scratch() / "days") + " --scenario " + q(kScenario) + " --days " + days);
    EXPECT_EQ(r.exit_code, 2) << days;
    EXPECT_THAT(r.err, HasSubstr("--days")) << days;
    EXPECT_FALSE(fs::exists(scratch() / "days")) << days;
  }
}

TEST(SecurityCommand, ProtectionProfileGoesIntoTheGovernanceAndIsPrinted) {
  const fs::path dir = scratch() / "payload";
  fs::remove_all(dir);
  const auto r = run_cli("security init " + q(dir) + " --scenario " + q(kScenario) + " --protection payload");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("governance: protection payload"));
  std::ifstream governance(dir / "governance.xml");
  std::string text((std::istreambuf_iterator<char>(governance)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, HasSubstr("<rtps_protection_kind>NONE</rtps_protection_kind>"));
  EXPECT_THAT(text, HasSubstr("<data_protection_kind>ENCRYPT</data_protection_kind>"));
  EXPECT_EQ(run_cli("security check " + q(dir)).exit_code, 0);
}

TEST(SecurityCommand, AnUnknownProtectionProfileIsBadInput) {
  const auto r = run_cli("security init " + q(scratch() / "bogus") + " --scenario " + q(kScenario) +
                         " --protection sign");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--protection"));
  EXPECT_FALSE(fs::exists(scratch() / "bogus"));
}

TEST(SecurityCommand, ABadDomainRangeIsBadInput) {
  const auto r = run_cli("security init " + q(scratch() / "domains") + " --scenario " + q(kScenario) +
                         " --domain-range 5-300");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("domain range '5-300': '300' is no domain id (0 to 232)"));
}

TEST(SecurityCommand, AnInvalidScenarioIsBadInput) {
  const fs::path bad = scratch() / "bad.yaml";
  std::ofstream(bad) << "kind: area\nname: bad\ntime: {step: -1}\n";
  const auto r = run_cli("security init " + q(scratch() / "badkeys") + " --scenario " + q(bad));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("covernet security init: " + bad.string()));
  EXPECT_FALSE(fs::exists(scratch() / "badkeys"));
}

TEST(SecurityCommand, CheckOfAFolderWithoutManifestOrScenarioIsBadInput) {
  const fs::path dir = scratch() / "nomanifest";
  fs::create_directories(dir);
  const auto r = run_cli("security check " + q(dir));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr((dir / "manifest.json").string() + " is missing"));
  EXPECT_THAT(r.err, HasSubstr("--scenario FILE"));
  const auto none = run_cli("security check " + q(scratch() / "nothing-here"));
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_THAT(none.err, HasSubstr("is not a folder"));
}

TEST(SecurityCommand, CheckOfAHostChecksOnlyItsOwnProcesses) {
  const fs::path dir = init("host");
  fs::remove_all(dir / "sn0");  // this host runs sn1 and gn0 only
  const auto host = run_cli("security check " + q(dir) + " --id sn1 --id gn0");
  EXPECT_EQ(host.exit_code, 0) << host.out << host.err;
  EXPECT_EQ(host.out.find("sn0"), std::string::npos) << host.out;
  EXPECT_THAT(host.out, HasSubstr("gn0: ok"));
  const auto all = run_cli("security check " + q(dir));
  EXPECT_EQ(all.exit_code, 2);
  EXPECT_THAT(all.out, HasSubstr("sn0: " + (dir / "sn0" / "identity.pem").string() + " is missing"));
}

TEST(SecurityCommand, ExportGivesAHostItsProcessesAndNoCaKey) {
  const fs::path dir = init("export-source");
  const fs::path out = scratch() / "export-host";
  fs::remove_all(out);
  const auto r = run_cli("security export " + q(dir) + " " + q(out) + " --id sn1 --id gn0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("wrote 13 files to " + out.string() + " for sn1 gn0"));
  EXPECT_TRUE(fs::exists(out / "ca" / "identity_ca.pem"));
  EXPECT_TRUE(fs::exists(out / "governance.p7s"));
  EXPECT_FALSE(fs::exists(out / "ca" / "identity_ca.key"));
  EXPECT_FALSE(fs::exists(out / "ca" / "permissions_ca.key"));
  EXPECT_FALSE(fs::exists(out / "sn0"));
  EXPECT_EQ(mode_of(out / "sn1" / "identity.key"), 0600u);
  const auto check = run_cli("security check " + q(out) + " --id sn1 --id gn0");
  EXPECT_EQ(check.exit_code, 0) << check.out;
  EXPECT_EQ(check.out.find("note:"), std::string::npos) << "no CA key on the host";
}

TEST(SecurityCommand, ExportWithAHostPlanWritesAFolderPerHost) {
  const fs::path dir = init("export-plan-source");
  const fs::path plan = scratch() / "two-hosts.yaml";
  std::ofstream(plan) << "hosts:\n  - name: field\n    agents: [sn0-sn3, gn0]\n"
                         "  - name: base\n    agents: [gateway, ground_station]\nclock: base\n";
  const fs::path out = scratch() / "export-plan";
  fs::remove_all(out);
  const auto r = run_cli("security export " + q(dir) + " " + q(out) + " --hosts " + q(plan) + " --scenario " +
                         q(kScenario));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr(" for sn0 sn1 sn2 sn3 gn0\n"));
  EXPECT_THAT(r.out, HasSubstr(" for gateway ground_station clock discovery_server\n"));
  EXPECT_TRUE(fs::exists(out / "base" / "clock" / "identity.key"));
  EXPECT_FALSE(fs::exists(out / "field" / "clock"));
  EXPECT_FALSE(fs::exists(out / "field" / "gateway"));
  EXPECT_TRUE(fs::exists(out / "field" / "sn3" / "permissions.p7s"));
}

TEST(SecurityCommand, ExportRefusesAFaultyProcessAndWritesNothing) {
  const fs::path dir = init("export-faulty");
  fs::permissions(dir / "sn2" / "identity.key", fs::perms(0644));
  const fs::path out = scratch() / "export-faulty-out";
  fs::remove_all(out);
  const auto r = run_cli("security export " + q(dir) + " " + q(out) + " --id sn2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err,
              HasSubstr("sn2: " + (dir / "sn2" / "identity.key").string() + " is readable by group/others"));
  EXPECT_FALSE(fs::exists(out));
  const auto neither = run_cli("security export " + q(dir) + " " + q(out));
  EXPECT_EQ(neither.exit_code, 2);
  EXPECT_THAT(neither.err, HasSubstr("--id ID... or a host plan with --hosts FILE"));
}
