#include "commands/security_export_command.hpp"

#include <sys/stat.h>

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/step/agent_roles.hpp"
#include "exit_codes.hpp"
#include "launch/host_plan.hpp"
#include "launch/launch_plan.hpp"
#include "launch/readable_file_check.hpp"
#include "process/role_topics.hpp"
#include "security/host_export.hpp"
#include "security/key_material.hpp"

namespace covernet::cli {

namespace {
namespace fs = std::filesystem;

struct SecurityExportOptions {
  std::string dir;
  std::string out;
  std::vector<std::string> ids;
  std::string hosts;
  std::string scenario;
};

const char* kCommand = "covernet security export: ";

struct HostProcesses {
  std::string host;  // empty: the one host of --id
  std::vector<std::string> ids;
};

// Each host of the plan with its agents, the clock on the clock's host and
// the Discovery Server beside the ground station (where `covernet run --hosts` starts it).
std::vector<HostProcesses> processes_by_host(const HostPlan& plan) {
  std::vector<HostProcesses> hosts;
  for (const PlannedHost& h : plan.hosts) {
    HostProcesses p{h.name, h.agents};
    if (h.name == plan.clock_host) p.ids.push_back(process::kClockProcessId);
    for (const std::string& a : h.agents) {
      if (a == core::kGroundStationId) p.ids.push_back(process::kDiscoveryServerProcessId);
    }
    hosts.push_back(std::move(p));
  }
  return hosts;
}

// Null after saying what is wrong with the scenario or the plan.
std::optional<std::vector<HostProcesses>> planned_hosts(const SecurityExportOptions& o) {
  const std::unique_ptr<const LaunchPlan> mission = load_launch_plan(o.scenario, "security export");
  if (!mission) return std::nullopt;
  try {
    return processes_by_host(load_host_plan(o.hosts, mission->plan().agents, /*discovery_server=*/true));
  } catch (const HostPlanError& e) {
    std::cerr << kCommand << e.what() << "\n";
    return std::nullopt;
  }
}

void export_one(const SecurityExportOptions& o, const HostProcesses& h, const fs::path& out) {
  const std::vector<fs::path> files = security::export_host_folder(o.dir, out, h.ids);
  std::cout << kCommand << "wrote " << files.size() << " files to " << out.string() << " for";
  for (const std::string& id : h.ids) std::cout << " " << id;
  std::cout << "\n";
}

int export_all(const SecurityExportOptions& o, const std::vector<HostProcesses>& hosts) {
  try {
    if (hosts.size() == 1 && hosts.front().host.empty()) {
      export_one(o, hosts.front(), o.out);
      return kExitOk;
    }
    security::require_new_or_empty_folder(o.out);
    fs::create_directories(o.out);
    for (const HostProcesses& h : hosts) export_one(o, h, fs::path(o.out) / h.host);
  } catch (const security::KeyMaterialInputError& e) {
    std::cerr << kCommand << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << kCommand << e.what() << "\n";
    return kExitFailure;
  }
  std::cout << kCommand << "copy each " << o.out << "/<host>/ to its host, keeping the modes\n";
  return kExitOk;
}

int run_security_export(const SecurityExportOptions& o) {
  if (o.ids.empty() == o.hosts.empty()) {
    std::cerr << kCommand << "name the processes with --id ID... or a host plan with --hosts FILE\n";
    return kExitBadInput;
  }
  if (!o.hosts.empty() && o.scenario.empty()) {
    std::cerr << kCommand << "--hosts needs --scenario FILE (the plan names the scenario's agents)\n";
    return kExitBadInput;
  }
  if (o.ids.empty()) {
    const auto hosts = planned_hosts(o);
    return hosts ? export_all(o, *hosts) : kExitBadInput;
  }
  return export_all(o, {{"", o.ids}});
}
}  // namespace

void register_security_export_command(CLI::App& security, int& exit_code) {
  auto o = std::make_shared<SecurityExportOptions>();
  CLI::App* cmd = security.add_subcommand(
      "export", "Copy what a host needs (CA certificates, governance, its processes' folders; no CA key)");
  cmd->add_option("dir", o->dir, "Folder `covernet security init` wrote")->required();
  cmd->add_option("out", o->out, "Folder to write (new or empty); with --hosts, one sub-folder per host")
      ->required();
  cmd->add_option("--id", o->ids, "A process the host runs (repeatable)");
  cmd->add_option("--hosts", o->hosts, "Host plan (as `covernet run --hosts`): one folder per host")
      ->check(readable_file())
      ->excludes("--id");
  cmd->add_option("--scenario", o->scenario, "The scenario of the host plan")->check(readable_file());
  cmd->callback([o, &exit_code] { exit_code = run_security_export(*o); });
}

}  // namespace covernet::cli
