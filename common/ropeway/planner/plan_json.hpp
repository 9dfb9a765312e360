#pragma once
// plan.json (docs/ropeway.md): merged_points (id, position, members), ropes
// (id, endpoints, length), metrics (with constraints_ok from the independent
// checker), the parameters and method that produced the plan, and the
// checker's violations (empty for a legal plan).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ropeway/planner/plan_metrics.hpp"
#include "ropeway/planner/rope_parameters.hpp"
#include "ropeway/planner/rope_plan.hpp"

namespace covernet::core {

struct PlanReport {
  std::string method;  // "proposed" or "kmeans"
  RopeParameters params;
  RopePlan plan;
  PlanMetrics metrics;
  std::vector<std::string> violations;
  nlohmann::json detail = nlohmann::json::object();  // method-specific: initial_point, k, seed
};

// Plans with `method`'s planner, then measures and checks the plan. Throws
// std::invalid_argument for an unknown method or parameters out of range.
PlanReport make_plan_report(const std::string& method, const std::vector<Vec3>& points,
                            const RopeParameters& params, unsigned threads = 0);

nlohmann::json plan_json(const PlanReport& report);

// The plan and parameters of a plan.json, read back (what plan_json wrote).
// Throws std::invalid_argument naming the field that is missing or wrong.
struct LoadedPlan {
  std::string method;
  RopeParameters params;
  RopePlan plan;
};
LoadedPlan plan_from_json(const nlohmann::json& j);

}  // namespace covernet::core
