#include "core/relay/gateway_agent.hpp"

#include "core/dtn/dtn_step_end.hpp"
#include "core/step/agent_state_json.hpp"

#include <algorithm>
#include <utility>

namespace covernet::core {

GatewayAgent::GatewayAgent(GatewayConfig config, BundleStore& store, const ContactModel& contacts)
    : config_(std::move(config)), dtn_(store, contacts, config_.ack_timeout), outbox_(config_.id) {
  screen_.bundles_from = config_.field;
  screen_.acks_from = std::set<std::string>{config_.ground_station};
  if (config_.bundle_check) dtn_.set_bundle_check(config_.bundle_check);
  if (std::optional<std::string> state = dtn_.agent_state()) {
    resumed_after_ = state_json::parse(config_.id, *state).at("step").get<std::uint64_t>();
  }
}

StepOutput GatewayAgent::step(const StepInput& input) {
  const double t = input.time;
  dtn_.begin_step(input.step, t);
  for (const Envelope& e : input.inbox) {
    if (std::optional<std::string> reason = screen_.check(e)) {
      dtn_.reject(*reason);
    } else {
      dtn_.receive(e);
    }
  }
  dtn_.send_acks(outbox_, input.step, t, [&](const std::string&) -> std::optional<LinkSpec> {
    if (ContactModel::in_outage(config_.gn_link, t)) return std::nullopt;
    return config_.gn_link;
  });
  if (dtn_.has_due(input.step) && !ContactModel::in_outage(config_.ground_link, t)) {
    dtn_.forward(outbox_, config_.ground_station, config_.ground_link, input.step, t);
  }
  dtn_.save_agent_state(nlohmann::json{{"step", input.step}}.dump());
  StepOutput out = end_dtn_step(dtn_, outbox_);
  out.next_event_step =
      dtn_.next_forwarding_step(config_.ground_link, config_.dt, input.step, config_.contact_scan_steps);
  out.finished = dtn_.held() == 0;
  wake_for_waiting(outbox_, input.step, out);
  return out;
}

}  // namespace covernet::core
