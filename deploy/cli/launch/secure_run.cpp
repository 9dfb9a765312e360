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

std::filesystem::path certificate_of(const std::filesystem::path& dir, const std::string& process_id) {
  return security::check_process_files(dir, process_id).identity_certificate;
}

namespace {
std::string property(const std::string& name, const std::string& value) {
  return "          <property><name>" + name + "</name><value>" + value + "</value></property>\n";
}
}  // namespace

std::string security_properties_xml(const std::filesystem::path& dir, const std::string& process_id) {
  const security::ProcessFiles f = security::check_process_files(dir, process_id);
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  const auto url = [](const std::filesystem::path& p) { return "file://" + p.string(); };
  return "        <propertiesPolicy><properties>\n" + property("dds.sec.auth.plugin", "builtin.PKI-DH") +
         property(auth + "identity_ca", url(f.identity_ca)) +
         property(auth + "identity_certificate", url(f.identity_certificate)) +
         property(auth + "private_key", url(f.private_key)) +
         property("dds.sec.access.plugin", "builtin.Access-Permissions") +
         property(access + "permissions_ca", url(f.permissions_ca)) +
         property(access + "governance", url(f.governance)) +
         property(access + "permissions", url(f.permissions)) +
         property("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC") +
         "        </properties></propertiesPolicy>\n";
}

}  // namespace covernet::cli
