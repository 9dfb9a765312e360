// The protection profiles of `security init --protection`: what each writes
// into the governance, and that authentication and access control stay on in
// every one of them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "security/governance_document.hpp"
#include "security/security_error.hpp"

namespace covernet::security {
namespace {

using ::testing::HasSubstr;

std::string xml_of(ProtectionProfile profile) { return governance_xml(covernet_governance({0, 232}, profile)); }

std::string element(const std::string& name, const std::string& value) {
  return "<" + name + ">" + value + "</" + name + ">";
}

void expect_kinds(const std::string& xml, const char* all, const char* messages) {
  EXPECT_THAT(xml, HasSubstr(element("discovery_protection_kind", all)));
  EXPECT_THAT(xml, HasSubstr(element("liveliness_protection_kind", all)));
  EXPECT_THAT(xml, HasSubstr(element("data_protection_kind", all)));
  EXPECT_THAT(xml, HasSubstr(element("rtps_protection_kind", messages)));
  EXPECT_THAT(xml, HasSubstr(element("metadata_protection_kind", messages)));
}

TEST(Governance, EncryptProfileEncryptsEverything) {
  expect_kinds(xml_of(ProtectionProfile::encrypt), "ENCRYPT", "ENCRYPT");
  EXPECT_EQ(xml_of(ProtectionProfile::encrypt), governance_xml(covernet_governance({0, 232})))
      << "encrypt is the default";
}

TEST(Governance, PayloadProfileLeavesMessagesAndMetadataUnprotected) {
  expect_kinds(xml_of(ProtectionProfile::payload), "ENCRYPT", "NONE");
}

TEST(Governance, EveryProfileKeepsAuthenticationAndAccessControl) {
  for (ProtectionProfile p : {ProtectionProfile::encrypt, ProtectionProfile::payload}) {
    const std::string xml = xml_of(p);
    EXPECT_THAT(xml, HasSubstr(element("allow_unauthenticated_participants", "false"))) << to_string(p);
    EXPECT_THAT(xml, HasSubstr(element("enable_join_access_control", "true"))) << to_string(p);
    EXPECT_THAT(xml, HasSubstr(element("enable_read_access_control", "true"))) << to_string(p);
    EXPECT_THAT(xml, HasSubstr(element("enable_write_access_control", "true"))) << to_string(p);
  }
}

TEST(Governance, ProfilesAreNamedAndUnknownNamesRefused) {
  for (ProtectionProfile p : {ProtectionProfile::encrypt, ProtectionProfile::payload}) {
    EXPECT_EQ(protection_profile_named(to_string(p)), p);
  }
  try {
    protection_profile_named("ENCRYPT");
    ADD_FAILURE() << "an unknown profile was accepted";
  } catch (const SecurityError& e) {
    EXPECT_THAT(e.what(), HasSubstr("'ENCRYPT'"));
    EXPECT_THAT(e.what(), HasSubstr("encrypt, payload"));
  }
}

}  // namespace
}  // namespace covernet::security
