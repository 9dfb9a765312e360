#include "ropeway/ropeway_output.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <set>

#include "core/step/agent_counters_json.hpp"

namespace covernet::core {

namespace {
nlohmann::json scores_json(const CoverageScores& s) {
  const std::array<double, 5> values = score_values(s);
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < values.size(); ++i) {
    j[kCoverageScoreNames[i]] = values[i];
    j[kDeprecatedCoverageScoreNames[i]] = values[i];
  }
  return j;
}

nlohmann::json window_json(const QuotaCoverage& coverage, double from, double to,
                           const std::vector<std::size_t>& watched) {
  const std::vector<double> c = coverage.ratios(from, to);
  nlohmann::json points = nlohmann::json::array();
  double min_watched = 1.0;
  for (std::size_t u : watched) {
    points.push_back({{"point", u}, {"coverage", c[u]}});
    min_watched = std::min(min_watched, c[u]);
  }
  return {{"from", from},
          {"to", to},
          {"scores", scores_json(coverage.scores(c))},
          {"dead_camera_points", points},
          {"dead_camera_points_min", watched.empty() ? 0.0 : min_watched}};
}
}  // namespace

std::string coverage_csv_header() { return "t,h1,h2,h3,h4,h5,observations\n"; }

std::string coverage_csv_row(const CoverageRow& row) {
  char buf[256];
  const CoverageScores& s = row.scores;
  std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%llu\n", row.t, s.h1_mean,
                s.h2_quota_achieved, s.h3_deviation, s.h4_uncovered_reduction, s.h5_quota_shortfall,
                static_cast<unsigned long long>(row.observations));
  return buf;
}

std::vector<std::size_t> points_watched_by(const RopewayScenario& scenario, const std::string& camera) {
  std::set<std::size_t> out;
  for (std::size_t e = 0; e < scenario.camera_count(); ++e) {
    if (rope_camera_id(e) != camera) continue;
    for (std::size_t v : {scenario.plan.ropes[e].a, scenario.plan.ropes[e].b}) {
      for (std::size_t u : scenario.plan.merged_points[v].members) out.insert(u);
    }
  }
  return {out.begin(), out.end()};
}

nlohmann::json coverage_json(const RopewayScenario& scenario, const RopewayStationAgent& station) {
  const QuotaCoverage& coverage = station.coverage();
  const double T = scenario.horizon;
  const std::vector<double> c = coverage.ratios(0.0, T);
  nlohmann::json points = nlohmann::json::array();
  for (std::size_t u = 0; u < c.size(); ++u) {
    const Vec3& p = scenario.points[u];
    points.push_back(
        {{"point", u}, {"position", {p.x, p.y, p.z}}, {"quota", scenario.quotas[u]}, {"coverage", c[u]}});
  }
  nlohmann::json lost = nlohmann::json::array();
  for (std::size_t i = 0; i < station.lost().size(); ++i) {
    const CameraLoss& l = station.lost()[i];
    nlohmann::json entry{{"camera", l.camera}, {"t", l.t}};
    // Sim time, so run and sim agree; absent if no camera ever guarded after it.
    if (const std::optional<double> guarded = station.guarded_at(i))
      entry["guard_latency_s"] = *guarded - l.t;
    lost.push_back(entry);
  }
  nlohmann::json out{{"horizon", T},
                     {"observations", station.observations()},
                     {"scores", scores_json(coverage.scores(c))},
                     {"points", points},
                     {"lost", lost}};
  if (!station.lost().empty()) {
    const CameraLoss& first = station.lost().front();
    const std::vector<std::size_t> watched = points_watched_by(scenario, first.camera);
    const double t = std::min(first.t, T);
    nlohmann::json failure{{"camera", first.camera}, {"t", first.t}};
    failure["before"] = t > 0.0 ? window_json(coverage, 0.0, t, watched) : nlohmann::json();
    failure["after"] = t < T ? window_json(coverage, t, T, watched) : nlohmann::json();
    out["failure"] = failure;
  }
  return out;
}

nlohmann::json ropeway_summary_json(const RopewayScenario& scenario, const nlohmann::json& coverage,
                                    const RunEnd& run) {
  nlohmann::json agents = nlohmann::json::object();
  std::uint64_t generated = 0;
  std::uint64_t retransmissions = 0;
  for (const auto& [id, c] : run.agents) {
    agents[id] = transfer_counters_json(c);
    if (id.rfind("cam", 0) == 0) generated += c.generated;
    retransmissions += c.retransmissions;
  }
  nlohmann::json j{{"scenario", scenario.name},
                   {"kind", "ropeway"},
                   {"method", scenario.method},
                   {"schedule", scenario.schedule == RopeScheduleKind::dwell ? "dwell" : "patrol"},
                   {"cameras", scenario.camera_count()},
                   {"monitoring_points", scenario.points.size()},
                   {"observations_made", generated},
                   {"observations_delivered", coverage.at("observations")},
                   {"retransmissions", retransmissions},
                   {"coverage", coverage},
                   {"agents", agents}};
  add_run_end_json(j, run);
  return j;
}

}  // namespace covernet::core
