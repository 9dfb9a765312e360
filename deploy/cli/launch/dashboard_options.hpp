#pragma once
// `covernet run`'s dashboard flags (--http ADDR:PORT, --no-dashboard) and the
// line that tells the user where to look: the ground station writes its
// page's URL to <run>/dashboard/address once it serves, the launcher prints it.

#include <CLI/CLI.hpp>

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace covernet::cli {

struct DashboardOptions {
  std::string http = "127.0.0.1:8470";  // loopback unless told otherwise
  bool off = false;
  double linger_s = 0.0;  // the page stays up this long after the mission
};

void add_dashboard_options(CLI::App& command, DashboardOptions& options);
// The ground station's extra arguments (empty when the dashboard is off).
// Throws std::invalid_argument for a bad --http value.
std::vector<std::string> ground_station_dashboard_args(const DashboardOptions& options);

// Prints "dashboard: URL" once the ground station has written it.
class DashboardAnnouncer {
 public:
  DashboardAnnouncer(std::filesystem::path run_dir, bool enabled);
  // Returns true once the URL is printed (then does nothing).
  bool poll(std::ostream& out);

 private:
  std::filesystem::path address_file_;
  bool done_;
};

}  // namespace covernet::cli
