#pragma once
// The camera coverage scenario (docs/model.md#camera-coverage): monitoring points with quotas,
// mobile cameras with a range and a waypoint trajectory, and the horizon T.
// Read from YAML; every bad input is a ScenarioError naming its key. The
// schema is documented in docs/scenarios.md, "Camera scenarios".

#include <string>
#include <vector>

#include "core/coverage/camera_trajectory.hpp"
#include "core/coverage/coverage_functions.hpp"
#include "core/geometry/vec3.hpp"
#include "core/scenario/yaml_reader.hpp"

namespace covernet::core {

struct MonitoringPoint {
  std::string id;
  Vec3 position;
  double quota = 0.0;  // α_u in [0, 1]
};

struct ScenarioCamera {
  std::string id;
  double range = 0.0;  // r, m
  CameraTrajectory trajectory;
};

struct CameraScenario {
  std::string name;
  std::string description;
  double horizon = 0.0;  // T, s
  std::vector<MonitoringPoint> points;
  std::vector<ScenarioCamera> cameras;
  // True if any position was written with a z coordinate.
  bool three_dimensional = false;

  std::vector<Vec3> point_positions() const;
  std::vector<double> quotas() const;
};

inline constexpr const char* kCameraScenarioKind = "camera_coverage";

// Reads the whole document under `root` and rejects unknown keys.
CameraScenario read_camera_scenario(YamlReader root);
CameraScenario parse_camera_scenario(const std::string& yaml_text);
CameraScenario load_camera_scenario(const std::string& path);

struct CoverageResult {
  std::vector<double> coverage;  // C_u in point order
  CoverageScores scores;
};

// Exact C_u for every point and H1–H5 with the points' quotas.
CoverageResult evaluate_camera_scenario(const CameraScenario& scenario);

}  // namespace covernet::core
