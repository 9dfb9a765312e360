#include "area/gn_partition.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace covernet::core {

namespace {

void check_counts(int sn_count, int gn_count) {
  if (gn_count < 1 || gn_count > sn_count) {
    throw std::invalid_argument("GN count must be in [1, " + std::to_string(sn_count) + "] (the SNs), got " +
                                std::to_string(gn_count));
  }
}

}  // namespace

SnRun sns_served_by(int gn, int sn_count, int gn_count) {
  check_counts(sn_count, gn_count);
  if (gn < 0 || gn >= gn_count) {
    throw std::invalid_argument("no GN " + std::to_string(gn) + " of " + std::to_string(gn_count));
  }
  const int base = sn_count / gn_count;
  const int longer = sn_count % gn_count;  // GNs 0..longer-1 serve base + 1
  const int first = gn * base + std::min(gn, longer);
  return SnRun{first, first + base + (gn < longer ? 1 : 0)};
}

int gn_serving(int sn, int sn_count, int gn_count) {
  check_counts(sn_count, gn_count);
  if (sn < 0 || sn >= sn_count) {
    throw std::invalid_argument("no SN " + std::to_string(sn) + " of " + std::to_string(sn_count));
  }
  const int base = sn_count / gn_count;
  const int longer = sn_count % gn_count;
  const int in_longer = longer * (base + 1);
  return sn < in_longer ? sn / (base + 1) : longer + (sn - in_longer) / base;
}

}  // namespace covernet::core
