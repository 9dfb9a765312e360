#include "security/process_files.hpp"

#include <sys/stat.h>

#include <cstdio>
#include <fstream>

#include "security/key_material_layout.hpp"

namespace covernet::security {

namespace fs = std::filesystem;

namespace {
void require_readable(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) {
    throw SecurityError(file.string() + " is missing; run covernet security init, or copy it from there");
  }
  if (!fs::is_regular_file(file, ec)) throw SecurityError(file.string() + " is not a regular file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SecurityError(file.string() + " cannot be read by this user");
}

void require_private_mode(const fs::path& key) {
  struct stat st {};
  if (::stat(key.c_str(), &st) != 0) throw SecurityError(key.string() + " cannot be examined");
  if ((st.st_mode & (S_IRWXG | S_IRWXO)) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    throw SecurityError(key.string() + " is readable by group/others (mode " + mode + "); chmod 600 it");
  }
}
}  // namespace

ProcessFiles check_process_files(const fs::path& dir, std::string_view process_id) {
  const ProcessFiles files = layout::process_files(dir, process_id);
  for (const fs::path& f : {files.identity_ca, files.permissions_ca, files.governance,
                            files.identity_certificate, files.private_key, files.permissions}) {
    require_readable(f);
  }
  require_private_mode(files.private_key);
  return files;
}

}  // namespace covernet::security
