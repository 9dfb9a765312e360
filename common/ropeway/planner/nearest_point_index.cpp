#include "ropeway/planner/nearest_point_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace covernet::core {

NearestPointIndex::NearestPointIndex(double cell) : cell_(cell > 0.0 ? cell : 1.0) {}

// Columns in plan view (z is always cell 0): the maps lie on terrain, so a
// column holds what a cube would, and a ring is 8 r cells instead of ~24 r^2.
NearestPointIndex::Cell NearestPointIndex::cell_of(Vec3 p) const {
  return {static_cast<std::int64_t>(std::floor(p.x / cell_)),
          static_cast<std::int64_t>(std::floor(p.y / cell_)), 0};
}

std::uint64_t NearestPointIndex::key(std::int64_t x, std::int64_t y, std::int64_t z) {
  const auto part = [](std::int64_t v) { return static_cast<std::uint64_t>(v + (1 << 20)) & 0x1fffffULL; };
  return (part(x) << 42) | (part(y) << 21) | part(z);
}

void NearestPointIndex::add(Vec3 p) {
  const Cell c = cell_of(p);
  if (points_.empty()) {
    lo_ = hi_ = c;
  } else {
    lo_ = {std::min(lo_.x, c.x), std::min(lo_.y, c.y), std::min(lo_.z, c.z)};
    hi_ = {std::max(hi_.x, c.x), std::max(hi_.y, c.y), std::max(hi_.z, c.z)};
  }
  cells_[key(c.x, c.y, c.z)].push_back(points_.size());
  points_.push_back(p);
}

double NearestPointIndex::unseen_distance(Vec3 at, Cell c, std::int64_t ring) const {
  const auto gap = [&](double v, std::int64_t cell) {
    const double lo = static_cast<double>(cell - ring) * cell_;
    const double hi = static_cast<double>(cell + ring + 1) * cell_;
    return std::min(v - lo, hi - v);
  };
  // Rounding in floor() can put `at` a hair outside its cell: never below ring · cell.
  // Columns: a point outside them is at least its plan-view gap away.
  return std::max(static_cast<double>(ring) * cell_, std::min(gap(at.x, c.x), gap(at.y, c.y)));
}

std::size_t NearestPointIndex::nearest(Vec3 at, std::size_t except) const {
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::size_t best = kNone;
  double best_d = 0.0;
  const Cell c = cell_of(at);
  const std::int64_t max_ring =
      std::max({std::abs(c.x - lo_.x), std::abs(c.x - hi_.x), std::abs(c.y - lo_.y), std::abs(c.y - hi_.y),
                std::abs(c.z - lo_.z), std::abs(c.z - hi_.z)});
  for (std::int64_t ring = 0; ring <= max_ring; ++ring) {
    for (std::int64_t z = std::max(c.z - ring, lo_.z); z <= std::min(c.z + ring, hi_.z); ++z) {
      for (std::int64_t y = std::max(c.y - ring, lo_.y); y <= std::min(c.y + ring, hi_.y); ++y) {
        const bool y_face = std::abs(z - c.z) == ring || std::abs(y - c.y) == ring;
        for (std::int64_t x = std::max(c.x - ring, lo_.x); x <= std::min(c.x + ring, hi_.x); ++x) {
          if (!y_face && std::abs(x - c.x) != ring) {
            x = std::max(x, c.x + ring - 1);  // jump over the shell's inside
            continue;
          }
          const auto it = cells_.find(key(x, y, z));
          if (it == cells_.end()) continue;
          for (std::size_t id : it->second) {
            if (id == except) continue;
            const double d = distance(at, points_[id]);
            if (best == kNone || d < best_d || (d == best_d && id < best)) {
              best = id;
              best_d = d;
            }
          }
        }
      }
    }
    // Anything outside the rings searched so far is at least as far as the
    // nearest face of their box of cells (which is at least ring · cell away).
    if (best != kNone && best_d < unseen_distance(at, c, ring)) break;
  }
  return best;
}

}  // namespace covernet::core
