#pragma once
// What a finished area mission leaves in its run folder (summary.json,
// mscr.csv, mscr.svg), built the same way by `covernet sim` and `covernet run`.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/mission/run_end.hpp"
#include "core/mission/run_folder.hpp"
#include "core/mscr/mscr_timeline.hpp"
#include "core/step/agent.hpp"

namespace covernet::core {

// The run's end (mode, processes, sim end, steps, wall time) is the base.
struct MissionSummary : RunEndFields {
  std::string scenario;
  std::uint64_t generated = 0;
  std::uint64_t delivered = 0;
  std::uint64_t duplicates_dropped = 0;
  std::uint64_t retransmissions = 0;
  std::uint64_t lost_transmissions = 0;
  std::uint64_t envelopes_delayed = 0;  // by the application-level transport model
  std::uint64_t rejected = 0;
  Rejections rejections;  // per reason, summed over the agents
  std::uint64_t expired = 0;
  double final_mscr = 0.0;
  std::optional<double> t_mscr_05;
  std::optional<double> t_mscr_085;
  std::optional<double> t_mscr_10;
  std::map<std::string, AgentCounters> agents;
  // `covernet run` only: each link's measured figures (dashboard/links.json
  // with the --netns packet counts); null: none, and no "links" key.
  nlohmann::json links;
  // Why these numbers cannot be trusted (empty if they can); then to_json
  // writes "complete": false and this as "error".
  std::string error;
};

// Why `summary` contradicts itself (more delivered than generated: a hop's
// counters were lost), or empty.
std::string summary_contradiction(const MissionSummary& summary);

// Totals over the agents' counters and threshold times from the timeline.
MissionSummary summarize(const std::map<std::string, AgentCounters>& agents, const MscrTimeline& timeline);

nlohmann::json to_json(const MissionSummary& summary);

// An SVG of MSCR and r_1..r_N against sim time.
std::string mscr_chart_svg(const MscrTimeline& timeline, const std::string& title);

// Writes summary.json, mscr.svg and (unless the ground station already wrote
// it during the run) mscr.csv into dir, which is created if missing.
void write_run_folder(const std::string& dir, const MissionSummary& summary, const MscrTimeline& timeline,
                      bool write_csv = true);

}  // namespace covernet::core
