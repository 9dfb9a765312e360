#pragma once
// The ground station: the destination of every sensing report. Counts each
// report exactly once, rejects malformed ones, and keeps the MSCR up to date
// incrementally, recording a timeline row whenever it changes. With a report
// log it records every accepted report durably and, on restart, rebuilds its
// MSCR and timeline from that log.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "area/report_plausibility.hpp"
#include "core/dtn/contact_model.hpp"
#include "core/dtn/dtn_node.hpp"
#include "core/dtn/report_log.hpp"
#include "core/mscr/block_grid.hpp"
#include "core/mscr/mscr_accumulator.hpp"
#include "core/mscr/mscr_timeline.hpp"
#include "core/step/agent.hpp"
#include "core/step/agent_roles.hpp"
#include "core/step/envelope_screen.hpp"
#include "core/step/outbox.hpp"

namespace covernet::core {

struct GroundStationConfig {
  std::string id = kGroundStationId;
  double side = 1024.0;
  int depth = 5;
  std::vector<double> level_weights;  // empty: uniform
  std::set<std::string> sources;      // origins whose reports are accepted
  std::string gateway = kGatewayId;   // the one hop that hands the station bundles
  // Each SN's plan: a report must be what its SN can have made (null: not checked).
  std::shared_ptr<const ReportPlausibility> plausibility;
  LinkSpec gateway_link;
  AckTimeout ack_timeout{2};
};

class GroundStationAgent : public Agent {
 public:
  // `log` may be null (no persistent record, as in `covernet sim` tests).
  GroundStationAgent(GroundStationConfig config, BundleStore& store, const ContactModel& contacts,
                     ReportLog* log = nullptr);

  const std::string& id() const override { return config_.id; }
  StepOutput step(const StepInput& input) override;
  std::optional<std::uint64_t> resumed_after() const override { return resumed_after_; }

  const MscrAccumulator& mscr() const { return mscr_; }
  const MscrTimeline& timeline() const { return timeline_; }
  // Rows appended since the last call (a process appends them to its CSV).
  std::vector<MscrRow> take_new_rows();
  const std::vector<LoggedReport>& accepted() const { return accepted_; }
  std::uint64_t delivered() const { return accepted_.size(); }
  std::uint64_t rejected() const { return total(dtn_.rejections()); }
  const Rejections& rejections() const { return dtn_.rejections(); }

 private:
  bool valid(const Bundle& b) const;
  std::optional<std::string> check(const Bundle& b, double now) const;
  // Counts a report again under an accepted id with other content.
  void note_conflict(const Envelope& e, double now);
  // Adds an accepted report to the MSCR; true if the MSCR changed.
  bool count(const LoggedReport& r);
  void restore_from_log();

  GroundStationConfig config_;
  DtnNode dtn_;
  Outbox outbox_;
  BlockGrid grid_;
  MscrAccumulator mscr_;
  MscrTimeline timeline_;
  std::size_t rows_taken_ = 0;
  ReportLog* log_;
  std::vector<LoggedReport> accepted_;
  std::map<BundleId, SensingReport> accepted_by_id_;
  EnvelopeScreen screen_;
  std::optional<std::uint64_t> resumed_after_;
};

}  // namespace covernet::core
