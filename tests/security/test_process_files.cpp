// check_process_files: passes on a fresh folder, and for each fault Fast DDS
// would only report as "Cannot create participant due to initialization
// error" names the file and what to do.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "key_material_fixture.hpp"
#include "security/certificate_authority.hpp"
#include "security/key_material_layout.hpp"
#include "security/new_file.hpp"
#include "security/private_key.hpp"
#include "security/process_files.hpp"

namespace covernet::security {
namespace {

using ::testing::HasSubstr;
using testing::KeyMaterialTest;
namespace fs = std::filesystem;

std::string fault(const fs::path& dir, const std::string& id) {
  try {
    check_process_files(dir, id);
  } catch (const SecurityError& e) {
    return e.what();
  }
  return "(passed)";
}

void replace_file(const fs::path& from, const fs::path& to) {
  fs::remove(to);
  fs::copy_file(from, to);
}

// Gives `id` of `dir` a new key and certificate from dir's identity CA, valid `validity`.
void reissue_identity(const fs::path& dir, const std::string& id, const Validity& validity) {
  const CertificateAuthority ca =
      load_certificate_authority(layout::identity_ca_certificate(dir), layout::identity_ca_key(dir));
  const Identity identity = issue_identity(ca, id, validity);
  const ProcessFiles files = layout::process_files(dir, id);
  fs::remove(files.private_key);
  fs::remove(files.identity_certificate);
  write_new_file(files.private_key, private_key_pem(identity.key.get()), FileAccess::owner_only);
  write_new_file(files.identity_certificate, certificate_pem(identity.certificate.get()),
                 FileAccess::world_readable);
}

TEST_F(KeyMaterialTest, AFreshFolderPassesForEveryProcess) {
  const fs::path dir = init();
  for (const char* id : {"sn0", "sn1", "clock"}) EXPECT_EQ(fault(dir, id), "(passed)") << id;
  const ProcessFiles files = check_process_files(dir, "sn1");
  EXPECT_TRUE(files.private_key.is_absolute());
  EXPECT_EQ(files.private_key, fs::absolute(dir) / "sn1" / "identity.key");
  EXPECT_EQ(files.governance, fs::absolute(dir) / "governance.p7s");
  EXPECT_EQ(files.subject, "CN=sn1,O=covernet");
}

TEST_F(KeyMaterialTest, AKeyOthersCanReadIsRefused) {
  const fs::path dir = init();
  fs::permissions(dir / "sn0" / "identity.key", fs::perms(0644));
  EXPECT_EQ(fault(dir, "sn0"), "sn0: " + (fs::absolute(dir) / "sn0" / "identity.key").string() +
                                   " is readable by group/others (mode 0644); chmod 600 it");
}

TEST_F(KeyMaterialTest, AnExpiredCertificateSaysWhen) {
  const fs::path dir = init();
  const std::time_t now = std::time(nullptr);
  reissue_identity(dir, "sn0", {now - 20 * 86400, now - 3 * 86400});
  const std::string f = fault(dir, "sn0");
  EXPECT_THAT(f, HasSubstr("sn0/identity.pem expired on " + utc_date(now - 3 * 86400) + " (now " +
                           utc_date(now) + "); run covernet security init again"));
  EXPECT_EQ(fault(dir, "sn1"), "(passed)");
}

TEST_F(KeyMaterialTest, ANotYetValidCertificateSaysFromWhen) {
  const fs::path dir = init();
  const std::time_t now = std::time(nullptr);
  reissue_identity(dir, "sn1", {now + 86400, now + 5 * 86400});
  EXPECT_THAT(fault(dir, "sn1"),
              HasSubstr("sn1/identity.pem is not valid before " + utc_timestamp(now + 86400)));
}

TEST_F(KeyMaterialTest, ACertificateOfAnotherCaIsNamed) {
  const fs::path dir = init();
  const fs::path other = init("other");
  replace_file(other / "sn0" / "identity.pem", dir / "sn0" / "identity.pem");
  replace_file(other / "sn0" / "identity.key", dir / "sn0" / "identity.key");
  EXPECT_THAT(fault(dir, "sn0"), HasSubstr("sn0/identity.pem is not signed by " +
                                           (fs::absolute(dir) / "ca" / "identity_ca.pem").string() +
                                           " (a certificate from another CA?)"));
}

TEST_F(KeyMaterialTest, AKeyOfAnotherCertificateIsRefused) {
  const fs::path dir = init();
  replace_file(dir / "sn1" / "identity.key", dir / "sn0" / "identity.key");
  EXPECT_THAT(fault(dir, "sn0"), HasSubstr("sn0/identity.key is not the key of "));
}

TEST_F(KeyMaterialTest, ATamperedPermissionsDocumentIsRefused) {
  const fs::path dir = init();
  const fs::path p7s = dir / "sn0" / "permissions.p7s";
  std::string text;
  {
    std::ifstream in(p7s);
    std::ostringstream s;
    s << in.rdbuf();
    text = s.str();
  }
  const std::size_t at = text.find("covernet/envelope/sn0");
  ASSERT_NE(at, std::string::npos);
  text[at + 18] = 'x';  // one byte of the signed content: the grant now names another topic
  fs::remove(p7s);
  std::ofstream(p7s) << text;
  EXPECT_THAT(
      fault(dir, "sn0"),
      HasSubstr("sn0/permissions.p7s was changed after it was signed (its signature does not match)"));
}

TEST_F(KeyMaterialTest, DocumentsOfAnotherInitAreNotSignedByThisPermissionsCa) {
  const fs::path dir = init();
  const fs::path other = init("other");
  replace_file(other / "sn0" / "permissions.p7s", dir / "sn0" / "permissions.p7s");
  EXPECT_THAT(fault(dir, "sn0"), HasSubstr("sn0/permissions.p7s is not signed by the permissions CA"));
  replace_file(other / "governance.p7s", dir / "governance.p7s");
  EXPECT_THAT(fault(dir, "sn1"), HasSubstr("governance.p7s is not signed by the permissions CA"));
}

TEST_F(KeyMaterialTest, PermissionsOfAnotherProcessAreRefused) {
  const fs::path dir = init();
  replace_file(dir / "sn1" / "permissions.p7s", dir / "sn0" / "permissions.p7s");
  EXPECT_THAT(
      fault(dir, "sn0"),
      HasSubstr("sn0/permissions.p7s grants 'CN=sn1,O=covernet', not this process's 'CN=sn0,O=covernet'"));
}

TEST_F(KeyMaterialTest, AMissingFileIsNamed) {
  const fs::path dir = init();
  fs::remove(dir / "clock" / "identity.pem");
  EXPECT_EQ(fault(dir, "clock"), "clock: " + (fs::absolute(dir) / "clock" / "identity.pem").string() +
                                     " is missing; run covernet security init, or copy it from its folder");
  EXPECT_THAT(fault(dir, "sn7"), HasSubstr("sn7: "));
  EXPECT_THAT(fault(dir, "sn7"), HasSubstr("sn7/identity.pem is missing"));
}

TEST_F(KeyMaterialTest, ACorruptCertificateIsNamed) {
  const fs::path dir = init();
  fs::remove(dir / "sn0" / "identity.pem");
  std::ofstream(dir / "sn0" / "identity.pem") << "not a certificate\n";
  EXPECT_THAT(fault(dir, "sn0"), HasSubstr("sn0/identity.pem holds no certificate in PEM"));
}

}  // namespace
}  // namespace covernet::security
