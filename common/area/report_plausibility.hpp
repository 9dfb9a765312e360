#pragma once
// What a sensing report can be, given the scenario: an SN makes report k at
// point k of its plan, after at least k+1 sensing hovers, so a report at
// another position, with a later seq or made too early is forged
// (docs/security.md#validation-without-dds-security). Every hop that knows the
// scenario checks this before taking custody of a bundle.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/vec3.hpp"
#include "core/step/bundle.hpp"

namespace covernet::core {

class ReportPlausibility {
 public:
  // plans: each SN's sensing points in visiting order; dt: the step length
  // (a report may be made up to one step ahead of the step that sends it).
  ReportPlausibility(std::map<std::string, std::vector<Vec3>> plans, double sensing_time, double dt,
                     std::string destination);

  // The reason to reject `b` when it arrives at `now` (core/step/rejection.hpp), or nullopt.
  std::optional<std::string> check(const Bundle& b, double now) const;
  bool knows(const std::string& sn) const { return plans_.count(sn) != 0; }

 private:
  std::map<std::string, std::vector<Vec3>> plans_;
  double sensing_time_;
  double dt_;
  std::string destination_;
};

}  // namespace covernet::core
