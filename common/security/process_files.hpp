#pragma once
// The key material of one process in a folder `covernet security init` wrote:
// where each file is, and the check that turns what Fast DDS would reject with
// a bare "Cannot create participant due to initialization error" into a
// message naming the file and the fault.

#include <filesystem>
#include <string>
#include <string_view>

#include "security/security_error.hpp"

namespace covernet::security {

struct ProcessFiles {  // absolute paths, for one process
  std::filesystem::path identity_ca, identity_certificate, private_key, permissions_ca, governance,
      permissions;
  std::string subject;  // "CN=<id>,O=covernet"
};

// "CN=<id>,O=covernet" (RFC 2253 order, as Fast DDS compares it). Throws
// SecurityError for an id that is empty or holds characters a subject name
// would have to escape.
std::string subject_for(std::string_view process_id);

// Checks everything Fast DDS would reject with a bare "Cannot create participant
// due to initialization error": files present and readable, private key 0600
// (refused if group/other can read it), key matches certificate, certificate
// signed by DIR's identity CA, not expired / not yet valid (says which),
// governance and permissions signed by the permissions CA, permissions'
// subject and validity. Throws SecurityError naming the file and the fault.
ProcessFiles check_process_files(const std::filesystem::path& dir, std::string_view process_id);

}  // namespace covernet::security
