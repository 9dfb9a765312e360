#include "core/dtn/retransmission_timer.hpp"

#include <algorithm>

#include "core/step/agent.hpp"  // kNoEvent

namespace covernet::core {

RetransmissionTimer::RetransmissionTimer(AckTimeout timeout) : timeout_(timeout) {
  timeout_.fixed_steps = std::max<std::uint64_t>(1, timeout_.fixed_steps);
}

RttEstimator& RetransmissionTimer::link(const std::string& peer) {
  return links_.try_emplace(peer, timeout_.measured->initial_steps).first->second;
}

std::uint64_t RetransmissionTimer::timeout_steps(const std::string& peer) const {
  if (!timeout_.measured) return timeout_.fixed_steps;
  const auto it = links_.find(peer);
  if (it == links_.end())
    return RttEstimator(timeout_.measured->initial_steps).timeout_steps(timeout_.fixed_steps);
  return it->second.timeout_steps(timeout_.fixed_steps);
}

std::uint64_t RetransmissionTimer::deadline(const Flight& f) const {
  if (!timeout_.measured) return f.sent + timeout_.fixed_steps;
  const std::uint64_t doublings = std::min<std::uint64_t>(f.attempts - 1, timeout_.measured->max_backoff);
  return f.sent + (timeout_steps(f.peer) << doublings);
}

bool RetransmissionTimer::answered_since(const Flight& f) const {
  const auto it = silence_.find(f.peer);
  return it != silence_.end() && it->second.answered && *it->second.answered > f.sent;
}

std::uint64_t RetransmissionTimer::due_step(const Flight& f) const {
  const std::uint64_t timeout = deadline(f);
  if (!timeout_.measured || answered_since(f)) return timeout;
  const auto it = silence_.find(f.peer);
  return it == silence_.end() ? timeout : std::max(timeout, it->second.gate);
}

bool RetransmissionTimer::transmit(const BundleId& id, const std::string& peer, std::uint64_t step) {
  auto [it, first] = flights_.try_emplace(id);
  if (timeout_.measured && !first && !answered_since(it->second)) {
    // A probe of a silent link: the next one waits a backed-off RTO.
    Silence& s = silence_[peer];
    s.gate =
        step + (timeout_steps(peer) << std::min<std::uint64_t>(s.probes, timeout_.measured->max_backoff));
    ++s.probes;
  }
  it->second.sent = step;
  it->second.peer = peer;
  ++it->second.attempts;
  return !first;
}

void RetransmissionTimer::acknowledge(const BundleId& id, std::uint64_t step) {
  const auto it = flights_.find(id);
  if (it == flights_.end()) return;
  const Flight& f = it->second;
  if (timeout_.measured && f.attempts == 1 && step >= f.sent) {
    link(f.peer).sample(static_cast<double>(step - f.sent));
  }
  if (timeout_.measured) silence_[f.peer] = Silence{step, 0, 0};
  flights_.erase(it);
}

bool RetransmissionTimer::in_flight_to(const BundleId& id, const std::string& peer) const {
  const auto it = flights_.find(id);
  return it != flights_.end() && (it->second.peer.empty() || it->second.peer == peer);
}

void RetransmissionTimer::forget(const BundleId& id) { flights_.erase(id); }

bool RetransmissionTimer::due(const BundleId& id, std::uint64_t step) const {
  const auto it = flights_.find(id);
  return it != flights_.end() && step >= due_step(it->second);
}

bool RetransmissionTimer::any_due(std::uint64_t step) const {
  return std::any_of(flights_.begin(), flights_.end(),
                     [&](const auto& f) { return step >= due_step(f.second); });
}

std::uint64_t RetransmissionTimer::next_due_step() const {
  std::uint64_t next = kNoEvent;
  for (const auto& [id, f] : flights_) next = std::min(next, due_step(f));
  return next;
}

nlohmann::json RetransmissionTimer::save_flights() const {
  nlohmann::json flights = nlohmann::json::array();
  for (const auto& [id, f] : flights_) {
    if (timeout_.measured) {
      flights.push_back({id.origin, id.seq, f.sent, f.attempts, f.peer});
    } else {
      flights.push_back({id.origin, id.seq, f.sent});
    }
  }
  return flights;
}

nlohmann::json RetransmissionTimer::save_links() const {
  nlohmann::json links = nlohmann::json::object();
  for (const auto& [peer, e] : links_) links[peer] = {e.smoothed(), e.variation(), e.samples()};
  return links;
}

// [answered or null, gate, probes] per peer.
nlohmann::json RetransmissionTimer::save_silence() const {
  nlohmann::json links = nlohmann::json::object();
  for (const auto& [peer, s] : silence_) {
    links[peer] = {s.answered ? nlohmann::json(*s.answered) : nlohmann::json(nullptr), s.gate, s.probes};
  }
  return links;
}

// A fixed timer's saved flights carry no attempts or peer: one attempt, to
// nobody measured; a measured hop restarted from them starts with no estimate.
void RetransmissionTimer::restore(const nlohmann::json& flights, const nlohmann::json* links,
                                  const nlohmann::json* silence) {
  flights_.clear();
  for (const nlohmann::json& f : flights) {
    Flight flight;
    flight.sent = f.at(2).get<std::uint64_t>();
    flight.attempts = f.size() > 3 ? f.at(3).get<std::uint64_t>() : 1;
    if (f.size() > 4) flight.peer = f.at(4).get<std::string>();
    flights_[BundleId{f.at(0).get<std::string>(), f.at(1).get<std::uint64_t>()}] = flight;
  }
  links_.clear();
  silence_.clear();
  if (!timeout_.measured) return;
  if (links) {
    for (const auto& [peer, e] : links->items()) {
      link(peer).restore(e.at(0).get<double>(), e.at(1).get<double>(), e.at(2).get<std::uint64_t>());
    }
  }
  if (!silence) return;
  for (const auto& [peer, e] : silence->items()) {
    Silence& s = silence_[peer];
    if (!e.at(0).is_null()) s.answered = e.at(0).get<std::uint64_t>();
    s.gate = e.at(1).get<std::uint64_t>();
    s.probes = e.at(2).get<std::uint64_t>();
  }
}

}  // namespace covernet::core
