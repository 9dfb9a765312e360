#include "security/memory_bio.hpp"

#include "security/openssl_error.hpp"

namespace covernet::security {

BioHandle bio_reading(std::string_view text) {
  // A copy, because BIO_new_mem_buf reads the caller's buffer for as long as the BIO lives.
  BioHandle bio(BIO_new(BIO_s_mem()));
  if (!bio ||
      BIO_write(bio.get(), text.data(), static_cast<int>(text.size())) != static_cast<int>(text.size())) {
    throw_openssl_error("cannot buffer " + std::to_string(text.size()) + " bytes");
  }
  return bio;
}

BioHandle bio_for_writing() {
  BioHandle bio(BIO_new(BIO_s_mem()));
  if (!bio) throw_openssl_error("cannot allocate a memory buffer");
  return bio;
}

std::string bio_text(BIO* bio) {
  char* data = nullptr;
  const long n = BIO_get_mem_data(bio, &data);
  return n > 0 ? std::string(data, static_cast<std::size_t>(n)) : std::string();
}

}  // namespace covernet::security
