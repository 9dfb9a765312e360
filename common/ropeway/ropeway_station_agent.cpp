#include "ropeway/ropeway_station_agent.hpp"

#include "core/dtn/dtn_step_end.hpp"
#include "ropeway/rope_camera_agent.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

namespace covernet::core {

namespace {
bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}  // namespace

RopewayStationAgent::RopewayStationAgent(RopewayStationConfig config, BundleStore& store,
                                         const ContactModel& contacts)
    : config_(std::move(config)),
      dtn_(store, contacts, config_.ack_timeout),
      outbox_(config_.id),
      coverage_(config_.points, config_.quotas) {
  if (dtn_.agent_state()) {
    throw std::runtime_error(
        config_.id +
        ": a ropeway ground station keeps its coverage in memory and cannot resume from its "
        "store; start the run afresh");
  }
}

bool RopewayStationAgent::valid(const Bundle& b) const {
  if (!b.observation || config_.cameras.count(b.id.origin) == 0) return false;
  const MotionSegment& m = b.observation->motion;
  return std::isfinite(m.t_begin) && std::isfinite(m.t_end) && m.t_end > m.t_begin && m.t_begin >= 0.0 &&
         finite(m.from) && finite(m.to) && b.observation->range > 0.0 && std::isfinite(b.observation->range);
}

void RopewayStationAgent::note_guarding(const std::string& camera, double t) {
  for (std::size_t i = 0; i < lost_.size(); ++i) {
    if (!guarded_t_[i] && lost_[i].camera != camera && t >= lost_[i].t) guarded_t_[i] = t;
  }
}

StepOutput RopewayStationAgent::step(const StepInput& input) {
  const double t = input.time;
  now_ = t;
  dtn_.begin_step(input.step, t);
  bool changed = false;
  for (const Envelope& e : input.inbox) {
    if (const auto* lost = std::get_if<AgentLost>(&e.payload)) {
      if (e.from == kClockSender && config_.cameras.count(lost->agent)) {
        lost_.push_back({lost->agent, t});
        guarded_t_.push_back(std::nullopt);
      } else {
        ++rejected_;
      }
      continue;
    }
    if (const auto* tel = std::get_if<Telemetry>(&e.payload)) {
      if (config_.cameras.count(e.from)) {
        cameras_[e.from] = *tel;
        if (tel->activity == kRopeCameraGuarding) note_guarding(e.from, t);
      }
      continue;
    }
    std::optional<Bundle> b = dtn_.receive(e);
    if (!b) continue;
    dtn_.consume(b->id);  // the station is the destination: custody ends here
    if (!valid(*b)) {
      ++rejected_;
      continue;
    }
    coverage_.add(b->observation->motion, b->observation->range);
    ++observations_;
    changed = true;
  }
  dtn_.send_acks(outbox_, input.step, t, [&](const std::string&) -> std::optional<LinkSpec> {
    if (ContactModel::in_outage(config_.gateway_link, t)) return std::nullopt;
    return config_.gateway_link;
  });
  dtn_.save_agent_state(nlohmann::json{{"step", input.step}}.dump());
  StepOutput out = end_dtn_step(dtn_, outbox_);
  if (changed && t > 0.0) {
    rows_.push_back(CoverageRow{t, coverage_.scores(0.0, std::min(t, config_.horizon)), observations_});
  }
  out.finished = true;
  out.counters.delivered = observations_;
  out.counters.rejected = rejected_;
  return out;
}

std::vector<CoverageRow> RopewayStationAgent::take_new_rows() {
  std::vector<CoverageRow> rows(rows_.begin() + static_cast<std::ptrdiff_t>(rows_taken_), rows_.end());
  rows_taken_ = rows_.size();
  return rows;
}

RopewayState RopewayStationAgent::state() const {
  RopewayState s;
  s.t = now_;
  const double until = std::min(now_, config_.horizon);
  s.coverage = until > 0.0 ? coverage_.ratios(0.0, until) : std::vector<double>(coverage_.size(), 0.0);
  s.quotas = &coverage_.quotas();
  s.cameras = cameras_;
  s.lost = lost_;
  s.rows = &rows_;
  s.observations = observations_;
  return s;
}

}  // namespace covernet::core
