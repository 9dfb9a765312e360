#include "area/area_thresholds.hpp"

#include <cstdio>

namespace covernet::core {

std::vector<AreaThresholdRow> area_threshold_rows(const std::vector<AreaFigureRun>& runs) {
  std::vector<AreaThresholdRow> rows;
  for (const AreaFigureRun& run : runs) {
    const MissionSummary& s = run.result.summary;
    rows.push_back({run.which, s.t_mscr_05, s.t_mscr_085, s.t_mscr_10, s.generated, s.delivered});
  }
  return rows;
}

std::string format_seconds(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", t);
  std::string text = buf;
  while (text.size() >= 2 && text.back() == '0' && text[text.size() - 2] != '.') text.pop_back();
  return text;
}

namespace {
std::string cell(const std::optional<double>& t, const char* never) {
  return t ? format_seconds(*t) : std::string(never);
}
}  // namespace

std::string area_thresholds_csv(const std::vector<AreaThresholdRow>& rows) {
  std::string out = "mode,policy,t_mscr_0.5,t_mscr_0.85,t_mscr_1.0,generated,delivered\n";
  for (const AreaThresholdRow& r : rows) {
    out += std::string(to_string(r.which.mode)) + "," + std::string(to_string(r.which.policy)) + "," +
           cell(r.t_05, "") + "," + cell(r.t_085, "") + "," + cell(r.t_10, "") + "," +
           std::to_string(r.generated) + "," + std::to_string(r.delivered) + "\n";
  }
  return out;
}

std::string area_thresholds_markdown(const std::vector<AreaThresholdRow>& rows) {
  std::string out =
      "| mode | policy | t_mscr_0.5 [s] | t_mscr_0.85 [s] | t_mscr_1.0 [s] | generated | delivered |\n"
      "|---|---|---:|---:|---:|---:|---:|\n";
  for (const AreaThresholdRow& r : rows) {
    out += "| " + std::string(to_string(r.which.mode)) + " | " + std::string(to_string(r.which.policy)) +
           " | " + cell(r.t_05, "never") + " | " + cell(r.t_085, "never") + " | " + cell(r.t_10, "never") +
           " | " + std::to_string(r.generated) + " | " + std::to_string(r.delivered) + " |\n";
  }
  return out;
}

}  // namespace covernet::core
