#pragma once
// The files of a run folder that every mission kind writes the same way: whole
// text files in and out (atomically, core/io/atomic_file.hpp), and the folder
// itself: prepare_run_folder creates it and refuses one that already exists
// unless the user asked to replace it (--force), and then replaces it whole.
// Names derived from input become file names only through safe_file_name, so
// a sweep value or an agent id never leads out of the folder.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace covernet::core {

// Writes `text` to `path` atomically (write_file_atomically); throws
// FileWriteError (a std::runtime_error) naming the path.
void write_text_file(const std::filesystem::path& path, const std::string& text);
// The whole file as is; throws std::runtime_error naming the path.
std::string read_text_file(const std::filesystem::path& path);

// Why a run folder cannot be used; what() names the folder.
class RunFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The marker every run folder carries, so that --force deletes only folders
// that covernet made.
inline constexpr const char* kRunFolderMarker = ".covernet-run";

// Creates `dir` (and its parents) with the marker in it. If `dir` exists and
// is not empty: without `force` throws RunFolderError ("exists ...; pass
// --force to replace it"); with `force` removes it whole first, but only if it
// carries the marker (a folder covernet did not make is never deleted). A
// `dir` that is a file is refused either way. A run folder describes one run:
// old stores would otherwise be resumed.
void prepare_run_folder(const std::filesystem::path& dir, bool force);

// `text` as one file-name component: characters other than letters, digits
// and "._-=,+" become '_', and a name that would be empty or start with '.'
// (".", "..", hidden) gets a leading '_'. Bounded to 200 bytes.
std::string safe_file_name(const std::string& text);

// True if `text` is usable as a file-name component as it is (safe_file_name
// would not change it).
bool is_safe_file_name(const std::string& text);

}  // namespace covernet::core
