#include "security/key_material.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <set>

#include "security/certificate_authority.hpp"
#include "security/governance_document.hpp"
#include "security/key_material_layout.hpp"
#include "security/manifest.hpp"
#include "security/new_file.hpp"
#include "security/private_key.hpp"
#include "security/process_files.hpp"
#include "security/security_error.hpp"
#include "security/smime_document.hpp"

namespace covernet::security {

namespace fs = std::filesystem;

namespace {
// Absolute, and without a trailing '/' (whose file name would be empty).
fs::path folder_path(const fs::path& dir) {
  fs::path p = fs::absolute(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p;
}
}  // namespace

void require_new_or_empty_folder(const fs::path& dir) {
  std::error_code ec;
  const fs::path parent = folder_path(dir).parent_path();
  if (!fs::is_directory(parent, ec)) {
    throw KeyMaterialInputError(dir.string() + ": its parent folder " + parent.string() + " does not exist");
  }
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec)) throw KeyMaterialInputError(dir.string() + " exists and is not a folder");
  if (!fs::is_empty(dir, ec)) {
    throw KeyMaterialInputError(dir.string() +
                                " is not empty: key material is never written over other files; " +
                                "name a new or empty folder");
  }
}

namespace {
void require_valid_request(const KeyMaterialRequest& r) {
  if (r.days < 1 || r.days > kMaxValidityDays) {
    throw KeyMaterialInputError("--days " + std::to_string(r.days) + ": certificates last 1 to " +
                                std::to_string(kMaxValidityDays) + " days");
  }
  if (r.processes.empty()) throw KeyMaterialInputError("no process to make key material for");
  std::set<std::string> ids;
  for (const KeyMaterialProcess& p : r.processes) {
    try {
      subject_for(p.id);
    } catch (const SecurityError& e) {
      throw KeyMaterialInputError(e.what());
    }
    if (!ids.insert(p.id).second) throw KeyMaterialInputError("process id '" + p.id + "' appears twice");
  }
}

// Writes the files under `root`, keeping the list of what it wrote.
class FolderWriter {
 public:
  explicit FolderWriter(fs::path root) : root_(std::move(root)) {}
  // Created with its mode (less the umask), as the files are.
  void folder(const fs::path& path, mode_t mode) {
    if (::mkdir(path.c_str(), mode) != 0) {
      throw SecurityError("cannot create " + path.string() + ": " + std::strerror(errno));
    }
  }
  void file(const fs::path& path, const std::string& content, FileAccess access) {
    write_new_file(path, content, access);
    written_.push_back(path.lexically_relative(root_));
  }
  std::vector<fs::path> written() const { return written_; }

 private:
  fs::path root_;
  std::vector<fs::path> written_;
};

void write_authority(FolderWriter& w, const CertificateAuthority& ca, const fs::path& certificate,
                     const fs::path& key) {
  w.file(key, private_key_pem(ca.key.get()), FileAccess::owner_only);
  w.file(certificate, certificate_pem(ca.certificate.get()), FileAccess::world_readable);
}

void write_process(FolderWriter& w, const fs::path& root, const KeyMaterialProcess& p,
                   const CertificateAuthority& identity_ca, const CertificateAuthority& permissions_ca,
                   const KeyMaterialRequest& r, const Validity& validity) {
  const ProcessFiles files = layout::process_files(root, p.id);
  w.folder(layout::process_folder(root, p.id), 0755);
  const Identity identity = issue_identity(identity_ca, p.id, validity);
  w.file(files.private_key, private_key_pem(identity.key.get()), FileAccess::owner_only);
  w.file(files.identity_certificate, certificate_pem(identity.certificate.get()), FileAccess::world_readable);
  const std::string xml =
      permissions_xml({p.id, files.subject, grant_validity_for(validity), r.domains, p.topics});
  w.file(layout::permissions_xml(root, p.id), xml, FileAccess::world_readable);
  w.file(files.permissions, sign_document(xml, permissions_ca), FileAccess::world_readable);
}

Manifest manifest_of(const KeyMaterialRequest& r, const Validity& validity) {
  Manifest m{r.scenario, r.domains, validity, {}};
  for (const KeyMaterialProcess& p : r.processes) m.processes.push_back({p.id, p.role, subject_for(p.id)});
  return m;
}

WrittenKeyMaterial write_folder(const fs::path& root, const KeyMaterialRequest& r) {
  const Validity validity = validity_for_days(r.now, r.days);
  FolderWriter w(root);
  w.folder(layout::ca_folder(root), 0700);
  const CertificateAuthority identity_ca =
      create_certificate_authority("covernet identity CA", CertificateRole::identity_ca, validity);
  write_authority(w, identity_ca, layout::identity_ca_certificate(root), layout::identity_ca_key(root));
  const CertificateAuthority permissions_ca =
      create_certificate_authority("covernet permissions CA", CertificateRole::permissions_ca, validity);
  write_authority(w, permissions_ca, layout::permissions_ca_certificate(root),
                  layout::permissions_ca_key(root));
  const std::string governance = governance_xml(covernet_governance(r.domains, r.protection));
  w.file(layout::governance_xml(root), governance, FileAccess::world_readable);
  w.file(layout::governance_signed(root), sign_document(governance, permissions_ca),
         FileAccess::world_readable);
  for (const KeyMaterialProcess& p : r.processes) {
    write_process(w, root, p, identity_ca, permissions_ca, r, validity);
  }
  w.file(layout::manifest(root), manifest_json(manifest_of(r, validity)), FileAccess::world_readable);
  return {w.written(), validity};
}
}  // namespace

WrittenKeyMaterial write_key_material(const fs::path& dir, const KeyMaterialRequest& request) {
  require_valid_request(request);
  require_new_or_empty_folder(dir);
  const fs::path target = folder_path(dir);
  const fs::path staging =
      target.parent_path() / ("." + target.filename().string() + ".partial-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(staging, ec);
  try {
    fs::create_directory(staging);
    WrittenKeyMaterial written = write_folder(staging, request);
    // An empty folder is replaced by the rename; a new one is created by it.
    fs::rename(staging, target);
    return written;
  } catch (const fs::filesystem_error& e) {
    fs::remove_all(staging, ec);
    throw SecurityError(std::string("cannot write the key material: ") + e.what());
  } catch (...) {
    fs::remove_all(staging, ec);
    throw;
  }
}

}  // namespace covernet::security
