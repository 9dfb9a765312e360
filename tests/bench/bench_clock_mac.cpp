// The clock key's cost per message (docs/security.md#clock-and-step-reports):
// signing and checking a step report and a tick, against serialising the same
// message to CDR (what a DDS write does to it anyway) as the baseline.
#include <benchmark/benchmark.h>

#include <string>

#include "covernet.h"
#include "dds/cdr_bytes.hpp"
#include "dds/clock_message_auth.hpp"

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
    msg::SentCount c;
    c.recipient(to);
    c.count(3);
    d.sent().push_back(c);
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

// A tick waking `agents` agents, each with envelopes to take.
msg::ClockTick typical_tick(int agents) {
  msg::ClockTick t;
  t.step(12345);
  t.sim_time(6172.5);
  t.previous_step(12344);
  for (int i = 0; i < agents; ++i) {
    const std::string id = "sn" + std::to_string(i);
    t.active().push_back(id);
    msg::SentCount c;
    c.recipient(id);
    c.count(2);
    t.expected().push_back(c);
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

}  // namespace
