#include "launch/dashboard_options.hpp"

#include <fstream>

#include "core/dashboard/http_address.hpp"

namespace covernet::cli {

void add_dashboard_options(CLI::App& command, DashboardOptions& options) {
  command.add_option("--http", options.http,
                     "Serve the live dashboard at ADDR:PORT (default 127.0.0.1:8470; a taken port "
                     "falls back to a free one, the address is printed)");
  command
      .add_option("--dashboard-linger", options.linger_s,
                  "Keep the dashboard up this many seconds after the mission ends (default 0)")
      ->check(CLI::Range(0.0, 86400.0));
  command.add_flag("--no-dashboard", options.off,
                   "Do not serve the dashboard (its event log is still recorded)");
}

std::vector<std::string> ground_station_dashboard_args(const DashboardOptions& options) {
  if (options.off) return {};
  core::parse_http_address(options.http);  // reject it here, not in a child's log
  std::vector<std::string> args{"--http", options.http};
  if (options.linger_s > 0.0) args.insert(args.end(), {"--linger", std::to_string(options.linger_s)});
  return args;
}

DashboardOptions behind_relay(DashboardOptions options) {
  options.http = "127.0.0.1:0";
  return options;
}

DashboardAnnouncer::DashboardAnnouncer(std::filesystem::path run_dir, bool enabled, std::string shown_url)
    : address_file_(std::move(run_dir) / "dashboard" / "address"),
      done_(!enabled),
      shown_url_(std::move(shown_url)) {}

bool DashboardAnnouncer::poll(std::ostream& out) {
  if (done_) return true;
  std::ifstream in(address_file_);
  std::string url;
  if (!(in >> url)) return false;
  if (!shown_url_.empty()) url = shown_url_;
  out << "covernet run: dashboard at " << url << std::endl;
  done_ = true;
  return true;
}

}  // namespace covernet::cli
