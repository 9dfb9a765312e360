#include "security/new_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "security/security_error.hpp"

namespace covernet::security {

namespace fs = std::filesystem;

namespace {
std::string system_error_text() { return std::strerror(errno); }

// Closes the descriptor and removes the temporary file unless it was kept.
class TemporaryFile {
 public:
  TemporaryFile(fs::path path, mode_t mode) : path_(std::move(path)) {
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
    if (fd_ < 0) throw SecurityError("cannot create " + path_.string() + ": " + system_error_text());
  }
  ~TemporaryFile() {
    if (fd_ >= 0) ::close(fd_);
    ::unlink(path_.c_str());
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  void write_all(std::string_view content) {
    while (!content.empty()) {
      const ssize_t n = ::write(fd_, content.data(), content.size());
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) throw SecurityError("cannot write " + path_.string() + ": " + system_error_text());
      content.remove_prefix(static_cast<std::size_t>(n));
    }
    if (::fsync(fd_) != 0) throw SecurityError("cannot sync " + path_.string() + ": " + system_error_text());
    if (::close(fd_) != 0) {
      fd_ = -1;
      throw SecurityError("cannot close " + path_.string() + ": " + system_error_text());
    }
    fd_ = -1;
  }

  // Gives the file its final name; link() fails rather than replace a file.
  void publish_as(const fs::path& target) {
    if (::link(path_.c_str(), target.c_str()) != 0) {
      if (errno == EEXIST) throw SecurityError(target.string() + " exists already; it is not overwritten");
      throw SecurityError("cannot create " + target.string() + ": " + system_error_text());
    }
  }

 private:
  fs::path path_;
  int fd_ = -1;
};
}  // namespace

void write_new_file(const fs::path& path, std::string_view content, FileAccess access) {
  const mode_t mode = access == FileAccess::owner_only ? 0600 : 0644;
  const fs::path temporary =
      path.parent_path() / ("." + path.filename().string() + ".tmp-" + std::to_string(::getpid()));
  TemporaryFile file(temporary, mode);
  file.write_all(content);
  file.publish_as(path);
}

}  // namespace covernet::security
