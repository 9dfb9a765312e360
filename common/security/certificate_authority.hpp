#pragma once
// A certificate authority of key material (the identity CA or the permissions
// CA): its certificate and private key, made fresh or loaded from a folder,
// and the identities the identity CA issues.

#include <filesystem>
#include <string>
#include <string_view>

#include "security/certificate.hpp"
#include "security/openssl_handles.hpp"
#include "security/validity.hpp"

namespace covernet::security {

struct CertificateAuthority {
  CertificateHandle certificate;
  KeyHandle key;
};

// A new self-signed CA, CN=<common_name>,O=covernet.
CertificateAuthority create_certificate_authority(const std::string& common_name, CertificateRole role,
                                                  const Validity& validity);
// Throws SecurityError naming the file that is missing or wrong.
CertificateAuthority load_certificate_authority(const std::filesystem::path& certificate,
                                                const std::filesystem::path& key);

// One process's identity: a new key and its certificate, subject subject_for(process_id).
struct Identity {
  KeyHandle key;
  CertificateHandle certificate;
};
Identity issue_identity(const CertificateAuthority& identity_ca, std::string_view process_id,
                        const Validity& validity);

}  // namespace covernet::security
