#include "core/mission/run_folder.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/scenario/file_readability.hpp"

namespace covernet::core {

void write_text_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::string read_text_file(const std::filesystem::path& path) {
  require_readable_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void reset_run_folder(const std::string& dir) {
  const std::filesystem::path root(dir);
  for (const char* stale : {"stores", "logs", "dashboard", "netns", "mscr.csv", "summary.json", "mscr.svg",
                            "scatter_run.csv", "scatter_map.svg", "coverage.csv", "coverage.json"}) {
    std::filesystem::remove_all(root / stale);
  }
  std::filesystem::create_directories(root);
}

}  // namespace covernet::core
