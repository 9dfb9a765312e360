#pragma once
// The one error of the key-material library: it names the file and what is
// wrong with it, in words an operator can act on.

#include <stdexcept>

namespace covernet::security {

class SecurityError : public std::runtime_error {
  using runtime_error::runtime_error;
};

}  // namespace covernet::security
