// What `security init` writes is what Fast DDS 2.9 takes: participants made
// from one folder with the builtin plugins (PKI-DH, Access-Permissions,
// AES-GCM-GMAC) are created, authenticate each other and exchange a sample on
// a topic their grants allow; a writer or reader outside a grant is refused;
// a certificate of another CA makes participant creation fail, as
// check_process_files says beforehand. Runs inside netns_run.sh.
#include <gtest/gtest.h>
#include <unistd.h>

#include <ctime>
#include <filesystem>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "covernet.h"
#include "covernetPubSubTypes.h"
#include "key_material_fixture.hpp"
#include "security/key_material_layout.hpp"
#include "security/process_files.hpp"

namespace covernet::security {
namespace {

namespace fdds = eprosima::fastdds::dds;
namespace fs = std::filesystem;
using testing::KeyMaterialTest;
constexpr int kDomain = 7;

std::string uri(const fs::path& file) { return "file://" + file.string(); }

fdds::DomainParticipantQos secure_qos(const ProcessFiles& f) {
  fdds::DomainParticipantQos qos;
  auto& p = qos.properties().properties();
  p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", uri(f.identity_ca));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(f.identity_certificate));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", uri(f.private_key));
  p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(f.permissions_ca));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", uri(f.governance));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", uri(f.permissions));
  p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  return qos;
}

// One participant and what it made, deleted in order.
class SecureParticipant {
 public:
  explicit SecureParticipant(const ProcessFiles& files) {
    participant_ =
        fdds::DomainParticipantFactory::get_instance()->create_participant(kDomain, secure_qos(files));
    if (participant_ != nullptr) type_.register_type(participant_);
  }
  ~SecureParticipant() {
    if (participant_ == nullptr) return;
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  SecureParticipant(const SecureParticipant&) = delete;
  SecureParticipant& operator=(const SecureParticipant&) = delete;

  bool created() const { return participant_ != nullptr; }

  fdds::DataWriter* writer(const std::string& topic) {
    fdds::DataWriterQos q = fdds::DATAWRITER_QOS_DEFAULT;
    q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    q.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
    return participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT)
        ->create_datawriter(this->topic(topic), q);
  }
  fdds::DataReader* reader(const std::string& topic) {
    fdds::DataReaderQos q = fdds::DATAREADER_QOS_DEFAULT;
    q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    q.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
    return participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT)
        ->create_datareader(this->topic(topic), q);
  }

 private:
  fdds::Topic* topic(const std::string& name) {
    if (fdds::TopicDescription* t = participant_->lookup_topicdescription(name))
      return static_cast<fdds::Topic*>(t);
    return participant_->create_topic(name, type_.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  }
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::TypeSupport type_{new msg::HeaderPubSubType()};
};

// The first sample `reader` gets within 30 s (authentication and discovery
// of secure participants take a few seconds on a loaded machine).
std::string first_sample(fdds::DataReader* reader) {
  if (!reader->wait_for_unread_message(eprosima::fastrtps::Duration_t(30, 0))) return "(nothing)";
  msg::Header h;
  fdds::SampleInfo info;
  if (reader->take_next_sample(&h, &info) != ReturnCode_t::RETCODE_OK || !info.valid_data) return "(no data)";
  return h.source();
}

TEST_F(KeyMaterialTest, FastDdsCreatesEveryProcessParticipant) {
  const fs::path dir = init();
  for (const char* id : {"sn0", "sn1", "clock"}) {
    SecureParticipant p(layout::process_files(dir, id));
    EXPECT_TRUE(p.created()) << id;
  }
}

TEST_F(KeyMaterialTest, ParticipantsOfOneFolderAuthenticateAndTalkWhereGranted) {
  const fs::path dir = init();
  SecureParticipant clock(layout::process_files(dir, "clock"));
  SecureParticipant sn0(layout::process_files(dir, "sn0"));
  ASSERT_TRUE(clock.created());
  ASSERT_TRUE(sn0.created());
  fdds::DataReader* done = clock.reader("covernet/step_done");
  fdds::DataWriter* report = sn0.writer("covernet/step_done");
  ASSERT_NE(done, nullptr);
  ASSERT_NE(report, nullptr);
  msg::Header h;
  h.source("sn0-step-report");
  ASSERT_TRUE(report->write(&h));
  EXPECT_EQ(first_sample(done), "sn0-step-report");
}

TEST_F(KeyMaterialTest, FastDdsRefusesEndpointsOutsideAGrant) {
  const fs::path dir = init();
  SecureParticipant sn0(layout::process_files(dir, "sn0"));
  ASSERT_TRUE(sn0.created());
  EXPECT_EQ(sn0.writer("covernet/clock_tick/sn1"), nullptr) << "only the clock ticks";
  EXPECT_EQ(sn0.reader("covernet/envelope/sn1"), nullptr) << "sn0 reads only its own envelopes";
  EXPECT_NE(sn0.reader("covernet/envelope/sn0"), nullptr);
  EXPECT_NE(sn0.writer("covernet/envelope/sn1"), nullptr);
}

TEST_F(KeyMaterialTest, AForeignCertificateFailsInFastDdsAsTheCheckSays) {
  const fs::path dir = init();
  const fs::path other = init("other");
  fs::remove(dir / "sn0" / "identity.pem");
  fs::remove(dir / "sn0" / "identity.key");
  fs::copy_file(other / "sn0" / "identity.pem", dir / "sn0" / "identity.pem");
  fs::copy_file(other / "sn0" / "identity.key", dir / "sn0" / "identity.key");
  EXPECT_THROW(check_process_files(dir, "sn0"), SecurityError);
  SecureParticipant sn0(layout::process_files(dir, "sn0"));
  EXPECT_FALSE(sn0.created());
}

}  // namespace
}  // namespace covernet::security

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // The refusals above are expected: keep Fast DDS's error log out of the test output.
  eprosima::fastdds::dds::Log::SetVerbosity(eprosima::fastdds::dds::Log::Kind::Info);
  const int result = RUN_ALL_TESTS();
  eprosima::fastdds::dds::Log::Flush();
  return result;
}
