#include "core/io/bounded_read.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace covernet::core {

std::optional<std::string> read_file_bounded(const std::filesystem::path& path, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot be read: " + std::strerror(errno));
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes) return std::nullopt;
  }
  if (in.bad()) throw std::runtime_error(path.string() + ": read failed: " + std::strerror(errno));
  return text;
}

}  // namespace covernet::core
