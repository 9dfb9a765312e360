#pragma once
// Governance and permissions documents travel as S/MIME signed by the
// permissions CA (multipart/signed, text/plain content), the form `openssl
// smime -sign -text` writes and Fast DDS 2.9 verifies with PKCS7_TEXT.

#include <string>
#include <string_view>

#include "security/certificate_authority.hpp"

namespace covernet::security {

std::string sign_document(std::string_view text, const CertificateAuthority& signer);

enum class DocumentFault {
  none,
  not_smime,     // not an S/MIME message at all
  altered,       // content or signature changed after signing
  other_signer,  // a valid signature, by somebody other than the CA
};

struct VerifiedDocument {
  DocumentFault fault = DocumentFault::none;
  std::string content;  // the signed text (empty unless fault == none)
  std::string reason;   // OpenSSL's words for the fault
};

// Verifies `smime` as Fast DDS does, against `ca` only.
VerifiedDocument verify_document(std::string_view smime, X509* ca);

}  // namespace covernet::security
