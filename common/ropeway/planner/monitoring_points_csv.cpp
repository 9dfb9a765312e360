#include "ropeway/planner/monitoring_points_csv.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

#include "core/io/bounded_read.hpp"
#include "core/scenario/file_readability.hpp"

namespace covernet::core {

namespace {
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(trim(field));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

bool parse_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, v);
  return ec == std::errc{} && ptr == end && std::isfinite(v);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}
}  // namespace

std::vector<Vec3> parse_monitoring_points(const std::string& text, const std::string& source) {
  std::vector<Vec3> points;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  std::size_t columns = 0;  // fixed by the header or the first row
  bool seen_row = false;
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '#') continue;
    const auto fields = split(line);
    const auto where = source + " line " + std::to_string(line_no) + ": ";
    if (!seen_row) {
      seen_row = true;
      const std::string head = lower(line);
      if (head == "x,y" || head == "x,y,z" || head == "x, y" || head == "x, y, z") {
        columns = fields.size();
        continue;
      }
    }
    if (fields.size() != 2 && fields.size() != 3) {
      throw PointsCsvError(where + "expected x,y or x,y,z, got " + std::to_string(fields.size()) +
                           " fields in '" + line + "'");
    }
    if (columns != 0 && fields.size() != columns) {
      throw PointsCsvError(where + "expected " + std::to_string(columns) +
                           " fields like the rows before, got " + std::to_string(fields.size()));
    }
    columns = fields.size();
    double v[3] = {0.0, 0.0, 0.0};
    for (std::size_t k = 0; k < fields.size(); ++k) {
      if (!parse_number(fields[k], v[k])) {
        throw PointsCsvError(where + "'" + fields[k] + "' is not a finite number (column " +
                             std::string(1, "xyz"[k]) + ")");
      }
    }
    points.push_back({v[0], v[1], v[2]});
  }
  if (points.empty()) throw PointsCsvError(source + ": no monitoring points");
  return points;
}

std::vector<Vec3> read_monitoring_points(const std::filesystem::path& path) {
  if (const std::string reason = unreadable_file_reason(path); !reason.empty()) throw PointsCsvError(reason);
  // Bounded, so that /dev/zero or a huge file is refused instead of read.
  std::optional<std::string> text;
  try {
    text = read_file_bounded(path, kMaxPointsCsvBytes);
  } catch (const std::runtime_error& e) {
    throw PointsCsvError(e.what());
  }
  if (!text) {
    throw PointsCsvError(path.string() + ": larger than " + std::to_string(kMaxPointsCsvBytes >> 20) +
                         " MiB; refusing to read it");
  }
  return parse_monitoring_points(*text, path.string());
}

std::string monitoring_points_csv(const std::vector<Vec3>& points) {
  std::string out = "x,y,z\n";
  char row[96];
  for (const Vec3& p : points) {
    std::snprintf(row, sizeof row, "%.3f,%.3f,%.3f\n", p.x, p.y, p.z);
    out += row;
  }
  return out;
}

}  // namespace covernet::core
