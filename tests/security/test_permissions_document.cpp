// A permissions grant as Fast DDS 2.9 reads it: its times in the host's local
// time. A grant init writes is valid at once in every time zone.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <ctime>
#include <optional>
#include <string>

#include "security/permissions_document.hpp"
#include "security/security_error.hpp"

namespace covernet::security {
namespace {

// Sets TZ for one test and puts the old value back.
class TimeZone {
 public:
  explicit TimeZone(const char* tz) {
    if (const char* old = std::getenv("TZ")) old_ = old;
    ::setenv("TZ", tz, 1);
    ::tzset();
  }
  ~TimeZone() {
    if (old_) {
      ::setenv("TZ", old_->c_str(), 1);
    } else {
      ::unsetenv("TZ");
    }
    ::tzset();
  }
  TimeZone(const TimeZone&) = delete;
  TimeZone& operator=(const TimeZone&) = delete;

 private:
  std::optional<std::string> old_;
};

PermissionsGrant grant_of(const Validity& v) {
  return {"sn0", "CN=sn0,O=covernet", v, {}, {{"covernet/envelope/*"}, {"covernet/envelope/sn0"}}};
}

TEST(PermissionsDocument, TimesAreReadInTheHostsLocalTimeAsFastDdsDoes) {
  const std::time_t t = 1800000000;
  const std::string xml = permissions_xml(grant_of({t, t + 86400}));
  {
    TimeZone utc("UTC0");
    EXPECT_EQ(read_grant_terms(xml).validity.not_before, t);
  }
  TimeZone west("WEST8");  // UTC-8: the written UTC time is 8 hours later there
  const GrantTerms terms = read_grant_terms(xml);
  EXPECT_EQ(terms.validity.not_before, t + 8 * 3600);
  EXPECT_EQ(terms.subject, "CN=sn0,O=covernet");
}

TEST(PermissionsDocument, AFreshGrantIsValidNowInEveryTimeZone) {
  const std::time_t now = std::time(nullptr);
  const std::string xml = permissions_xml(grant_of(grant_validity_for(validity_for_days(now, 30))));
  for (const char* tz : {"UTC0", "WEST12", "EAST-14", "WEST5"}) {
    TimeZone zone(tz);
    const Validity v = read_grant_terms(xml).validity;
    EXPECT_LE(v.not_before, now) << tz;
    EXPECT_GE(v.not_after, now + 29 * 86400) << tz;
  }
}

TEST(PermissionsDocument, AGrantAllowsItsTopicsAndDeniesTheRest) {
  const std::string xml = permissions_xml(grant_of({0, 86400}));
  EXPECT_THAT(xml, ::testing::HasSubstr("<grant name=\"sn0\">"));
  EXPECT_THAT(xml, ::testing::HasSubstr("<topic>covernet/envelope/*</topic>"));
  EXPECT_THAT(xml, ::testing::HasSubstr("<not_before>1970-01-01T00:00:00</not_before>"));
  EXPECT_THAT(xml, ::testing::HasSubstr("</allow_rule>\n      <default>DENY</default>"));
}

TEST(PermissionsDocument, ADocumentWithoutSubjectOrValidityIsNamedSo) {
  EXPECT_THROW(read_grant_terms("<dds/>"), SecurityError);
  try {
    read_grant_terms("<subject_name>CN=a,O=covernet</subject_name><not_before>soon</not_before>");
    FAIL();
  } catch (const SecurityError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("<not_before> 'soon' is no date and time"));
  }
}

}  // namespace
}  // namespace covernet::security
