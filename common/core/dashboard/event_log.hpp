#pragma once
// The dashboard's recorded event stream, <run>/dashboard/events.jsonl: one
// event per line as the live stream sent it (see dashboard_event.hpp).

#include <cstddef>
#include <filesystem>
#include <vector>

#include "core/dashboard/dashboard_event.hpp"

namespace covernet::core {

inline constexpr const char* kDashboardEventLog = "dashboard/events.jsonl";

// Every event in the file, in order. Throws std::runtime_error naming the
// file (and the line) if it is missing or a line is not an event. A torn last
// line (the station was killed mid-write) is ignored; its number goes to
// *torn_line (0 if none) so that the caller can say so.
std::vector<DashboardEvent> read_event_log(const std::filesystem::path& path,
                                           std::size_t* torn_line = nullptr);

}  // namespace covernet::core
