#pragma once
// X.509 certificates of key material: the two CAs' (self-signed) and each
// process's identity (signed by the identity CA), ECDSA-SHA256 as Fast DDS
// 2.9 verifies them, in PEM.

#include <filesystem>
#include <string>

#include "security/openssl_handles.hpp"
#include "security/validity.hpp"

namespace covernet::security {

enum class CertificateRole {
  identity_ca,     // signs the identity certificates
  permissions_ca,  // signs governance and permissions (S/MIME): keyUsage digitalSignature
  participant,     // one process's identity: it signs PKI-DH handshakes
};

struct CertificateRequest {
  std::string common_name;  // the subject is CN=<common_name>,O=covernet
  CertificateRole role = CertificateRole::participant;
  Validity validity;
};

// A certificate for `subject_key`, signed by `issuer_key` as `issuer`, or
// self-signed when `issuer` is null.
CertificateHandle issue_certificate(const CertificateRequest& request, EVP_PKEY* subject_key, X509* issuer,
                                    EVP_PKEY* issuer_key);

std::string certificate_pem(X509* certificate);
// Throws SecurityError naming `file` if it holds no PEM certificate.
CertificateHandle read_certificate(const std::filesystem::path& file);

Validity certificate_validity(const X509* certificate);
// RFC 2253, as Fast DDS prints a certificate's subject to compare it with a permissions grant.
std::string certificate_subject(const X509* certificate);

}  // namespace covernet::security
