#include "commands/coverage_command.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "core/coverage/camera_scenario.hpp"
#include "core/scenario/scenario_error.hpp"
#include "core/scenario/value_range.hpp"
#include "exit_codes.hpp"
#include "launch/readable_file_check.hpp"

namespace covernet::cli {

namespace {

using core::CameraScenario;
using core::CoverageResult;
using core::format_number;

struct CoverageOptions {
  std::string file;
  bool json = false;
};

std::vector<double> coordinates(const CameraScenario& s, core::Vec3 p) {
  if (s.three_dimensional) return {p.x, p.y, p.z};
  return {p.x, p.y};
}

std::string format_position(const CameraScenario& s, core::Vec3 p) {
  std::string out = "(";
  for (double c : coordinates(s, p)) out += (out.size() > 1 ? ", " : "") + format_number(c);
  return out + ")";
}

std::string fixed(double v, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << v;
  return out.str();
}

void print_json(const std::string& file, const CameraScenario& s, const CoverageResult& r,
                std::ostream& out) {
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const auto& p = s.points[i];
    points.push_back({{"id", p.id},
                      {"position", coordinates(s, p.position)},
                      {"quota", p.quota},
                      {"coverage", r.coverage[i]},
                      {"achieved", core::quota_achieved(r.coverage[i], p.quota)}});
  }
  nlohmann::ordered_json cameras = nlohmann::ordered_json::array();
  for (const auto& c : s.cameras) {
    cameras.push_back({{"id", c.id},
                       {"range", c.range},
                       {"speed", c.trajectory.speed()},
                       {"repeat", std::string(core::to_string(c.trajectory.repeat()))},
                       {"cycle_duration", c.trajectory.cycle_duration()}});
  }
  nlohmann::ordered_json doc = {
      {"file", file},     {"name", s.name},     {"horizon", s.horizon},
      {"points", points}, {"cameras", cameras}, {"coverage", r.coverage},
  };
  const std::array<double, 5> scores = core::score_values(r.scores);
  for (std::size_t i = 0; i < scores.size(); ++i) doc[core::kCoverageScoreNames[i]] = scores[i];
  out << doc.dump(2) << "\n";
}

void print_table(const CameraScenario& s, const CoverageResult& r, std::ostream& out) {
  const std::string title = s.name.empty() ? "camera scenario" : s.name;
  out << title << ": horizon " << format_number(s.horizon) << " s, " << s.points.size()
      << (s.points.size() == 1 ? " point, " : " points, ") << s.cameras.size()
      << (s.cameras.size() == 1 ? " camera\n\n" : " cameras\n\n");

  std::vector<std::vector<std::string>> rows = {{"id", "position", "quota", "C_u", "achieved"}};
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const auto& p = s.points[i];
    rows.push_back({p.id, format_position(s, p.position), format_number(p.quota), fixed(r.coverage[i], 6),
                    core::quota_achieved(r.coverage[i], p.quota) ? "yes" : "no"});
  }
  std::vector<std::size_t> width(rows[0].size(), 0);
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      std::string cell = row[c];
      if (c + 1 < row.size()) cell.resize(width[c] + 2, ' ');
      line += cell;
    }
    out << line << "\n";
  }

  const struct {
    const char* label;
    double value;
    const char* note;
  } scores[] = {
      {"H1 mean coverage", r.scores.h1_mean, ""},
      {"H2 quota-achieved coverage", r.scores.h2_quota_achieved, ""},
      {"H3 deviation from quota", r.scores.h3_deviation, "  (lower is better)"},
      {"H4 uncovered-time reduction", r.scores.h4_uncovered_reduction, ""},
      {"H5 quota shortfall", r.scores.h5_quota_shortfall, "  (lower is better)"},
  };
  out << "\n";
  for (const auto& score : scores) {
    out << std::left << std::setw(30) << score.label << fixed(score.value, 6) << score.note << "\n";
  }
}

// Above this many point-camera pairs the evaluation takes seconds or more: it
// says so first, so that no run is silent for a minute (10^6 points took one).
constexpr std::size_t kNoticeablePairs = 200000;

int run_coverage(const CoverageOptions& options, std::ostream& out, std::ostream& err) {
  try {
    const CameraScenario scenario = core::load_camera_scenario(options.file);
    if (const std::size_t pairs = scenario.points.size() * scenario.cameras.size();
        pairs > kNoticeablePairs) {
      err << "covernet coverage: " << options.file << ": " << scenario.points.size() << " points x "
          << scenario.cameras.size() << " cameras; evaluating (this takes a while) ...\n";
      err.flush();
    }
    const CoverageResult result = core::evaluate_camera_scenario(scenario);
    if (options.json) {
      print_json(options.file, scenario, result, out);
    } else {
      print_table(scenario, result, out);
    }
    out.flush();
    return out ? kExitOk : kExitFailure;
  } catch (const core::ScenarioError& e) {
    err << "covernet coverage: error: " << e.located(options.file) << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "covernet coverage: error: " << options.file << ": " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace

void register_coverage_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<CoverageOptions>();
  CLI::App* sub = app.add_subcommand(
      "coverage", "Exact coverage ratios C_u and evaluation functions H1-H5 of a camera scenario");
  sub->add_option("file", options->file, "camera scenario (YAML)")->required()->check(readable_file());
  sub->add_flag("--json", options->json, "print machine-readable JSON instead of a table");
  sub->callback([options, &exit_code] { exit_code = run_coverage(*options, std::cout, std::cerr); });
}

}  // namespace covernet::cli
