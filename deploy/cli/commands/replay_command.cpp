#include "commands/replay_command.hpp"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>
#include <thread>

#include "core/dashboard/dashboard_hub.hpp"
#include "core/dashboard/event_log.hpp"
#include "core/dashboard/http_address.hpp"
#include "core/scenario/file_readability.hpp"
#include "exit_codes.hpp"
#include "process/stop_signal.hpp"
#include "web/dashboard_server.hpp"

namespace covernet::cli {

namespace {
namespace fs = std::filesystem;

struct ReplayOptions {
  std::string run_dir;
  std::string http = "127.0.0.1:8470";
  double for_s = 0.0;
};

int replay(const ReplayOptions& o) {
  core::HttpAddress address;
  try {
    address = core::parse_http_address(o.http);
  } catch (const std::invalid_argument& e) {
    std::cerr << "covernet replay: --http " << e.what() << "\n";
    return kExitBadInput;
  }
  const fs::path log = fs::path(o.run_dir) / core::kDashboardEventLog;
  if (const std::string reason = core::unreadable_file_reason(log); !reason.empty()) {
    std::error_code ec;
    if (!fs::exists(log, ec) && !ec) {
      std::cerr << "covernet replay: " << log.string()
                << " not found: is this a run folder written by `covernet run`?\n";
    } else {
      std::cerr << "covernet replay: " << reason << "\n";
    }
    return kExitBadInput;
  }
  std::vector<core::DashboardEvent> events;
  std::size_t torn_line = 0;
  try {
    events = core::read_event_log(log, &torn_line);
    if (torn_line != 0) {
      std::cerr << "covernet replay: note: " << log.string() << ":" << torn_line
                << ": the last line is cut short (the station was killed while writing it?); replaying the "
                << events.size() << " events before it\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "covernet replay: " << e.what() << "\n";
    return kExitBadInput;
  }
  nlohmann::json all = nlohmann::json::array();
  core::DashboardHubOptions hub_options;
  hub_options.mode = "replay";
  core::DashboardHub hub(hub_options);
  for (const core::DashboardEvent& e : events) {
    all.push_back(nlohmann::json::parse(core::to_json_line(e)));
    hub.publish(e.kind, e.t, e.fields);
  }
  hub.flush();
  web::DashboardServer server(hub, all.dump());
  core::HttpAddress bound;
  try {
    bound = server.start(address);
  } catch (const std::exception& e) {
    std::cerr << "covernet replay: " << e.what() << "\n";
    return kExitFailure;
  }
  std::cerr << "covernet replay: " << events.size() << " events from " << log.string() << "\n";
  std::cout << "covernet replay: dashboard at " << bound.url() << std::endl;
  const std::atomic<bool>& stop = process::install_stop_signal();
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.for_s);
  while (!stop && (o.for_s <= 0.0 || std::chrono::steady_clock::now() < until)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  server.stop();
  return kExitOk;
}
}  // namespace

void register_replay_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ReplayOptions>();
  CLI::App* cmd = app.add_subcommand("replay", "Serve the dashboard of a recorded run, with a time slider");
  cmd->add_option("run_dir", o->run_dir, "Run folder written by `covernet run` or `covernet sim --event-log`")->required();
  cmd->add_option("--http", o->http, "Serve at ADDR:PORT (default 127.0.0.1:8470; port 0: any free one)");
  cmd->add_option("--for", o->for_s, "Stop after this many seconds (default: until interrupted)")
      ->check(CLI::Range(0.0, 1e9));
  cmd->callback([o, &exit_code] { exit_code = replay(*o); });
}

}  // namespace covernet::cli
