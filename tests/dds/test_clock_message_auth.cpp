// The clock key's MACs: a tick or step report verifies under the key it was
// signed with and under no other, and changing any field breaks it.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "covernet.h"
#include "dds/clock_message_auth.hpp"
#include "dds/mac_key.hpp"

namespace {
namespace cdds = covernet::dds;
namespace msg = covernet::msg;

cdds::MacKey fixed_key() {
  return *cdds::MacKey::from_hex("000102030405060708090a0b0c0d0e0f101112131415161718191a1b1c1d1e1f");
}

msg::ClockTick some_tick() {
  msg::ClockTick t;
  t.step(40);
  t.sim_time(20.0);
  t.previous_step(38);
  t.revision(1);
  t.active({"sn0", "gn0"});
  msg::VouchedEnvelope v;
  v.from("gn0");
  v.seq(17);
  v.sha256().fill(0x5a);
  t.vouched({v, v});
  t.vouched().at(1).seq(18);
  return t;
}

msg::StepDone some_report() {
  msg::StepDone d;
  d.source("sn0");
  d.step(40);
  d.next_event_step(41);
  msg::SentEnvelope e;
  e.to("gn0");
  e.seq(9);
  e.sha256().fill(0x3c);
  d.sent({e});
  d.counters().generated(3);
  msg::RejectionCount r;
  r.reason("forged_ack");
  r.count(1);
  d.counters().rejections({r});
  d.mscr(0.25);
  return d;
}

TEST(MacKey, DerivesHmacSha256OfTheLabel) {
  // Python: hmac.new(bytes(range(32)), b"sn0", hashlib.sha256).hexdigest()
  EXPECT_EQ(fixed_key().derive("sn0").hex(),
            "9d90154b4c75ef99bea358ac261f39d5d70c50c69e51defd294b40b6b47d195a");
  EXPECT_NE(fixed_key().derive("sn0").hex(), fixed_key().derive("sn1").hex());
}

TEST(MacKey, HexRoundTripsAndRefusesWhatIsNoKey) {
  const cdds::MacKey k = cdds::MacKey::random();
  ASSERT_TRUE(cdds::MacKey::from_hex(k.hex() + "\n"));
  EXPECT_EQ(cdds::MacKey::from_hex(k.hex())->hex(), k.hex());
  EXPECT_FALSE(cdds::MacKey::from_hex(""));
  EXPECT_FALSE(cdds::MacKey::from_hex(k.hex().substr(1)));
  EXPECT_FALSE(cdds::MacKey::from_hex(std::string(64, 'g')));
  EXPECT_NE(cdds::MacKey::random().hex(), k.hex());
}

TEST(ClockMessageAuth, ATickVerifiesOnlyForItsRecipientsKey) {
  const cdds::MacKey sn0 = fixed_key().derive("sn0");
  msg::ClockTick t = some_tick();
  EXPECT_FALSE(cdds::verify(t, "sn0", sn0)) << "unsigned";
  cdds::sign(t, "sn0", sn0);
  EXPECT_TRUE(cdds::verify(t, "sn0", sn0));
  EXPECT_FALSE(cdds::verify(t, "sn0", fixed_key().derive("gn0")));
  EXPECT_FALSE(cdds::verify(t, "gn0", sn0)) << "the recipient is part of what is signed";
}

TEST(ClockMessageAuth, ChangingAnyFieldOfATickBreaksItsMac) {
  const cdds::MacKey sn0 = fixed_key().derive("sn0");
  const std::vector<std::function<void(msg::ClockTick&)>> changes = {
      [](auto& t) { t.step(t.step() + 1); },
      [](auto& t) { t.sim_time(t.sim_time() + 0.5); },
      [](auto& t) { t.previous_step(0); },
      [](auto& t) { t.stop(true); },
      [](auto& t) { t.revision(t.revision() + 1); },
      [](auto& t) { t.active().push_back("gateway"); },
      [](auto& t) { t.vouched().at(0).seq(3); },
      [](auto& t) { t.vouched().at(0).from("sn1"); },
      [](auto& t) { t.vouched().at(1).sha256()[31] ^= 1; },
      [](auto& t) { t.vouched().pop_back(); },
      [](auto& t) { std::swap(t.vouched().at(0), t.vouched().at(1)); },
  };
  for (std::size_t i = 0; i < changes.size(); ++i) {
    msg::ClockTick t = some_tick();
    cdds::sign(t, "sn0", sn0);
    changes[i](t);
    EXPECT_FALSE(cdds::verify(t, "sn0", sn0)) << "change " << i;
  }
}

// The digests are in the canonical form as their 32 raw bytes, after the
// sender's (or recipient's) length-prefixed id and the big-endian seq.
TEST(ClockMessageAuth, TheCanonicalFormEndsATickWithItsVouchedEnvelopes) {
  msg::ClockTick t = some_tick();
  t.vouched().pop_back();
  std::string tail;
  for (char c : std::string{0, 0, 0, 0, 0, 0, 0, 1}) tail += c;  // one entry
  for (char c : std::string{0, 0, 0, 0, 0, 0, 0, 3}) tail += c;  // "gn0".size()
  tail += "gn0";
  for (char c : std::string{0, 0, 0, 0, 0, 0, 0, 17}) tail += c;  // seq
  tail += std::string(32, static_cast<char>(0x5a));               // SHA-256
  const std::string canonical = cdds::canonical_bytes(t, "sn0");
  ASSERT_GE(canonical.size(), tail.size());
  EXPECT_EQ(canonical.substr(canonical.size() - tail.size()), tail);
  EXPECT_EQ(canonical.substr(8, 22), "covernet/clock_tick/v2") << "the label names the encoding's version";
}

TEST(ClockMessageAuth, ChangingAnyFieldOfAStepReportBreaksItsMac) {
  const cdds::MacKey sn0 = fixed_key().derive("sn0");
  const std::vector<std::function<void(msg::StepDone&)>> changes = {
      [](auto& d) { d.source("sn1"); },
      [](auto& d) { d.step(41); },
      [](auto& d) { d.next_event_step(1000); },
      [](auto& d) { d.finished(true); },
      [](auto& d) { d.sent().clear(); },
      [](auto& d) { d.sent().at(0).to("gateway"); },
      [](auto& d) { d.sent().at(0).seq(10); },
      [](auto& d) { d.sent().at(0).sha256()[0] ^= 1; },
      [](auto& d) { d.counters().generated(4); },
      [](auto& d) { d.counters().rejections().at(0).count(0); },
      [](auto& d) { d.mscr(1.0); },
      [](auto& d) { d.mac().at(0) ^= 1; },
  };
  for (std::size_t i = 0; i < changes.size(); ++i) {
    msg::StepDone d = some_report();
    cdds::sign(d, sn0);
    ASSERT_TRUE(cdds::verify(d, sn0));
    changes[i](d);
    EXPECT_FALSE(cdds::verify(d, sn0)) << "change " << i;
  }
}

}  // namespace
