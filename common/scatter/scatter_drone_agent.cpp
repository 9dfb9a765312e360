#include "scatter/scatter_drone_agent.hpp"

#include <cmath>
#include <limits>
#include <utility>

#include "core/step/agent_state_json.hpp"
#include "scatter/planner/scatter_random.hpp"

namespace covernet::core {

namespace {
// The first step whose time is at or after t: the drone acts once it is there.
std::uint64_t step_at_or_after(double t, double dt) {
  const double k = std::ceil(t / dt - 1e-9);
  return k <= 0.0 ? 0 : static_cast<std::uint64_t>(k);
}

const char* phase_name(ScatterDroneAgent::Phase p) {
  switch (p) {
    case ScatterDroneAgent::Phase::waiting:
      return "waiting";
    case ScatterDroneAgent::Phase::outbound:
      return "outbound";
    case ScatterDroneAgent::Phase::returning:
      return "returning";
  }
  return "?";
}
}  // namespace

ScatterDroneAgent::ScatterDroneAgent(ScatterDroneConfig config, BundleStore& store)
    : config_(std::move(config)),
      store_(store),
      outbox_(config_.id),
      home_{config_.landing.start.x(), config_.landing.start.y(), 0.0} {
  motion_ = MotionSegment{0.0, std::numeric_limits<double>::infinity(), home_, home_};
  if (std::optional<std::string> state = store_.agent_state()) restore(*state);
}

void ScatterDroneAgent::start_flight(Phase phase, double t, Vec3 from, Vec3 to, std::uint64_t step) {
  phase_ = phase;
  const double end = t + distance(from, to) / config_.speed;
  motion_ = MotionSegment{t, end, from, to};
  // A flight shorter than a step still ends at a later step than it began.
  flight_end_step_ = std::max(step + 1, step_at_or_after(end, config_.dt));
}

void ScatterDroneAgent::send_telemetry(double t) {
  const std::string& activity = phase_ == Phase::waiting    ? kScatterDroneWaiting
                                : phase_ == Phase::outbound ? kScatterDroneOutbound
                                                            : kScatterDroneReturning;
  outbox_.send(config_.ground_station, t, Telemetry{kScatterDroneRole, motion_, activity});
}

StepOutput ScatterDroneAgent::step(const StepInput& input) {
  const double t = input.time;
  bool moved = !announced_;  // the first step says where the drone waits
  announced_ = true;

  // Arrivals due by now, in flight order: drop at the target, then home.
  if (phase_ == Phase::outbound && input.step >= flight_end_step_) {
    const Vec3 target = command_->target;
    const Eigen::Vector2d z = scatter_landing_draw(config_.seed, command_->sensor);
    const ScatterPoint p = config_.landing.landing(ScatterPoint{target.x, target.y}, z);
    outbox_.send(config_.ground_station, t,
                 DropReport{command_->sensor, command_->target_index, target, Vec3{p.x(), p.y(), 0.0}});
    ++drops_;
    command_.reset();
    start_flight(Phase::returning, t, target, home_, input.step);
    moved = true;
  }
  if (phase_ == Phase::returning && input.step >= flight_end_step_) {
    phase_ = Phase::waiting;
    motion_ = MotionSegment{t, std::numeric_limits<double>::infinity(), home_, home_};
    flight_end_step_ = kNoEvent;
    moved = true;
  }

  for (const Envelope& e : input.inbox) {
    const auto* command = std::get_if<ScatterCommand>(&e.payload);
    if (command == nullptr) continue;  // a drone reads nothing else
    if (e.from != config_.ground_station || phase_ != Phase::waiting) {
      ++rejected_;  // only the ground station commands, and only a waiting drone
      continue;
    }
    command_ = *command;
    start_flight(Phase::outbound, t, home_, command->target, input.step);
    moved = true;
  }
  if (moved) send_telemetry(t);
  // One transaction, which a lockstep host holds until the step is logged.
  BundleStore::Batch batch(store_);
  store_.save_agent_state(saved_state(input.step));
  batch.commit();

  StepOutput out;
  out.outbox = outbox_.take();
  out.next_event_step = phase_ == Phase::waiting ? kNoEvent : flight_end_step_;
  out.finished = phase_ == Phase::waiting;
  out.counters.generated = drops_;
  out.counters.rejected = rejected_;
  return out;
}

std::string ScatterDroneAgent::saved_state(std::uint64_t step) const {
  nlohmann::json j{{"step", step},
                   {"phase", phase_name(phase_)},
                   {"motion", state_json::segment(motion_)},
                   {"flight_end_step", flight_end_step_},
                   {"drops", drops_},
                   {"rejected", rejected_}};
  if (command_) {
    j["command"] = {{"sensor", command_->sensor},
                    {"target_index", command_->target_index},
                    {"target", state_json::point(command_->target)}};
  }
  return j.dump();
}

void ScatterDroneAgent::restore(const std::string& text) {
  const nlohmann::json j = state_json::parse(config_.id, text);
  try {
    resumed_after_ = j.at("step").get<std::uint64_t>();
    const std::string phase = j.at("phase").get<std::string>();
    phase_ = phase == "outbound" ? Phase::outbound : phase == "returning" ? Phase::returning : Phase::waiting;
    motion_ = state_json::segment(j.at("motion"));
    flight_end_step_ = j.at("flight_end_step").get<std::uint64_t>();
    drops_ = j.at("drops").get<std::uint64_t>();
    rejected_ = j.at("rejected").get<std::uint64_t>();
    if (j.contains("command")) {
      const auto& c = j.at("command");
      command_ = ScatterCommand{c.at("sensor").get<std::uint64_t>(),
                                c.at("target_index").get<std::uint64_t>(), state_json::point(c.at("target"))};
    }
    if (phase_ == Phase::outbound && !command_) throw std::runtime_error("outbound without a command");
    announced_ = true;
  } catch (const std::exception& e) {
    throw std::runtime_error(config_.id + ": saved agent state in its store is unreadable (" + e.what() +
                             ")");
  }
}

}  // namespace covernet::core
