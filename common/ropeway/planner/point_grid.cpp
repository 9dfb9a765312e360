#include "ropeway/planner/point_grid.hpp"

#include <limits>
#include <utility>

namespace covernet::core {

PointGrid::PointGrid(const std::vector<Vec3>& points, double cell) : points_(&points) {
  const std::size_t n = points.size();
  Vec3 lo{0, 0, 0}, hi{0, 0, 0};
  if (n > 0) {
    lo = hi = points[0];
    for (const Vec3& p : points) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
  }
  origin_ = lo;
  cell_ = cell > 0.0 && std::isfinite(cell) ? cell : 1.0;
  // Columns: the maps lie on terrain, so one z cell holds what a stack would.
  hi.z = lo.z;
  const double limit = 8.0 * static_cast<double>(n) + 1024.0;
  for (;;) {
    const auto count = [&](double extent) { return std::floor(extent / cell_) + 1.0; };
    const double cells = count(hi.x - lo.x) * count(hi.y - lo.y) * count(hi.z - lo.z);
    if (cells <= limit) {
      nx_ = static_cast<std::int64_t>(count(hi.x - lo.x));
      ny_ = static_cast<std::int64_t>(count(hi.y - lo.y));
      nz_ = static_cast<std::int64_t>(count(hi.z - lo.z));
      break;
    }
    cell_ *= 1.5;  // a sparse far-flung set: coarser cells, same answers
  }
  const std::size_t cells = static_cast<std::size_t>(nx_ * ny_ * nz_);
  cell_of_.resize(n);
  std::vector<std::size_t> counts(cells, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto idx = [&](double v, double o, std::int64_t m) {
      return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((v - o) / cell_)), 0, m - 1);
    };
    const std::int64_t x = idx(points[i].x, origin_.x, nx_);
    const std::int64_t y = idx(points[i].y, origin_.y, ny_);
    const std::int64_t z = idx(points[i].z, origin_.z, nz_);
    cell_of_[i] = static_cast<std::size_t>((z * ny_ + y) * nx_ + x);
    ++counts[cell_of_[i]];
  }
  cell_start_.assign(cells + 1, 0);
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] = cell_start_[c] + counts[c];
  in_play_in_cell_ = counts;
  items_.resize(n);
  slot_.resize(n);
  std::vector<std::size_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    slot_[i] = fill[cell_of_[i]]++;
    items_[slot_[i]] = i;
  }
  in_play_.assign(n, 1);
  in_play_count_ = n;
}

void PointGrid::remove(std::size_t i) {
  if (in_play_.at(i) == 0) return;
  const std::size_t c = cell_of_[i];
  const std::size_t last = cell_start_[c] + in_play_in_cell_[c] - 1;
  const std::size_t moved = items_[last];
  std::swap(items_[slot_[i]], items_[last]);
  slot_[moved] = slot_[i];
  slot_[i] = last;
  --in_play_in_cell_[c];
  in_play_[i] = 0;
  --in_play_count_;
}

void PointGrid::put_back(std::size_t i) {
  if (in_play_.at(i) != 0) return;
  const std::size_t c = cell_of_[i];
  const std::size_t first_out = cell_start_[c] + in_play_in_cell_[c];
  const std::size_t moved = items_[first_out];
  std::swap(items_[slot_[i]], items_[first_out]);
  slot_[moved] = slot_[i];
  slot_[i] = first_out;
  ++in_play_in_cell_[c];
  in_play_[i] = 1;
  ++in_play_count_;
}

}  // namespace covernet::core
