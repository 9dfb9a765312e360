#pragma once
// Every output file covernet writes goes through write_file_atomically: the
// text goes to a temporary file in the same folder, every write, the fsync and
// the close are checked, and only then is it renamed over the target. A reader
// therefore sees the old file or the whole new one, never a truncated one, and
// a full disk or a failing device is an error instead of "wrote ...".

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace covernet::core {

// A file that could not be written whole; what() names the path and the cause.
class FileWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Replaces `path` with `text` atomically (temp file, fsync, rename). Creates
// missing parent folders. Refuses a target that exists and is not a regular
// file (a folder, /dev/full, a FIFO): renaming over it would replace the
// device or fail later. Throws FileWriteError; on failure the target is
// untouched and the temporary file removed.
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

}  // namespace covernet::core
