// covernet-dds-probe-reader: reads Telemetry from covernet/probe and exits 0 only if
// it received header.seq 0..N-1 from one source exactly once and in order, and nothing
// more during a short linger. Non-zero, with the reason on stderr, otherwise.
// SIGTERM/SIGINT stop it cleanly (exit 3) so its shared-memory files are removed.

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "dds/error.hpp"
#include "dds/participant.hpp"
#include "dds/qos.hpp"
#include "dds/topic_names.hpp"
#include "dds/typed_reader.hpp"

namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_signal(int) { g_stop.store(true); }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Receive N probe samples over DDS and check exactly-once, in-order delivery"};
  std::uint64_t count = 1000;
  double timeout_s = 20.0;
  int linger_ms = 200;
  std::string source = "probe-writer";
  app.add_option("-n,--count", count, "samples expected");
  app.add_option("-t,--timeout", timeout_s, "seconds to wait for all samples");
  app.add_option("--linger-ms", linger_ms, "after the last sample, watch this long for extras");
  app.add_option("--source", source, "expected header.source");
  CLI11_PARSE(app, argc, argv);

  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);

  using clock = std::chrono::steady_clock;
  const auto slice = std::chrono::milliseconds(50);  // how often we look at g_stop
  try {
    covernet::dds::Participant participant({.name = "probe-reader"});
    covernet::dds::Reader<covernet::msg::Telemetry> reader(participant, covernet::dds::topic::probe,
                                                           covernet::dds::reliable_stream());
    std::printf("ready\n");
    std::fflush(stdout);

    std::uint64_t next = 0;
    std::vector<covernet::msg::Telemetry> batch;
    // Returns an error message, or empty if the batch is what we expect next.
    const auto check = [&](const covernet::msg::Telemetry& t) -> std::string {
      if (t.header().source() != source) return "sample from unexpected source '" + t.header().source() + "'";
      if (t.header().seq() != next) {
        return "expected seq " + std::to_string(next) + ", got " + std::to_string(t.header().seq()) +
               (t.header().seq() < next ? " (duplicate)" : " (gap or reorder)");
      }
      ++next;
      return {};
    };

    const auto deadline = clock::now() + std::chrono::duration<double>(timeout_s);
    while (next < count) {
      if (g_stop.load()) {
        std::fprintf(stderr, "probe-reader: interrupted after %llu of %llu samples\n",
                     static_cast<unsigned long long>(next), static_cast<unsigned long long>(count));
        return 3;
      }
      if (clock::now() >= deadline) {
        std::fprintf(stderr, "probe-reader: timeout: received %llu of %llu samples in %.1f s\n",
                     static_cast<unsigned long long>(next), static_cast<unsigned long long>(count),
                     timeout_s);
        return 1;
      }
      if (!reader.wait(slice)) continue;
      const bool first = next == 0;
      batch.clear();
      reader.take(batch);
      for (const auto& t : batch) {
        if (next >= count) {
          std::fprintf(stderr, "probe-reader: extra sample seq %llu after all %llu\n",
                       static_cast<unsigned long long>(t.header().seq()),
                       static_cast<unsigned long long>(count));
          return 1;
        }
        if (auto err = check(t); !err.empty()) {
          std::fprintf(stderr, "probe-reader: %s\n", err.c_str());
          return 1;
        }
      }
      if (first && next > 0) {
        std::printf("receiving\n");
        std::fflush(stdout);
      }
    }
    if (reader.wait(std::chrono::milliseconds(linger_ms))) {
      const auto extra = reader.take();
      std::fprintf(stderr, "probe-reader: %zu extra sample(s) after all %llu, first seq %llu\n", extra.size(),
                   static_cast<unsigned long long>(count),
                   static_cast<unsigned long long>(extra.empty() ? 0 : extra.front().header().seq()));
      return 1;
    }
    if (reader.lost_count() != 0) {
      std::fprintf(stderr, "probe-reader: middleware reported %zu lost samples\n", reader.lost_count());
      return 1;
    }
    std::printf("received %llu in order\n", static_cast<unsigned long long>(count));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "probe-reader: %s\n", e.what());
    return 1;
  }
}
