#pragma once
// Wall-clock time the scatter ground station spends choosing each drop's
// target (one re-plan per target commanded), kept per re-plan and summarised
// for summary.json. Wall time, so it is the one planner figure that differs
// between runs; the plan itself does not depend on it.

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace covernet::core {

struct ReplanLatency {
  std::uint64_t plans = 0;
  double p50_ms = 0.0;
  double max_ms = 0.0;
  double mean_ms = 0.0;
  double total_ms = 0.0;
};

// Throws std::invalid_argument if a sample is negative or not finite.
ReplanLatency summarize_replan_latency(std::vector<double> samples_ms);

// Adds replan_plans, replan_p50_ms, replan_max_ms, replan_mean_ms and
// replan_total_ms at the top level of summary (flat, so that one line per
// key can be left out when comparing a run with sim); nothing without plans.
void add_replan_latency_json(nlohmann::json& summary, const ReplanLatency& latency);

// The file a distributed run's ground station keeps them in, in its run folder.
inline constexpr const char* kReplanLatencyFile = "replan_latency.json";

// The ground station's file of samples ({"replan_ms": [...]}) and back;
// parsing throws std::runtime_error on anything else.
std::string replan_samples_json(const std::vector<double>& samples_ms);
std::vector<double> replan_samples_from_json(const std::string& text);

// Milliseconds since start, for one sample.
inline double elapsed_ms(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace covernet::core
