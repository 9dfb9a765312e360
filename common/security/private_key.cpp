#include "security/private_key.hpp"

#include <openssl/pem.h>

#include "security/file_text.hpp"
#include "security/memory_bio.hpp"
#include "security/openssl_error.hpp"
#include "security/security_error.hpp"

namespace covernet::security {

KeyHandle generate_private_key() {
  KeyHandle key(EVP_EC_gen("P-256"));
  if (!key) throw_openssl_error("cannot generate a P-256 key");
  return key;
}

std::string private_key_pem(EVP_PKEY* key) {
  BioHandle out = bio_for_writing();
  if (PEM_write_bio_PrivateKey(out.get(), key, nullptr, nullptr, 0, nullptr, nullptr) != 1) {
    throw_openssl_error("cannot write a private key");
  }
  return bio_text(out.get());
}

KeyHandle read_private_key(const std::filesystem::path& file) {
  BioHandle in = bio_reading(read_file_text(file));
  KeyHandle key(PEM_read_bio_PrivateKey(in.get(), nullptr, nullptr, nullptr));
  if (!key) {
    take_openssl_errors();
    throw SecurityError(file.string() + " holds no private key in PEM (or it is encrypted)");
  }
  return key;
}

}  // namespace covernet::security
