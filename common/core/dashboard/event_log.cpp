#include "core/dashboard/event_log.hpp"

#include <fstream>
#include <stdexcept>
#include <string>

#include "core/scenario/file_readability.hpp"

namespace covernet::core {

std::vector<DashboardEvent> read_event_log(const std::filesystem::path& path, std::size_t* torn_line) {
  if (torn_line != nullptr) *torn_line = 0;
  require_readable_file(path);
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read the dashboard event log " + path.string());
  std::vector<DashboardEvent> events;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    try {
      events.push_back(event_from_json_line(line));
    } catch (const std::invalid_argument& e) {
      if (in.eof()) {  // the last line, cut short by a kill
        if (torn_line != nullptr) *torn_line = number;
        break;
      }
      throw std::runtime_error(path.string() + ":" + std::to_string(number) +
                               ": not a dashboard event: " + e.what());
    }
  }
  return events;
}

}  // namespace covernet::core
