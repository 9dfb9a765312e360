#include "security/openssl_error.hpp"

#include <openssl/err.h>

#include "security/security_error.hpp"

namespace covernet::security {

std::string take_openssl_errors() {
  std::string text;
  while (const unsigned long code = ERR_get_error()) {
    char buffer[256];
    ERR_error_string_n(code, buffer, sizeof buffer);
    if (!text.empty()) text += "; ";
    text += buffer;
  }
  return text;
}

void throw_openssl_error(const std::string& what) {
  const std::string errors = take_openssl_errors();
  throw SecurityError(errors.empty() ? what : what + ": " + errors);
}

}  // namespace covernet::security
