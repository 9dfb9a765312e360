#include "core/dtn/store_seal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>

#include "core/io/atomic_file.hpp"

namespace covernet::core {

namespace {

constexpr const char* kMagic = "covernet-store-seal";

// Fixed width, so that update() rewrites the whole line with one pwrite.
std::string format(const SealRecord& r) {
  char line[96];
  std::snprintf(line, sizeof line, "%s 1 %s %020" PRIu64 "\n", kMagic, r.store_id.c_str(), r.commits);
  return line;
}

}  // namespace

std::filesystem::path StoreSeal::path_for(const std::filesystem::path& store_path) {
  return store_path.string() + ".seal";
}

std::optional<SealRecord> StoreSeal::read(const std::filesystem::path& seal_path) {
  std::ifstream in(seal_path);
  if (!in) {
    if (errno == ENOENT) return std::nullopt;
    throw DamagedStoreError(seal_path.string() + ": cannot read the store's seal: " + std::strerror(errno));
  }
  std::string line;
  std::getline(in, line);
  std::istringstream fields(line);
  std::string magic;
  int version = 0;
  SealRecord r;
  if (!(fields >> magic >> version >> r.store_id >> r.commits) || magic != kMagic || version != 1 ||
      r.store_id.size() != 16) {
    throw DamagedStoreError(seal_path.string() + ": is not a covernet store seal (damaged?)");
  }
  return r;
}

std::string StoreSeal::new_store_id() {
  std::random_device device;
  const std::uint64_t id = (static_cast<std::uint64_t>(device()) << 32) ^ device();
  char text[24];
  std::snprintf(text, sizeof text, "%016" PRIx64, id);
  return text;
}

StoreSeal::StoreSeal(std::filesystem::path seal_path, const SealRecord& record)
    : path_(std::move(seal_path)), record_(record) {
  write_file_atomically(path_, format(record_));
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd_ < 0)
    throw DamagedStoreError(path_.string() + ": cannot open the store's seal: " + std::strerror(errno));
}

StoreSeal::~StoreSeal() {
  if (fd_ >= 0) ::close(fd_);
}

void StoreSeal::update(std::uint64_t commits) {
  record_.commits = commits;
  const std::string line = format(record_);
  if (::pwrite(fd_, line.data(), line.size(), 0) != static_cast<ssize_t>(line.size())) {
    throw DamagedStoreError(path_.string() + ": cannot update the store's seal: " + std::strerror(errno));
  }
}

}  // namespace covernet::core
