#include "core/scenario/scenario_error.hpp"

#include <gtest/gtest.h>

using covernet::core::ScenarioError;

TEST(ScenarioError, CarriesKeyPathAndLine) {
  const ScenarioError e("cameras[1].speed", "cameras[1].speed: must be in (0, inf), got 0", 7);
  EXPECT_EQ(e.key_path(), "cameras[1].speed");
  EXPECT_EQ(e.line(), 7);
  EXPECT_STREQ(e.what(), "cameras[1].speed: must be in (0, inf), got 0");
  EXPECT_EQ(e.located("fig1.yaml"), "fig1.yaml:7: cameras[1].speed: must be in (0, inf), got 0");
}

TEST(ScenarioError, LocatedWithoutLineOmitsIt) {
  const ScenarioError e("", "cannot read scenario file: No such file or directory");
  EXPECT_EQ(e.line(), 0);
  EXPECT_EQ(e.located("x.yaml"), "x.yaml: cannot read scenario file: No such file or directory");
}

TEST(ScenarioError, IsARuntimeError) {
  try {
    throw ScenarioError("horizon", "horizon: bad");
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "horizon: bad");
  }
}
