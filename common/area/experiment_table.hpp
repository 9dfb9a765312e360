#pragma once
// The results of an experiment sweep, one row per setting: means over the
// repeats of what each run's summary.json says, and the delay of the MSCR
// thresholds against the first (baseline) setting. Written as experiment.csv
// and experiment.md by `covernet experiment`.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace covernet::core {

struct SettingResult {
  std::string label;      // e.g. "links.sn_gn.loss=0.1"
  std::string loss_kind;  // "emulated" (bundles dropped in sim time) or "netns" (real packets)
  std::size_t repeats = 0;
  double generated = 0.0;
  double delivered = 0.0;
  bool all_delivered = true;  // every repeat delivered exactly what it generated
  double duplicates_dropped = 0.0;
  double retransmissions = 0.0;
  // Bundles held at peak per hop: "sn" (the largest over the SNs), "gn", "gateway".
  std::map<std::string, double> peak_held;
  std::optional<double> t_mscr_05;  // unset if a repeat never reached it
  std::optional<double> t_mscr_10;
  std::optional<double> delay_05;  // against the baseline setting
  std::optional<double> delay_10;
  double wall_s = 0.0;
  // Per link kind (sn_gn, gn_gateway, gateway_ground), from the summaries'
  // measured "links" (`covernet run` only); unset if a repeat lacks it.
  struct LinkFigures {
    std::optional<double> packet_loss;      // real packets dropped / sent, over the kind's links (--netns)
    std::optional<double> retransmissions;  // bundles, summed over the kind's links
    std::optional<double> duplicates;
    std::optional<double> delay_p95;  // the largest over the kind's links
  };
  std::map<std::string, LinkFigures> links;
};

// The hop names of SettingResult::peak_held, in column order.
const std::vector<std::string>& experiment_hops();
// The link kinds of SettingResult::links, in column order.
const std::vector<std::string>& experiment_link_kinds();

// summaries[s][r]: the parsed summary.json of setting s, repeat r; labels[s]
// names setting s; setting 0 is the baseline. Throws std::runtime_error if a
// summary lacks a field.
std::vector<SettingResult> tabulate_experiment(const std::vector<std::string>& labels,
                                               const std::vector<std::vector<nlohmann::json>>& summaries,
                                               const std::string& loss_kind);

// Header: setting,loss_kind,repeats,generated,delivered,duplicates_dropped,
// retransmissions,peak_held_sn,peak_held_gn,peak_held_gateway,t_mscr_0.5,
// t_mscr_1.0,delay_0.5,delay_1.0,wall_s, then per link kind K
// K_packet_loss,K_retransmissions,K_duplicates,K_delay_p95; an unset value is empty.
std::string experiment_csv(const std::vector<SettingResult>& rows);
// A Markdown table of the same, with a title line naming the scenario.
std::string experiment_markdown(const std::vector<SettingResult>& rows, const std::string& scenario);

}  // namespace covernet::core
