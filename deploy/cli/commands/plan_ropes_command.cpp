#include "commands/plan_ropes_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/atomic_file.hpp"
#include "exit_codes.hpp"
#include "launch/readable_file_check.hpp"
#include "ropeway/planner/monitoring_points_csv.hpp"
#include "ropeway/planner/plan_json.hpp"
#include "ropeway/planner/plan_svg.hpp"

namespace covernet::cli {

namespace {
struct PlanRopesOptions {
  std::string points;
  double rd = 10.0;
  double lmax = 10.0;
  double theta_deg = 90.0;
  double q = 0.75;
  std::string method = "proposed";
  std::string out;
  std::string svg;
  unsigned threads = 0;
};

// The first bad flag with its allowed range, or empty.
std::string flag_problem(const PlanRopesOptions& o) {
  std::ostringstream m;
  if (!(o.rd > 0.0) || !std::isfinite(o.rd)) {
    m << "--rd must be > 0 (metres), got " << o.rd;
  } else if (!(o.lmax > 0.0) || !std::isfinite(o.lmax)) {
    m << "--lmax must be > 0 (metres), got " << o.lmax;
  } else if (!(o.theta_deg > 0.0 && o.theta_deg <= 180.0)) {
    m << "--theta-deg must be in (0, 180], got " << o.theta_deg;
  } else if (!(o.q >= 0.0 && o.q <= 1.0)) {
    m << "--q must be in [0, 1], got " << o.q;
  }
  return m.str();
}

// Bounds on the work one plan takes on. Ropes are at most --lmax long, so a
// map spanning S metres needs about S / lmax of them along each axis: two
// points 10,000 km apart at 10 m ropes made a million ropes and a 190 MB plan,
// and points at +-1e308 hung (their squared distances overflow). The
// planners' work grows with the square of the points.
constexpr double kMaxCoordinate = 1e6;  // +-1000 km
constexpr std::size_t kMaxPoints = 200000;
constexpr double kMaxRopes = 100000;

std::string work_problem(const std::vector<core::Vec3>& points, const PlanRopesOptions& o) {
  std::ostringstream m;
  if (points.size() > kMaxPoints) {
    m << points.size() << " monitoring points, more than the " << kMaxPoints
      << " this command plans (the planners' work grows with their square)";
    return m.str();
  }
  core::Vec3 lo = points.front();
  core::Vec3 hi = points.front();
  for (const core::Vec3& p : points) {
    for (const double v : {p.x, p.y, p.z}) {
      if (std::abs(v) <= kMaxCoordinate) continue;
      m << "a point at (" << p.x << ", " << p.y << ", " << p.z << ") is beyond +-"
        << static_cast<long>(kMaxCoordinate / 1000.0) << " km; no map is that large";
      return m.str();
    }
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const double span = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  const double ropes = span / std::min(o.lmax, o.rd);
  if (ropes <= kMaxRopes) return {};
  m << "the points span " << span << " m; at --lmax " << o.lmax << " m and --rd " << o.rd
    << " m that is about " << static_cast<long long>(ropes) << " ropes, more than the "
    << static_cast<long long>(kMaxRopes) << " this command plans (use longer ropes or a smaller map)";
  return m.str();
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  core::write_file_atomically(path, text);
}

int run_plan_ropes(const PlanRopesOptions& o) {
  if (const std::string problem = flag_problem(o); !problem.empty()) {
    std::cerr << "covernet plan-ropes: " << problem << "\n";
    return kExitBadInput;
  }
  std::vector<core::Vec3> points;
  try {
    points = core::read_monitoring_points(o.points);
  } catch (const core::PointsCsvError& e) {
    std::cerr << "covernet plan-ropes: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (const std::string why = work_problem(points, o); !why.empty()) {
    std::cerr << "covernet plan-ropes: " << o.points << ": " << why << "\n";
    return kExitBadInput;
  }
  core::RopeParameters params;
  params.rd = o.rd;
  params.lmax = o.lmax;
  params.theta = o.theta_deg * std::numbers::pi / 180.0;
  params.q = o.q;

  const core::PlanReport report = core::make_plan_report(o.method, points, params, o.threads);
  write_text(o.out, core::plan_json(report).dump(1) + "\n");
  std::cout << "wrote    " << o.out << "\n";
  if (!o.svg.empty()) {
    const std::string title = o.method + ", q = " + std::to_string(o.q).substr(0, 4) + ": " +
                              std::to_string(report.metrics.n_ropes) + " ropes";
    write_text(o.svg, core::plan_svg(points, report.plan, title));
    std::cout << "wrote    " << o.svg << "\n";
  }
  const core::PlanMetrics& m = report.metrics;
  std::printf(
      "%s: %zu monitoring points -> %zu merged points, %zu ropes (= cameras), angle rate "
      "%.1f %%, movable mean %.2f m, min %.2f m\n",
      o.method.c_str(), points.size(), m.n_merged, m.n_ropes, 100.0 * m.angle_rate, m.movable_mean,
      m.movable_min);
  if (!report.violations.empty()) {
    std::cerr << "covernet plan-ropes: the plan breaks " << report.violations.size()
              << " rope-placement constraint(s) (docs/model.md#rope-placement):\n";
    for (const auto& v : report.violations) std::cerr << "  " << v << "\n";
    return kExitFailure;
  }
  std::cout << "constraints ok (independent checker)\n";
  return kExitOk;
}
}  // namespace

void register_plan_ropes_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<PlanRopesOptions>();
  CLI::App* cmd = app.add_subcommand("plan-ropes",
                                     "Seed 001: where to hang ropes for rope cameras over monitoring points");
  cmd->add_option("points", options->points, "Monitoring points CSV: x,y[,z] per row")
      ->required()
      ->check(readable_file());
  cmd->add_option("--rd", options->rd, "Camera range r_d [m] (> 0)")->capture_default_str();
  cmd->add_option("--lmax", options->lmax, "Longest rope l_max [m] (> 0)")->capture_default_str();
  cmd->add_option("--theta-deg", options->theta_deg, "Wanted angle between ropes [deg] (0, 180]")
      ->capture_default_str();
  cmd->add_option("--q", options->q, "Merging coefficient q in [0, 1]")->capture_default_str();
  cmd->add_option("--method", options->method, "proposed (the paper's) or kmeans (baseline)")
      ->check(CLI::IsMember({"proposed", "kmeans"}))
      ->capture_default_str();
  cmd->add_option("--out", options->out, "plan.json to write")->required();
  cmd->add_option("--svg", options->svg, "Also draw the plan (plan view) to this SVG");
  cmd->add_option("--threads", options->threads,
                  "Worker threads for the restarts or k-means seedings (0: one per core)")
      ->capture_default_str();
  cmd->callback([options, &exit_code] {
    try {
      exit_code = run_plan_ropes(*options);
    } catch (const std::exception& e) {
      std::cerr << "covernet plan-ropes: " << e.what() << "\n";
      exit_code = kExitFailure;
    }
  });
}

}  // namespace covernet::cli
