#pragma once
// Whether a certificate was signed by a CA, verified as Fast DDS 2.9's
// PKI-DH does (X509_verify_cert with the same flags, at the current time).

#include <string>

#include "security/openssl_handles.hpp"

namespace covernet::security {

struct ChainVerdict {
  bool trusted = false;
  bool other_issuer = false;  // not signed by this CA at all (as opposed to e.g. an expired CA)
  std::string reason;         // OpenSSL's words for the failure
};

ChainVerdict verify_signed_by(X509* certificate, X509* ca);

}  // namespace covernet::security
