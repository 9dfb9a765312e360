#include "commands/security_command.hpp"

#include <ctime>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands/security_export_command.hpp"
#include "exit_codes.hpp"
#include "launch/launch_plan.hpp"
#include "launch/readable_file_check.hpp"
#include "process/role_topics.hpp"
#include "security/certificate.hpp"
#include "security/key_material.hpp"
#include "security/key_material_layout.hpp"
#include "security/manifest.hpp"
#include "security/process_files.hpp"

namespace covernet::cli {

namespace {
namespace fs = std::filesystem;

struct SecurityInitOptions {
  std::string dir;
  std::string scenario;
  int days = 30;
  std::string domain_range = "0-" + std::to_string(security::kHighestDomainId);
  std::string protection = "encrypt";
};

struct SecurityCheckOptions {
  std::string dir;
  std::string scenario;          // empty: the processes of DIR/manifest.json
  std::vector<std::string> ids;  // non-empty: only these (a host's processes)
};

// The processes of a scenario with their grants; null after saying what is wrong with the file.
std::optional<std::vector<process::MissionProcess>> scenario_processes(const std::string& scenario,
                                                                       const std::string& command,
                                                                       std::string* name = nullptr) {
  const std::unique_ptr<const LaunchPlan> plan = load_launch_plan(scenario, command);
  if (!plan) return std::nullopt;
  if (name != nullptr) *name = plan->plan().name;
  return process::mission_processes(plan->plan().agents);
}

// What init wrote, a line per folder: "  sn0/  identity.key (0600) identity.pem ...".
void print_written(const fs::path& dir, const security::WrittenKeyMaterial& written) {
  std::map<fs::path, std::string> folders;
  std::vector<fs::path> order;
  for (const fs::path& f : written.files) {
    const fs::path folder = f.parent_path();
    if (!folders.count(folder)) order.push_back(folder);
    std::string& line = folders[folder];
    line += " " + f.filename().string();
    if (f.extension() == ".key") line += " (0600)";
  }
  std::cout << "covernet security init: wrote " << written.files.size() << " files to " << dir.string()
            << ":\n";
  for (const fs::path& folder : order) {
    std::cout << "  " << (folder.empty() ? std::string(".") : folder.string() + "/") << folders[folder]
              << "\n";
  }
  std::cout << "certificates and grants valid from " << security::utc_timestamp(written.validity.not_before)
            << " until " << security::utc_timestamp(written.validity.not_after) << " (expiry)\n"
            << "keep " << security::layout::ca_folder(dir).string()
            << "/*.key offline: a host needs only the CA certificates, governance.p7s and its own processes' "
               "folders (docs/security.md)\n";
}

int run_security_init(const SecurityInitOptions& o) {
  const char* command = "covernet security init: ";
  security::KeyMaterialRequest request;
  try {
    security::require_new_or_empty_folder(o.dir);
    request.domains = security::parse_domain_range(o.domain_range);
  } catch (const security::SecurityError& e) {
    std::cerr << command << e.what() << "\n";
    return kExitBadInput;
  }
  const auto processes = scenario_processes(o.scenario, "security init", &request.scenario);
  if (!processes) return kExitBadInput;
  request.days = o.days;
  request.now = std::time(nullptr);
  request.protection = security::protection_profile_named(o.protection);
  for (const process::MissionProcess& p : *processes) {
    request.processes.push_back({p.id, p.role, {p.topics.publish, p.topics.subscribe}});
  }
  try {
    print_written(o.dir, security::write_key_material(o.dir, request));
    std::cout << "governance: protection " << to_string(request.protection) << " (docs/security.md)\n";
  } catch (const security::KeyMaterialInputError& e) {
    std::cerr << command << e.what() << "\n";
    return kExitBadInput;
  } catch (const security::SecurityError& e) {
    std::cerr << command << e.what() << "\n";
    return kExitFailure;
  }
  return kExitOk;
}

// The ids to check: those named, else the scenario's processes, else the manifest's.
std::optional<std::vector<std::string>> ids_to_check(const SecurityCheckOptions& o) {
  if (!o.ids.empty()) return o.ids;
  std::vector<std::string> ids;
  if (!o.scenario.empty()) {
    const auto processes = scenario_processes(o.scenario, "security check");
    if (!processes) return std::nullopt;
    for (const process::MissionProcess& p : *processes) ids.push_back(p.id);
    return ids;
  }
  try {
    for (const security::ManifestProcess& p : security::read_manifest(o.dir).processes) ids.push_back(p.id);
  } catch (const security::SecurityError& e) {
    std::cerr << "covernet security check: " << e.what() << " (or name the processes with --scenario FILE)\n";
    return std::nullopt;
  }
  return ids;
}

std::string valid_until(const security::ProcessFiles& files) {
  const security::CertificateHandle cert = security::read_certificate(files.identity_certificate);
  return security::utc_timestamp(security::certificate_validity(cert.get()).not_after);
}

int run_security_check(const SecurityCheckOptions& o) {
  std::error_code ec;
  if (!fs::is_directory(o.dir, ec)) {
    std::cerr << "covernet security check: " << o.dir << " is not a folder\n";
    return kExitBadInput;
  }
  const auto ids = ids_to_check(o);
  if (!ids) return kExitBadInput;
  std::size_t faults = 0;
  for (const std::string& id : *ids) {
    try {
      const security::ProcessFiles files = security::check_process_files(o.dir, id);
      std::cout << id << ": ok (" << files.subject << ", valid until " << valid_until(files) << ")\n";
    } catch (const security::SecurityError& e) {
      std::cout << e.what() << "\n";
      ++faults;
    }
  }
  for (const fs::path& key :
       {security::layout::identity_ca_key(o.dir), security::layout::permissions_ca_key(o.dir)}) {
    if (fs::exists(key, ec)) {
      std::cout << "note: " << key.string() << " is here; a host running processes needs no CA key\n";
    }
  }
  if (faults == 0) return kExitOk;
  std::cerr << "covernet security check: " << faults << " of " << ids->size() << " processes have faults\n";
  return kExitBadInput;
}
}  // namespace

void register_security_command(CLI::App& app, int& exit_code) {
  CLI::App* security = app.add_subcommand("security", "Key material of DDS Security (docs/security.md)");
  security->require_subcommand(1);

  auto init_options = std::make_shared<SecurityInitOptions>();
  CLI::App* init = security->add_subcommand(
      "init",
      "Write both CAs, a key, certificate and signed permissions per process, and the signed governance");
  init->add_option("dir", init_options->dir, "Folder to write (new or empty)")->required();
  init->add_option("--scenario", init_options->scenario, "Scenario file whose processes get key material")
      ->required()
      ->check(readable_file());
  init->add_option("--days", init_options->days, "Days the certificates and grants are valid (default 30)")
      ->check(CLI::Range(1, security::kMaxValidityDays));
  init->add_option("--domain-range", init_options->domain_range,
                   "DDS domain ids the governance and grants cover, A-B (default 0-232)");
  init->add_option("--protection", init_options->protection,
                   "What the governance protects: encrypt (default: everything encrypted), payload "
                   "(samples' data, discovery and liveliness encrypted; RTPS messages and "
                   "heartbeats/acknacks unprotected)")
      ->check(CLI::IsMember({"encrypt", "payload"}));
  init->callback([init_options, &exit_code] { exit_code = run_security_init(*init_options); });

  auto check_options = std::make_shared<SecurityCheckOptions>();
  CLI::App* check = security->add_subcommand(
      "check", "Check every process's key material as Fast DDS would take it (exit 2 on any fault)");
  check->add_option("dir", check_options->dir, "Folder `covernet security init` wrote (or a host's copy)")
      ->required();
  check
      ->add_option("--scenario", check_options->scenario,
                   "Check this scenario's processes (default: those of DIR/manifest.json)")
      ->check(readable_file());
  check
      ->add_option("--id", check_options->ids,
                   "Check only this process (repeatable): on a host, the processes it runs")
      ->excludes("--scenario");
  check->callback([check_options, &exit_code] { exit_code = run_security_check(*check_options); });

  register_security_export_command(*security, exit_code);
}

}  // namespace covernet::cli
