#include "core/scenario/yaml_reader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "scenario_error_from.hpp"

using covernet::core::ScenarioError;
using covernet::core::ValueRange;
using covernet::core::YamlReader;
using ::testing::HasSubstr;

namespace {

const char* kDoc = R"(
name: demo
count: 3
cameras:
  - id: a
    range: 8
    speed: 1.5
    tags: [x, y]
  - id: b
    range: -3
    spede: 2
)";
}  // namespace

TEST(YamlReader, ReadsRequiredAndOptionalValues) {
  YamlReader root = YamlReader::parse("a: 1.5\nb: hello\nc: true\nn: 7\nv: [1, 2, 3]\n");
  EXPECT_DOUBLE_EQ(root.require<double>("a"), 1.5);
  EXPECT_EQ(root.require<std::string>("b"), "hello");
  EXPECT_TRUE(root.require<bool>("c"));
  EXPECT_EQ(root.require<int>("n"), 7);
  EXPECT_EQ(root.require<std::vector<double>>("v"), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(root.optional<int>("missing", 42), 42);
  EXPECT_TRUE(root.has("a"));
  EXPECT_FALSE(root.has("other"));
  EXPECT_NO_THROW(root.finish());
}

TEST(YamlReader, EmptyValueOfAnOptionalKeyMeansDefault) {
  YamlReader root = YamlReader::parse("speed:\ndwell: ~\n");
  EXPECT_EQ(root.optional<double>("speed", 2.0), 2.0);
  EXPECT_EQ(root.optional<double>("dwell", 0.5), 0.5);
  EXPECT_NO_THROW(root.finish());
}

TEST(YamlReader, ListElementsCarryIndexedPaths) {
  YamlReader root = YamlReader::parse(kDoc);
  auto cameras = root.require_list("cameras");
  ASSERT_EQ(cameras.size(), 2u);
  EXPECT_EQ(cameras[0].path(), "cameras[0]");
  EXPECT_EQ(cameras[0].child("tags").items()[1].path(), "cameras[0].tags[1]");
  EXPECT_EQ(cameras[0].child("tags").items()[1].as<std::string>(), "y");
}

TEST(YamlReader, OutOfRangeNamesKeyAndAllowedRange) {
  YamlReader root = YamlReader::parse(kDoc);
  auto cameras = root.require_list("cameras");
  EXPECT_DOUBLE_EQ(cameras[0].require<double>("range", ValueRange::positive()), 8.0);
  const auto e = scenario_error_from([&] { cameras[1].require<double>("range", ValueRange::positive()); });
  EXPECT_STREQ(e.what(), "cameras[1].range: must be in (0, inf), got -3");
  EXPECT_EQ(e.key_path(), "cameras[1].range");
  EXPECT_EQ(e.line(), 10);
}

TEST(YamlReader, RangeAppliesToEveryListElement) {
  YamlReader root = YamlReader::parse("q: [0.2, 1.5]\n");
  const auto e = scenario_error_from([&] { root.require<std::vector<double>>("q", ValueRange::unit()); });
  EXPECT_STREQ(e.what(), "q[1]: must be in [0, 1], got 1.5");
}

TEST(YamlReader, IntegerRangeOfTheTargetType) {
  YamlReader root = YamlReader::parse("n: -1\nbig: 300\n");
  EXPECT_THAT(scenario_error_from([&] { root.require<unsigned>("n"); }).what(),
              HasSubstr("n: must be in [0, "));
  EXPECT_STREQ(scenario_error_from([&] { root.require<std::uint8_t>("big"); }).what(),
               "big: must be in [0, 255], got 300");
}

TEST(YamlReader, UnknownKeyListsAllowedKeysAndGuesses) {
  YamlReader root = YamlReader::parse(kDoc);
  root.require<std::string>("name");
  root.optional<int>("count", 0);
  for (YamlReader camera : root.require_list("cameras")) {
    camera.require<std::string>("id");
    camera.require<double>("range");
    camera.optional<double>("speed", 1.0);
    camera.optional<std::vector<std::string>>("tags", {});
  }
  const auto e = scenario_error_from([&] { root.finish(); });
  EXPECT_STREQ(e.what(),
               "unknown key 'spede' in cameras[1] (allowed: id, range, speed, tags); did you mean "
               "'speed'?");
  EXPECT_EQ(e.key_path(), "cameras[1].spede");
  EXPECT_EQ(e.line(), 11);
}

TEST(YamlReader, UnknownTopLevelKey) {
  YamlReader root = YamlReader::parse("horizon: 5\nzzz: 1\n");
  root.require<double>("horizon");
  const auto e = scenario_error_from([&] { root.finish(); });
  EXPECT_STREQ(e.what(), "unknown key 'zzz' at top level (allowed: horizon)");
  EXPECT_EQ(e.key_path(), "zzz");
}

TEST(YamlReader, MapsNeverReadAreCheckedToo) {
  // A list element the loader skipped still has its keys checked by finish().
  YamlReader root = YamlReader::parse("items:\n  - {a: 1}\n  - {b: 2}\n");
  auto items = root.require_list("items");
  items[0].require<int>("a");
  items[1].require<int>("b");
  EXPECT_NO_THROW(root.finish());
  YamlReader other = YamlReader::parse("items:\n  - {a: 1}\n");
  other.require_list("items");
  EXPECT_THAT(scenario_error_from([&] { other.finish(); }).what(), HasSubstr("unknown key 'a' in items[0]"));
}

TEST(YamlReader, CopiesAndRepeatedLookupsShareDeclaredKeys) {
  YamlReader root = YamlReader::parse("cam: {range: 1, speed: 2}\n");
  YamlReader first = root.child("cam");
  first.require<double>("range");
  YamlReader again = root.child("cam");  // a fresh reader over the same node
  again.require<double>("speed");
  EXPECT_NO_THROW(root.finish());
}

TEST(YamlReader, AllowDeclaresWithoutReading) {
  YamlReader root = YamlReader::parse("x: 1\nlater: 2\n");
  root.require<int>("x");
  root.allow("later");
  EXPECT_NO_THROW(root.finish());
}

TEST(YamlReader, FinishOnASubtreeChecksOnlyThatSubtree) {
  YamlReader root = YamlReader::parse("a: {k: 1}\nb: {junk: 1}\n");
  YamlReader a = root.child("a");
  a.require<int>("k");
  root.child("b");
  EXPECT_NO_THROW(a.finish());
  EXPECT_THROW(root.finish(), ScenarioError);
}

TEST(YamlReader, MissingKeyIsNamed) {
  YamlReader root = YamlReader::parse("cameras:\n  - id: a\n");
  auto cameras = root.require_list("cameras");
  const auto e = scenario_error_from([&] { cameras[0].require<double>("range"); });
  EXPECT_STREQ(e.what(), "missing required key 'range' in cameras[0]");
  EXPECT_EQ(e.key_path(), "cameras[0].range");
  const auto top = scenario_error_from([&] { root.require<double>("horizon"); });
  EXPECT_STREQ(top.what(), "missing required key 'horizon' at top level");
}

TEST(YamlReader, TypeMismatchesAreNamed) {
  YamlReader root = YamlReader::parse("r: abc\nm: {a: 1}\nl: [1]\nb: maybe\nn: 1.5\ne:\ns: [1]\n");
  EXPECT_STREQ(scenario_error_from([&] { root.require<double>("r"); }).what(),
               "r: expected a number, got 'abc'");
  EXPECT_STREQ(scenario_error_from([&] { root.require<double>("m"); }).what(),
               "m: expected a number, got a map");
  EXPECT_STREQ(scenario_error_from([&] { root.require<std::string>("l"); }).what(),
               "l: expected a string, got a list");
  EXPECT_STREQ(scenario_error_from([&] { root.require<bool>("b"); }).what(),
               "b: expected true or false, got 'maybe'");
  EXPECT_STREQ(scenario_error_from([&] { root.require<int>("n"); }).what(),
               "n: expected an integer, got '1.5'");
  EXPECT_STREQ(scenario_error_from([&] { root.require<double>("e"); }).what(),
               "e: expected a number, got no value");
  EXPECT_STREQ(scenario_error_from([&] { root.child("r").items(); }).what(), "r: expected a list, got 'abc'");
  EXPECT_STREQ(scenario_error_from([&] { root.child("s").require<int>("x"); }).what(),
               "s: expected a map, got a list");
}

TEST(YamlReader, NonFiniteNumbersAreRejected) {
  YamlReader root = YamlReader::parse("a: .inf\nb: .nan\n");
  EXPECT_STREQ(scenario_error_from([&] { root.require<double>("a"); }).what(),
               "a: must be a finite number, got .inf");
  EXPECT_THROW(root.require<double>("b"), ScenarioError);
}

TEST(YamlReader, ChoicesListTheAllowedValues) {
  YamlReader root = YamlReader::parse("repeat: pingpong\n");
  const auto e = scenario_error_from([&] { root.require_choice("repeat", {"none", "loop"}); });
  EXPECT_STREQ(e.what(), "repeat: must be one of none, loop, got 'pingpong'");
  EXPECT_EQ(root.optional_choice("mode", {"a", "b"}, "b"), "b");
}

TEST(YamlReader, FailIsLocatedAtTheNode) {
  YamlReader root = YamlReader::parse("position: [1, 2, 3, 4]\n");
  YamlReader position = root.child("position");
  const auto e = scenario_error_from([&] { position.fail("expected 2 or 3 numbers"); });
  EXPECT_STREQ(e.what(), "position: expected 2 or 3 numbers");
  EXPECT_EQ(e.key_path(), "position");
  EXPECT_EQ(e.line(), 1);
}

TEST(YamlReader, MalformedYamlReportsLine) {
  const auto e = scenario_error_from([] { YamlReader::parse("a: 1\nb: [1, 2\n"); });
  EXPECT_THAT(e.what(), HasSubstr("invalid YAML"));
  EXPECT_GT(e.line(), 0);
}

TEST(YamlReader, UnreadableFileIsAScenarioError) {
  const auto e = scenario_error_from([] { YamlReader::load_file("/nonexistent/covernet/scenario.yaml"); });
  EXPECT_THAT(e.what(), HasSubstr("cannot read scenario file"));
  EXPECT_THAT(e.what(), HasSubstr("No such file"));
}

TEST(YamlReader, EmptyDocumentIsNotAMap) {
  YamlReader root = YamlReader::parse("");
  EXPECT_STREQ(scenario_error_from([&] { root.require<double>("horizon"); }).what(),
               "top level: expected a map, got no value");
}

TEST(YamlReader, MissingKeyHintsAtAMisspelling) {
  YamlReader root = YamlReader::parse("cam: {rnage: 8}\n");
  YamlReader cam = root.child("cam");
  const auto e = scenario_error_from([&] { cam.require<double>("range"); });
  EXPECT_STREQ(e.what(), "missing required key 'range' in cam (is 'rnage' a typo?)");
}

// Why #4: a second `links:` block was ignored silently (yaml-cpp keeps the first).
TEST(YamlReader, DuplicateKeysAreRejectedNamingBothLines) {
  try {
    YamlReader::parse("name: a\nlinks:\n  sn_gn: {loss: 0}\nseed: 1\nlinks:\n  sn_gn: {loss: 0.5}\n");
    ADD_FAILURE() << "duplicate key accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key_path(), "links");
    EXPECT_EQ(e.line(), 5);
    EXPECT_THAT(e.what(), HasSubstr("duplicate key 'links' at lines 2 and 5"));
  }
  try {
    YamlReader::parse("cameras:\n  - id: a\n    range: 1\n    range: 2\n");
    ADD_FAILURE() << "duplicate nested key accepted";
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr("duplicate key 'cameras[0].range' at lines 3 and 4"));
  }
  EXPECT_THROW(YamlReader::parse("a: {x: 1, x: 2}\n"), ScenarioError);
}

TEST(YamlReader, AliasesAreWalkedOnceNotExpanded) {
  // Twenty levels of doubling: 2^20 leaves if walked naively.
  std::string doc = "l0: &l0 [x, x]\n";
  for (int i = 1; i <= 20; ++i) {
    doc += "l" + std::to_string(i) + ": &l" + std::to_string(i) + " [*l" + std::to_string(i - 1) + ", *l" +
           std::to_string(i - 1) + "]\n";
  }
  EXPECT_NO_THROW(YamlReader::parse(doc));
}

// Why #3: `/dev/zero` as a scenario was read without bound.
TEST(YamlReader, AnEndlessFileIsRefusedAtTheSizeBound) {
  try {
    YamlReader::load_file("/dev/zero");
    ADD_FAILURE() << "/dev/zero accepted";
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr("larger than 16 MiB"));
  }
}
