#include "dds/coverage_status_publisher.hpp"

#include "covernet.h"
#include "dds/topic_names.hpp"

namespace covernet::dds {

CoverageStatusPublisher::CoverageStatusPublisher(const Participant& participant)
    : writer_(participant, topic::coverage_status) {}

void CoverageStatusPublisher::publish(double t, const std::vector<double>& coverage,
                                      const core::CoverageScores& scores) {
  msg::CoverageStatus s;
  s.sim_time(t);
  s.coverage(coverage);
  s.h1(scores.h1_mean);
  s.h2(scores.h2_quota_achieved);
  s.h3(scores.h3_deviation);
  s.h4(scores.h4_uncovered_reduction);
  s.h5(scores.h5_quota_shortfall);
  writer_.write(s);
}

}  // namespace covernet::dds
