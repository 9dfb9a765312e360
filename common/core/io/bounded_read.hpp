#pragma once
// Input files read whole, but never past a bound: /dev/zero, a FIFO that never
// ends or a multi-gigabyte file given by mistake is refused after `max_bytes`
// instead of filling memory.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace covernet::core {

// The whole of `path`, or nullopt if it holds more than `max_bytes` (then
// at most max_bytes plus one buffer were read). Throws std::runtime_error naming the
// path and the cause if it cannot be opened or read.
std::optional<std::string> read_file_bounded(const std::filesystem::path& path, std::size_t max_bytes);

}  // namespace covernet::core
