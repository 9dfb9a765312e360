#include "scatter/replan_latency.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace covernet::core {

ReplanLatency summarize_replan_latency(std::vector<double> samples_ms) {
  ReplanLatency l;
  for (const double s : samples_ms) {
    if (!std::isfinite(s) || s < 0.0)
      throw std::invalid_argument("re-plan latency: a sample is not a duration");
  }
  if (samples_ms.empty()) return l;
  std::sort(samples_ms.begin(), samples_ms.end());
  l.plans = samples_ms.size();
  const std::size_t n = samples_ms.size();
  l.p50_ms = n % 2 == 1 ? samples_ms[n / 2] : 0.5 * (samples_ms[n / 2 - 1] + samples_ms[n / 2]);
  l.max_ms = samples_ms.back();
  l.total_ms = std::accumulate(samples_ms.begin(), samples_ms.end(), 0.0);
  l.mean_ms = l.total_ms / static_cast<double>(n);
  return l;
}

void add_replan_latency_json(nlohmann::json& summary, const ReplanLatency& l) {
  if (l.plans == 0) return;
  summary["replan_plans"] = l.plans;
  summary["replan_p50_ms"] = l.p50_ms;
  summary["replan_max_ms"] = l.max_ms;
  summary["replan_mean_ms"] = l.mean_ms;
  summary["replan_total_ms"] = l.total_ms;
}

std::string replan_samples_json(const std::vector<double>& samples_ms) {
  return nlohmann::json{{"replan_ms", samples_ms}}.dump() + "\n";
}

std::vector<double> replan_samples_from_json(const std::string& text) {
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    return j.at("replan_ms").get<std::vector<double>>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("re-plan latency file is not {\"replan_ms\": [numbers]}: ") +
                             e.what());
  }
}

}  // namespace covernet::core
