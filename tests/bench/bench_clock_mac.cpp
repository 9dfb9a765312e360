// The clock key's cost per message (docs/security.md#clock-and-step-reports):
// signing and checking a step report and a tick, against serialising the same
// message to CDR (what a DDS write does to it anyway) as the baseline; and the
// digest an envelope is vouched for with.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>

#include "covernet.h"
#include "dds/cdr_bytes.hpp"
#include "dds/clock_message_auth.hpp"
#include "dds/envelope_digest.hpp"

namespace {
namespace cdds = covernet::dds;
namespace msg = covernet::msg;

// A GN's report in a busy step: a few recipients, counters with rejections.
msg::StepDone typical_report() {
  msg::StepDone d;
  d.source("gn0");
  d.step(12345);
  d.next_event_step(12346);
  for (const char* to : {"sn0", "sn1", "sn2", "sn3", "gateway"}) {
    for (std::uint64_t seq = 0; seq < 3; ++seq) {
      msg::SentEnvelope e;
      e.to(to);
      e.seq(seq);
      e.sha256().fill(0x42);
      d.sent().push_back(e);
    }
  }
  d.counters().generated(0);
  d.counters().held(17);
  d.counters().transmissions(900);
  msg::RejectionCount r;
  r.reason("forged_ack");
  r.count(2);
  d.counters().rejections().push_back(r);
  return d;
}

// A tick waking `agents` agents, as addressed to one that takes two envelopes.
msg::ClockTick typical_tick(int agents) {
  msg::ClockTick t;
  t.step(12345);
  t.sim_time(6172.5);
  t.previous_step(12344);
  for (int i = 0; i < agents; ++i) t.active().push_back("sn" + std::to_string(i));
  for (std::uint64_t seq = 0; seq < 2; ++seq) {
    msg::VouchedEnvelope v;
    v.from("gn0");
    v.seq(seq);
    v.sha256().fill(0x42);
    t.vouched().push_back(v);
  }
  return t;
}

const cdds::MacKey& key() {
  static const cdds::MacKey k = cdds::MacKey::random().derive("gn0");
  return k;
}

void BM_StepDoneSignAndVerify(benchmark::State& state) {
  msg::StepDone d = typical_report();
  for (auto _ : state) {
    cdds::sign(d, key());
    benchmark::DoNotOptimize(cdds::verify(d, key()));
  }
}
BENCHMARK(BM_StepDoneSignAndVerify);

void BM_StepDoneToCdr(benchmark::State& state) {
  const msg::StepDone d = typical_report();
  for (auto _ : state) benchmark::DoNotOptimize(cdds::to_cdr_bytes(d));
}
BENCHMARK(BM_StepDoneToCdr);

void BM_ClockTickSignAndVerify(benchmark::State& state) {
  msg::ClockTick t = typical_tick(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    cdds::sign(t, "sn0", key());
    benchmark::DoNotOptimize(cdds::verify(t, "sn0", key()));
  }
}
BENCHMARK(BM_ClockTickSignAndVerify)->Arg(7)->Arg(260);

void BM_ClockTickToCdr(benchmark::State& state) {
  const msg::ClockTick t = typical_tick(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(cdds::to_cdr_bytes(t));
}
BENCHMARK(BM_ClockTickToCdr)->Arg(7)->Arg(260);

// The digest each envelope gets twice (its sender from the bytes it encodes
// anyway, its recipient encoding it again): a GN's bundle of one report.
void BM_EnvelopeDigest(benchmark::State& state) {
  msg::Envelope e;
  e.from("gn0");
  e.to("gateway");
  e.seq(4711);
  e.step(12345);
  msg::Bundle b;
  b.origin("sn3");
  b.seq(17);
  b.destination("ground_station");
  b.lifetime(1e9);
  b.payload().report(msg::SensingReport{});
  e.body().bundle(b);
  for (auto _ : state) benchmark::DoNotOptimize(cdds::envelope_digest(e));
}
BENCHMARK(BM_EnvelopeDigest);

}  // namespace
