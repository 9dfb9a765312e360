// Tests of the DDS layer in one process: profile/domain lookup, QoS, typed round trips
// and entity lifetime. Run only through tests/integration/netns_run.sh (main() refuses
// to start in a network namespace that has interfaces besides loopback).

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "dds/error.hpp"
#include "dds/heartbeat.hpp"
#include "dds/lockstep_agent_host.hpp"
#include "dds/participant.hpp"
#include "dds/qos.hpp"
#include "dds/topic_names.hpp"
#include "dds/typed_reader.hpp"
#include "dds/typed_writer.hpp"
#include "liveliness_beacon_child.hpp"

namespace dds = covernet::dds;
namespace msg = covernet::msg;
namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

// Sets (or unsets) an environment variable for one test and restores it afterwards.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::optional<std::string>& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value) {
      ::setenv(name, value->c_str(), 1);
    } else {
      ::unsetenv(name);
    }
  }
  ~ScopedEnv() {
    if (old_) {
      ::setenv(name_, old_->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

// A file in a fresh temporary directory, removed with the directory at the end.
class TempFile {
 public:
  TempFile(const std::string& name, const std::string& content) {
    std::string pattern = (fs::temp_directory_path() / "covernet-dds-test-XXXXXX").string();
    dir_ = ::mkdtemp(pattern.data());
    path_ = dir_ / name;
    std::ofstream(path_) << content;
  }
  ~TempFile() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path dir_;
  fs::path path_;
};

msg::Telemetry sample(std::uint64_t seq, const std::string& source = "test") {
  msg::Telemetry t;
  t.header().source(source);
  t.header().seq(seq);
  t.header().sim_time(static_cast<double>(seq));
  t.role("sn");
  t.activity("testing");
  return t;
}

// Takes from `reader` until `n` samples arrived or `timeout` passed.
template <class T>
std::vector<T> take_n(dds::Reader<T>& reader, std::size_t n, std::chrono::milliseconds timeout = 10s) {
  std::vector<T> out;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (out.size() < n && std::chrono::steady_clock::now() < deadline) {
    if (reader.wait(20ms)) reader.take(out);
  }
  return out;
}

void expect_seqs(const std::vector<msg::Telemetry>& got, std::uint64_t first, std::size_t n) {
  ASSERT_EQ(got.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(got[i].header().seq(), first + i) << "at index " << i;
  }
}

// Distinct topic per test so TRANSIENT_LOCAL history of one test never reaches another.
std::string test_topic() {
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  return std::string(dds::topic::prefix) + "test/" + info->test_suite_name() + "/" + info->name();
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

}  // namespace

// ---- profile and domain lookup ---------------------------------------------------------

TEST(ProfileLookup, DefaultIsNextToTheExecutable) {
  ScopedEnv env(dds::kProfileEnv, std::nullopt);
  const fs::path p = dds::resolve_profile_file();
  EXPECT_EQ(p, dds::default_profile_file());
  EXPECT_EQ(p.filename(), "covernet-localhost.xml");
  EXPECT_EQ(p.parent_path(), fs::read_symlink("/proc/self/exe").parent_path().parent_path() / "share" /
                                 "covernet" / "fastdds");
}

TEST(ProfileLookup, EnvironmentOverridesDefault) {
  TempFile file("custom.xml", "<dds/>");
  ScopedEnv env(dds::kProfileEnv, file.path().string());
  EXPECT_EQ(dds::resolve_profile_file(), file.path());
}

TEST(ProfileLookup, ExplicitPathOverridesEnvironment) {
  TempFile file("explicit.xml", "<dds/>");
  ScopedEnv env(dds::kProfileEnv, "/nonexistent/from-env.xml");
  EXPECT_EQ(dds::resolve_profile_file(file.path()), file.path());
}

TEST(ProfileLookup, MissingFileFromEnvironmentNamesPathAndVariable) {
  ScopedEnv env(dds::kProfileEnv, "/nonexistent/covernet/profile.xml");
  try {
    dds::Participant p;
    FAIL() << "expected ConfigError";
  } catch (const dds::ConfigError& e) {
    EXPECT_TRUE(contains(e.what(), "/nonexistent/covernet/profile.xml")) << e.what();
    EXPECT_TRUE(contains(e.what(), dds::kProfileEnv)) << e.what();
  }
}

TEST(ProfileLookup, MissingExplicitFileNamesPath) {
  try {
    dds::Participant p({.profile_file = "/nonexistent/explicit.xml"});
    FAIL() << "expected ConfigError";
  } catch (const dds::ConfigError& e) {
    EXPECT_TRUE(contains(e.what(), "/nonexistent/explicit.xml")) << e.what();
  }
}

TEST(ProfileLookup, MalformedXmlNamesPath) {
  TempFile file("broken.xml", "<dds><profiles><participant profile_name=");
  try {
    dds::Participant p({.profile_file = file.path()});
    FAIL() << "expected ConfigError";
  } catch (const dds::ConfigError& e) {
    EXPECT_TRUE(contains(e.what(), file.path().string())) << e.what();
  }
}

TEST(ProfileLookup, ASecondProfileFileInOneProcessIsRefused) {
  // Fast DDS would silently keep the first file's profiles; we refuse instead.
  dds::Participant first;
  std::ifstream in(first.profile_file());
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  TempFile copy("copy.xml", xml);
  try {
    dds::Participant second({.profile_file = copy.path()});
    FAIL() << "expected ConfigError";
  } catch (const dds::ConfigError& e) {
    EXPECT_TRUE(contains(e.what(), copy.path().string())) << e.what();
    EXPECT_TRUE(contains(e.what(), first.profile_file().string())) << e.what();
  }
}

TEST(DomainId, DefaultsToZero) {
  ScopedEnv env(dds::kDomainEnv, std::nullopt);
  EXPECT_EQ(dds::resolve_domain_id(), 0u);
}

TEST(DomainId, EnvironmentAndExplicitArgument) {
  ScopedEnv env(dds::kDomainEnv, "7");
  EXPECT_EQ(dds::resolve_domain_id(), 7u);
  EXPECT_EQ(dds::resolve_domain_id(3u), 3u);
}

TEST(DomainId, InvalidValuesAreRejectedWithTheVariableName) {
  for (const char* bad : {"abc", "-1", "233", "7x", "99999999999999999999"}) {
    ScopedEnv env(dds::kDomainEnv, bad);
    try {
      dds::resolve_domain_id();
      ADD_FAILURE() << "accepted " << bad;
    } catch (const dds::ConfigError& e) {
      EXPECT_TRUE(contains(e.what(), dds::kDomainEnv)) << e.what();
      EXPECT_TRUE(contains(e.what(), bad)) << e.what();
    }
  }
  EXPECT_THROW(dds::resolve_domain_id(dds::kMaxDomainId + 1), dds::ConfigError);
}

TEST(Heartbeat, DefaultsTo10MsAndTheEnvironmentOverridesWithinRange) {
  EXPECT_EQ(dds::heartbeat_period(), std::chrono::milliseconds(dds::kDefaultHeartbeatMs));
  {
    ScopedEnv env(dds::kHeartbeatEnv, "40");
    EXPECT_EQ(dds::heartbeat_period(), std::chrono::milliseconds(40));
  }
  for (const char* bad : {"0", "-5", "10001", "40ms", "x"}) {
    ScopedEnv env(dds::kHeartbeatEnv, bad);
    try {
      dds::heartbeat_period();
      ADD_FAILURE() << "accepted " << bad;
    } catch (const dds::ConfigError& e) {
      EXPECT_TRUE(contains(e.what(), dds::kHeartbeatEnv)) << e.what();
      EXPECT_TRUE(contains(e.what(), bad)) << e.what();
    }
  }
}

TEST(WriterDepth, AStepBeyondTheWriterDepthIsRefusedByName) {
  EXPECT_NO_THROW(dds::require_within_writer_depth("gn0", "step 7 sends", dds::qos::kStreamWriterDepth));
  try {
    dds::require_within_writer_depth("gn0", "step 7 sends", dds::qos::kStreamWriterDepth + 1);
    ADD_FAILURE() << "accepted one envelope more than the writer keeps";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), "gn0: step 7 sends 5001 envelopes")) << e.what();
    EXPECT_TRUE(contains(e.what(), "kStreamWriterDepth")) << e.what();
  }
}

TEST(ParticipantId, ComesFromTheEnvironmentAndIsChecked) {
  {
    ScopedEnv env(dds::kParticipantIdEnv, std::nullopt);
    EXPECT_EQ(dds::resolve_participant_id(), std::nullopt);
  }
  {
    ScopedEnv env(dds::kParticipantIdEnv, "37");
    EXPECT_EQ(dds::resolve_participant_id(), 37u);
  }
  for (const char* bad : {"x", "-2", "120", "5 "}) {
    ScopedEnv env(dds::kParticipantIdEnv, bad);
    try {
      dds::resolve_participant_id();
      ADD_FAILURE() << "accepted " << bad;
    } catch (const dds::ConfigError& e) {
      EXPECT_TRUE(contains(e.what(), dds::kParticipantIdEnv)) << e.what();
    }
  }
}

TEST(DomainId, ParticipantJoinsTheRequestedDomain) {
  dds::Participant p({.domain_id = 5u, .name = "domain-test"});
  EXPECT_EQ(p.domain_id(), 5u);
  EXPECT_EQ(p.name(), "domain-test");
  EXPECT_EQ(p.profile_file(), dds::default_profile_file());
}

// ---- QoS and topic names ---------------------------------------------------------------

TEST(Qos, ReliableStreamIsExplicitOnBothSides) {
  namespace f = eprosima::fastdds::dds;
  const auto& q = dds::reliable_stream();
  EXPECT_EQ(q.writer.reliability().kind, f::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(q.reader.reliability().kind, f::RELIABLE_RELIABILITY_QOS);
  // A writer must not wait on readers that never acknowledge (a killed process's).
  EXPECT_EQ(q.writer.history().kind, f::KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(q.writer.history().depth, dds::qos::kStreamWriterDepth);
  EXPECT_EQ(q.reader.history().kind, f::KEEP_ALL_HISTORY_QOS);
  EXPECT_EQ(q.writer.durability().kind, f::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(q.reader.durability().kind, f::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(q.writer.data_sharing().kind(), f::OFF);
  EXPECT_EQ(q.reader.data_sharing().kind(), f::OFF);
  EXPECT_EQ(q.writer.reliable_writer_qos().times.heartbeatPeriod.to_ns(), 10'000'000);
  EXPECT_EQ(q.reader.reliable_reader_qos().times.heartbeatResponseDelay.to_ns(), 0);
  for (const auto* r : {&q.writer.resource_limits(), &q.reader.resource_limits()}) {
    EXPECT_GE(r->max_samples, r->max_instances * r->max_samples_per_instance);
  }
}

TEST(Qos, StateKeepsTheLatestValue) {
  namespace f = eprosima::fastdds::dds;
  const auto& q = dds::state();
  EXPECT_EQ(q.writer.history().kind, f::KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(q.writer.history().depth, 1);
  EXPECT_EQ(q.reader.history().kind, f::KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(q.reader.history().depth, 1);
  EXPECT_EQ(q.writer.reliability().kind, f::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(q.reader.reliability().kind, f::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(q.writer.durability().kind, f::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(q.writer.data_sharing().kind(), f::OFF);
  EXPECT_EQ(q.reader.data_sharing().kind(), f::OFF);
}

TEST(Qos, XmlDefaultsMirrorReliableStream) {
  dds::Participant p;
  const auto mismatches = dds::xml_default_mismatches(p);
  for (const auto& m : mismatches) ADD_FAILURE() << m;
}

TEST(TopicNames, AllCarryThePrefix) {
  namespace t = dds::topic;
  for (auto name : {t::telemetry, t::sensing_report, t::camera_observation, t::scatter_command,
                    t::drop_report, t::bundle, t::custody_ack, t::envelope, t::clock_tick, t::step_done,
                    t::mscr_status, t::coverage_status, t::link_status, t::probe}) {
    EXPECT_TRUE(t::is_covernet_topic(name)) << name;
  }
  EXPECT_FALSE(t::is_covernet_topic("covernet/"));
  EXPECT_FALSE(t::is_covernet_topic("telemetry"));
}

TEST(TopicNames, EndpointsRejectNamesWithoutThePrefix) {
  dds::Participant p;
  EXPECT_THROW((dds::Writer<msg::Telemetry>(p, "telemetry", dds::reliable_stream())), dds::DdsError);
  EXPECT_THROW((dds::Reader<msg::Telemetry>(p, "rt/telemetry", dds::reliable_stream())), dds::DdsError);
}

TEST(TopicNames, OneTopicCannotCarryTwoTypes) {
  dds::Participant p;
  dds::Writer<msg::Telemetry> w(p, test_topic(), dds::reliable_stream());
  EXPECT_THROW((dds::Reader<msg::ClockTick>(p, test_topic(), dds::reliable_stream())), dds::DdsError);
}

// ---- round trips -------------------------------------------------------------------------

TEST(RoundTrip, ReliableStreamDeliversEverySampleOnceInOrder) {
  dds::Participant a({.name = "a"});
  dds::Participant b({.name = "b"});
  dds::Writer<msg::Telemetry> writer(a, test_topic(), dds::reliable_stream());
  dds::Reader<msg::Telemetry> reader(b, test_topic(), dds::reliable_stream());
  ASSERT_TRUE(writer.wait_for_matched(1, 10s));
  ASSERT_TRUE(reader.wait_for_matched(1, 10s));
  EXPECT_EQ(writer.matched_count(), 1u);
  EXPECT_EQ(reader.matched_count(), 1u);
  constexpr std::size_t n = 3000;
  for (std::uint64_t i = 0; i < n; ++i) writer.write(sample(i));
  EXPECT_TRUE(writer.wait_for_acknowledgments(10s));
  const auto got = take_n(reader, n);
  expect_seqs(got, 0, n);
  EXPECT_EQ(got.back().header().source(), "test");
  EXPECT_EQ(got.back().header().sim_time(), static_cast<double>(n - 1));
  EXPECT_EQ(got.back().activity(), "testing");
  EXPECT_FALSE(reader.wait(50ms)) << "duplicates after the last sample";
  EXPECT_EQ(reader.lost_count(), 0u);
}

TEST(RoundTrip, WriterAndReaderShareATopicInOneParticipant) {
  dds::Participant p;
  dds::Writer<msg::Telemetry> writer(p, test_topic(), dds::reliable_stream());
  dds::Reader<msg::Telemetry> reader(p, test_topic(), dds::reliable_stream());
  dds::Reader<msg::Telemetry> second(p, test_topic(), dds::reliable_stream());
  ASSERT_TRUE(writer.wait_for_matched(2, 10s));
  for (std::uint64_t i = 0; i < 10; ++i) writer.write(sample(i));
  expect_seqs(take_n(reader, 10), 0, 10);
  expect_seqs(take_n(second, 10), 0, 10);
}

TEST(RoundTrip, LateReaderIsReplayedTheHistory) {
  dds::Participant a({.name = "a"});
  dds::Participant b({.name = "b"});
  dds::Writer<msg::Telemetry> writer(a, test_topic(), dds::reliable_stream());
  for (std::uint64_t i = 0; i < 100; ++i) writer.write(sample(i));
  dds::Reader<msg::Telemetry> reader(b, test_topic(), dds::reliable_stream());
  expect_seqs(take_n(reader, 100), 0, 100);
}

TEST(RoundTrip, WritesPastTheWriterDepthWithoutReadersDoNotFail) {
  // With nobody to acknowledge, the writer must drop the oldest samples rather
  // than block; a late joiner then gets the newest kStreamWriterDepth samples.
  constexpr auto depth = static_cast<std::size_t>(dds::qos::kStreamWriterDepth);
  dds::Participant a({.name = "a"});
  dds::Writer<msg::Telemetry> writer(a, test_topic(), dds::reliable_stream());
  const auto start = std::chrono::steady_clock::now();
  for (std::uint64_t i = 0; i < depth + 500; ++i) writer.write(sample(i));
  EXPECT_LT(std::chrono::steady_clock::now() - start, 2s) << "writes blocked";
  dds::Participant b({.name = "b"});
  dds::Reader<msg::Telemetry> reader(b, test_topic(), dds::reliable_stream());
  expect_seqs(take_n(reader, depth), 500, depth);
}

// A reliable_stream writer keeps its newest kStreamWriterDepth samples and never
// blocks (see qos.hpp): a burst of that size, far more than a shared-memory port
// queues, arrives complete, which covers the largest step output of a lockstep mission.
TEST(RoundTrip, BurstsAsLargeAsTheWriterDepthArriveComplete) {
  constexpr std::size_t n = static_cast<std::size_t>(dds::qos::kStreamWriterDepth);
  dds::Participant a({.name = "a"});
  dds::Participant b({.name = "b"});
  dds::Writer<msg::Telemetry> writer(a, test_topic(), dds::reliable_stream());
  dds::Reader<msg::Telemetry> reader(b, test_topic(), dds::reliable_stream());
  ASSERT_TRUE(writer.wait_for_matched(1, 10s));
  std::vector<msg::Telemetry> got;
  std::thread consumer([&] { got = take_n(reader, n, 20s); });
  for (std::uint64_t i = 0; i < n; ++i) writer.write(sample(i));
  consumer.join();
  expect_seqs(got, 0, n);
}

TEST(RoundTrip, StateGivesALateReaderOnlyTheLatestValue) {
  dds::Participant a({.name = "a"});
  dds::Participant b({.name = "b"});
  dds::Writer<msg::Telemetry> writer(a, test_topic(), dds::state());
  for (std::uint64_t i = 0; i < 10; ++i) writer.write(sample(i));
  dds::Reader<msg::Telemetry> reader(b, test_topic(), dds::state());
  const auto got = take_n(reader, 1);
  expect_seqs(got, 9, 1);
  EXPECT_FALSE(reader.wait(100ms));
}

TEST(RoundTrip, OtherGeneratedTypesWork) {
  dds::Participant p;
  dds::Writer<msg::StepDone> writer(p, test_topic(), dds::reliable_stream());
  dds::Reader<msg::StepDone> reader(p, test_topic(), dds::reliable_stream());
  msg::StepDone done;
  done.source("sn-1");
  done.step(42);
  done.finished(true);
  done.sent().resize(3);  // a sequence member survives the round trip
  writer.write(done);
  const auto got = take_n(reader, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], done);
}

// ---- waiting and lifetime ------------------------------------------------------------

TEST(Reader, WaitTimesOutWithoutData) {
  dds::Participant p;
  dds::Reader<msg::Telemetry> reader(p, test_topic(), dds::reliable_stream());
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(reader.wait(100ms));
  EXPECT_GE(std::chrono::steady_clock::now() - start, 90ms);
  EXPECT_TRUE(reader.take().empty());
  EXPECT_FALSE(reader.wait_for_matched(1, 50ms));
}

TEST(Reader, WaitReturnsAtOnceIfDataIsAlreadyThere) {
  dds::Participant p;
  dds::Writer<msg::Telemetry> writer(p, test_topic(), dds::reliable_stream());
  dds::Reader<msg::Telemetry> reader(p, test_topic(), dds::reliable_stream());
  ASSERT_TRUE(writer.wait_for_matched(1, 10s));
  writer.write(sample(0));
  ASSERT_TRUE(writer.wait_for_acknowledgments(5s));
  std::this_thread::sleep_for(50ms);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(reader.wait(5s));
  EXPECT_LT(std::chrono::steady_clock::now() - start, 1s) << "waited although data was pending";
  EXPECT_EQ(reader.take().size(), 1u);
}

TEST(Lifetime, EndpointsOutliveTheParticipantHandle) {
  auto p = std::make_unique<dds::Participant>();
  auto writer = std::make_unique<dds::Writer<msg::Telemetry>>(*p, test_topic(), dds::reliable_stream());
  auto reader = std::make_unique<dds::Reader<msg::Telemetry>>(*p, test_topic(), dds::reliable_stream());
  p.reset();  // the DomainParticipant lives on until the last endpoint is gone
  ASSERT_TRUE(writer->wait_for_matched(1, 10s));
  writer->write(sample(1));
  expect_seqs(take_n(*reader, 1), 1, 1);
  writer.reset();
  reader.reset();
}

TEST(Lifetime, ClosingAWriterDeliversWhatItWrote) {
  dds::Participant a({.name = "a"});
  dds::Participant b({.name = "b"});
  dds::Reader<msg::Telemetry> reader(b, test_topic(), dds::reliable_stream());
  {
    dds::Writer<msg::Telemetry> writer(a, test_topic(), dds::reliable_stream());
    ASSERT_TRUE(writer.wait_for_matched(1, 10s));
    for (std::uint64_t i = 0; i < 1000; ++i) writer.write(sample(i));
  }  // destructor waits for acknowledgements before deleting the DataWriter
  expect_seqs(take_n(reader, 1000), 0, 1000);
}

TEST(Lifetime, ManyParticipantsComeAndGo) {
  for (int i = 0; i < 5; ++i) {
    dds::Participant p({.name = "churn"});
    dds::Writer<msg::Telemetry> writer(p, test_topic(), dds::reliable_stream());
    dds::Reader<msg::Telemetry> reader(p, test_topic(), dds::reliable_stream());
    writer.write(sample(static_cast<std::uint64_t>(i)));
    ASSERT_EQ(take_n(reader, 1).size(), 1u);
  }
}

// DDS must never start in the root network namespace: default discovery would multicast
// off the machine if a profile were wrong. netns_run.sh leaves only "lo". (/proc/self/net
// follows our network namespace; /sys/class/net would show the host's.)
int main(int argc, char** argv) {
  // The liveliness test's agent process (test_agent_liveliness.cpp).
  if (argc == 3 && std::string(argv[1]) == covernet::dds::test::kBeaconFlag) {
    covernet::dds::test::run_beacon_child(argv[2]);
  }
  testing::InitGoogleTest(&argc, argv);
  std::ifstream devices("/proc/self/net/dev");
  std::string line;
  while (std::getline(devices, line)) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;  // the two header lines
    const auto begin = line.find_first_not_of(' ');
    const std::string name = line.substr(begin, colon - begin);
    if (name != "lo") {
      std::fprintf(stderr,
                   "refusing to run: network interface %s is visible; run through "
                   "tests/integration/netns_run.sh\n",
                   name.c_str());
      return 2;
    }
  }
  return RUN_ALL_TESTS();
}
