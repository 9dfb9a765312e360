#include "area/ground_station_agent.hpp"

#include "core/dtn/dtn_step_end.hpp"
#include "core/step/agent_state_json.hpp"

#include <cmath>
#include <utility>

namespace covernet::core {

namespace {
MscrAccumulator make_accumulator(const GroundStationConfig& c) {
  return c.level_weights.empty() ? MscrAccumulator(c.depth) : MscrAccumulator(c.depth, c.level_weights);
}
}  // namespace

GroundStationAgent::GroundStationAgent(GroundStationConfig config, BundleStore& store,
                                       const ContactModel& contacts, ReportLog* log)
    : config_(std::move(config)),
      dtn_(store, contacts, config_.ack_timeout),
      outbox_(config_.id),
      grid_(config_.side, config_.depth),
      mscr_(make_accumulator(config_)),
      timeline_(config_.depth),
      log_(log) {
  if (log_) restore_from_log();
  if (std::optional<std::string> state = dtn_.agent_state()) {
    const nlohmann::json saved = state_json::parse(config_.id, *state);
    resumed_after_ = saved.at("step").get<std::uint64_t>();
    rejected_ = saved.value("rejected", std::uint64_t{0});
  }
}

bool GroundStationAgent::count(const LoggedReport& r) {
  accepted_.push_back(r);
  const double before = mscr_.mscr();
  mscr_.add(grid_.locate(r.report.position.x, r.report.position.y));
  return mscr_.mscr() != before;
}

void GroundStationAgent::restore_from_log() {
  // The timeline is a function of the arrivals: replaying them step by step
  // (records are in arrival order) rebuilds exactly the rows written before.
  const std::vector<LoggedReport> records = log_->records();
  for (std::size_t i = 0; i < records.size();) {
    const double t = records[i].arrived;
    bool changed = false;
    for (; i < records.size() && records[i].arrived == t; ++i) changed = count(records[i]) || changed;
    if (changed) timeline_.append(MscrRow{t, mscr_.mscr(), mscr_.level_ratios(), delivered()});
  }
  rows_taken_ = timeline_.rows().size();
}

bool GroundStationAgent::valid(const Bundle& b) const {
  const Vec3& p = b.report.position;
  const bool inside = std::isfinite(p.x) && std::isfinite(p.y) && p.x >= 0.0 && p.y >= 0.0 &&
                      p.x <= config_.side && p.y <= config_.side;
  return inside && config_.sources.count(b.id.origin) != 0;
}

StepOutput GroundStationAgent::step(const StepInput& input) {
  const double t = input.time;
  // The custody store and the report log commit together at the step's end,
  // before any ack leaves: an acked report is always on disk.
  dtn_.begin_step(input.step, t);
  std::optional<ReportLog::Batch> log_batch;
  if (log_) log_batch.emplace(*log_);
  bool changed = false;
  for (const Envelope& e : input.inbox) {
    std::optional<Bundle> b = dtn_.receive(e);
    if (!b) continue;
    // The station is the destination: custody ends here, the id stays seen.
    dtn_.consume(b->id);
    if (!valid(*b)) {
      ++rejected_;
      continue;
    }
    const LoggedReport record{b->id, b->report, t};
    // The log also filters duplicates: after a kill between the log's commit
    // and the store's, the store has not seen a report that is on record.
    if (log_ && !log_->append(record.id, record.report, record.arrived)) continue;
    changed = count(record) || changed;
  }
  dtn_.send_acks(outbox_, input.step, t, [&](const std::string&) -> std::optional<LinkSpec> {
    if (ContactModel::in_outage(config_.gateway_link, t)) return std::nullopt;
    return config_.gateway_link;
  });
  dtn_.save_agent_state(nlohmann::json{{"step", input.step}, {"rejected", rejected_}}.dump());
  if (log_batch) log_batch->commit();
  StepOutput out = end_dtn_step(dtn_, outbox_);
  if (changed) timeline_.append(MscrRow{t, mscr_.mscr(), mscr_.level_ratios(), delivered()});
  out.finished = true;
  out.counters.delivered = delivered();
  out.counters.rejected = rejected_;
  return out;
}

std::vector<MscrRow> GroundStationAgent::take_new_rows() {
  std::vector<MscrRow> rows(timeline_.rows().begin() + static_cast<std::ptrdiff_t>(rows_taken_),
                            timeline_.rows().end());
  rows_taken_ = timeline_.rows().size();
  return rows;
}

}  // namespace covernet::core
