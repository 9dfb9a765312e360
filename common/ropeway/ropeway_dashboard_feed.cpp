#include "ropeway/ropeway_dashboard_feed.hpp"

#include "core/dashboard/dashboard_json.hpp"

namespace covernet::core {

namespace {
nlohmann::json scores_json(const CoverageScores& s) {
  return nlohmann::json::array(
      {s.h1_mean, s.h2_quota_achieved, s.h3_deviation, s.h4_uncovered_reduction, s.h5_quota_shortfall});
}
bool same(const CoverageScores& a, const CoverageScores& b) {
  return a.h1_mean == b.h1_mean && a.h2_quota_achieved == b.h2_quota_achieved &&
         a.h3_deviation == b.h3_deviation && a.h4_uncovered_reduction == b.h4_uncovered_reduction &&
         a.h5_quota_shortfall == b.h5_quota_shortfall;
}
}  // namespace

RopewayDashboardFeed::RopewayDashboardFeed(const RopewayMission& mission, DashboardHub& hub)
    : MissionDashboardFeed(hub, mission.scenario().dt), mission_(mission) {}

void RopewayDashboardFeed::publish_mission() {
  const RopewayScenario& s = mission_.scenario();
  nlohmann::json points = nlohmann::json::array();
  for (const Vec3& p : s.points) points.push_back(xyz_json(p));
  nlohmann::json merged = nlohmann::json::array();
  for (const MergedPoint& m : s.plan.merged_points) merged.push_back(xyz_json(m.position));
  nlohmann::json ropes = nlohmann::json::array();
  for (std::size_t e = 0; e < s.plan.ropes.size(); ++e) {
    ropes.push_back({{"camera", rope_camera_id(e)}, {"a", s.plan.ropes[e].a}, {"b", s.plan.ropes[e].b}});
  }
  nlohmann::json agents = nlohmann::json::array();
  std::size_t rope = 0;
  for (const AgentSpec& a : mission_.agents()) {
    nlohmann::json j = {{"id", a.id}, {"role", a.role}};
    if (a.role == kRopeCameraRole) j["rope"] = rope++;
    agents.push_back(std::move(j));
  }
  hub_.publish("mission", 0.0,
               {{"mission",
                 {{"kind", "ropeway"},
                  {"name", s.name},
                  {"method", s.plan_file.empty() ? s.method : "file"},
                  {"schedule", s.schedule == RopeScheduleKind::dwell ? "dwell" : "patrol"},
                  {"horizon", s.horizon},
                  {"dt", s.dt},
                  {"range", s.params.rd},
                  {"points", points},
                  {"quotas", s.quotas},
                  {"quota_tolerance", kQuotaTolerance},
                  {"merged", merged},
                  {"ropes", ropes},
                  {"agents", agents}}}});
}

void RopewayDashboardFeed::on_station(const RopewayState& state) {
  {
    std::lock_guard lock(mutex_);
    bool new_rows = false;
    if (state.rows) {
      for (; rows_seen_ < state.rows->size(); ++rows_seen_) {
        const CoverageRow& row = (*state.rows)[rows_seen_];
        note_time(row.t);
        hub_.publish("coverage", row.t, {{"h", scores_json(row.scores)}, {"observations", row.observations}});
        scores_published_ = row.scores;
        new_rows = true;
      }
    }
    for (; lost_seen_ < state.lost.size(); ++lost_seen_) {
      const CameraLoss& loss = state.lost[lost_seen_];
      note_time(loss.t);
      hub_.publish("camera_lost", loss.t, {{"camera", loss.camera}});
    }
    if (new_rows) publish_points(state);
  }
  // The cameras also reach the monitor; the base publishes a segment once.
  for (const auto& [camera, telemetry] : state.cameras) on_telemetry(camera, telemetry, state.t);
}

void RopewayDashboardFeed::on_final_state(const RopewayState& state) {
  on_station(state);
  std::lock_guard lock(mutex_);
  if (!state.quotas || state.coverage.empty() || state.t <= 0.0) return;
  const CoverageScores scores = evaluate_coverage_functions(state.coverage, *state.quotas);
  if (!scores_published_ || !same(scores, *scores_published_)) {
    note_time(state.t);
    hub_.publish("coverage", state.t,
                 {{"h", scores_json(scores)}, {"observations", state.observations}, {"final", true}});
    scores_published_ = scores;
  }
  publish_points(state);
}

void RopewayDashboardFeed::publish_points(const RopewayState& state) {
  if (state.coverage == points_published_) return;
  points_published_ = state.coverage;
  note_time(state.t);
  hub_.publish("points", state.t, {{"c", state.coverage}});
}

}  // namespace covernet::core
