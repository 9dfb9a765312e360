#include "ropeway/rope_camera_agent.hpp"

#include "core/dtn/dtn_step_end.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/step/agent_state_json.hpp"

namespace covernet::core {

namespace {
// The first step whose time is at or after t.
std::uint64_t step_at_or_after(double t, double dt) {
  const double k = std::ceil(t / dt - 1e-9);
  return k <= 0.0 ? 0 : static_cast<std::uint64_t>(k);
}
}  // namespace

RopeCameraAgent::RopeCameraAgent(RopeCameraConfig config, BundleStore& store, const ContactModel& contacts)
    : config_(std::move(config)),
      dtn_(store, contacts, config_.ack_timeout),
      outbox_(config_.id),
      schedule_(config_.ends, config_.speed, config_.dwell),
      leg_(schedule_.first()) {
  if (std::optional<std::string> state = dtn_.agent_state()) restore(*state);
}

void RopeCameraAgent::observe(const MotionSegment& segment, double t) {
  if (!(segment.t_end > segment.t_begin)) return;
  Bundle b;
  b.id = BundleId{config_.id, next_seq_++};
  b.destination = config_.ground_station;
  b.created = t;
  b.report = SensingReport{segment.to, segment.t_end};
  b.observation = CameraObservation{segment, config_.range};
  dtn_.originate(b);
}

void RopeCameraAgent::advance_to(double t) {
  if (closed_) return;
  const double until = std::min(t, config_.horizon);
  while (leg_.motion.t_end <= until) {
    observe(leg_.motion, t);
    leg_ = schedule_.after(leg_);
    telemetry_dirty_ = true;
  }
  if (t >= config_.horizon) {
    // The mission's horizon cuts the leg under way: observe what was seen.
    MotionSegment cut = leg_.motion;
    cut.t_end = config_.horizon;
    cut.to = leg_.motion.position_at(config_.horizon);
    observe(cut, t);
    leg_ = RopeLeg{MotionSegment{config_.horizon, config_.horizon, cut.to, cut.to}, true, leg_.end};
    closed_ = true;
    telemetry_dirty_ = true;
  }
}

void RopeCameraAgent::on_loss(const std::string& camera, double t) {
  auto rope = config_.ropes.find(camera);
  if (rope == config_.ropes.end() || camera == config_.id || closed_) return;
  bool changed = false;
  for (std::size_t end = 0; end < 2; ++end) {
    const std::size_t v = config_.merged[end];
    if (v != rope->second[0] && v != rope->second[1]) continue;
    if (!guarding_.insert(v).second) continue;
    schedule_.set_dwell(end, std::max(schedule_.dwell(end), config_.recovery_dwell));
    changed = true;
  }
  if (!changed) return;
  // Observe what was seen up to now, then carry on under the new schedule.
  if (t > leg_.motion.t_begin) {
    MotionSegment seen = leg_.motion;
    seen.t_end = t;
    seen.to = leg_.motion.position_at(t);
    observe(seen, t);
    leg_ = schedule_.continued(leg_, t);
  } else {
    leg_ = schedule_.continued(leg_, leg_.motion.t_begin);
  }
  telemetry_dirty_ = true;
}

StepOutput RopeCameraAgent::step(const StepInput& input) {
  const double t = input.time;
  dtn_.begin_step(input.step, t);
  advance_to(t);
  for (const Envelope& e : input.inbox) {
    if (const auto* lost = std::get_if<AgentLost>(&e.payload)) {
      if (e.from == kClockSender) {
        on_loss(lost->agent, t);
      } else {
        ++rejected_;  // only the clock declares an agent dead
      }
      continue;
    }
    dtn_.receive(e);
  }
  // A replanned leg may already be over (a hover whose new dwell has passed).
  advance_to(t);
  if (telemetry_dirty_) {
    const char* activity = closed_      ? "done"
                           : leg_.hover ? (guarding_.empty() ? "dwell" : kRopeCameraGuarding)
                                        : "patrol";
    outbox_.send(config_.ground_station, t, Telemetry{kRopeCameraRole, leg_.motion, activity});
    telemetry_dirty_ = false;
  }
  if (dtn_.has_due(input.step) && !ContactModel::in_outage(config_.link, t)) {
    dtn_.forward(outbox_, config_.gateway, config_.link, input.step, t);
  }
  dtn_.save_agent_state(saved_state(input.step));
  StepOutput out = end_dtn_step(dtn_, outbox_);
  out.next_event_step = next_event(input.step);
  out.finished = closed_ && dtn_.held() == 0;
  out.counters.generated = next_seq_;
  out.counters.rejected = rejected_;
  return out;
}

std::uint64_t RopeCameraAgent::next_event(std::uint64_t step) const {
  std::uint64_t next = dtn_.next_forwarding_step(config_.link, config_.dt, step, config_.contact_scan_steps);
  if (!closed_) {
    const double due = std::min(leg_.motion.t_end, config_.horizon);
    next = std::min(next, std::max(step + 1, step_at_or_after(due, config_.dt)));
  }
  return next;
}

std::string RopeCameraAgent::saved_state(std::uint64_t step) const {
  return nlohmann::json{
      {"step", step},
      {"leg", state_json::segment(leg_.motion)},
      {"hover", leg_.hover},
      {"end", leg_.end},
      {"dwell", {state_json::number(schedule_.dwell(0)), state_json::number(schedule_.dwell(1))}},
      {"closed", closed_},
      {"guarding", guarding_},
      {"next_seq", next_seq_},
      {"rejected", rejected_}}
      .dump();
}

void RopeCameraAgent::restore(const std::string& text) {
  const nlohmann::json j = state_json::parse(config_.id, text);
  try {
    resumed_after_ = j.at("step").get<std::uint64_t>();
    leg_ =
        RopeLeg{state_json::segment(j.at("leg")), j.at("hover").get<bool>(), j.at("end").get<std::size_t>()};
    schedule_.set_dwell(0, state_json::number(j.at("dwell").at(0)));
    schedule_.set_dwell(1, state_json::number(j.at("dwell").at(1)));
    closed_ = j.at("closed").get<bool>();
    guarding_ = j.at("guarding").get<std::set<std::size_t>>();
    next_seq_ = j.at("next_seq").get<std::uint64_t>();
    rejected_ = j.at("rejected").get<std::uint64_t>();
    telemetry_dirty_ = false;
  } catch (const std::exception& e) {
    throw std::runtime_error(config_.id + ": saved agent state in its store is unreadable (" + e.what() +
                             ")");
  }
}

}  // namespace covernet::core
