#pragma once
// Errors thrown by the DDS layer. Setup problems (a missing profile, a bad domain id)
// and runtime failures (a write that could not be queued) are exceptions because an
// agent that silently carries on without its link would produce wrong results.

#include <stdexcept>
#include <string>

namespace covernet::dds {

/// A DDS entity could not be created or an operation on it failed.
class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The environment or the XML profile is unusable; the message names the culprit
/// (file path, variable, value) so the user can fix it without a debugger.
class ConfigError : public DdsError {
 public:
  using DdsError::DdsError;
};

}  // namespace covernet::dds
