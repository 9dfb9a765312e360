#include "core/mscr/mscr_timeline.hpp"

#include <cinttypes>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace covernet::core {

namespace {
// The whole field must be the number ("0.5x" is not 0.5; "-1" is no count).
double parse_real(const std::string& s) {
  std::size_t used = 0;
  const double v = std::stod(s, &used);
  if (used != s.size()) throw std::invalid_argument(s);
  return v;
}

std::uint64_t parse_count(const std::string& s) {
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos) {
    throw std::invalid_argument(s);
  }
  return std::stoull(s);
}
}  // namespace

std::optional<double> MscrTimeline::first_time_at_least(double threshold) const {
  for (const MscrRow& row : rows_) {
    if (row.mscr >= threshold - 1e-9) return row.t;
  }
  return std::nullopt;
}

std::string MscrTimeline::csv_header() const {
  std::string h = "t,mscr";
  for (int i = 1; i <= depth_; ++i) h += ",r" + std::to_string(i);
  return h + ",delivered\n";
}

std::string MscrTimeline::csv_row(const MscrRow& row) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f,%.9f", row.t, row.mscr);
  std::string line = buf;
  for (double r : row.ratios) {
    std::snprintf(buf, sizeof buf, ",%.9f", r);
    line += buf;
  }
  std::snprintf(buf, sizeof buf, ",%" PRIu64 "\n", row.delivered);
  return line + buf;
}

std::string MscrTimeline::to_csv() const {
  std::string out = csv_header();
  for (const MscrRow& row : rows_) out += csv_row(row);
  return out;
}

MscrTimeline MscrTimeline::from_csv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error("mscr.csv: empty");
  int depth = 0;
  for (char c : line) depth += c == ',' ? 1 : 0;
  depth -= 2;  // t, mscr, r1..rN, delivered
  if (line.rfind("t,mscr", 0) != 0 || depth < 1) {
    throw std::runtime_error("mscr.csv: line 1: expected header t,mscr,r1..rN,delivered");
  }
  MscrTimeline timeline(depth);
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::istringstream fields(line);
    std::string field;
    std::vector<std::string> parts;
    while (std::getline(fields, field, ',')) parts.push_back(field);
    if (parts.size() != static_cast<std::size_t>(depth) + 3) {
      throw std::runtime_error("mscr.csv: line " + std::to_string(line_no) + ": expected " +
                               std::to_string(depth + 3) + " fields");
    }
    try {
      MscrRow row;
      row.t = parse_real(parts[0]);
      row.mscr = parse_real(parts[1]);
      for (int i = 0; i < depth; ++i) row.ratios.push_back(parse_real(parts[2 + i]));
      row.delivered = parse_count(parts.back());
      timeline.append(std::move(row));
    } catch (const std::logic_error&) {
      throw std::runtime_error("mscr.csv: line " + std::to_string(line_no) + ": not a number");
    }
  }
  return timeline;
}

}  // namespace covernet::core
