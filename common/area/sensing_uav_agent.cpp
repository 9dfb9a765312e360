#include "area/sensing_uav_agent.hpp"

#include "core/dtn/dtn_step_end.hpp"
#include "core/step/agent_roles.hpp"
#include "core/step/agent_state_json.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <utility>

namespace covernet::core {

namespace {
constexpr double kForever = std::numeric_limits<double>::infinity();
}

SensingUavAgent::SensingUavAgent(SensingUavConfig config, BundleStore& store, const ContactModel& contacts)
    : config_(std::move(config)),
      contacts_(contacts),
      dtn_(store, contacts, config_.ack_timeout),
      clock_(config_.dt),
      outbox_(config_.id) {
  if (config_.plan.empty()) throw std::invalid_argument(config_.id + ": empty sensing plan");
  if (!(config_.speed > 0.0)) throw std::invalid_argument(config_.id + ": speed must be > 0");
  if (!(config_.sensing_time >= 0.0)) {
    throw std::invalid_argument(config_.id + ": sensing time must be >= 0");
  }
  start_hover(Purpose::sense, 0.0, config_.plan.front(), config_.sensing_time);
  const std::set<std::string> gns(config_.gns.begin(), config_.gns.end());
  screen_.telemetry_from = gns;
  screen_.acks_from = gns;
  if (std::optional<std::string> state = dtn_.agent_state()) restore(*state);
  // A restarted SN that was done said so before its last step ended.
  announced_done_ = finished();
}

std::string SensingUavAgent::saved_state(std::uint64_t step) const {
  using namespace state_json;
  return nlohmann::json{{"step", step},
                        {"purpose", static_cast<int>(current_.purpose)},
                        {"segment", segment(current_.segment)},
                        {"plan_index", plan_index_},
                        {"return_point", point(return_point_)},
                        {"plan_done", plan_done_},
                        {"next_seq", next_report_seq_},
                        {"generated", generated_},
                        {"telemetry_dirty", telemetry_dirty_},
                        {"peers", peers_.to_json()}}
      .dump();
}

void SensingUavAgent::restore(const std::string& state) {
  using namespace state_json;
  const nlohmann::json j = parse(config_.id, state);
  current_ = Activity{static_cast<Purpose>(j.at("purpose").get<int>()), segment(j.at("segment"))};
  plan_index_ = j.at("plan_index").get<std::size_t>();
  return_point_ = point(j.at("return_point"));
  plan_done_ = j.at("plan_done").get<bool>();
  next_report_seq_ = j.at("next_seq").get<std::uint64_t>();
  generated_ = j.at("generated").get<std::uint64_t>();
  telemetry_dirty_ = j.at("telemetry_dirty").get<bool>();
  peers_.restore(j.at("peers"));
  resumed_after_ = j.at("step").get<std::uint64_t>();
}

void SensingUavAgent::start_hover(Purpose purpose, double t, Vec3 at, double duration) {
  current_ = Activity{purpose, MotionSegment{t, t + duration, at, at}};
  telemetry_dirty_ = true;
}

void SensingUavAgent::start_flight(Purpose purpose, double t, Vec3 from, Vec3 to) {
  const double duration = distance(from, to) / config_.speed;
  current_ = Activity{purpose, MotionSegment{t, t + duration, from, to}};
  telemetry_dirty_ = true;
}

void SensingUavAgent::head_for_plan_point(std::size_t index, double t, Vec3 from) {
  plan_index_ = index;
  if (index < config_.plan.size()) {
    start_flight(Purpose::to_plan_point, t, from, config_.plan[index]);
    return;
  }
  if (config_.mode == ConnectionMode::fixed_intermittent) {
    if (auto wait_at = approach_point(t, from)) {
      start_flight(Purpose::park, t, from, *wait_at);
      return;
    }
  }
  start_hover(Purpose::idle, t, from, kForever);
  plan_done_ = true;
}

void SensingUavAgent::create_report(double t, Vec3 at) {
  Bundle b;
  b.id = BundleId{config_.id, next_report_seq_++};
  b.destination = config_.destination;
  b.created = t;
  b.lifetime = config_.bundle_lifetime;
  b.report = SensingReport{at, t};
  dtn_.originate(b);
  ++generated_;
}

std::optional<Vec3> SensingUavAgent::approach_point(double t, Vec3 from) const {
  std::optional<Vec3> best;
  double best_distance = kForever;
  for (const std::string& gn : config_.gns) {
    const std::optional<Vec3> g = peers_.position_at(gn, t);
    if (!g) continue;
    const double d = distance(from, *g);
    if (d < best_distance) {
      best_distance = d;
      const double stand_off = 0.9 * config_.link.range;
      best = d <= stand_off ? std::nullopt : std::optional<Vec3>(*g + (stand_off / d) * (from - *g));
    }
  }
  return best;
}

void SensingUavAgent::finish_activity() {
  const double e = current_.segment.t_end;
  const Vec3 here = current_.segment.to;
  switch (current_.purpose) {
    case Purpose::sense: {
      create_report(e, here);
      // After the last plan point the SN flies to the GN to park anyway; a
      // round trip back to that point first would only delay the mission end.
      const bool last_point = plan_index_ + 1 >= config_.plan.size();
      const bool batch_ready =
          config_.mode == ConnectionMode::fixed_intermittent && dtn_.held() >= config_.batch && !last_point;
      if (batch_ready) {
        // Out of range means no GN within range now; the model's decision point
        // (docs/model.md#connection-modes) is the end of the sensing hover that completed the batch.
        if (auto wait_at = approach_point(e, here); wait_at && !gn_in_contact(e)) {
          return_point_ = here;
          start_flight(Purpose::to_gn, e, here, *wait_at);
          return;
        }
      }
      head_for_plan_point(plan_index_ + 1, e, here);
      return;
    }
    case Purpose::to_plan_point:
      start_hover(Purpose::sense, e, here, config_.sensing_time);
      return;
    case Purpose::to_gn:
      start_flight(Purpose::back_from_gn, e, here, return_point_);
      return;
    case Purpose::back_from_gn:
      head_for_plan_point(plan_index_ + 1, e, here);
      return;
    case Purpose::park:
      start_hover(Purpose::idle, e, here, kForever);
      plan_done_ = true;
      return;
    case Purpose::idle:
      return;
  }
}

void SensingUavAgent::advance_to(double t) {
  while (current_.segment.t_end <= t) finish_activity();
}

std::optional<std::string> SensingUavAgent::gn_in_contact(double t) const {
  const Vec3 me = position_at(t);
  for (const std::string& gn : config_.gns) {
    const std::optional<Vec3> g = peers_.position_at(gn, t);
    if (g && ContactModel::up(config_.link, t, me, *g)) return gn;
  }
  return std::nullopt;
}

const char* SensingUavAgent::activity_name() const {
  switch (current_.purpose) {
    case Purpose::sense:
      return "sensing";
    case Purpose::to_plan_point:
      return "flying";
    case Purpose::to_gn:
      return "to_gn";
    case Purpose::back_from_gn:
      return "from_gn";
    case Purpose::park:
      return "to_gn";
    case Purpose::idle:
      return finished() ? kSnDoneActivity.c_str() : "idle";
  }
  return "?";
}

std::uint64_t SensingUavAgent::next_event(std::uint64_t step) const {
  const std::uint64_t own_end = std::max(step + 1, clock_.step_reaching(current_.segment.t_end));
  std::uint64_t next = own_end;
  const std::uint64_t timeout = dtn_.next_timeout_step();
  if (timeout > step + 1) next = std::min(next, timeout);
  if (dtn_.has_due(step + 1)) {
    // Our segment and every GN's are known up to their ends; scan step
    // boundaries in that span with the same contact test the step uses.
    std::uint64_t limit = std::min(own_end, step + config_.contact_scan_steps);
    for (const std::string& gn : config_.gns) {
      limit = std::min(limit, std::max(step + 1, clock_.step_reaching(peers_.known_until(gn))));
    }
    std::uint64_t s = step + 1;
    while (s < limit && !gn_in_contact(clock_.time(s))) ++s;
    next = std::min(next, s);
  }
  return next;
}

StepOutput SensingUavAgent::step(const StepInput& input) {
  const double t = input.time;
  dtn_.begin_step(input.step, t);
  advance_to(t);  // catch up over steps the clock skipped
  for (const Envelope& e : input.inbox) {
    if (std::optional<std::string> reason = screen_.check(e)) {
      dtn_.reject(*reason);
    } else if (const auto* tel = std::get_if<Telemetry>(&e.payload)) {
      peers_.update(e.from, *tel);
    } else {
      dtn_.receive(e);
    }
  }
  if (dtn_.has_due(input.step)) {
    if (auto gn = gn_in_contact(t)) dtn_.forward(outbox_, *gn, config_.link, input.step, t);
  }
  // Look ahead to the next step boundary, so peers can place us there.
  advance_to(clock_.time(input.step + 1));
  // The GNs stop telling a done SN where they fly: it must say it is done.
  if (finished() && !announced_done_) telemetry_dirty_ = true;
  if (telemetry_dirty_) {
    announced_done_ = finished();
    for (const std::string& gn : config_.gns) {
      outbox_.send(gn, t, Telemetry{kSnRole, current_.segment, activity_name()});
    }
    telemetry_dirty_ = false;
  }
  dtn_.save_agent_state(saved_state(input.step));
  StepOutput out = end_dtn_step(dtn_, outbox_);
  out.next_event_step = next_event(input.step);
  out.finished = finished();
  wake_for_waiting(outbox_, input.step, out);
  out.counters.generated = generated_;
  return out;
}

}  // namespace covernet::core
