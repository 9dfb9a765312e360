#pragma once
// Nearest neighbour among a growing set of points (the merged points of a
// plan being built): a hash grid of plan-view columns searched in rings of
// cells around the query, stopping once no unseen cell can hold anything closer. Ties go to
// the lowest id, exactly like a linear scan.

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/geometry/vec3.hpp"

namespace covernet::core {

class NearestPointIndex {
 public:
  explicit NearestPointIndex(double cell);

  // Ids are 0, 1, 2, ... in insertion order.
  void add(Vec3 p);
  std::size_t size() const { return points_.size(); }
  // The nearest point other than `except` (SIZE_MAX: none).
  std::size_t nearest(Vec3 at, std::size_t except) const;

 private:
  struct Cell {
    std::int64_t x, y, z;
  };
  Cell cell_of(Vec3 p) const;
  // A lower bound on the distance from `at` (in cell c) to any point outside
  // the cells within `ring` of c.
  double unseen_distance(Vec3 at, Cell c, std::int64_t ring) const;
  static std::uint64_t key(std::int64_t x, std::int64_t y, std::int64_t z);

  double cell_;
  std::vector<Vec3> points_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
  Cell lo_{0, 0, 0}, hi_{0, 0, 0};  // occupied cell bounds
};

}  // namespace covernet::core
