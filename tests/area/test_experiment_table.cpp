// The experiment's results table and chart, from runs' summary.json objects.
#include "area/experiment_table.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "area/experiment_chart.hpp"

using namespace covernet::core;
using ::testing::HasSubstr;

namespace {
nlohmann::json summary(double generated, double t05, std::optional<double> t10, double gn_peak) {
  return {{"generated", generated},
          {"delivered", generated},
          {"duplicates_dropped", 2},
          {"retransmissions", 4},
          {"wall_s", 1.5},
          {"t_mscr_0.5", t05},
          {"t_mscr_1.0", t10 ? nlohmann::json(*t10) : nlohmann::json(nullptr)},
          {"agents",
           {{"sn0", {{"peak_held", 3}}},
            {"sn1", {{"peak_held", 7}}},
            {"gn0", {{"peak_held", gn_peak}}},
            {"gateway", {{"peak_held", 1}}},
            {"ground_station", {{"peak_held", 0}}}}}};
}
}  // namespace

TEST(ExperimentTable, MeansOverRepeatsAndDelayAgainstTheBaseline) {
  const std::vector<SettingResult> rows = tabulate_experiment(
      {"loss=0", "loss=0.5"},
      {{summary(10, 100, 200, 4)}, {summary(10, 150, 300, 6), summary(10, 170, 340, 10)}}, "emulated");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].repeats, 2u);
  EXPECT_DOUBLE_EQ(rows[1].peak_held.at("sn"), 7.0);  // the fullest SN
  EXPECT_DOUBLE_EQ(rows[1].peak_held.at("gn"), 8.0);  // mean of 6 and 10
  EXPECT_DOUBLE_EQ(*rows[1].t_mscr_05, 160.0);
  EXPECT_DOUBLE_EQ(*rows[1].delay_05, 60.0);
  EXPECT_DOUBLE_EQ(*rows[1].delay_10, 120.0);
  EXPECT_DOUBLE_EQ(*rows[0].delay_10, 0.0);
  const std::string csv = experiment_csv(rows);
  EXPECT_THAT(csv,
              HasSubstr("setting,loss_kind,repeats,generated,delivered,duplicates_dropped,retransmissions,"
                        "peak_held_sn,peak_held_gn,peak_held_gateway,t_mscr_0.5,t_mscr_1.0,delay_0.5,"
                        "delay_1.0,wall_s,sn_gn_packet_loss,sn_gn_retransmissions,sn_gn_duplicates,"
                        "sn_gn_delay_p95,gn_gateway_packet_loss,"));
  EXPECT_THAT(csv, HasSubstr("\"loss=0.5\",emulated,2,10,10,2,4,7,8,1,160,320,60,120,1.5,,,,,,,,,,,,\n"));
  EXPECT_THAT(experiment_markdown(rows, "tiny"), HasSubstr("| `loss=0.5` | emulated | 2 |"));
  EXPECT_THAT(experiment_markdown(rows, "tiny"), HasSubstr("| 60 | 120 | 1.50 |\n"));  // wall to 1/100 s
}

TEST(ExperimentTable, ANeverReachedThresholdHasNoTimeNorDelay) {
  const std::vector<SettingResult> rows = tabulate_experiment(
      {"a", "b"}, {{summary(10, 100, 200, 4)}, {summary(10, 100, 200, 4), summary(10, 100, std::nullopt, 4)}},
      "emulated");
  EXPECT_FALSE(rows[1].t_mscr_10.has_value());
  EXPECT_FALSE(rows[1].delay_10.has_value());
  EXPECT_THAT(experiment_csv(rows), HasSubstr("\"b\",emulated,2,10,10,2,4,7,4,1,100,,0,,1.5,"));
  EXPECT_THAT(experiment_markdown(rows, "tiny"), HasSubstr("never"));
}

nlohmann::json measured_link(const std::string& kind, const std::string& a, double sent, double dropped,
                             double retransmissions, double p95) {
  return {{"link", kind},
          {"a", a},
          {"b", "x"},
          {"packets_sent", sent},
          {"packets_dropped", dropped},
          {"retransmissions", retransmissions},
          {"duplicates", 1},
          {"delay_p95", p95}};
}

TEST(ExperimentTable, LinkFiguresPerKindFromTheMeasuredLinks) {
  nlohmann::json a = summary(10, 100, 200, 4);
  a["links"] = {measured_link("sn_gn", "sn0", 100, 10, 2, 30), measured_link("sn_gn", "sn1", 300, 50, 4, 50),
                measured_link("gn_gateway", "gn0", 200, 0, 0, 5)};
  nlohmann::json b = a;
  b["links"][0]["packets_dropped"] = 30;  // sn_gn loss (30 + 50) / 400 = 0.2
  const std::vector<SettingResult> rows = tabulate_experiment({"s"}, {{a, b}}, "netns");
  const SettingResult::LinkFigures& sn = rows[0].links.at("sn_gn");
  EXPECT_DOUBLE_EQ(*sn.packet_loss, (0.15 + 0.2) / 2);
  EXPECT_DOUBLE_EQ(*sn.retransmissions, 6.0);
  EXPECT_DOUBLE_EQ(*sn.duplicates, 2.0);
  EXPECT_DOUBLE_EQ(*sn.delay_p95, 50.0);  // the worse SN link
  EXPECT_DOUBLE_EQ(*rows[0].links.at("gn_gateway").packet_loss, 0.0);
  EXPECT_FALSE(rows[0].links.at("gateway_ground").retransmissions.has_value());  // no such link measured
  EXPECT_THAT(experiment_csv(rows), HasSubstr(",1.5,0.175,6,2,50,0,0,1,5,,,,\n"));
  EXPECT_THAT(experiment_markdown(rows, "tiny"),
              HasSubstr("| `s` | 0.175 | 6 | 2 | 50 | 0 | 0 | 1 | 5 | – |"));

  // A repeat without packet counts (no --netns) leaves the mean unset.
  b["links"][0].erase("packets_sent");
  EXPECT_FALSE(tabulate_experiment({"s"}, {{a, b}}, "netns")[0].links.at("sn_gn").packet_loss.has_value());
}

TEST(ExperimentTable, ASettingThatLostReportsSaysSoInTheChart) {
  nlohmann::json lossy = summary(10, 150, 300, 6);
  lossy["delivered"] = 9;
  const std::vector<SettingResult> rows = tabulate_experiment(
      {"loss=0", "loss=0.5"}, {{summary(10, 100, 200, 4)}, {summary(10, 150, 300, 6), lossy}}, "netns");
  EXPECT_TRUE(rows[0].all_delivered);
  EXPECT_FALSE(rows[1].all_delivered);
  MscrTimeline curve(2);
  curve.append(MscrRow{50.0, 0.6, {0.5, 0.7}, 3});
  const std::string svg =
      experiment_svg(rows, {curve, curve}, experiment_axis({"loss"}, {{"0"}, {"0.5"}}), "tiny");
  EXPECT_THAT(svg, HasSubstr("loss=0: all 10 reports delivered"));
  EXPECT_THAT(svg, HasSubstr("loss=0.5: 9.5 of 10.0 reports delivered"));
}

TEST(ExperimentTable, MissingFieldIsAnError) {
  nlohmann::json broken = summary(10, 100, 200, 4);
  broken.erase("retransmissions");
  EXPECT_THROW(tabulate_experiment({"a"}, {{broken}}, "emulated"), std::runtime_error);
}

TEST(ExperimentChart, NumericSweepGivesTheDelayAxis) {
  EXPECT_EQ(experiment_axis({"links.sn_gn.loss"}, {{"0"}, {"0.3"}}).x, (std::vector<double>{0.0, 0.3}));
  const ExperimentAxis policy = experiment_axis({"sn.policy"}, {{"bfs"}, {"xy_sweep"}});
  EXPECT_EQ(policy.x, (std::vector<double>{0.0, 1.0}));
  EXPECT_THAT(policy.label, HasSubstr("setting"));
  const std::vector<SettingResult> rows = tabulate_experiment(
      {"loss=0", "loss=0.5"}, {{summary(10, 100, 200, 4)}, {summary(10, 150, 300, 6)}}, "emulated");
  MscrTimeline curve(2);
  curve.append(MscrRow{50.0, 0.6, {0.5, 0.7}, 3});
  const std::string svg =
      experiment_svg(rows, {curve, curve}, experiment_axis({"loss"}, {{"0"}, {"0.5"}}), "tiny");
  EXPECT_THAT(svg, HasSubstr("MSCR per setting"));
  EXPECT_THAT(svg, HasSubstr("loss=0.5: all 10 reports delivered"));
  EXPECT_THAT(svg, HasSubstr("covernet-plot-area-mscr"));
  EXPECT_THAT(svg, HasSubstr("covernet-plot-area-delay"));
  EXPECT_THROW(experiment_svg(rows, {curve}, experiment_axis({"loss"}, {{"0"}, {"0.5"}}), "tiny"),
               std::invalid_argument);
}
