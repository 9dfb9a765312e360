#pragma once
// A ropeway ground station's coverage on `covernet/coverage_status` (latest
// value): C_u per monitoring point over [0, t] and H1..H5.

#include <memory>
#include <vector>

#include "core/coverage/coverage_functions.hpp"

namespace covernet::dds {

class Participant;

class CoverageStatusPublisher {
 public:
  explicit CoverageStatusPublisher(const Participant& participant);
  ~CoverageStatusPublisher();
  void publish(double t, const std::vector<double>& coverage, const core::CoverageScores& scores);

 private:
  struct Writer;
  std::unique_ptr<Writer> writer_;
};

}  // namespace covernet::dds
