// What `security init` writes is what Fast DDS 2.9 takes, through covernet's
// own DDS layer (dds::Participant with a SecurityIdentity, as every process
// joins): participants made from one folder with the builtin plugins
// (PKI-DH, Access-Permissions, AES-GCM-GMAC) are created, authenticate each
// other and exchange a sample on a topic their grants allow; a writer or
// reader outside a grant is refused by Fast DDS; a certificate of another CA
// is refused before Fast DDS sees it. Runs inside netns_run.sh.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "covernet.h"
#include "dds/error.hpp"
#include "dds/participant.hpp"
#include "dds/qos.hpp"
#include "dds/typed_reader.hpp"
#include "dds/typed_writer.hpp"
#include "key_material_fixture.hpp"
#include "security/process_files.hpp"

namespace covernet::security {
namespace {

namespace fs = std::filesystem;
using testing::KeyMaterialTest;
using namespace std::chrono_literals;
constexpr std::uint32_t kDomain = 7;

dds::Participant secure_participant(const fs::path& dir, const std::string& id) {
  dds::ParticipantOptions options;
  options.domain_id = kDomain;
  options.name = dds::participant_name_for(id);
  options.security = dds::SecurityIdentity{dir, id};
  return dds::Participant(options);
}

using HeaderWriter = dds::Writer<msg::Header>;
using HeaderReader = dds::Reader<msg::Header>;

// The first sample `reader` gets within 30 s (authentication and discovery
// of secure participants take a few seconds on a loaded machine).
std::string first_sample(HeaderReader& reader) {
  if (!reader.wait(30s)) return "(nothing)";
  const std::vector<msg::Header> got = reader.take();
  return got.empty() ? "(no data)" : got.front().source();
}

TEST_F(KeyMaterialTest, FastDdsCreatesEveryProcessParticipant) {
  const fs::path dir = init();
  for (const char* id : {"sn0", "sn1", "clock"}) {
    EXPECT_NO_THROW({
      dds::Participant p = secure_participant(dir, id);
      EXPECT_TRUE(p.secured()) << id;
    }) << id;
  }
}

TEST_F(KeyMaterialTest, ParticipantsOfOneFolderAuthenticateAndTalkWhereGranted) {
  const fs::path dir = init();
  dds::Participant clock = secure_participant(dir, "clock");
  dds::Participant sn0 = secure_participant(dir, "sn0");
  HeaderReader done(clock, "covernet/step_done", dds::reliable_stream());
  HeaderWriter report(sn0, "covernet/step_done", dds::reliable_stream());
  ASSERT_TRUE(report.wait_for_matched(1, 30s)) << "sn0's step-report writer never matched the clock's reader";
  msg::Header h;
  h.source("sn0-step-report");
  report.write(h);
  EXPECT_EQ(first_sample(done), "sn0-step-report");
}

// Fast DDS takes the governance of every protection profile, and its
// participants still authenticate and talk.
TEST_F(KeyMaterialTest, EveryProtectionProfileAuthenticatesAndTalks) {
  for (ProtectionProfile profile : {ProtectionProfile::encrypt, ProtectionProfile::payload}) {
    const fs::path dir = init(to_string(profile), profile);
    dds::Participant clock = secure_participant(dir, "clock");
    dds::Participant sn0 = secure_participant(dir, "sn0");
    HeaderReader done(clock, "covernet/step_done", dds::reliable_stream());
    HeaderWriter report(sn0, "covernet/step_done", dds::reliable_stream());
    ASSERT_TRUE(report.wait_for_matched(1, 30s)) << to_string(profile);
    msg::Header h;
    h.source("report-" + to_string(profile));
    report.write(h);
    EXPECT_EQ(first_sample(done), "report-" + to_string(profile));
  }
}

TEST_F(KeyMaterialTest, FastDdsRefusesEndpointsOutsideAGrant) {
  const fs::path dir = init();
  dds::Participant sn0 = secure_participant(dir, "sn0");
  EXPECT_THROW(HeaderWriter(sn0, "covernet/clock_tick/sn1", dds::reliable_stream()), dds::DdsError)
      << "only the clock ticks";
  EXPECT_THROW(HeaderReader(sn0, "covernet/envelope/sn1", dds::reliable_stream()), dds::DdsError)
      << "sn0 reads only its own envelopes";
  EXPECT_NO_THROW(HeaderReader(sn0, "covernet/envelope/sn0", dds::reliable_stream()));
  EXPECT_NO_THROW(HeaderWriter(sn0, "covernet/envelope/sn1", dds::reliable_stream()));
}

TEST_F(KeyMaterialTest, AForeignCertificateIsRefusedBeforeFastDdsSeesIt) {
  const fs::path dir = init();
  const fs::path other = init("other");
  for (const char* file : {"identity.pem", "identity.key"}) {
    fs::remove(dir / "sn0" / file);
    fs::copy_file(other / "sn0" / file, dir / "sn0" / file);
  }
  EXPECT_THROW(check_process_files(dir, "sn0"), SecurityError);
  try {
    secure_participant(dir, "sn0");
    ADD_FAILURE() << "a participant was made from another CA's certificate";
  } catch (const dds::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("sn0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace covernet::security
