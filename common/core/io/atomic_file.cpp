#include "core/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

namespace covernet::core {

namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what, int error) {
  throw FileWriteError("cannot write " + path.string() + ": " + what +
                       (error != 0 ? std::string(": ") + std::strerror(error) : std::string()));
}

void write_all(int fd, std::string_view text, const std::filesystem::path& path) {
  while (!text.empty()) {
    const ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(path, "write failed", n < 0 ? errno : ENOSPC);
    text.remove_prefix(static_cast<std::size_t>(n));
  }
}

// Read once: umask(2) can only be read by setting it, which races with other
// threads creating files if done at every write.
mode_t process_umask() {
  static const mode_t mask = [] {
    const mode_t m = ::umask(022);
    ::umask(m);
    return m;
  }();
  return mask;
}

// The temporary file, removed unless it was renamed into place.
struct TempFile {
  std::string name;
  int fd = -1;
  bool renamed = false;
  ~TempFile() {
    if (fd >= 0) ::close(fd);
    if (!renamed && !name.empty()) ::unlink(name.c_str());
  }
};

}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view text) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(path, ec);
  if (fs::exists(status) && !fs::is_regular_file(status))
    fail(path, "it exists and is not a regular file", 0);
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  fs::create_directories(folder, ec);
  if (ec) fail(path, "cannot create its folder " + folder.string(), ec.value());

  TempFile temp;
  // Appended piece by piece: `"." + string&&` (an insert at position 0 of a
  // temporary) makes GCC 12 at -O3 report a false -Wrestrict.
  std::string hidden = ".";
  hidden += path.filename().string();
  hidden += ".tmp-XXXXXX";
  temp.name = (folder / hidden).string();
  temp.fd = ::mkstemp(temp.name.data());
  if (temp.fd < 0) {
    const int error = errno;
    temp.name.clear();
    fail(path, "cannot create a temporary file in " + folder.string(), error);
  }
  // mkstemp makes it 0600; outputs are ordinary files, as open(2) would make them.
  ::fchmod(temp.fd, 0666 & ~process_umask());
  write_all(temp.fd, text, path);
  if (::fsync(temp.fd) != 0) fail(path, "fsync failed", errno);
  const int fd = temp.fd;
  temp.fd = -1;
  if (::close(fd) != 0) fail(path, "close failed", errno);
  if (::rename(temp.name.c_str(), path.c_str()) != 0) fail(path, "rename failed", errno);
  temp.renamed = true;
  // The rename itself lasts only once the folder's entry is on disk.
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

}  // namespace covernet::core
