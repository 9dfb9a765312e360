// Envelope conversion for the scatter mission's messages: a command and a
// drop report survive the IDL round trip exactly; a non-finite position is
// refused with a reason, never half-converted.
#include "dds/envelope_conversion.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "covernet.h"

using namespace covernet;

TEST(EnvelopeConversion, ScatterCommandRoundTrips) {
  const core::Envelope e{"ground_station", "uav1", 4, 9.5,
                         core::ScatterCommand{7, 12, core::Vec3{2.0, 2.0, 0.0}}};
  const msg::Envelope wire = dds::to_idl(e, 19);
  EXPECT_EQ(wire.body()._d(), msg::SCATTER_COMMAND_MSG);
  EXPECT_EQ(wire.body().scatter_command().drone(), "uav1");
  std::string error;
  const auto back = dds::from_idl(wire, error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(*back, e);
}

TEST(EnvelopeConversion, DropReportRoundTripsAndRejectsNonFinitePositions) {
  core::Envelope e{"uav0", "ground_station", 2, 5.0,
                   core::DropReport{3, 11, core::Vec3{1.0, 2.0, 0.0}, core::Vec3{1.0 / 3.0, 2.25, 0.0}}};
  std::string error;
  const auto back = dds::from_idl(dds::to_idl(e, 10), error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(*back, e);

  std::get<core::DropReport>(e.payload).landed.x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(dds::from_idl(dds::to_idl(e, 10), error));
  EXPECT_NE(error.find("drop report"), std::string::npos);
}
