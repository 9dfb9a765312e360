#pragma once
// Delay-tolerant store-and-forward unit (docs/model.md#delay-tolerant-transport): a sensing report (or a
// camera's observation segment) wrapped
// with a system-wide unique id, its creation time and lifetime.

#include <compare>
#include <cstdint>
#include <limits>
#include <string>

#include <optional>

#include "core/geometry/motion_segment.hpp"
#include "core/geometry/vec3.hpp"

namespace covernet::core {

// (origin, seq) names a bundle everywhere; ordering it gives receivers a
// deterministic processing order.
struct BundleId {
  std::string origin;
  std::uint64_t seq = 0;
  friend auto operator<=>(const BundleId&, const BundleId&) = default;
  friend bool operator==(const BundleId&, const BundleId&) = default;
};

std::string to_string(const BundleId& id);

// What a sensing UAV measured: where, and when the sensing ended.
struct SensingReport {
  Vec3 position;
  double sensed_at = 0.0;
  friend bool operator==(const SensingReport&, const SensingReport&) = default;
};

// What a rope camera saw: it moved along `motion` and saw every point
// strictly closer than `range` (docs/model.md#camera-coverage, docs/model.md#rope-placement).
struct CameraObservation {
  MotionSegment motion;
  double range = 0.0;
  friend bool operator==(const CameraObservation&, const CameraObservation&) = default;
};

struct Bundle {
  BundleId id;
  std::string destination;
  double created = 0.0;
  double lifetime = std::numeric_limits<double>::infinity();
  SensingReport report;                          // a sensing UAV's bundle
  std::optional<CameraObservation> observation;  // set: a rope camera's bundle instead

  bool expired_at(double t) const { return t > created + lifetime; }
  friend bool operator==(const Bundle&, const Bundle&) = default;
};

}  // namespace covernet::core
