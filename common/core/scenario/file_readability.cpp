#include "core/scenario/file_readability.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace covernet::core {
namespace {

std::string lower_first(std::string text) {
  if (!text.empty()) text[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[0])));
  return text;
}

}  // namespace

std::string unreadable_file_reason(const std::filesystem::path& path) {
  // Opening is the only test that agrees with the reader: stat() alone says
  // "no such file" for a file in a folder we may not search, and access()
  // answers for the real uid rather than the effective one.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return "cannot read " + path.string() + ": " + lower_first(std::strerror(errno));
  struct stat info {};
  const bool directory = ::fstat(fd, &info) == 0 && S_ISDIR(info.st_mode);
  ::close(fd);
  if (directory) return "cannot read " + path.string() + ": it is a directory";
  return "";
}

void require_readable_file(const std::filesystem::path& path) {
  const std::string reason = unreadable_file_reason(path);
  if (!reason.empty()) throw std::runtime_error(reason);
}

}  // namespace covernet::core
