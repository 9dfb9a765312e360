#include "security/key_material_layout.hpp"

namespace covernet::security::layout {

namespace fs = std::filesystem;

fs::path manifest(const fs::path& dir) { return dir / "manifest.json"; }
fs::path ca_folder(const fs::path& dir) { return dir / "ca"; }
fs::path identity_ca_certificate(const fs::path& dir) { return ca_folder(dir) / "identity_ca.pem"; }
fs::path identity_ca_key(const fs::path& dir) { return ca_folder(dir) / "identity_ca.key"; }
fs::path permissions_ca_certificate(const fs::path& dir) { return ca_folder(dir) / "permissions_ca.pem"; }
fs::path permissions_ca_key(const fs::path& dir) { return ca_folder(dir) / "permissions_ca.key"; }
fs::path governance_xml(const fs::path& dir) { return dir / "governance.xml"; }
fs::path governance_signed(const fs::path& dir) { return dir / "governance.p7s"; }
fs::path process_folder(const fs::path& dir, std::string_view process_id) { return dir / process_id; }
fs::path identity_certificate(const fs::path& dir, std::string_view process_id) {
  return process_folder(dir, process_id) / "identity.pem";
}
fs::path private_key(const fs::path& dir, std::string_view process_id) {
  return process_folder(dir, process_id) / "identity.key";
}
fs::path permissions_xml(const fs::path& dir, std::string_view process_id) {
  return process_folder(dir, process_id) / "permissions.xml";
}
fs::path permissions_signed(const fs::path& dir, std::string_view process_id) {
  return process_folder(dir, process_id) / "permissions.p7s";
}

ProcessFiles process_files(const fs::path& dir, std::string_view process_id) {
  const fs::path root = fs::absolute(dir).lexically_normal();
  ProcessFiles files;
  files.identity_ca = identity_ca_certificate(root);
  files.identity_certificate = identity_certificate(root, process_id);
  files.private_key = private_key(root, process_id);
  files.permissions_ca = permissions_ca_certificate(root);
  files.governance = governance_signed(root);
  files.permissions = permissions_signed(root, process_id);
  files.subject = subject_for(process_id);
  return files;
}

}  // namespace covernet::security::layout
