#include "core/mission/run_folder.hpp"

#include <fstream>
#include <sstream>
#include <system_error>

#include "core/io/atomic_file.hpp"
#include "core/scenario/file_readability.hpp"

namespace covernet::core {

namespace fs = std::filesystem;

namespace {

bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
         c == '-' || c == '=' || c == ',' || c == '+';
}

constexpr std::size_t kMaxNameBytes = 200;

// Nothing in `dir` but, perhaps, the marker of a run that wrote nothing else.
bool holds_nothing(const fs::path& dir) {
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
    if (entry.path().filename() != kRunFolderMarker) return false;
  }
  if (ec) throw RunFolderError(dir.string() + ": cannot read it: " + ec.message());
  return true;
}

// Removes `dir` whole, but only a folder an earlier covernet command made.
void replace_earlier_run(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir / kRunFolderMarker, ec)) {
    throw RunFolderError(dir.string() + ": is not a covernet run folder (no " + kRunFolderMarker +
                         " in it); refusing to delete it even with --force");
  }
  fs::remove_all(dir, ec);
  if (ec) throw RunFolderError(dir.string() + ": cannot remove it: " + ec.message());
}

}  // namespace

void write_text_file(const fs::path& path, const std::string& text) { write_file_atomically(path, text); }

std::string read_text_file(const fs::path& path) {
  require_readable_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void prepare_run_folder(const fs::path& dir, bool force) {
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (fs::exists(status)) {
    if (!fs::is_directory(status)) throw RunFolderError(dir.string() + ": exists and is not a folder");
    const bool empty = holds_nothing(dir);
    if (!empty && !force) {
      throw RunFolderError(dir.string() + ": exists and is not empty; pass --force to replace it");
    }
    if (!empty) replace_earlier_run(dir);
  }
  fs::create_directories(dir, ec);
  if (ec) throw RunFolderError(dir.string() + ": cannot create it: " + ec.message());
  try {
    write_file_atomically(dir / kRunFolderMarker, "a covernet run folder; `--force` may replace it\n");
  } catch (const FileWriteError& e) {
    throw RunFolderError(e.what());
  }
}

std::string safe_file_name(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (out.size() >= kMaxNameBytes) break;
    out += is_name_char(c) ? c : '_';
  }
  if (out.empty() || out.front() == '.') out.insert(out.begin(), '_');
  return out;
}

bool is_safe_file_name(const std::string& text) { return safe_file_name(text) == text; }

}  // namespace covernet::core
