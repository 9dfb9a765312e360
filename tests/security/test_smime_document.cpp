// The signed documents are standard S/MIME: the `openssl` command verifies
// them against the permissions CA (as Fast DDS does with PKCS7_TEXT), and the
// library's own verification returns exactly the document written beside them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "key_material_fixture.hpp"
#include "security/certificate.hpp"
#include "security/certificate_authority.hpp"
#include "security/smime_document.hpp"

namespace covernet::security {
namespace {

using testing::KeyMaterialTest;
namespace fs = std::filesystem;

std::string text_of(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// S/MIME carries text with CRLF line ends (its canonical form); Fast DDS's XML parser takes either.
std::string without_cr(std::string s) {
  std::erase(s, '\r');
  return s;
}

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

// Exit code of `openssl <args>`, its output discarded.
int openssl(const std::string& args) {
  const int status =
      std::system((std::string("'" COVERNET_OPENSSL_BIN "' ") + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST_F(KeyMaterialTest, TheOpensslCommandVerifiesTheDocumentsAndCertificates) {
  ASSERT_TRUE(fs::exists(COVERNET_OPENSSL_BIN)) << "the openssl command (deploy/install-deps.sh installs it)";
  const fs::path dir = init();
  const fs::path other = init("other");
  const std::string ca = quoted(dir / "ca" / "permissions_ca.pem");
  EXPECT_EQ(openssl("smime -verify -text -in " + quoted(dir / "sn0" / "permissions.p7s") + " -CAfile " + ca),
            0);
  EXPECT_EQ(openssl("smime -verify -text -in " + quoted(dir / "governance.p7s") + " -CAfile " + ca), 0);
  EXPECT_NE(openssl("smime -verify -text -in " + quoted(other / "governance.p7s") + " -CAfile " + ca), 0);
  const std::string identity_ca = quoted(dir / "ca" / "identity_ca.pem");
  EXPECT_EQ(openssl("verify -CAfile " + identity_ca + " " + quoted(dir / "clock" / "identity.pem")), 0);
  EXPECT_NE(openssl("verify -CAfile " + identity_ca + " " + quoted(other / "clock" / "identity.pem")), 0);
}

TEST_F(KeyMaterialTest, VerificationGivesBackTheSignedDocument) {
  const fs::path dir = init();
  const CertificateHandle ca = read_certificate(dir / "ca" / "permissions_ca.pem");
  const VerifiedDocument d = verify_document(text_of(dir / "sn1" / "permissions.p7s"), ca.get());
  EXPECT_EQ(d.fault, DocumentFault::none) << d.reason;
  EXPECT_EQ(without_cr(d.content), text_of(dir / "sn1" / "permissions.xml"));
  const VerifiedDocument g = verify_document(text_of(dir / "governance.p7s"), ca.get());
  EXPECT_EQ(without_cr(g.content), text_of(dir / "governance.xml"));
}

TEST(SmimeDocument, ASignatureOfAnotherSignerIsNotTakenForTheCa) {
  const std::time_t now = std::time(nullptr);
  const CertificateAuthority ca = create_certificate_authority(
      "covernet permissions CA", CertificateRole::permissions_ca, {now - 60, now + 600});
  const CertificateAuthority rogue = create_certificate_authority(
      "covernet permissions CA", CertificateRole::permissions_ca, {now - 60, now + 600});
  EXPECT_EQ(verify_document(sign_document("<dds/>\n", ca), ca.certificate.get()).fault, DocumentFault::none);
  EXPECT_EQ(verify_document(sign_document("<dds/>\n", rogue), ca.certificate.get()).fault,
            DocumentFault::other_signer);
  EXPECT_EQ(verify_document("<dds/>\n", ca.certificate.get()).fault, DocumentFault::not_smime);
}

}  // namespace
}  // namespace covernet::security
