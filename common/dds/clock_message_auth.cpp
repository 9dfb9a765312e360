#include "dds/clock_message_auth.hpp"

#include <array>
#include <bit>
#include <cstdint>

namespace covernet::dds {

namespace {

// Append-only canonical form: a field added to a message must be added here,
// or it travels unprotected.
class Canonical {
 public:
  explicit Canonical(std::string_view label) { text(label); }
  Canonical& u64(std::uint64_t v) {
    for (int shift = 56; shift >= 0; shift -= 8) out_.push_back(static_cast<char>((v >> shift) & 0xff));
    return *this;
  }
  Canonical& real(double v) { return u64(std::bit_cast<std::uint64_t>(v)); }
  Canonical& flag(bool v) { return u64(v ? 1 : 0); }
  Canonical& text(std::string_view s) {
    u64(s.size());
    out_.append(s);
    return *this;
  }
  Canonical& digest(const std::array<std::uint8_t, 32>& d) {
    out_.append(reinterpret_cast<const char*>(d.data()), d.size());  // fixed length: no prefix
    return *this;
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

void envelopes(Canonical& c, const std::vector<msg::SentEnvelope>& sent) {
  c.u64(sent.size());
  for (const msg::SentEnvelope& s : sent) c.text(s.to()).u64(s.seq()).digest(s.sha256());
}

void envelopes(Canonical& c, const std::vector<msg::VouchedEnvelope>& vouched) {
  c.u64(vouched.size());
  for (const msg::VouchedEnvelope& v : vouched) c.text(v.from()).u64(v.seq()).digest(v.sha256());
}

void counters(Canonical& c, const msg::AgentCounters& k) {
  c.u64(k.generated()).u64(k.held()).u64(k.peak_held()).u64(k.transmissions()).u64(k.retransmissions());
  c.u64(k.lost_transmissions()).u64(k.duplicates_dropped()).u64(k.expired()).u64(k.delivered());
  c.u64(k.rejected()).u64(k.transport_delayed());
  c.u64(k.rejections().size());
  for (const msg::RejectionCount& r : k.rejections()) c.text(r.reason()).u64(r.count());
}

std::vector<std::uint8_t> mac_bytes(const MacKey& key, const std::string& canonical) {
  const MacKey::Mac m = key.mac(canonical);
  return {m.begin(), m.end()};
}

}  // namespace

std::string canonical_bytes(const msg::ClockTick& tick, std::string_view recipient) {
  Canonical c("covernet/clock_tick/v2");
  c.text(recipient).u64(tick.step()).real(tick.sim_time()).u64(tick.previous_step()).flag(tick.stop());
  c.u64(tick.revision()).u64(tick.active().size());
  for (const std::string& a : tick.active()) c.text(a);
  envelopes(c, tick.vouched());
  return c.take();
}

std::string canonical_bytes(const msg::StepDone& report) {
  Canonical c("covernet/step_done/v2");
  c.text(report.source()).u64(report.step()).u64(report.next_event_step()).flag(report.finished());
  envelopes(c, report.sent());
  counters(c, report.counters());
  c.real(report.mscr());
  return c.take();
}

void sign(msg::ClockTick& tick, std::string_view recipient, const MacKey& recipient_key) {
  tick.mac(mac_bytes(recipient_key, canonical_bytes(tick, recipient)));
}

bool verify(const msg::ClockTick& tick, std::string_view recipient, const MacKey& recipient_key) {
  return recipient_key.verify(canonical_bytes(tick, recipient), tick.mac());
}

void sign(msg::StepDone& report, const MacKey& source_key) {
  report.mac(mac_bytes(source_key, canonical_bytes(report)));
}

bool verify(const msg::StepDone& report, const MacKey& source_key) {
  return source_key.verify(canonical_bytes(report), report.mac());
}

}  // namespace covernet::dds
