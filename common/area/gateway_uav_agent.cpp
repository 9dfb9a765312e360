#include "area/gateway_uav_agent.hpp"

#include "area/sensing_uav_agent.hpp"
#include "core/dtn/dtn_step_end.hpp"
#include "core/step/agent_roles.hpp"
#include "core/step/agent_state_json.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <utility>

namespace covernet::core {

GatewayUavAgent::GatewayUavAgent(GatewayUavConfig config, BundleStore& store, const ContactModel& contacts)
    : config_(std::move(config)),
      dtn_(store, contacts, config_.ack_timeout),
      clock_(config_.dt),
      outbox_(config_.id) {
  if (config_.route.empty()) throw std::invalid_argument(config_.id + ": empty route");
  if (config_.route.size() > 1 && !(config_.speed > 0.0)) {
    throw std::invalid_argument(config_.id + ": a patrolling GN needs speed > 0");
  }
  start_leg(0.0);
  // SNs hand us their own bundles and tell us where they fly; the gateway
  // takes custody of what we forward.
  const std::set<std::string> sns(config_.sns.begin(), config_.sns.end());
  screen_.telemetry_from = sns;
  screen_.bundles_from = sns;
  screen_.acks_from = std::set<std::string>{config_.gateway};
  dtn_.set_bundle_check([this](const Envelope& e, const Bundle& b, double now) -> std::optional<std::string> {
    if (b.id.origin != e.from) return rejection::kUnknownSender;
    if (config_.plausibility) return config_.plausibility->check(b, now);
    return std::nullopt;
  });
  if (std::optional<std::string> state = dtn_.agent_state()) {
    const nlohmann::json j = state_json::parse(config_.id, *state);
    leg_index_ = j.at("leg_index").get<std::size_t>();
    leg_ = state_json::segment(j.at("leg"));
    telemetry_dirty_ = j.at("telemetry_dirty").get<bool>();
    peers_.restore(j.at("peers"));
    done_sns_ = j.at("done_sns").get<std::set<std::string>>();
    resumed_after_ = j.at("step").get<std::uint64_t>();
  }
}

void GatewayUavAgent::start_leg(double t) {
  const std::size_t n = config_.route.size();
  const Vec3 from = config_.route[leg_index_ % n];
  if (n == 1) {
    leg_ = MotionSegment{t, std::numeric_limits<double>::infinity(), from, from};
  } else {
    const Vec3 to = config_.route[(leg_index_ + 1) % n];
    leg_ = MotionSegment{t, t + distance(from, to) / config_.speed, from, to};
  }
  telemetry_dirty_ = true;
}

void GatewayUavAgent::advance_to(double t) {
  while (leg_.t_end <= t) {
    ++leg_index_;
    start_leg(leg_.t_end);
  }
}

std::optional<LinkSpec> GatewayUavAgent::sn_link_if_up(const std::string& sn, double t) const {
  const std::optional<Vec3> p = peers_.position_at(sn, t);
  if (!p || !ContactModel::up(config_.sn_link, t, position_at(t), *p)) return std::nullopt;
  return config_.sn_link;
}

StepOutput GatewayUavAgent::step(const StepInput& input) {
  const double t = input.time;
  dtn_.begin_step(input.step, t);
  advance_to(t);
  for (const Envelope& e : input.inbox) {
    if (std::optional<std::string> reason = screen_.check(e)) {
      dtn_.reject(*reason);
    } else if (const auto* tel = std::get_if<Telemetry>(&e.payload)) {
      peers_.update(e.from, *tel);
      if (tel->activity == kSnDoneActivity) done_sns_.insert(e.from);
    } else {
      dtn_.receive(e);
    }
  }
  dtn_.send_acks(outbox_, input.step, t, [&](const std::string& peer) -> std::optional<LinkSpec> {
    if (peer == config_.gateway) {
      if (ContactModel::in_outage(config_.gateway_link, t)) return std::nullopt;
      return config_.gateway_link;
    }
    return sn_link_if_up(peer, t);
  });
  if (dtn_.has_due(input.step) && !ContactModel::in_outage(config_.gateway_link, t)) {
    dtn_.forward(outbox_, config_.gateway, config_.gateway_link, input.step, t);
  }
  advance_to(clock_.time(input.step + 1));
  if (telemetry_dirty_) {
    for (const std::string& sn : config_.sns) {
      if (done_sns_.count(sn) != 0) continue;
      outbox_.send(sn, t, Telemetry{kGnRole, leg_, config_.route.size() > 1 ? "patrol" : "hover"});
    }
    telemetry_dirty_ = false;
  }
  dtn_.save_agent_state(nlohmann::json{
      {"step", input.step},
      {"leg_index", leg_index_},
      {"leg", state_json::segment(leg_)},
      {"telemetry_dirty", telemetry_dirty_},
      {"peers", peers_.to_json()},
      {"done_sns",
       done_sns_}}.dump());
  StepOutput out = end_dtn_step(dtn_, outbox_);
  const std::uint64_t next_leg = std::max(input.step + 1, clock_.step_reaching(leg_.t_end));
  out.next_event_step = std::min(next_leg, dtn_.next_forwarding_step(config_.gateway_link, config_.dt,
                                                                     input.step, config_.contact_scan_steps));
  out.finished = dtn_.held() == 0;
  wake_for_waiting(outbox_, input.step, out);
  return out;
}

}  // namespace covernet::core
