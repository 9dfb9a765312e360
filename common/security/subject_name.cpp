#include <string>

#include "security/process_files.hpp"

namespace covernet::security {

namespace {
// Characters RFC 2253 never escapes, so the subject Fast DDS prints from a
// certificate is the very string written into the permissions document.
bool plain_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
         c == '.';
}
}  // namespace

std::string subject_for(std::string_view process_id) {
  if (process_id.empty()) throw SecurityError("a process id must not be empty");
  for (char c : process_id) {
    if (!plain_name_char(c)) {
      throw SecurityError(
          "process id '" + std::string(process_id) +
          "' may hold only letters, digits, '_', '-' and '.' (it becomes a certificate's CN)");
    }
  }
  return "CN=" + std::string(process_id) + ",O=covernet";
}

}  // namespace covernet::security
