#include "dds/envelope_conversion.hpp"

#include <cmath>

#include "covernet.h"

namespace covernet::dds {

namespace {
msg::Vec3 to_idl(core::Vec3 v) {
  msg::Vec3 out;
  out.x(v.x);
  out.y(v.y);
  out.z(v.z);
  return out;
}

core::Vec3 from_idl(const msg::Vec3& v) { return {v.x(), v.y(), v.z()}; }

bool finite(core::Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

msg::Bundle to_idl(const core::Bundle& b) {
  msg::Bundle out;
  out.origin(b.id.origin);
  out.seq(b.id.seq);
  out.destination(b.destination);
  out.created(b.created);
  out.lifetime(b.lifetime);
  if (b.observation) {
    msg::CameraObservation o;
    o.header().source(b.id.origin);
    o.header().seq(b.id.seq);
    o.header().sim_time(b.report.sensed_at);
    o.t_start(b.observation->motion.t_begin);
    o.t_end(b.observation->motion.t_end);
    o.from(to_idl(b.observation->motion.from));
    o.to(to_idl(b.observation->motion.to));
    o.range(b.observation->range);
    msg::Payload payload;
    payload.observation(o);
    out.payload(payload);
    return out;
  }
  msg::SensingReport report;
  report.header().source(b.id.origin);
  report.header().seq(b.id.seq);
  report.header().sim_time(b.report.sensed_at);
  report.position(to_idl(b.report.position));
  msg::Payload payload;
  payload.report(report);
  out.payload(payload);
  return out;
}

std::optional<core::Bundle> from_idl(const msg::Bundle& b, std::string& error) {
  core::Bundle out;
  out.id = core::BundleId{b.origin(), b.seq()};
  out.destination = b.destination();
  out.created = b.created();
  out.lifetime = b.lifetime();
  if (b.payload()._d() == msg::CAMERA_OBSERVATION) {
    const msg::CameraObservation& o = b.payload().observation();
    const core::MotionSegment m{o.t_start(), o.t_end(), from_idl(o.from()), from_idl(o.to())};
    if (!std::isfinite(m.t_begin) || !std::isfinite(m.t_end) || !finite(m.from) || !finite(m.to) ||
        !std::isfinite(o.range())) {
      error = "camera observation " + core::to_string(out.id) + " has a non-finite value";
      return std::nullopt;
    }
    // The report mirrors what the camera put there (where the leg ended, when).
    out.report = core::SensingReport{m.to, o.header().sim_time()};
    out.observation = core::CameraObservation{m, o.range()};
  } else if (b.payload()._d() == msg::SENSING_REPORT) {
    const msg::SensingReport& r = b.payload().report();
    out.report = core::SensingReport{from_idl(r.position()), r.header().sim_time()};
  } else {
    error = "bundle payload is neither a sensing report nor a camera observation";
    return std::nullopt;
  }
  if (!std::isfinite(out.created) || std::isnan(out.lifetime)) {
    error = "bundle " + core::to_string(out.id) + " has a non-finite creation time or lifetime";
    return std::nullopt;
  }
  return out;
}
}  // namespace

msg::Envelope to_idl(const core::Envelope& e, std::uint64_t step) {
  msg::Envelope out;
  out.from(e.from);
  out.to(e.to);
  out.seq(e.seq);
  out.step(step);
  out.sent_at(e.sent_at);
  msg::EnvelopeBody body;
  if (const auto* tel = std::get_if<core::Telemetry>(&e.payload)) {
    msg::Telemetry t;
    t.header().source(e.from);
    t.header().seq(e.seq);
    t.header().sim_time(e.sent_at);
    t.role(tel->role);
    t.t_begin(tel->motion.t_begin);
    t.t_end(tel->motion.t_end);
    t.from(to_idl(tel->motion.from));
    t.to(to_idl(tel->motion.to));
    t.activity(tel->activity);
    body.telemetry(t);
  } else if (const auto* transfer = std::get_if<core::BundleTransfer>(&e.payload)) {
    body.bundle(to_idl(transfer->bundle));
  } else if (const auto* ack = std::get_if<core::CustodyAck>(&e.payload)) {
    msg::CustodyAck a;
    for (const core::BundleId& id : ack->ids) {
      msg::BundleId bid;
      bid.origin(id.origin);
      bid.seq(id.seq);
      a.bundles().push_back(bid);
    }
    body.ack(a);
  } else if (const auto* command = std::get_if<core::ScatterCommand>(&e.payload)) {
    msg::ScatterCommand c;
    c.header().source(e.from);
    c.header().seq(e.seq);
    c.header().sim_time(e.sent_at);
    c.drone(e.to);
    c.sensor(command->sensor);
    c.target_index(static_cast<std::uint32_t>(command->target_index));
    c.target(to_idl(command->target));
    body.scatter_command(c);
  } else if (const auto* drop = std::get_if<core::DropReport>(&e.payload)) {
    msg::DropReport d;
    d.header().source(e.from);
    d.header().seq(e.seq);
    d.header().sim_time(e.sent_at);
    d.drone(e.from);
    d.sensor(drop->sensor);
    d.target_index(static_cast<std::uint32_t>(drop->target_index));
    d.target(to_idl(drop->target));
    d.landed(to_idl(drop->landed));
    body.drop_report(d);
  } else if (const auto* lost = std::get_if<core::AgentLost>(&e.payload)) {
    msg::AgentLost l;
    l.header().source(e.from);
    l.header().seq(e.seq);
    l.header().sim_time(e.sent_at);
    l.agent(lost->agent);
    body.agent_lost(l);
  }
  out.body(body);
  return out;
}

std::optional<core::Envelope> from_idl(const msg::Envelope& e, std::string& error) {
  core::Envelope out;
  out.from = e.from();
  out.to = e.to();
  out.seq = e.seq();
  out.sent_at = e.sent_at();
  switch (e.body()._d()) {
    case msg::TELEMETRY_MSG: {
      const msg::Telemetry& t = e.body().telemetry();
      core::Telemetry tel;
      tel.role = t.role();
      tel.motion = core::MotionSegment{t.t_begin(), t.t_end(), from_idl(t.from()), from_idl(t.to())};
      tel.activity = t.activity();
      if (!std::isfinite(tel.motion.t_begin) || std::isnan(tel.motion.t_end)) {
        error = "telemetry with a non-finite segment start";
        return std::nullopt;
      }
      out.payload = tel;
      break;
    }
    case msg::BUNDLE_MSG: {
      std::optional<core::Bundle> b = from_idl(e.body().bundle(), error);
      if (!b) return std::nullopt;
      out.payload = core::BundleTransfer{std::move(*b)};
      break;
    }
    case msg::CUSTODY_ACK_MSG: {
      core::CustodyAck ack;
      for (const msg::BundleId& id : e.body().ack().bundles()) ack.ids.push_back({id.origin(), id.seq()});
      out.payload = std::move(ack);
      break;
    }
    case msg::SCATTER_COMMAND_MSG: {
      const msg::ScatterCommand& c = e.body().scatter_command();
      core::ScatterCommand command{c.sensor(), c.target_index(), from_idl(c.target())};
      if (!finite(command.target)) {
        error = "scatter command with a non-finite target";
        return std::nullopt;
      }
      out.payload = command;
      break;
    }
    case msg::DROP_REPORT_MSG: {
      const msg::DropReport& d = e.body().drop_report();
      core::DropReport drop{d.sensor(), d.target_index(), from_idl(d.target()), from_idl(d.landed())};
      if (!finite(drop.target) || !finite(drop.landed)) {
        error = "drop report with a non-finite position";
        return std::nullopt;
      }
      out.payload = drop;
      break;
    }
    case msg::AGENT_LOST_MSG: {
      const std::string& agent = e.body().agent_lost().agent();
      if (agent.empty()) {
        error = "agent-lost notice naming no agent";
        return std::nullopt;
      }
      out.payload = core::AgentLost{agent};
      break;
    }
    default:
      error = "envelope with an unknown body kind";
      return std::nullopt;
  }
  return out;
}

msg::AgentCounters to_idl(const core::AgentCounters& c) {
  msg::AgentCounters out;
  out.generated(c.generated);
  out.held(c.held);
  out.peak_held(c.peak_held);
  out.transmissions(c.transmissions);
  out.retransmissions(c.retransmissions);
  out.lost_transmissions(c.lost_transmissions);
  out.transport_delayed(c.transport_delayed);
  out.duplicates_dropped(c.duplicates_dropped);
  out.expired(c.expired);
  out.delivered(c.delivered);
  out.rejected(c.rejected);
  for (const auto& [reason, count] : c.rejections) {
    msg::RejectionCount r;
    r.reason(reason);
    r.count(count);
    out.rejections().push_back(std::move(r));
  }
  return out;
}

core::AgentCounters from_idl(const msg::AgentCounters& c) {
  core::AgentCounters out;
  out.generated = c.generated();
  out.held = c.held();
  out.peak_held = c.peak_held();
  out.transmissions = c.transmissions();
  out.retransmissions = c.retransmissions();
  out.lost_transmissions = c.lost_transmissions();
  out.transport_delayed = c.transport_delayed();
  out.duplicates_dropped = c.duplicates_dropped();
  out.expired = c.expired();
  out.delivered = c.delivered();
  out.rejected = c.rejected();
  for (const msg::RejectionCount& r : c.rejections()) out.rejections[r.reason()] += r.count();
  return out;
}

}  // namespace covernet::dds
