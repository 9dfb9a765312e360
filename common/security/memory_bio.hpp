#pragma once
// Text in and out of OpenSSL's BIO streams, in memory.

#include <string>
#include <string_view>

#include "security/openssl_handles.hpp"

namespace covernet::security {

// A read-only BIO over a copy of `text`.
BioHandle bio_reading(std::string_view text);
// An empty, writable memory BIO.
BioHandle bio_for_writing();
// Everything written into a memory BIO so far.
std::string bio_text(BIO* bio);

}  // namespace covernet::security
