#include "launch/shm_janitor.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

namespace covernet::cli {

namespace fs = std::filesystem;

namespace {
// Every /dev/shm path some process maps or holds open right now.
std::set<std::string> paths_in_use(const std::string& dir) {
  std::set<std::string> used;
  std::error_code ec;
  for (const fs::directory_entry& proc : fs::directory_iterator("/proc", ec)) {
    const std::string pid = proc.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream maps(proc.path() / "maps");
    for (std::string line; std::getline(maps, line);) {
      const auto at = line.find(dir + "/");
      if (at != std::string::npos) used.insert(line.substr(at));
    }
    std::error_code fd_ec;
    for (const fs::directory_entry& fd : fs::directory_iterator(proc.path() / "fd", fd_ec)) {
      std::error_code link_ec;
      const fs::path target = fs::read_symlink(fd.path(), link_ec);
      if (!link_ec && target.string().rfind(dir + "/", 0) == 0) used.insert(target.string());
    }
  }
  return used;
}
}  // namespace

std::size_t remove_orphaned_fastdds_shm(const std::string& dir) {
  const std::set<std::string> used = paths_in_use(dir);
  std::size_t removed = 0;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const bool ours = name.rfind("fastrtps_", 0) == 0 || name.rfind("sem.fastrtps_", 0) == 0;
    if (!ours || used.count(e.path().string())) continue;
    // A segment's lock file (_el) being held means its owner is alive.
    if (used.count(e.path().string() + "_el")) continue;
    std::error_code rm_ec;
    if (fs::remove(e.path(), rm_ec)) ++removed;
  }
  return removed;
}

}  // namespace covernet::cli
