#include "scatter/scatter_planner_agent.hpp"

#include <chrono>
#include <cmath>
#include <utility>

#include "core/step/agent_state_json.hpp"
#include "scatter/replan_latency.hpp"
#include "scatter/scatter_drone_agent.hpp"

namespace covernet::core {

ScatterPlannerAgent::ScatterPlannerAgent(ScatterPlannerConfig config, BundleStore& store)
    : config_(std::move(config)),
      store_(store),
      outbox_(config_.id),
      gp_(config_.candidates, config_.kernel),
      chooser_(config_.method, config_.candidates, config_.kernel, config_.landing,
               smi_expectation_rule(config_.lattice_points, 0, config_.quadrature_order), config_.seed,
               config_.smi_locality) {
  for (std::size_t i = 0; i < config_.drones.size(); ++i) drone_index_[config_.drones[i]] = i;
  // Every landing's realised delta needs the candidates' factor: build it
  // here, so that no drop's re-plan pays for it and a kernel that is not
  // positive definite fails at start-up.
  gp_.others_factor();
  if (std::optional<std::string> state = store_.agent_state()) restore(*state);
}

std::vector<ScatterDrop> ScatterPlannerAgent::take_new_drops() {
  std::vector<ScatterDrop> out(drops_.begin() + static_cast<std::ptrdiff_t>(new_drops_from_), drops_.end());
  new_drops_from_ = drops_.size();
  return out;
}

void ScatterPlannerAgent::receive_drop(const Envelope& e, const DropReport& drop, double t) {
  const auto it = assigned_.find(e.from);
  const bool finite = std::isfinite(drop.landed.x) && std::isfinite(drop.landed.y);
  if (it == assigned_.end() || it->second.sensor != drop.sensor || !finite) {
    ++rejected_;  // not the drop this drone was sent for
    return;
  }
  const ScatterPoint p{drop.landed.x, drop.landed.y};
  ScatterDrop d;
  d.sensor = drop.sensor;
  d.drone = e.from;
  d.target_index = it->second.target;
  d.target = Vec3{config_.candidates[d.target_index].x(), config_.candidates[d.target_index].y(), 0.0};
  d.landed = Vec3{p.x(), p.y(), 0.0};
  d.delta = gp_.realised_delta(p);
  d.cumulative_delta = (drops_.empty() ? 0.0 : drops_.back().cumulative_delta) + d.delta;
  d.t = t;
  gp_.place(p);
  drops_.push_back(std::move(d));
  assigned_.erase(it);
}

void ScatterPlannerAgent::command_waiting_drones(double t) {
  for (const std::string& drone : config_.drones) {
    if (next_sensor_ >= static_cast<std::uint64_t>(config_.sensors)) return;
    if (!waiting_.contains(drone) || assigned_.contains(drone)) continue;
    std::set<std::size_t> pending;
    for (const auto& [other, a] : assigned_) pending.insert(a.target);
    const auto started = std::chrono::steady_clock::now();
    const std::size_t target = chooser_.next(gp_, drone_index_.at(drone), next_sensor_, pending);
    replan_ms_.push_back(elapsed_ms(started));
    const ScatterPoint& p = config_.candidates[target];
    outbox_.send(drone, t, ScatterCommand{next_sensor_, target, Vec3{p.x(), p.y(), 0.0}});
    assigned_[drone] = Assignment{next_sensor_, target};
    waiting_.erase(drone);
    ++next_sensor_;
  }
}

StepOutput ScatterPlannerAgent::step(const StepInput& input) {
  for (const Envelope& e : input.inbox) {
    if (!drone_index_.contains(e.from)) {
      ++rejected_;
      continue;
    }
    if (const auto* drop = std::get_if<DropReport>(&e.payload)) {
      receive_drop(e, *drop, input.time);
    } else if (const auto* tel = std::get_if<Telemetry>(&e.payload)) {
      if (tel->activity == kScatterDroneWaiting) {
        waiting_.insert(e.from);
      } else {
        waiting_.erase(e.from);
      }
    } else {
      ++rejected_;
    }
  }
  command_waiting_drones(input.time);
  // One transaction, which a lockstep host holds until the step is logged.
  BundleStore::Batch batch(store_);
  store_.save_agent_state(saved_state(input.step));
  batch.commit();

  StepOutput out;
  out.outbox = outbox_.take();
  out.next_event_step = kNoEvent;  // it only ever reacts to messages
  out.finished = complete();
  out.counters.delivered = drops_.size();
  out.counters.rejected = rejected_;
  return out;
}

std::string ScatterPlannerAgent::saved_state(std::uint64_t step) const {
  nlohmann::json drops = nlohmann::json::array();
  for (const ScatterDrop& d : drops_) {
    drops.push_back({{"sensor", d.sensor},
                     {"drone", d.drone},
                     {"target_index", d.target_index},
                     {"landed", state_json::point(d.landed)},
                     {"t", state_json::number(d.t)}});
  }
  nlohmann::json assigned = nlohmann::json::object();
  for (const auto& [drone, a] : assigned_) assigned[drone] = {{"sensor", a.sensor}, {"target", a.target}};
  return nlohmann::json{{"step", step},
                        {"next_sensor", next_sensor_},
                        {"waiting", waiting_},
                        {"assigned", assigned},
                        {"drops", drops},
                        {"rejected", rejected_},
                        {"random", chooser_.random_state()}}
      .dump();
}

void ScatterPlannerAgent::restore(const std::string& text) {
  const nlohmann::json j = state_json::parse(config_.id, text);
  try {
    resumed_after_ = j.at("step").get<std::uint64_t>();
    next_sensor_ = j.at("next_sensor").get<std::uint64_t>();
    waiting_ = j.at("waiting").get<std::set<std::string>>();
    chooser_.restore_random_state(j.at("random").get<std::string>());
    // Replaying the drops in order rebuilds the GP and every delta exactly.
    for (const auto& d : j.at("drops")) {
      const std::string drone = d.at("drone").get<std::string>();
      assigned_[drone] =
          Assignment{d.at("sensor").get<std::uint64_t>(), d.at("target_index").get<std::size_t>()};
      Envelope e;
      e.from = drone;
      receive_drop(e,
                   DropReport{d.at("sensor").get<std::uint64_t>(), 0, {}, state_json::point(d.at("landed"))},
                   state_json::number(d.at("t")));
    }
    if (drops_.size() != j.at("drops").size()) throw std::runtime_error("a saved drop does not replay");
    for (const auto& [drone, a] : j.at("assigned").items()) {
      assigned_[drone] = Assignment{a.at("sensor").get<std::uint64_t>(), a.at("target").get<std::size_t>()};
    }
    rejected_ = j.at("rejected").get<std::uint64_t>();
  } catch (const std::exception& e) {
    throw std::runtime_error(config_.id + ": saved agent state in its store is unreadable (" + e.what() +
                             ")");
  }
}

}  // namespace covernet::core
