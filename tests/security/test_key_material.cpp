// `security init`'s folder as the library writes it: every file of the
// layout, private keys 0600, the validity asked for, and refusals of a folder
// or request it must not write.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <sstream>

#include "key_material_fixture.hpp"
#include "security/certificate.hpp"
#include "security/key_material_layout.hpp"
#include "security/manifest.hpp"
#include "security/security_error.hpp"

namespace covernet::security {
namespace {

using ::testing::HasSubstr;
using testing::KeyMaterialTest;
using testing::three_process_request;
namespace fs = std::filesystem;

unsigned mode_of(const fs::path& file) {
  struct stat st {};
  EXPECT_EQ(::stat(file.c_str(), &st), 0) << file;
  return st.st_mode & 07777;
}

unsigned current_umask() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return mask;
}

std::string text_of(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string refusal(const fs::path& dir, const KeyMaterialRequest& request) {
  try {
    write_key_material(dir, request);
  } catch (const SecurityError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST_F(KeyMaterialTest, WritesEveryFileWithPrivateKeysOwnerOnly) {
  const fs::path dir = init();
  const unsigned public_mode = 0644 & ~current_umask();
  for (const char* key : {"ca/identity_ca.key", "ca/permissions_ca.key"})
    EXPECT_EQ(mode_of(dir / key), 0600u);
  for (const char* file :
       {"ca/identity_ca.pem", "ca/permissions_ca.pem", "governance.xml", "governance.p7s", "manifest.json"}) {
    EXPECT_EQ(mode_of(dir / file), public_mode) << file;
  }
  for (const char* id : {"sn0", "sn1", "clock"}) {
    EXPECT_EQ(mode_of(dir / id / "identity.key"), 0600u) << id;
    for (const char* file : {"identity.pem", "permissions.xml", "permissions.p7s"}) {
      EXPECT_EQ(mode_of(dir / id / file), public_mode) << id << "/" << file;
    }
  }
  std::size_t files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) files += entry.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 7u + 3u * 4u) << "no temporary or extra file is left";
}

TEST_F(KeyMaterialTest, ListsWhatItWroteAndLeavesNoStagingFolder) {
  const WrittenKeyMaterial written = write_key_material(scratch_ / "keys", three_process_request());
  EXPECT_EQ(written.files.size(), 19u);
  EXPECT_THAT(written.files, ::testing::Contains(fs::path("sn0/identity.key")));
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(scratch_)) entries += e.path().filename() == "keys" ? 0 : 1;
  EXPECT_EQ(entries, 0u);
}

TEST_F(KeyMaterialTest, CertificatesLastTheDaysAskedFor) {
  KeyMaterialRequest request = three_process_request(7);
  const WrittenKeyMaterial written = write_key_material(scratch_ / "keys", request);
  const CertificateHandle cert = read_certificate(scratch_ / "keys" / "sn1" / "identity.pem");
  const Validity v = certificate_validity(cert.get());
  EXPECT_EQ(v.not_after, request.now + 7 * 86400);
  EXPECT_EQ(v.not_before, request.now - kClockSkewAllowance);
  EXPECT_EQ(v.not_after, written.validity.not_after);
  EXPECT_EQ(certificate_subject(cert.get()), "CN=sn1,O=covernet");
}

TEST_F(KeyMaterialTest, ManifestNamesEveryProcessAndTheValidity) {
  const fs::path dir = init();
  const Manifest m = read_manifest(dir);
  EXPECT_EQ(m.scenario, "fixture");
  EXPECT_EQ(m.domains.min, 0);
  EXPECT_EQ(m.domains.max, 232);
  ASSERT_EQ(m.processes.size(), 3u);
  EXPECT_EQ(m.processes[2].id, "clock");
  EXPECT_EQ(m.processes[2].role, "clock");
  EXPECT_EQ(m.processes[0].subject, "CN=sn0,O=covernet");
  const CertificateHandle cert = read_certificate(dir / "clock" / "identity.pem");
  EXPECT_EQ(m.validity.not_after, certificate_validity(cert.get()).not_after);
}

TEST_F(KeyMaterialTest, PermissionsGrantTheProcessTopicsAndDenyTheRest) {
  const fs::path dir = init();
  const std::string xml = text_of(dir / "clock" / "permissions.xml");
  EXPECT_THAT(xml, HasSubstr("<subject_name>CN=clock,O=covernet</subject_name>"));
  EXPECT_THAT(xml,
              HasSubstr("<publish>\n          <topics>\n            <topic>covernet/clock_tick/*</topic>"));
  EXPECT_THAT(xml,
              HasSubstr("<subscribe>\n          <topics>\n            <topic>covernet/step_done</topic>"));
  EXPECT_THAT(xml, HasSubstr("<min>0</min>"));
  EXPECT_THAT(xml, HasSubstr("<max>232</max>"));
  EXPECT_THAT(xml, HasSubstr("<default>DENY</default>"));
  EXPECT_THAT(xml, ::testing::Not(HasSubstr("covernet/envelope")));
}

TEST_F(KeyMaterialTest, GovernanceProtectsEverythingOnTheDomains) {
  KeyMaterialRequest request = three_process_request();
  request.domains = {3, 9};
  write_key_material(scratch_ / "keys", request);
  const std::string xml = text_of(scratch_ / "keys" / "governance.xml");
  for (const char* element :
       {"<min>3</min>", "<max>9</max>",
        "<allow_unauthenticated_participants>false</allow_unauthenticated_participants>",
        "<enable_join_access_control>true</enable_join_access_control>",
        "<discovery_protection_kind>ENCRYPT</discovery_protection_kind>",
        "<liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>",
        "<rtps_protection_kind>ENCRYPT</rtps_protection_kind>",
        "<topic_expression>covernet/*</topic_expression>",
        "<enable_read_access_control>true</enable_read_access_control>",
        "<enable_write_access_control>true</enable_write_access_control>",
        "<metadata_protection_kind>ENCRYPT</metadata_protection_kind>",
        "<data_protection_kind>ENCRYPT</data_protection_kind>"}) {
    EXPECT_THAT(xml, HasSubstr(element));
  }
  EXPECT_THAT(text_of(scratch_ / "keys" / "sn0" / "permissions.xml"), HasSubstr("<max>9</max>"));
}

TEST_F(KeyMaterialTest, AnEmptyFolderIsFilled) {
  fs::create_directory(scratch_ / "empty");
  write_key_material(scratch_ / "empty", three_process_request());
  EXPECT_TRUE(fs::exists(scratch_ / "empty" / "sn0" / "identity.key"));
}

TEST_F(KeyMaterialTest, RefusesAFolderThatHoldsAnything) {
  fs::create_directory(scratch_ / "full");
  std::ofstream(scratch_ / "full" / "notes.txt") << "mine\n";
  EXPECT_THAT(refusal(scratch_ / "full", three_process_request()),
              HasSubstr((scratch_ / "full").string() + " is not empty"));
  EXPECT_FALSE(fs::exists(scratch_ / "full" / "ca"));
}

TEST_F(KeyMaterialTest, RefusesAFolderWhoseParentIsMissing) {
  EXPECT_THAT(refusal(scratch_ / "no" / "keys", three_process_request()),
              HasSubstr("its parent folder " + (scratch_ / "no").string() + " does not exist"));
}

TEST_F(KeyMaterialTest, RefusesDaysOutsideOneToTenYears) {
  EXPECT_THAT(refusal(scratch_ / "k0", three_process_request(0)),
              HasSubstr("--days 0: certificates last 1 to"));
  EXPECT_THAT(refusal(scratch_ / "kbig", three_process_request(kMaxValidityDays + 1)),
              HasSubstr("certificates last 1 to 3650 days"));
  EXPECT_FALSE(fs::exists(scratch_ / "k0"));
}

TEST_F(KeyMaterialTest, RefusesAnIdASubjectCannotCarryOrTwice) {
  KeyMaterialRequest twice = three_process_request();
  twice.processes.push_back(twice.processes[0]);
  EXPECT_THAT(refusal(scratch_ / "k", twice), HasSubstr("process id 'sn0' appears twice"));
  KeyMaterialRequest comma = three_process_request();
  comma.processes[1].id = "sn1,O=evil";
  EXPECT_THAT(refusal(scratch_ / "k", comma), HasSubstr("process id 'sn1,O=evil' may hold only"));
}

}  // namespace
}  // namespace covernet::security
