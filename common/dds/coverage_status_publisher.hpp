#pragma once
// A ropeway ground station's coverage on `covernet/coverage_status` (latest
// value): C_u per monitoring point over [0, t] and H1..H5.

#include <vector>

#include "core/coverage/coverage_functions.hpp"
#include "dds/state_writer.hpp"

namespace covernet::msg {
class CoverageStatus;
}

namespace covernet::dds {

class CoverageStatusPublisher {
 public:
  explicit CoverageStatusPublisher(const Participant& participant);
  void publish(double t, const std::vector<double>& coverage, const core::CoverageScores& scores);

 private:
  StateWriter<msg::CoverageStatus> writer_;
};

}  // namespace covernet::dds
