#include "ropeway/planner/centre_index.hpp"

#include <limits>

namespace covernet::core {

CentreIndex::CentreIndex(const std::vector<Vec3>& centres, double cell) : grid_(centres, cell) {}

std::size_t CentreIndex::nearest(Vec3 p) const {
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::size_t best = kNone;
  double best_d2 = 0.0;
  const std::int64_t last = grid_.last_ring(p);
  for (std::int64_t ring = 0; ring <= last; ++ring) {
    grid_.for_each_in_ring(p, ring, [&](std::size_t c, double d2) {
      if (best == kNone || d2 < best_d2 || (d2 == best_d2 && c < best)) {
        best = c;
        best_d2 = d2;
      }
    });
    // Every unseen centre is farther than the clearance, so it can neither
    // beat nor tie the best.
    const double clear = grid_.ring_clearance(p, ring);
    if (best != kNone && clear * clear > best_d2) break;
  }
  return best;
}

}  // namespace covernet::core
