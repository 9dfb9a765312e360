#include "area/mission_summary.hpp"

#include <filesystem>
#include <stdexcept>

#include "core/mission/run_end.hpp"
#include "core/plot/svg_chart.hpp"
#include "core/step/agent_counters_json.hpp"

namespace covernet::core {

MissionSummary summarize(const std::map<std::string, AgentCounters>& agents, const MscrTimeline& timeline) {
  MissionSummary s;
  s.agents = agents;
  for (const auto& [id, c] : agents) {
    s.generated += c.generated;
    s.delivered += c.delivered;
    s.duplicates_dropped += c.duplicates_dropped;
    s.retransmissions += c.retransmissions;
    s.lost_transmissions += c.lost_transmissions;
    s.envelopes_delayed += c.transport_delayed;
    s.rejected += c.rejected;
    for (const auto& [reason, n] : c.rejections) s.rejections[reason] += n;
    s.expired += c.expired;
  }
  if (!timeline.rows().empty()) s.final_mscr = timeline.rows().back().mscr;
  s.t_mscr_05 = timeline.first_time_at_least(0.5);
  s.t_mscr_085 = timeline.first_time_at_least(0.85);
  s.t_mscr_10 = timeline.first_time_at_least(1.0);
  return s;
}

std::string summary_contradiction(const MissionSummary& s) {
  if (s.delivered <= s.generated) return {};
  return "delivered " + std::to_string(s.delivered) + " > generated " + std::to_string(s.generated) +
         ": some hop's record of what it generated was lost (a store replaced or rolled back?)";
}

namespace {
nlohmann::json optional_number(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

// summary.json's agents also say what expired and what the transport model
// delayed; "rejections" only when something was rejected: a mission nobody
// attacked writes the summary it always did.
nlohmann::json summary_counters_json(const AgentCounters& c) {
  nlohmann::json j = transfer_counters_json(c);
  j["transport_delayed"] = c.transport_delayed;
  j["expired"] = c.expired;
  if (!c.rejections.empty()) j["rejections"] = c.rejections;
  return j;
}

nlohmann::json summary_json(const MissionSummary& s) {
  nlohmann::json agents = nlohmann::json::object();
  for (const auto& [id, c] : s.agents) agents[id] = summary_counters_json(c);
  nlohmann::json j{{"scenario", s.scenario},
                   {"generated", s.generated},
                   {"delivered", s.delivered},
                   {"duplicates_dropped", s.duplicates_dropped},
                   {"retransmissions", s.retransmissions},
                   {"lost_transmissions", s.lost_transmissions},
                   {"envelopes_delayed", s.envelopes_delayed},
                   {"rejected", s.rejected},
                   {"expired", s.expired},
                   {"final_mscr", s.final_mscr},
                   {"t_mscr_0.5", optional_number(s.t_mscr_05)},
                   {"t_mscr_0.85", optional_number(s.t_mscr_085)},
                   {"t_mscr_1.0", optional_number(s.t_mscr_10)},
                   {"agents", agents}};
  add_run_end_json(j, s);
  if (!s.rejections.empty()) j["rejections"] = s.rejections;
  return j;
}

}  // namespace

nlohmann::json to_json(const MissionSummary& s) {
  nlohmann::json j = summary_json(s);
  if (!s.links.is_null()) j["links"] = s.links;
  if (!s.error.empty()) {
    j["complete"] = false;
    j["error"] = s.error;
  }
  return j;
}

std::string mscr_chart_svg(const MscrTimeline& timeline, const std::string& title) {
  LineChart chart;
  chart.title = title;
  chart.x_label = "sim time [s]";
  chart.y_label = "coverage";
  chart.y_range = AxisRange{0.0, 1.0};
  chart.x_range.min = 0.0;
  std::vector<double> t{0.0};
  std::vector<double> q{0.0};
  std::vector<std::vector<double>> r(static_cast<std::size_t>(timeline.depth()), {0.0});
  for (const MscrRow& row : timeline.rows()) {
    t.push_back(row.t);
    q.push_back(row.mscr);
    for (std::size_t i = 0; i < r.size() && i < row.ratios.size(); ++i) r[i].push_back(row.ratios[i]);
  }
  chart.add_series("MSCR", t, q, Interpolation::step);
  for (std::size_t i = 0; i < r.size(); ++i) {
    Series& s = chart.add_series("r" + std::to_string(i + 1), t, r[i], Interpolation::step);
    s.dash = "4 3";
  }
  chart.add_reference_line(0.5, "0.5");
  chart.add_reference_line(0.85, "0.85");
  return chart.to_svg();
}

void write_run_folder(const std::string& dir, const MissionSummary& summary, const MscrTimeline& timeline,
                      bool write_csv) {
  const std::filesystem::path root(dir);
  std::filesystem::create_directories(root);
  write_text_file(root / "summary.json", to_json(summary).dump(2) + "\n");
  if (write_csv) write_text_file(root / "mscr.csv", timeline.to_csv());
  write_text_file(root / "mscr.svg", mscr_chart_svg(timeline, summary.scenario + " — MSCR"));
}

}  // namespace covernet::core
