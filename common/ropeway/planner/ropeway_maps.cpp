#include "ropeway/planner/ropeway_maps.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace covernet::core {

namespace {
constexpr double kSlopeHeight = 10.5;
constexpr double kFieldDepth = 32.0;

// Millimetres, so the CSV (three decimals) reads back to the same doubles.
double mm(double v) { return std::round(v * 1000.0) / 1000.0; }
Vec3 on_slope(double x, double y) { return {mm(x), mm(y), mm(kSlopeHeight * y / kFieldDepth)}; }
}  // namespace

std::vector<Vec3> ropeway_grid_map() {
  std::vector<Vec3> points;
  for (int j = 0; j <= 8; ++j) {
    for (int i = 0; i <= 10; ++i) {
      if (i == 10 && j == 8) continue;
      points.push_back(on_slope(4.0 * i, 4.0 * j));
    }
  }
  return points;
}

std::vector<Vec3> ropeway_trail_map() {
  constexpr int kSamples = 4000;
  constexpr std::size_t kPoints = 98;
  const auto trail = [](double x) { return 16.0 + 5.0 * std::cos(2.0 * std::numbers::pi * x / 40.0); };
  std::vector<double> xs(kSamples + 1), arc(kSamples + 1, 0.0);
  for (int i = 0; i <= kSamples; ++i) {
    xs[i] = 40.0 * i / kSamples;
    if (i > 0) arc[i] = arc[i - 1] + std::hypot(xs[i] - xs[i - 1], trail(xs[i]) - trail(xs[i - 1]));
  }
  std::vector<Vec3> sparse;
  for (int j = 0; j <= 6; ++j) {
    for (int i = 0; i <= 8; ++i) {
      const double x = 5.0 * i, y = 5.0 * j;
      double gap = 1e300;
      for (int k = 0; k <= kSamples; ++k) gap = std::min(gap, std::hypot(x - xs[k], y - trail(xs[k])));
      if (gap >= 3.0) sparse.push_back(on_slope(x, y));
    }
  }
  const std::size_t columns = (kPoints - sparse.size()) / 2;
  std::vector<Vec3> points;
  std::size_t k = 0;
  for (std::size_t c = 0; c < columns; ++c) {
    const double s = arc.back() * static_cast<double>(c) / static_cast<double>(columns - 1);
    while (k + 1 < arc.size() && arc[k + 1] < s) ++k;
    const std::size_t k1 = std::min(k + 1, arc.size() - 1);
    const double f = arc[k1] > arc[k] ? std::clamp((s - arc[k]) / (arc[k1] - arc[k]), 0.0, 1.0) : 0.0;
    const double x = xs[k] + f * (xs[k1] - xs[k]);
    const double h = 1e-4;
    const double slope = (trail(std::min(x + h, 40.0)) - trail(std::max(x - h, 0.0))) /
                         (std::min(x + h, 40.0) - std::max(x - h, 0.0));
    const double len = std::hypot(1.0, slope);
    const double nx = -slope / len, ny = 1.0 / len;  // unit normal, pointing up-slope
    for (const double side : {-1.0, 1.0}) {
      points.push_back(on_slope(std::clamp(x + side * nx, 0.0, 40.0), trail(x) + side * ny));
    }
  }
  points.insert(points.end(), sparse.begin(), sparse.end());
  return points;
}

std::vector<Vec3> ropeway_jittered_grid(std::size_t n) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-0.5, 0.5);
  const auto side = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
  std::vector<Vec3> points;
  for (std::size_t i = 0; points.size() < n; ++i) {
    const double x = 4.0 * static_cast<double>(i % side) + jitter(rng);
    const double y = 4.0 * static_cast<double>(i / side) + jitter(rng);
    points.push_back({x, y, kSlopeHeight * y / kFieldDepth});
  }
  return points;
}

}  // namespace covernet::core
