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
    resumed_after_ = state_json::parse(config_.id, *state).at("step").get<std::uint64_t>();
  }
  // Bundles come from the gateway only; the station forwards nothing, so
  // nobody has a custody ack to give it.
  screen_.bundles_from = std::set<std::string>{config_.gateway};
  dtn_.set_bundle_check([this](const Envelope&, const Bundle& b, double now) { return check(b, now); });
}

std::optional<std::string> GroundStationAgent::check(const Bundle& b, double now) const {
  if (!valid(b)) return rejection::kMalformed;
  if (config_.plausibility) return config_.plausibility->check(b, now);
  if (b.observation) return rejection::kWrongKind;
  return std::nullopt;
}

// The first accepted copy counts (its position is the plan's, as is any
// plausible copy's, so coverage is the same either way); the duplicate is
// still acked, so the hop holding it lets it go.
void GroundStationAgent::note_conflict(const Envelope& e, double now) {
  const auto* transfer = std::get_if<BundleTransfer>(&e.payload);
  if (!transfer || check(transfer->bundle, now)) return;  // an implausible one is rejected instead
  const auto it = accepted_by_id_.find(transfer->bundle.id);
  if (it != accepted_by_id_.end() && !(it->second == transfer->bundle.report)) dtn_.reject(rejection::kConflict);
}

bool GroundStationAgent::count(const LoggedReport& r) {
  accepted_.push_back(r);
  accepted_by_id_.emplace(r.id, r.report);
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
    if (std::optional<std::string> reason = screen_.check(e)) {
      dtn_.reject(*reason);
      continue;
    }
    note_conflict(e, t);
    std::optional<Bundle> b = dtn_.receive(e);
    if (!b) continue;
    // The station is the destination: custody ends here, the id stays seen.
    dtn_.consume(b->id);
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
  // "rejected" as the station always saved it (its store file stays byte-identical).
  dtn_.save_agent_state(nlohmann::json{{"step", input.step}, {"rejected", rejected()}}.dump());
  if (log_batch) log_batch->commit();
  StepOutput out = end_dtn_step(dtn_, outbox_);
  if (changed) timeline_.append(MscrRow{t, mscr_.mscr(), mscr_.level_ratios(), delivered()});
  out.finished = true;
  wake_for_waiting(outbox_, input.step, out);
  out.counters.delivered = delivered();
  return out;
}

std::vector<MscrRow> GroundStationAgent::take_new_rows() {
  std::vector<MscrRow> rows(timeline_.rows().begin() + static_cast<std::ptrdiff_t>(rows_taken_),
                            timeline_.rows().end());
  rows_taken_ = timeline_.rows().size();
  return rows;
}

}  // namespace covernet::core
