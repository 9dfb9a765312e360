#include "ropeway/planner/plan_json.hpp"

#include <numbers>
#include <stdexcept>

#include "ropeway/planner/kmeans_planner.hpp"
#include "ropeway/planner/plan_checker.hpp"
#include "ropeway/planner/proposed_planner.hpp"

namespace covernet::core {

PlanReport make_plan_report(const std::string& method, const std::vector<Vec3>& points,
                            const RopeParameters& params, unsigned threads) {
  if (const auto problem = validate(params)) throw std::invalid_argument(*problem);
  PlanReport r;
  r.method = method;
  r.params = params;
  if (method == "proposed") {
    ProposedPlan p = plan_proposed(points, params, threads);
    r.plan = std::move(p.plan);
    r.detail["initial_point"] = p.initial_point;
  } else if (method == "kmeans") {
    KmeansOptions options;
    options.threads = threads;
    KmeansPlan p = plan_kmeans(points, params, options);
    r.plan = std::move(p.plan);
    r.detail["k"] = p.k;
    r.detail["seed"] = options.seed;
    r.detail["restarts"] = options.restarts;
  } else {
    throw std::invalid_argument("unknown rope planning method '" + method + "'");
  }
  r.metrics = plan_metrics(points, params, r.plan);
  r.violations = check_plan(points, params, r.plan);
  return r;
}

nlohmann::json plan_json(const PlanReport& report) {
  using nlohmann::json;
  json merged = json::array();
  for (std::size_t v = 0; v < report.plan.merged_points.size(); ++v) {
    const MergedPoint& mp = report.plan.merged_points[v];
    merged.push_back(
        {{"id", v}, {"position", {mp.position.x, mp.position.y, mp.position.z}}, {"members", mp.members}});
  }
  json ropes = json::array();
  for (std::size_t e = 0; e < report.plan.ropes.size(); ++e) {
    const Rope& r = report.plan.ropes[e];
    ropes.push_back({{"id", e}, {"endpoints", {r.a, r.b}}, {"length", rope_length(report.plan, r)}});
  }
  const PlanMetrics& m = report.metrics;
  return {{"method", report.method},
          {"parameters",
           {{"rd", report.params.rd},
            {"lmax", report.params.lmax},
            {"theta_deg", report.params.theta * 180.0 / std::numbers::pi},
            {"q", report.params.q}}},
          {"detail", report.detail},
          {"merged_points", merged},
          {"ropes", ropes},
          {"metrics",
           {{"n_merged", m.n_merged},
            {"n_ropes", m.n_ropes},
            {"n_cameras", m.n_cameras},
            {"angle_rate", m.angle_rate},
            {"movable_mean", m.movable_mean},
            {"movable_min", m.movable_min},
            {"constraints_ok", report.violations.empty()}}},
          {"violations", report.violations}};
}

}  // namespace covernet::core

namespace covernet::core {

LoadedPlan plan_from_json(const nlohmann::json& j) {
  LoadedPlan out;
  try {
    out.method = j.value("method", std::string{});
    const nlohmann::json& p = j.at("parameters");
    out.params.rd = p.at("rd").get<double>();
    out.params.lmax = p.at("lmax").get<double>();
    out.params.theta = p.at("theta_deg").get<double>() * std::numbers::pi / 180.0;
    out.params.q = p.at("q").get<double>();
    const nlohmann::json& merged = j.at("merged_points");
    for (std::size_t v = 0; v < merged.size(); ++v) {
      const nlohmann::json& m = merged.at(v);
      if (m.at("id").get<std::size_t>() != v)
        throw std::invalid_argument("merged_points[" + std::to_string(v) + "].id is not " +
                                    std::to_string(v));
      const auto xyz = m.at("position").get<std::vector<double>>();
      if (xyz.size() != 3)
        throw std::invalid_argument("merged_points[" + std::to_string(v) + "].position needs 3 numbers");
      out.plan.merged_points.push_back(
          {Vec3{xyz[0], xyz[1], xyz[2]}, m.at("members").get<std::vector<std::size_t>>()});
    }
    for (const nlohmann::json& r : j.at("ropes")) {
      const auto ends = r.at("endpoints").get<std::vector<std::size_t>>();
      if (ends.size() != 2 || ends[0] >= merged.size() || ends[1] >= merged.size()) {
        throw std::invalid_argument("rope " + r.value("id", nlohmann::json()).dump() + " has bad endpoints");
      }
      out.plan.ropes.push_back({ends[0], ends[1]});
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("not a covernet plan.json: ") + e.what());
  }
  if (const auto problem = validate(out.params)) throw std::invalid_argument("parameters: " + *problem);
  return out;
}

}  // namespace covernet::core
