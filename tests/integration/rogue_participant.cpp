// covernet-rogue-participant: a hostile participant written with covernet's own
// DDS layer, for the tests of docs/security.md ("Threat model"). Until killed
// (or --for seconds) it publishes, every 50 ms, clock ticks with stop=true to
// each --tick-to agent, a custody ack and a bundle claiming to come from
// --claim to each --envelope-to agent, and a finished step report claiming to
// come from --report-as. It joins plain, or with --keys DIR --as ID with that
// process's key material (a valid certificate of the mission's CA, or one of
// another CA). At the end it prints what it could write to and how many
// readers it ever matched, so a test sees "never matched" from outside.

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "dds/error.hpp"
#include "dds/participant.hpp"
#include "dds/qos.hpp"
#include "dds/topic_names.hpp"
#include "dds/typed_writer.hpp"

namespace {

namespace msg = covernet::msg;
namespace dds = covernet::dds;

std::atomic<bool> g_stop{false};

template <class T>
struct Target {
  std::string topic;
  std::unique_ptr<dds::Writer<T>> writer;  // null: refused (Access-Permissions)
  std::size_t most_matched = 0;
};

template <class T>
Target<T> open_writer(const dds::Participant& p, const std::string& topic) {
  Target<T> t{topic, nullptr, 0};
  try {
    t.writer =
        std::make_unique<dds::Writer<T>>(p, topic, dds::reliable_stream(), std::chrono::milliseconds(200));
  } catch (const dds::DdsError& e) {
    std::printf("refused %s\n", topic.c_str());
  }
  return t;
}

template <class T>
void write_to(Target<T>& t, const T& sample, std::uint64_t& written) {
  if (!t.writer) return;
  t.most_matched = std::max(t.most_matched, t.writer->matched_count());
  t.writer->write(sample);
  ++written;
}

msg::ClockTick stop_tick() {
  msg::ClockTick tick;
  tick.step(1u << 20);
  tick.previous_step(0);
  tick.stop(true);
  return tick;
}

msg::Envelope forged_ack(const std::string& from, const std::string& to, std::uint64_t seq) {
  msg::CustodyAck ack;
  for (std::uint64_t s = 0; s < 8; ++s) {
    msg::BundleId id;
    id.origin("sn0");
    id.seq(s);
    ack.bundles().push_back(id);
  }
  msg::Envelope e;
  e.from(from);
  e.to(to);
  e.seq(seq);
  e.step(1);
  e.body().ack(ack);
  return e;
}

msg::Envelope forged_bundle(const std::string& from, const std::string& to, std::uint64_t seq) {
  msg::SensingReport report;
  report.header().source("sn0");
  report.header().seq(seq);
  report.position().x(1.0);
  report.position().y(1.0);
  msg::Bundle b;
  b.origin("sn0");
  b.seq(seq);
  b.destination("ground_station");
  b.lifetime(1e9);
  b.payload().report(report);
  msg::Envelope e;
  e.from(from);
  e.to(to);
  e.seq(seq + 1);
  e.step(1);
  e.body().bundle(b);
  return e;
}

msg::StepDone forged_report(const std::string& source) {
  msg::StepDone d;
  d.source(source);
  d.step(0);
  d.next_event_step(~std::uint64_t{0});
  d.finished(true);
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"A hostile participant: forged ticks, envelopes and step reports (covernet tests)"};
  std::string name = "rogue";
  std::string keys;
  std::string as;
  std::string claim = "gateway";
  std::string report_as;
  std::vector<std::string> tick_to;
  std::vector<std::string> envelope_to;
  double seconds = 0;
  app.add_option("--name", name, "participant name: covernet-NAME");
  app.add_option("--keys", keys, "key-material folder (DDS Security); none: plain");
  app.add_option("--as", as, "with --keys: the process whose files to load");
  app.add_option("--claim", claim, "the sender every forged envelope claims");
  app.add_option("--report-as", report_as, "forge finished step reports of this agent");
  app.add_option("--tick-to", tick_to, "agents to send stop ticks to");
  app.add_option("--envelope-to", envelope_to, "agents to send forged acks and bundles to");
  app.add_option("--for", seconds, "stop after this many seconds (0: at SIGTERM/SIGINT)");
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGTERM, [](int) { g_stop = true; });
  std::signal(SIGINT, [](int) { g_stop = true; });

  try {
    dds::ParticipantOptions options;
    options.name = dds::participant_name_for(name);
    if (!keys.empty()) options.security = dds::SecurityIdentity{keys, as.empty() ? name : as};
    dds::Participant participant(options);
    std::vector<Target<msg::ClockTick>> ticks;
    std::vector<Target<msg::Envelope>> envelopes;
    for (const std::string& a : tick_to)
      ticks.push_back(open_writer<msg::ClockTick>(participant, dds::topic::clock_tick_to(a)));
    for (const std::string& a : envelope_to) {
      envelopes.push_back(open_writer<msg::Envelope>(participant, dds::topic::envelope_to(a)));
    }
    Target<msg::StepDone> reports{std::string(dds::topic::step_done), nullptr, 0};
    if (!report_as.empty())
      reports = open_writer<msg::StepDone>(participant, std::string(dds::topic::step_done));
    std::printf("rogue %s ready\n", options.name.c_str());
    std::fflush(stdout);

    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    std::uint64_t written = 0;
    std::uint64_t seq = 0;
    while (!g_stop && (seconds <= 0 || std::chrono::steady_clock::now() < end)) {
      for (auto& t : ticks) write_to(t, stop_tick(), written);
      for (std::size_t i = 0; i < envelopes.size(); ++i) {
        write_to(envelopes[i], forged_ack(claim, envelope_to[i], seq), written);
        write_to(envelopes[i], forged_bundle(claim, envelope_to[i], seq), written);
      }
      if (!report_as.empty()) write_to(reports, forged_report(report_as), written);
      ++seq;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    std::size_t matched = reports.most_matched;
    for (const auto& t : ticks) matched += t.most_matched;
    for (const auto& t : envelopes) matched += t.most_matched;
    std::printf("wrote %llu\nmatched %zu\n", static_cast<unsigned long long>(written), matched);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rogue: %s\n", e.what());
    return 1;
  }
}
