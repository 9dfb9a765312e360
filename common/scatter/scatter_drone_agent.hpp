#pragma once
// A scatter drone (docs/model.md#sensor-scattering): waits at its home, and on a ScatterCommand from
// the ground station flies to the target at its speed, drops the sensor there
// (its landing position drawn from the landing model with the draw of (seed,
// sensor number), so it does not matter which drone drops which sensor),
// reports the drop, flies home and reports itself waiting again. It publishes
// its motion as telemetry only when it changes; its next event is the end of
// the current flight, so the clock skips the flight time.

#include <cstdint>
#include <optional>
#include <string>

#include "core/dtn/bundle_store.hpp"
#include "core/geometry/motion_segment.hpp"
#include "core/step/agent.hpp"
#include "core/step/agent_roles.hpp"
#include "core/step/outbox.hpp"
#include "scatter/planner/landing_model.hpp"

namespace covernet::core {

// Telemetry activities of a scatter drone (its role is kScatterDroneRole); the planner commands a
// drone whose latest telemetry says kScatterDroneWaiting.
inline const std::string kScatterDroneWaiting = "waiting";
inline const std::string kScatterDroneOutbound = "to target";
inline const std::string kScatterDroneReturning = "returning";

struct ScatterDroneConfig {
  std::string id;
  std::string ground_station = kGroundStationId;
  LandingModel landing;  // landing.start is the drone's home
  double speed = 1.0;    // m/s
  double dt = 0.5;
  std::uint64_t seed = 1;
};

class ScatterDroneAgent : public Agent {
 public:
  // The store keeps the drone's state across a restart (no bundles).
  ScatterDroneAgent(ScatterDroneConfig config, BundleStore& store);

  const std::string& id() const override { return config_.id; }
  StepOutput step(const StepInput& input) override;
  std::optional<std::uint64_t> resumed_after() const override { return resumed_after_; }

  enum class Phase { waiting, outbound, returning };
  Phase phase() const { return phase_; }
  const MotionSegment& motion() const { return motion_; }
  std::uint64_t drops() const { return drops_; }

 private:
  void start_flight(Phase phase, double t, Vec3 from, Vec3 to, std::uint64_t step);
  void send_telemetry(double t);
  std::string saved_state(std::uint64_t step) const;
  void restore(const std::string& state);

  ScatterDroneConfig config_;
  BundleStore& store_;
  Outbox outbox_;
  Vec3 home_;
  Phase phase_ = Phase::waiting;
  MotionSegment motion_;
  std::uint64_t flight_end_step_ = kNoEvent;  // first step at or after the flight's end
  std::optional<ScatterCommand> command_;     // the drop under way
  std::uint64_t drops_ = 0;
  std::uint64_t rejected_ = 0;
  bool announced_ = false;
  std::optional<std::uint64_t> resumed_after_;
};

}  // namespace covernet::core
