#include "scatter/planner/scatter_random.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace covernet::core {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

Eigen::Vector2d standard_normal_pair(std::mt19937_64& rng) {
  const double u1 = (static_cast<double>(rng() >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
  const double u2 = static_cast<double>(rng() >> 11) * 0x1.0p-53;          // [0, 1)
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double a = 2.0 * std::numbers::pi * u2;
  return {r * std::cos(a), r * std::sin(a)};
}

std::size_t uniform_index(std::mt19937_64& rng, std::size_t n) {
  const std::uint64_t bound = static_cast<std::uint64_t>(n);
  const std::uint64_t limit =
      std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % bound;
  for (;;) {
    const std::uint64_t x = rng();
    if (x < limit) return static_cast<std::size_t>(x % bound);
  }
}

std::uint64_t scatter_trial_seed(std::uint64_t seed, int trial) {
  return splitmix64(seed ^ splitmix64(static_cast<std::uint64_t>(trial)));
}

std::uint64_t scatter_choice_seed(std::uint64_t trial_seed) { return splitmix64(trial_seed ^ 0x5ca77e7ULL); }

Eigen::Vector2d scatter_landing_draw(std::uint64_t seed, std::size_t sensor, int trial) {
  std::mt19937_64 rng(scatter_trial_seed(seed, trial));
  rng.discard(2 * static_cast<unsigned long long>(sensor));  // each pair takes two calls
  return standard_normal_pair(rng);
}

}  // namespace covernet::core
