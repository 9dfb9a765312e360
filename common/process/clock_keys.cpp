#include "process/clock_keys.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <spdlog/spdlog.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

namespace covernet::process {

namespace fs = std::filesystem;

namespace {

dds::MacKey parse_key(const std::string& text, const std::string& where) {
  const std::optional<dds::MacKey> key = dds::MacKey::from_hex(text);
  if (!key) throw ClockKeyError(where + ": not a clock key (64 hex digits)");
  return *key;
}

// A key others can read is no secret: refused, as ssh refuses such a private key.
dds::MacKey read_key_file(const fs::path& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) {
    throw ClockKeyError(path.string() + ": cannot read the clock key: " + std::strerror(errno));
  }
  if ((st.st_mode & 077) != 0) {
    throw ClockKeyError(path.string() + ": the clock key is readable by group or others (mode " +
                        fmt::format("{:o}", st.st_mode & 0777) + "); chmod 600 it");
  }
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw ClockKeyError(path.string() + ": cannot read the clock key");
  return parse_key(text.str(), path.string());
}

void write_key_file(const fs::path& path, const dds::MacKey& key) {
  const fs::path partial = path.string() + ".partial";
  const int fd = open(partial.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  if (fd < 0) throw ClockKeyError(partial.string() + ": cannot write the clock key: " + std::strerror(errno));
  const std::string text = key.hex() + "\n";
  const bool written = write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  fchmod(fd, 0600);  // also when the file existed with another mode
  close(fd);
  if (!written) throw ClockKeyError(partial.string() + ": cannot write the clock key");
  // Renamed into place: a waiting agent never reads half a key.
  fs::rename(partial, path);
}

}  // namespace

dds::MacKey agent_clock_key(const std::string& id, const std::atomic<bool>* stop) {
  if (const char* hex = std::getenv(kClockKeyEnv); hex != nullptr && *hex != '\0') {
    return parse_key(hex, std::string("$") + kClockKeyEnv);
  }
  const char* dir = std::getenv(kClockKeyDirEnv);
  if (dir == nullptr || *dir == '\0') {
    throw ClockKeyError(std::string("no clock key: set $") + kClockKeyEnv + " or $" + kClockKeyDirEnv +
                        " (a folder with " + id +
                        ".key, written by `covernet run --no-spawn`; "
                        "docs/security.md)");
  }
  const fs::path path = fs::path(dir) / (id + ".key");
  bool said = false;
  while (!fs::exists(path)) {
    if (stop != nullptr && stop->load())
      throw ClockKeyError(id + ": stopped while waiting for " + path.string());
    if (!said) spdlog::info("{}: waiting for its clock key {} (the clock writes it)", id, path.string());
    said = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return read_key_file(path);
}

dds::MacKey load_or_create_run_key(const fs::path& dir) {
  const fs::path path = dir / "run.key";
  if (fs::exists(path)) return read_key_file(path);
  fs::create_directories(dir);
  fs::permissions(dir, fs::perms::owner_all, fs::perm_options::replace);
  const dds::MacKey key = dds::MacKey::random();
  write_key_file(path, key);
  return key;
}

void write_agent_key_files(const fs::path& dir, const dds::MacKey& run_key,
                           const std::vector<std::string>& agents) {
  for (const std::string& agent : agents) write_key_file(dir / (agent + ".key"), run_key.derive(agent));
}

}  // namespace covernet::process
