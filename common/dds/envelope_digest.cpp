#include "dds/envelope_digest.hpp"

#include <openssl/evp.h>

#include <stdexcept>

#include "dds/cdr_bytes.hpp"

namespace covernet::dds {

EnvelopeDigest digest_of_cdr(std::string_view cdr_bytes) {
  EnvelopeDigest digest{};
  unsigned int length = 0;
  if (EVP_Digest(cdr_bytes.data(), cdr_bytes.size(), digest.data(), &length, EVP_sha256(), nullptr) != 1 ||
      length != digest.size()) {
    throw std::runtime_error("SHA-256 of an envelope failed (OpenSSL EVP_Digest)");
  }
  return digest;
}

EnvelopeDigest envelope_digest(const msg::Envelope& envelope) {
  return digest_of_cdr(to_cdr_bytes(envelope));
}

}  // namespace covernet::dds
