#include "core/coverage/camera_scenario.hpp"

#include <map>
#include <optional>
#include <stdexcept>
#include <utility>

#include "core/coverage/coverage_evaluator.hpp"
#include "core/scenario/scenario_error.hpp"

namespace covernet::core {

std::vector<Vec3> CameraScenario::point_positions() const {
  std::vector<Vec3> out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(p.position);
  return out;
}

std::vector<double> CameraScenario::quotas() const {
  std::vector<double> out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(p.quota);
  return out;
}

namespace {

struct Position {
  Vec3 value;
  bool has_z = false;
};

Position read_position(const YamlReader& r) {
  const auto xyz = r.as<std::vector<double>>();
  if (xyz.size() != 2 && xyz.size() != 3) {
    r.fail("expected a position [x, y] or [x, y, z], got " + std::to_string(xyz.size()) + " numbers");
  }
  return {{xyz[0], xyz[1], xyz.size() == 3 ? xyz[2] : 0.0}, xyz.size() == 3};
}

// Ids default to the 1-based index, as the paper numbers its points.
std::string read_id(YamlReader& r, std::size_t index, std::map<std::string, std::string>& seen) {
  std::string id = r.optional<std::string>("id", std::to_string(index + 1));
  if (id.empty()) r.child("id").fail("must not be empty");
  const auto [it, inserted] = seen.emplace(id, r.path());
  if (!inserted) r.child("id").fail("duplicate id '" + id + "' (also " + it->second + ")");
  return id;
}

Waypoint read_waypoint(YamlReader& r, bool& three_dimensional) {
  Waypoint w;
  if (r.is_list()) {
    const Position p = read_position(r);
    w.position = p.value;
    three_dimensional |= p.has_z;
    return w;
  }
  if (!r.is_map()) r.fail("expected a position [x, y] or a map with 'position'");
  const Position p = read_position(r.child("position"));
  w.position = p.value;
  three_dimensional |= p.has_z;
  w.dwell = r.optional<double>("dwell", 0.0, ValueRange::non_negative());
  if (auto speed = r.optional_child("speed")) w.leg_speed = speed->as<double>(ValueRange::positive());
  return w;
}

ScenarioCamera read_camera(YamlReader& r, std::size_t index, std::map<std::string, std::string>& ids,
                           bool& three_dimensional) {
  std::string id = read_id(r, index, ids);
  const double range = r.require<double>("range", ValueRange::positive());
  r.allow("speed");  // read below, once the waypoints tell whether it is needed
  const std::string repeat_text = r.optional_choice("repeat", {"none", "loop", "back_and_forth"}, "none");
  const RepeatMode repeat = *parse_repeat_mode(repeat_text);
  const double start = r.optional<double>("start", 0.0, ValueRange::non_negative());

  YamlReader waypoint_list = r.child("waypoints");
  std::vector<YamlReader> items = waypoint_list.items();
  if (items.empty()) waypoint_list.fail("needs at least one waypoint");
  std::vector<Waypoint> waypoints;
  for (YamlReader& item : items) waypoints.push_back(read_waypoint(item, three_dimensional));

  // A camera that never leaves its single waypoint needs no speed.
  double speed = 1.0;
  if (waypoints.size() > 1) {
    speed = r.require<double>("speed", ValueRange::positive());
  } else {
    speed = r.optional<double>("speed", speed, ValueRange::positive());
  }
  if (repeat == RepeatMode::none && waypoints.back().leg_speed) {
    items.back().child("speed").fail("the last waypoint has no leg after it with repeat: none");
  }
  return {std::move(id), range, CameraTrajectory(std::move(waypoints), speed, repeat, start)};
}

}  // namespace

CameraScenario read_camera_scenario(YamlReader root) {
  CameraScenario s;
  if (auto kind = root.optional_child("kind")) {
    const auto value = kind->as<std::string>();
    if (value != kCameraScenarioKind) {
      kind->fail(std::string("this reader takes kind '") + kCameraScenarioKind + "', got '" + value + "'");
    }
  }
  s.name = root.optional<std::string>("name", "");
  s.description = root.optional<std::string>("description", "");
  s.horizon = root.require<double>("horizon", ValueRange::positive());
  const bool has_default_quota = root.optional_child("default_quota").has_value();
  const double default_quota = root.optional<double>("default_quota", 0.0, ValueRange::unit());

  YamlReader point_list = root.child("points");
  std::vector<YamlReader> points = point_list.items();
  if (points.empty()) point_list.fail("needs at least one monitoring point");
  std::map<std::string, std::string> point_ids;
  for (std::size_t i = 0; i < points.size(); ++i) {
    YamlReader& p = points[i];
    MonitoringPoint point;
    point.id = read_id(p, i, point_ids);
    const Position position = read_position(p.child("position"));
    point.position = position.value;
    s.three_dimensional |= position.has_z;
    if (has_default_quota) {
      point.quota = p.optional<double>("quota", default_quota, ValueRange::unit());
    } else if (p.has("quota")) {
      point.quota = p.require<double>("quota", ValueRange::unit());
    } else {
      throw ScenarioError(
          p.path() + ".quota",
          "missing required key 'quota' in " + p.path() + " (or set 'default_quota' at top level)", p.line());
    }
    s.points.push_back(std::move(point));
  }

  YamlReader camera_list = root.child("cameras");
  std::vector<YamlReader> cameras = camera_list.items();
  if (cameras.empty()) camera_list.fail("needs at least one camera");
  std::map<std::string, std::string> camera_ids;
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    s.cameras.push_back(read_camera(cameras[i], i, camera_ids, s.three_dimensional));
  }

  root.finish();
  return s;
}

CameraScenario parse_camera_scenario(const std::string& yaml_text) {
  return read_camera_scenario(YamlReader::parse(yaml_text));
}

CameraScenario load_camera_scenario(const std::string& path) {
  return read_camera_scenario(YamlReader::load_file(path));
}

CoverageResult evaluate_camera_scenario(const CameraScenario& scenario) {
  CoverageEvaluator evaluator(scenario.point_positions());
  for (std::size_t i = 0; i < scenario.cameras.size(); ++i) {
    const ScenarioCamera& camera = scenario.cameras[i];
    std::vector<MotionSegment> segments;
    try {
      segments = camera.trajectory.segments(scenario.horizon);
    } catch (const std::length_error& e) {
      const std::string path = "cameras[" + std::to_string(i) + "]";
      throw ScenarioError(path, path + ": " + e.what() + "; shorten the horizon or the repetitions");
    }
    evaluator.add_segments(segments, camera.range);
  }
  CoverageResult result;
  result.coverage = evaluator.coverage(scenario.horizon);
  result.scores = evaluate_coverage_functions(result.coverage, scenario.quotas());
  return result;
}

}  // namespace covernet::core
