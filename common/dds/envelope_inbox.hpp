#pragma once
// The envelopes addressed to one agent host, held by the step they were sent
// in until the host consumes that step; each is taken once by (sender, seq),
// and a replay of what this agent (or its predecessor) consumed is dropped.

#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "covernet.h"

namespace covernet::dds {

class EnvelopeInbox {
 public:
  enum class Verdict { held, not_for_us, stale };

  // resumed_after: the last step our predecessor committed (kReadyStep if none);
  // it consumed everything sent before that step.
  EnvelopeInbox(std::string me, std::uint64_t resumed_after);

  // The one place a sample from the bus is accepted or turned away.
  Verdict accept(msg::Envelope&& e);
  std::size_t held(std::uint64_t step) const;
  // Consumes, in (sender, seq) order, what was sent in `step`.
  std::vector<msg::Envelope> take_step(std::uint64_t step);
  // Consumes everything sent before `step`, oldest step first (real time).
  std::vector<msg::Envelope> take_before(std::uint64_t step);
  // Drops what was sent in `step` or earlier and is still held: replays from
  // before a restart, since a step consumes its predecessor's envelopes.
  void drop_up_to(std::uint64_t step);
  std::uint64_t stale() const { return stale_; }

 private:
  using Key = std::pair<std::string, std::uint64_t>;
  // Per sender, the newest step we consumed envelopes of and their seqs.
  struct Consumed {
    std::uint64_t step = 0;
    std::set<std::uint64_t> seqs;
  };
  bool seen(const msg::Envelope& e) const;
  void consume(std::map<Key, msg::Envelope>& envelopes, std::vector<msg::Envelope>& into);

  std::string me_;
  std::uint64_t resumed_after_;
  // Those of later steps arrive early when a peer runs ahead.
  std::map<std::uint64_t, std::map<Key, msg::Envelope>> pending_;
  std::map<std::string, Consumed> consumed_;
  std::uint64_t stale_ = 0;
};

}  // namespace covernet::dds
