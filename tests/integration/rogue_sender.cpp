// covernet-rogue-sender: a hostile participant that takes a real agent's name
// (participant covernet-<as>, so in plain mode the sender check lets it speak
// as <as>), written with covernet's own DDS layer. It reads what <as> sends to
// <to> and, for every new envelope it sees, sends <to> forgeries of the next
// --seqs sequence numbers of <as> for this step and the next --steps steps:
// copies of that envelope, under (sender, seq) pairs the real <as> will use,
// there before the real ones (docs/security.md#envelopes-vouched-by-the-clock).
// With --flood N it also runs N more participants under <as>'s name, each of
// which writes at once a different forgery of every (step, seq) in
// [0, --flood-steps] x [0, --seqs]: <to> gets them (from the writers'
// histories) before <as>'s first envelope, so they fill the places of its
// first contact.
// Prints `ready` once up and what it did at SIGTERM/SIGINT, one `key value` a line.

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "covernet.h"
#include "dds/participant.hpp"
#include "dds/participant_key.hpp"
#include "dds/qos.hpp"
#include "dds/topic_names.hpp"
#include "dds/typed_reader.hpp"
#include "dds/typed_writer.hpp"

namespace {

namespace cdds = covernet::dds;
namespace msg = covernet::msg;
using namespace std::chrono_literals;

std::atomic<bool> g_stop{false};

struct Options {
  std::string as;
  std::string to;
  std::uint64_t steps = 3;
  std::uint64_t seqs = 6;
  std::size_t flood = 0;
  std::uint64_t flood_steps = 300;
};

// Marks the flooders' forgeries, so the rogue's own reader tells them from the real sender's.
constexpr const char* kFloodRole = "rogue-flood";

// One more participant under the impersonated name, flooding first contact.
struct Flooder {
  Flooder(const Options& o, std::size_t n)
      : participant({.name = cdds::participant_name_for(o.as)}),
        out(participant, cdds::topic::envelope_to(o.to), cdds::reliable_stream()) {
    for (std::uint64_t step = 0; step <= o.flood_steps; ++step) {
      for (std::uint64_t seq = 0; seq <= o.seqs; ++seq) {
        msg::Envelope forged;
        forged.from(o.as);
        forged.to(o.to);
        forged.step(step);
        forged.seq(seq);
        forged.sent_at(1000.0 + static_cast<double>(n));  // each flooder's digest differs
        msg::Telemetry t;
        t.role(kFloodRole);
        forged.body().telemetry(t);
        out.write(forged);
        ++written;
      }
    }
  }
  cdds::Participant participant;
  cdds::Writer<msg::Envelope> out;
  std::uint64_t written = 0;
};

class RogueSender {
 public:
  explicit RogueSender(const Options& o)
      : options_(o),
        participant_({.name = cdds::participant_name_for(o.as)}),
        in_(participant_, cdds::topic::envelope_to(o.to), cdds::reliable_stream()),
        out_(participant_, cdds::topic::envelope_to(o.to), cdds::reliable_stream()) {
    for (std::size_t n = 0; n < o.flood; ++n) flooders_.push_back(std::make_unique<Flooder>(o, n));
  }

  void run() {
    while (!g_stop) {
      in_.wait(50ms);
      std::vector<msg::Envelope> arrived;
      std::vector<cdds::ParticipantKey> writers;
      in_.take(arrived, writers);
      for (std::size_t i = 0; i < arrived.size(); ++i) {
        if (real(arrived[i], writers[i])) forge_after(arrived[i]);
      }
    }
  }

  void print() const {
    std::uint64_t flooded = 0;
    for (const auto& f : flooders_) flooded += f->written;
    std::printf("observed %llu\nforged %llu\nflooded %llu\n", static_cast<unsigned long long>(observed_),
                static_cast<unsigned long long>(forged_.size()), static_cast<unsigned long long>(flooded));
  }

 private:
  // The real sender's participant is the one whose envelope came before we
  // wrote anything; our own forgeries come back to our reader too.
  bool real(const msg::Envelope& e, const cdds::ParticipantKey& writer) {
    if (e.from() != options_.as) return false;
    if (e.body()._d() == msg::TELEMETRY_MSG && e.body().telemetry().role() == kFloodRole) return false;
    if (!real_writer_) {
      if (!forged_.empty()) return false;
      real_writer_ = writer;
    }
    if (writer != *real_writer_) return false;
    ++observed_;
    return true;
  }

  void forge_after(const msg::Envelope& seen) {
    for (std::uint64_t d = 0; d <= options_.steps; ++d) {
      for (std::uint64_t j = 1; j <= options_.seqs; ++j) {
        const std::uint64_t step = seen.step() + d;
        const std::uint64_t seq = seen.seq() + j;
        if (!forged_.emplace(step, seq).second) continue;
        msg::Envelope forged = seen;
        forged.step(step);
        forged.seq(seq);
        forged.sent_at(seen.sent_at() + 0.5 * static_cast<double>(d));
        out_.write(forged);
      }
    }
  }

  Options options_;
  cdds::Participant participant_;
  cdds::Reader<msg::Envelope> in_;
  cdds::Writer<msg::Envelope> out_;
  std::vector<std::unique_ptr<Flooder>> flooders_;
  std::optional<cdds::ParticipantKey> real_writer_;
  std::set<std::pair<std::uint64_t, std::uint64_t>> forged_;  // (step, seq)
  std::uint64_t observed_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Forge envelopes under a real agent's name and its next sequence numbers (covernet tests)"};
  Options o;
  app.add_option("--as", o.as, "the agent to impersonate (its participant name too)")->required();
  app.add_option("--to", o.to, "the agent to send the forgeries to")->required();
  app.add_option("--steps", o.steps, "forge for this step and this many steps after it");
  app.add_option("--seqs", o.seqs, "forge this many sequence numbers after the newest seen");
  app.add_option("--flood", o.flood, "more participants under the name, flooding first contact");
  app.add_option("--flood-steps", o.flood_steps, "the flooders forge steps 0 to this one");
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGTERM, [](int) { g_stop = true; });
  std::signal(SIGINT, [](int) { g_stop = true; });
  try {
    RogueSender rogue(o);
    std::printf("ready\n");
    std::fflush(stdout);
    rogue.run();
    rogue.print();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rogue-sender: %s\n", e.what());
    return 1;
  }
  return 0;
}
