#include "security/host_export.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "security/file_text.hpp"
#include "security/key_material.hpp"
#include "security/key_material_layout.hpp"
#include "security/new_file.hpp"
#include "security/process_files.hpp"

namespace covernet::security {

namespace fs = std::filesystem;

namespace {
class HostFolderWriter {
 public:
  HostFolderWriter(fs::path from, fs::path to) : from_(std::move(from)), to_(std::move(to)) {}

  void folder(const fs::path& relative) {
    const fs::path path = to_ / relative;
    if (::mkdir(path.c_str(), 0755) != 0) {
      throw SecurityError("cannot create " + path.string() + ": " + std::strerror(errno));
    }
  }
  void copy(const fs::path& relative, FileAccess access) {
    write_new_file(to_ / relative, read_file_text(from_ / relative), access);
    written_.push_back(relative);
  }
  const std::vector<fs::path>& written() const { return written_; }

 private:
  fs::path from_;
  fs::path to_;
  std::vector<fs::path> written_;
};

void require_sound(const fs::path& dir, const std::vector<std::string>& ids) {
  if (ids.empty()) throw KeyMaterialInputError("no process to export the key material of");
  for (const std::string& id : ids) {
    try {
      check_process_files(dir, id);
    } catch (const SecurityError& e) {
      throw KeyMaterialInputError(std::string(e.what()) + " (nothing exported)");
    }
  }
}
}  // namespace

std::vector<fs::path> export_host_folder(const fs::path& dir, const fs::path& out,
                                         const std::vector<std::string>& process_ids) {
  require_sound(dir, process_ids);
  require_new_or_empty_folder(out);
  std::error_code ec;
  if (!fs::exists(out, ec) && !fs::create_directory(out, ec)) {
    throw SecurityError("cannot create " + out.string() + ": " + ec.message());
  }
  HostFolderWriter w(dir, out);
  w.folder(layout::ca_folder(""));
  w.copy(layout::identity_ca_certificate(""), FileAccess::world_readable);
  w.copy(layout::permissions_ca_certificate(""), FileAccess::world_readable);
  w.copy(layout::governance_xml(""), FileAccess::world_readable);
  w.copy(layout::governance_signed(""), FileAccess::world_readable);
  w.copy(layout::manifest(""), FileAccess::world_readable);
  for (const std::string& id : process_ids) {
    w.folder(layout::process_folder("", id));
    w.copy(layout::private_key("", id), FileAccess::owner_only);
    w.copy(layout::identity_certificate("", id), FileAccess::world_readable);
    w.copy(layout::permissions_xml("", id), FileAccess::world_readable);
    w.copy(layout::permissions_signed("", id), FileAccess::world_readable);
  }
  return w.written();
}

}  // namespace covernet::security
