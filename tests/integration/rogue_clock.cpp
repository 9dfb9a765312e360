// covernet-rogue-clock: a hostile participant on a running lockstep mission's
// DDS domain, written with covernet's own DDS layer but without its clock key.
// Whenever it sees the clock move to a new step it attacks every agent given:
// forged ticks (stop=true, a far-future step, an older step), a genuine
// earlier tick it read off the wire sent again, and forged step reports in
// each agent's name (the current step, finished) and in no agent's name, plus
// a genuine earlier report sent again. Prints what it sent when it ends
// (SIGTERM/SIGINT or --bursts reached), one `key value` per line.

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "covernet.h"
#include "dds/participant.hpp"
#include "dds/qos.hpp"
#include "dds/topic_names.hpp"
#include "dds/typed_reader.hpp"
#include "dds/typed_writer.hpp"

namespace {

namespace cdds = covernet::dds;
namespace msg = covernet::msg;
using namespace std::chrono_literals;

std::atomic<bool> g_stop{false};

struct Sent {
  std::uint64_t bursts = 0;
  std::uint64_t forged_ticks = 0;
  std::uint64_t replayed_ticks = 0;
  std::uint64_t forged_reports = 0;
  std::uint64_t replayed_reports = 0;
};

// One agent's tick topic: read (to learn the step, and keep genuine ticks to
// replay) and written (the forgeries).
struct TickTopic {
  TickTopic(const cdds::Participant& p, const std::string& agent)
      : id(agent),
        reader(p, cdds::topic::clock_tick_to(agent), cdds::reliable_stream()),
        writer(p, cdds::topic::clock_tick_to(agent), cdds::reliable_stream()) {}
  std::string id;
  cdds::Reader<msg::ClockTick> reader;
  cdds::Writer<msg::ClockTick> writer;
  std::vector<msg::ClockTick> genuine;  // in arrival order
};

msg::ClockTick forged_tick(const std::string& agent, std::uint64_t step, bool stop) {
  msg::ClockTick t;
  t.step(step);
  t.sim_time(static_cast<double>(step) * 0.5);
  t.previous_step(step == 0 ? 0 : step - 1);
  t.stop(stop);
  t.revision(7);
  t.active({agent});
  t.mac(std::vector<std::uint8_t>(32, 0xab));  // the right length, a wrong MAC
  return t;
}

msg::StepDone forged_report(const std::string& source, std::uint64_t step) {
  msg::StepDone d;
  d.source(source);
  d.step(step);
  d.next_event_step(~std::uint64_t{0} - 1);
  d.finished(true);
  d.mscr(1.0);
  return d;
}

class Rogue {
 public:
  Rogue(const std::vector<std::string>& agents, std::uint64_t max_bursts)
      // It takes the clock's participant name: in plain mode names are only
      // announced, so the MAC is what must stop its ticks.
      : participant_({.name = cdds::participant_name_for("clock")}),
        reports_in_(participant_, cdds::topic::step_done, cdds::reliable_stream()),
        reports_out_(participant_, cdds::topic::step_done, cdds::reliable_stream()),
        max_bursts_(max_bursts) {
    for (const std::string& a : agents) ticks_.push_back(std::make_unique<TickTopic>(participant_, a));
  }

  void run() {
    while (!g_stop && (max_bursts_ == 0 || sent_.bursts < max_bursts_)) {
      if (const std::optional<std::uint64_t> step = newest_step(); step && (!last_ || *step > *last_)) {
        last_ = step;
        attack(*step);
      }
      ticks_.front()->reader.wait(50ms);
    }
  }
  const Sent& sent() const { return sent_; }

 private:
  std::optional<std::uint64_t> newest_step() {
    std::optional<std::uint64_t> newest;
    for (auto& t : ticks_) {
      for (msg::ClockTick& tick : t->reader.take()) {
        if (tick.stop()) continue;
        if (!newest || tick.step() > *newest) newest = tick.step();
        t->genuine.push_back(std::move(tick));
      }
    }
    for (msg::StepDone& d : reports_in_.take()) {
      if (d.mac().size() == 32 && d.mac().front() != 0xab && d.step() != ~std::uint64_t{0}) {
        genuine_reports_.push_back(std::move(d));
      }
    }
    return newest;
  }

  void attack(std::uint64_t step) {
    ++sent_.bursts;
    for (auto& t : ticks_) {
      t->writer.write(forged_tick(t->id, step, /*stop=*/true));
      t->writer.write(forged_tick(t->id, step + 1000, false));
      t->writer.write(forged_tick(t->id, step == 0 ? 0 : step - 1, false));
      sent_.forged_ticks += 3;
      // A genuine tick of an earlier step: its MAC holds, its step is old.
      if (t->genuine.size() >= 2) {
        t->writer.write(t->genuine.front());
        ++sent_.replayed_ticks;
      }
      reports_out_.write(forged_report(t->id, step));
      ++sent_.forged_reports;
    }
    reports_out_.write(forged_report("rogue", step));
    ++sent_.forged_reports;
    if (!genuine_reports_.empty()) {
      reports_out_.write(genuine_reports_.front());
      ++sent_.replayed_reports;
    }
  }

  cdds::Participant participant_;
  cdds::Reader<msg::StepDone> reports_in_;
  cdds::Writer<msg::StepDone> reports_out_;
  std::vector<std::unique_ptr<TickTopic>> ticks_;
  std::vector<msg::StepDone> genuine_reports_;
  std::optional<std::uint64_t> last_;
  std::uint64_t max_bursts_;
  Sent sent_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Forge and replay lockstep clock ticks and step reports on a running mission's domain"};
  std::vector<std::string> agents;
  std::uint64_t bursts = 0;
  app.add_option("--agents", agents, "Agent ids to attack (their tick topics and names)")
      ->required()
      ->delimiter(',');
  app.add_option("--bursts", bursts, "Stop after this many attacked steps (0: until SIGTERM)");
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGTERM, [](int) { g_stop = true; });
  std::signal(SIGINT, [](int) { g_stop = true; });
  try {
    Rogue rogue(agents, bursts);
    std::printf("ready\n");
    std::fflush(stdout);
    rogue.run();
    const Sent& s = rogue.sent();
    std::printf(
        "bursts %llu\nforged_ticks %llu\nreplayed_ticks %llu\nforged_reports %llu\nreplayed_reports %llu\n",
        static_cast<unsigned long long>(s.bursts), static_cast<unsigned long long>(s.forged_ticks),
        static_cast<unsigned long long>(s.replayed_ticks), static_cast<unsigned long long>(s.forged_reports),
        static_cast<unsigned long long>(s.replayed_reports));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rogue-clock: %s\n", e.what());
    return 1;
  }
  return 0;
}
