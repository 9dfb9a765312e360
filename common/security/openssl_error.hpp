#pragma once
// OpenSSL reports failures on a per-thread error queue: these turn the queue
// into the text of a SecurityError (and empty it, so no old error is blamed later).

#include <string>

namespace covernet::security {

// The queued errors, "; "-separated (empty if none), and the queue emptied.
std::string take_openssl_errors();

// Throws SecurityError("<what>: <queued errors>").
[[noreturn]] void throw_openssl_error(const std::string& what);

}  // namespace covernet::security
