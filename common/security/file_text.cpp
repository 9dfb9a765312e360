#include "security/file_text.hpp"

#include <fstream>
#include <sstream>

#include "security/security_error.hpp"

namespace covernet::security {

namespace fs = std::filesystem;

std::string read_file_text(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) {
    throw SecurityError(file.string() +
                        " is missing; run covernet security init, or copy it from its folder");
  }
  if (!fs::is_regular_file(file, ec)) throw SecurityError(file.string() + " is not a regular file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SecurityError(file.string() + " cannot be read by this user");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw SecurityError("cannot read " + file.string());
  return text.str();
}

}  // namespace covernet::security
