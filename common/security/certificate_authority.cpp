#include "security/certificate_authority.hpp"

#include "security/private_key.hpp"
#include "security/process_files.hpp"
#include "security/security_error.hpp"

namespace covernet::security {

CertificateAuthority create_certificate_authority(const std::string& common_name, CertificateRole role,
                                                  const Validity& validity) {
  CertificateAuthority ca;
  ca.key = generate_private_key();
  ca.certificate = issue_certificate({common_name, role, validity}, ca.key.get(), nullptr, ca.key.get());
  return ca;
}

CertificateAuthority load_certificate_authority(const std::filesystem::path& certificate,
                                                const std::filesystem::path& key) {
  CertificateAuthority ca;
  ca.certificate = read_certificate(certificate);
  ca.key = read_private_key(key);
  if (X509_check_private_key(ca.certificate.get(), ca.key.get()) != 1) {
    throw SecurityError(key.string() + " is not the key of " + certificate.string());
  }
  return ca;
}

Identity issue_identity(const CertificateAuthority& identity_ca, std::string_view process_id,
                        const Validity& validity) {
  subject_for(process_id);  // refuses an id a subject cannot carry as it is
  Identity identity;
  identity.key = generate_private_key();
  identity.certificate =
      issue_certificate({std::string(process_id), CertificateRole::participant, validity}, identity.key.get(),
                        identity_ca.certificate.get(), identity_ca.key.get());
  return identity;
}

}  // namespace covernet::security
