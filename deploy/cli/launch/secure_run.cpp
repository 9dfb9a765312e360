#include "launch/secure_run.hpp"

#include "security/process_files.hpp"

namespace covernet::cli {

std::string security_fault(const std::filesystem::path& dir, const std::vector<std::string>& process_ids) {
  for (const std::string& id : process_ids) {
    try {
      security::check_process_files(dir, id);
    } catch (const security::SecurityError& e) {
      return "process '" + id + "': " + e.what();
    }
  }
  return "";
}

}  // namespace covernet::cli
