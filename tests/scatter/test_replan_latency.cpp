// The scatter ground station's re-plan latency summary: order statistics of
// the samples, the flat summary.json keys, and the station's samples file.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "scatter/replan_latency.hpp"

namespace covernet::core {
namespace {

TEST(ReplanLatency, SummarisesMedianMaxMeanAndTotal) {
  const ReplanLatency odd = summarize_replan_latency({3.0, 1.0, 2.0});
  EXPECT_EQ(odd.plans, 3u);
  EXPECT_DOUBLE_EQ(odd.p50_ms, 2.0);
  EXPECT_DOUBLE_EQ(odd.max_ms, 3.0);
  EXPECT_DOUBLE_EQ(odd.mean_ms, 2.0);
  EXPECT_DOUBLE_EQ(odd.total_ms, 6.0);
  const ReplanLatency even = summarize_replan_latency({4.0, 1.0, 10.0, 2.0});
  EXPECT_DOUBLE_EQ(even.p50_ms, 3.0);
  EXPECT_DOUBLE_EQ(even.max_ms, 10.0);
  EXPECT_DOUBLE_EQ(even.mean_ms, 4.25);
}

TEST(ReplanLatency, RefusesSamplesThatAreNotDurations) {
  EXPECT_THROW(summarize_replan_latency({1.0, -0.5}), std::invalid_argument);
  EXPECT_THROW(summarize_replan_latency({std::numeric_limits<double>::quiet_NaN()}), std::invalid_argument);
  EXPECT_THROW(summarize_replan_latency({std::numeric_limits<double>::infinity()}), std::invalid_argument);
}

TEST(ReplanLatency, AddsFlatKeysOnlyWhenThereWereReplans) {
  nlohmann::json none = nlohmann::json::object();
  add_replan_latency_json(none, summarize_replan_latency({}));
  EXPECT_TRUE(none.empty());
  nlohmann::json j = nlohmann::json::object();
  add_replan_latency_json(j, summarize_replan_latency({0.5, 1.5}));
  EXPECT_EQ(j.at("replan_plans"), 2);
  EXPECT_DOUBLE_EQ(j.at("replan_p50_ms").get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j.at("replan_max_ms").get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(j.at("replan_total_ms").get<double>(), 2.0);
}

TEST(ReplanLatency, SamplesFileRoundTripsAndRejectsOtherText) {
  const std::vector<double> samples{0.25, 7.5, 1e-3};
  EXPECT_EQ(replan_samples_from_json(replan_samples_json(samples)), samples);
  EXPECT_THROW(replan_samples_from_json("not json"), std::runtime_error);
  EXPECT_THROW(replan_samples_from_json(R"({"other": [1]})"), std::runtime_error);
  EXPECT_THROW(replan_samples_from_json(R"({"replan_ms": ["x"]})"), std::runtime_error);
}

}  // namespace
}  // namespace covernet::core
