// covernet-dds-probe-writer: publishes N Telemetry samples with header.seq 0..N-1 on
// covernet/probe and exits 0 only once every matched reader acknowledged all of them.
// Used by the multi-process DDS tests; also handy to check a machine's DDS setup.

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>

#include "dds/error.hpp"
#include "dds/participant.hpp"
#include "dds/qos.hpp"
#include "dds/topic_names.hpp"
#include "dds/typed_writer.hpp"

namespace {

covernet::msg::Telemetry make_sample(const std::string& source, std::uint64_t seq) {
  covernet::msg::Telemetry t;
  t.header().source(source);
  t.header().seq(seq);
  t.header().sim_time(static_cast<double>(seq) * 0.5);
  t.role("probe");
  t.activity("probing");
  return t;
}

bool wait_for_file(const std::string& path, std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!std::filesystem::exists(path)) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Publish N probe samples over DDS and wait until they are acknowledged"};
  std::uint64_t count = 1000;
  std::size_t readers = 1;
  double match_timeout_s = 10.0;
  double ack_timeout_s = 10.0;
  std::uint64_t interval_us = 0;
  bool write_before_match = false;
  bool no_ack_wait = false;
  std::string source = "probe-writer";
  std::string hold_file;
  app.add_option("-n,--count", count, "samples to write");
  app.add_option("-r,--readers", readers, "readers that must be matched (0: do not wait)");
  app.add_option("--match-timeout", match_timeout_s, "seconds to wait for the readers");
  app.add_option("--ack-timeout", ack_timeout_s, "seconds to wait for acknowledgements");
  app.add_option("--interval-us", interval_us, "pause between writes, microseconds");
  app.add_flag("--write-before-match", write_before_match,
               "write everything first, then wait for readers (tests late joiners)");
  app.add_option("--source", source, "header.source of every sample");
  app.add_option(
      "--hold-file", hold_file,
      "once matched, wait (up to --match-timeout) until this file exists before writing, so a test "
      "can inspect the live process first");
  app.add_flag("--no-ack-wait", no_ack_wait,
               "do not wait for acknowledgements (a killed reader never sends any)");
  CLI11_PARSE(app, argc, argv);

  const auto secs = [](double s) {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(s));
  };
  try {
    covernet::dds::Participant participant({.name = source});
    covernet::dds::Writer<covernet::msg::Telemetry> writer(participant, covernet::dds::topic::probe,
                                                           covernet::dds::reliable_stream());
    const auto wait_readers = [&] {
      if (readers == 0) return true;
      if (!writer.wait_for_matched(readers, secs(match_timeout_s))) {
        std::fprintf(stderr, "probe-writer: timeout: %zu of %zu readers matched after %.1f s\n",
                     writer.matched_count(), readers, match_timeout_s);
        return false;
      }
      std::printf("matched %zu\n", writer.matched_count());
      std::fflush(stdout);
      return true;
    };
    if (!write_before_match && !wait_readers()) return 1;
    if (!hold_file.empty() && !wait_for_file(hold_file, secs(match_timeout_s))) {
      std::fprintf(stderr, "probe-writer: timeout: %s not there after %.1f s\n", hold_file.c_str(),
                   match_timeout_s);
      return 1;
    }
    for (std::uint64_t seq = 0; seq < count; ++seq) {
      writer.write(make_sample(source, seq));
      if (interval_us > 0) std::this_thread::sleep_for(std::chrono::microseconds(interval_us));
    }
    std::printf("wrote %llu\n", static_cast<unsigned long long>(count));
    std::fflush(stdout);
    if (write_before_match && !wait_readers()) return 1;
    if (no_ack_wait) return 0;
    if (!writer.wait_for_acknowledgments(secs(ack_timeout_s))) {
      std::fprintf(stderr, "probe-writer: timeout: samples not acknowledged after %.1f s\n", ack_timeout_s);
      return 1;
    }
    std::printf("acknowledged %llu\n", static_cast<unsigned long long>(count));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "probe-writer: %s\n", e.what());
    return 1;
  }
}
