#pragma once
// `covernet security init`'s work: a key-material folder for one deployment
// (docs/security.md, "Key material"): both CAs, a key and certificate per
// process, the signed governance, a signed permissions document per process
// and manifest.json.

#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "security/domain_range.hpp"
#include "security/governance_document.hpp"
#include "security/permissions_document.hpp"
#include "security/security_error.hpp"
#include "security/validity.hpp"

namespace covernet::security {

// What a request or its folder gets wrong (bad input, as opposed to a failure while writing).
class KeyMaterialInputError : public SecurityError {
  using SecurityError::SecurityError;
};

// Certificates last 1 to this many days.
inline constexpr int kMaxValidityDays = 3650;

struct KeyMaterialProcess {
  std::string id;
  std::string role;   // for the manifest and the operator
  TopicGrant topics;  // what its permissions allow
};

struct KeyMaterialRequest {
  std::string scenario;  // the scenario's name, for the manifest
  DomainRange domains;
  int days = 30;
  std::time_t now = 0;
  std::vector<KeyMaterialProcess> processes;
  ProtectionProfile protection = ProtectionProfile::encrypt;  // what the governance protects how
};

struct WrittenKeyMaterial {
  std::vector<std::filesystem::path> files;  // relative to the folder, in the order written
  Validity validity;                         // of every certificate and grant
};

// Throws KeyMaterialInputError unless `dir` is a new or empty folder whose parent exists.
void require_new_or_empty_folder(const std::filesystem::path& dir);

// Writes the folder `dir`, which must not exist or be empty (its parent must
// exist). Everything is written beside it first and moved into place at the
// end, so a failure leaves no half folder. Throws KeyMaterialInputError for
// bad input (the folder, the days, a process id) and SecurityError for a
// failure while writing.
WrittenKeyMaterial write_key_material(const std::filesystem::path& dir, const KeyMaterialRequest& request);

}  // namespace covernet::security
