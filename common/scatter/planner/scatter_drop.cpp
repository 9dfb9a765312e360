#include "scatter/planner/scatter_drop.hpp"

#include <cinttypes>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace covernet::core {

namespace {
const char* const kHeader =
    "sensor,drone,target_index,target_x,target_y,landed_x,landed_y,delta,cumulative_delta,t";

double parse_real(const std::string& s) {
  std::size_t used = 0;
  const double v = std::stod(s, &used);
  if (used != s.size()) throw std::invalid_argument(s);
  return v;
}

std::uint64_t parse_count(const std::string& s) {
  std::size_t used = 0;
  if (s.empty() || s[0] == '-') throw std::invalid_argument(s);
  const unsigned long long v = std::stoull(s, &used);
  if (used != s.size()) throw std::invalid_argument(s);
  return v;
}
}  // namespace

std::string scatter_drop_csv_header() { return std::string(kHeader) + "\n"; }

std::string scatter_drop_csv_row(const ScatterDrop& d) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%" PRIu64 ",%s,%" PRIu64 ",%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                d.sensor, d.drone.c_str(), d.target_index, d.target.x, d.target.y, d.landed.x, d.landed.y,
                d.delta, d.cumulative_delta, d.t);
  return buf;
}

std::string scatter_drops_csv(const std::vector<ScatterDrop>& drops) {
  std::string out = scatter_drop_csv_header();
  for (const ScatterDrop& d : drops) out += scatter_drop_csv_row(d);
  return out;
}

std::vector<ScatterDrop> scatter_drops_from_csv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != kHeader) {
    throw std::runtime_error(std::string("scatter_run.csv: line 1: expected header ") + kHeader);
  }
  std::vector<ScatterDrop> drops;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::istringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) f.push_back(field);
    if (f.size() != 10) {
      throw std::runtime_error("scatter_run.csv: line " + std::to_string(line_no) + ": expected 10 fields");
    }
    try {
      ScatterDrop d;
      d.sensor = parse_count(f[0]);
      d.drone = f[1];
      d.target_index = parse_count(f[2]);
      d.target = {parse_real(f[3]), parse_real(f[4]), 0.0};
      d.landed = {parse_real(f[5]), parse_real(f[6]), 0.0};
      d.delta = parse_real(f[7]);
      d.cumulative_delta = parse_real(f[8]);
      d.t = parse_real(f[9]);
      drops.push_back(std::move(d));
    } catch (const std::logic_error&) {
      throw std::runtime_error("scatter_run.csv: line " + std::to_string(line_no) + ": not a number");
    }
  }
  return drops;
}

}  // namespace covernet::core
