// ImpairedOutbox: without impairment every envelope goes out at once; a
// bandwidth cap holds an envelope back for size / rate and then publishes
// it, in sending order per link; packet-loss delays are drawn from the seed,
// so two hosts with one seed hold back the same envelopes.
#include "dds/impaired_outbox.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "dds/envelope_conversion.hpp"
#include "dds/participant.hpp"
#include "dds/qos.hpp"
#include "dds/topic_names.hpp"
#include "dds/typed_reader.hpp"
#include "dds/typed_writer.hpp"

namespace core = covernet::core;
namespace dds = covernet::dds;
namespace msg = covernet::msg;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

namespace {

msg::Envelope envelope(const std::string& to, std::uint64_t seq) {
  return dds::to_idl(core::Envelope{"gateway", to, seq, 1.0, core::CustodyAck{{{"sn0", seq}}}}, 2);
}

std::vector<std::uint64_t> take_seqs(dds::Reader<msg::Envelope>& reader, std::size_t n,
                                     std::chrono::seconds timeout) {
  std::vector<std::uint64_t> seqs;
  const auto deadline = Clock::now() + timeout;
  while (seqs.size() < n && Clock::now() < deadline) {
    if (!reader.wait(20ms)) continue;
    for (const msg::Envelope& e : reader.take()) seqs.push_back(e.seq());
  }
  return seqs;
}

// Flushes until nothing is held, sleeping only as long as the outbox says.
void drain(dds::ImpairedOutbox& out, std::chrono::seconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    out.flush();
    const auto bound = out.wait_bound(1s);
    if (bound == 1s) return;  // nothing held any more
    std::this_thread::sleep_for(bound);
  }
}

// The gateway's writers and the readers of two of its recipients (each on its own topic).
struct Bus {
  dds::Participant sender{{.name = "impaired-sender"}};
  dds::Participant receiver{{.name = "impaired-receiver"}};
  dds::EnvelopeWriters writers{sender, 5s};
  dds::Reader<msg::Envelope> to_station{receiver, dds::topic::envelope_to("ground_station"),
                                        dds::reliable_stream()};
  dds::Reader<msg::Envelope> to_gn0{receiver, dds::topic::envelope_to("gn0"), dds::reliable_stream()};
  Bus() {
    writers.open({"ground_station", "gn0"});
    if (!to_station.wait_for_matched(1, 20s) || !to_gn0.wait_for_matched(1, 20s))
      throw std::runtime_error("no match");
  }
};

}  // namespace

TEST(ImpairedOutbox, WithoutImpairmentEverythingGoesOutAtOnce) {
  Bus bus;
  dds::ImpairedOutbox out(bus.writers);
  for (std::uint64_t i = 0; i < 3; ++i) EXPECT_FALSE(out.plan(envelope("ground_station", i), 1'000'000));
  EXPECT_EQ(out.wait_bound(7s), 7s);
  out.send_planned();
  EXPECT_EQ(take_seqs(bus.to_station, 3, 20s), (std::vector<std::uint64_t>{0, 1, 2}));
  EXPECT_EQ(out.delayed(), 0u);
}

TEST(ImpairedOutbox, ABandwidthCapHoldsAnEnvelopeForSizeOverRateInLinkOrder) {
  Bus bus;
  dds::ImpairedOutbox out(bus.writers);
  // 1000 bytes/s towards gn0 only: 600 bytes take 0.6 s, the next 600 queue behind them.
  out.impair(
      [](const std::string& to) {
        return core::TransportImpairment{0.0, to == "gn0" ? 1000.0 : 0.0};
      },
      1);
  const auto planned = Clock::now();
  EXPECT_TRUE(out.plan(envelope("gn0", 0), 600));
  EXPECT_TRUE(out.plan(envelope("gn0", 1), 600));
  EXPECT_FALSE(out.plan(envelope("ground_station", 2), 600));
  EXPECT_EQ(out.delayed(), 2u);
  EXPECT_LE(out.wait_bound(1h), 600ms);
  out.send_planned();
  EXPECT_EQ(take_seqs(bus.to_station, 1, 20s), (std::vector<std::uint64_t>{2}));
  drain(out, 30s);
  EXPECT_EQ(take_seqs(bus.to_gn0, 2, 20s), (std::vector<std::uint64_t>{0, 1}));
  // Never early: the second is through the cap only after 1.2 s.
  EXPECT_GE(Clock::now() - planned, 1200ms);
  EXPECT_EQ(out.wait_bound(5s), 5s);
}

TEST(ImpairedOutbox, PacketLossDelaysAreTheSameForTheSameSeed) {
  Bus bus;
  auto lossy = [](const std::string&) { return core::TransportImpairment{0.5, 0.0}; };
  auto decisions = [&](std::uint64_t seed) {
    dds::ImpairedOutbox out(bus.writers);
    out.impair(lossy, seed);
    std::vector<bool> held;
    // One envelope per link: a link's envelopes queue behind its first held one.
    for (std::uint64_t i = 0; i < 200; ++i)
      held.push_back(out.plan(envelope("gn" + std::to_string(i), i), 100));
    return held;
  };
  const std::vector<bool> a = decisions(42);
  EXPECT_EQ(decisions(42), a);
  EXPECT_NE(decisions(43), a);
  const auto held = static_cast<int>(std::count(a.begin(), a.end(), true));
  EXPECT_GT(held, 60) << "about half of 200 sendings lose their first attempt";
  EXPECT_LT(held, 140);
}
