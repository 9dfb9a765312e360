#pragma once
// The files of a run folder that every mission kind writes the same way:
// whole text files in and out, and clearing what an earlier run left.

#include <filesystem>
#include <string>

namespace covernet::core {

// Writes `text` to `path` as is; throws std::runtime_error naming the path.
void write_text_file(const std::filesystem::path& path, const std::string& text);
// The whole file as is; throws std::runtime_error naming the path.
std::string read_text_file(const std::filesystem::path& path);

// Empties what an earlier run left in dir (stores, logs, outputs): a run
// folder describes one run, and old stores would otherwise be resumed.
void reset_run_folder(const std::string& dir);

}  // namespace covernet::core
