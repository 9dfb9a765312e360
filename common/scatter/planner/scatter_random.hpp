#pragma once
// The random numbers of seed 002, shared by the Fig. 5 experiment and the
// scatter mission so that both draw the same landings: counter-based seeds,
// and normal / uniform draws built on the generator's raw bits (unlike
// std::normal_distribution, the same on every standard library).

#include <cstddef>
#include <cstdint>
#include <random>

#include <Eigen/Core>

namespace covernet::core {

std::uint64_t splitmix64(std::uint64_t x);

// A pair of independent standard-normal draws (Box-Muller), two generator calls.
Eigen::Vector2d standard_normal_pair(std::mt19937_64& rng);

// Uniform in [0, n) by rejection; n > 0.
std::size_t uniform_index(std::mt19937_64& rng, std::size_t n);

// The seed of trial `trial`'s landing draws; the random method's choices use
// scatter_choice_seed of it.
std::uint64_t scatter_trial_seed(std::uint64_t seed, int trial);
std::uint64_t scatter_choice_seed(std::uint64_t trial_seed);

// Landing draw z of drop `sensor` (0-based) in trial `trial`: the sensor-th
// pair of that trial's stream, so any process can draw it from (seed, sensor)
// alone, whichever drone drops it, and the mission equals experiment trial 0.
Eigen::Vector2d scatter_landing_draw(std::uint64_t seed, std::size_t sensor, int trial = 0);

}  // namespace covernet::core
