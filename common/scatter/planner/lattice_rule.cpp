#include "scatter/planner/lattice_rule.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace covernet::core {

namespace {
// The previous Fibonacci number of n, or 0 if n is none (n >= 13).
int previous_fibonacci(int n) {
  int a = 8, b = 13;
  while (b < n) {
    const int next = a + b;
    a = b;
    b = next;
  }
  return b == n ? a : 0;
}

double unit_of(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
}  // namespace

std::optional<std::string> lattice_size_problem(int n) {
  if (n >= 13 && n <= 1'000'000 && previous_fibonacci(n) > 0) return std::nullopt;
  return "lattice size must be a Fibonacci number in 13..1000000 (e.g. 987, 1597, 2584, 4181), got " +
         std::to_string(n);
}

std::vector<QuadratureNode> fibonacci_lattice_normal_2d(int n, std::uint64_t shift) {
  if (const auto problem = lattice_size_problem(n)) throw std::invalid_argument(*problem);
  const int g = previous_fibonacci(n);
  std::uint64_t state = 0x5ca77e7ULL + shift;
  const double s1 = unit_of(splitmix64(state));
  const double s2 = unit_of(splitmix64(state));
  std::vector<QuadratureNode> out;
  out.reserve(static_cast<std::size_t>(n));
  const double w = 1.0 / n;
  for (int i = 0; i < n; ++i) {
    const double u1 = std::fmod(static_cast<double>(i) / n + s1, 1.0);
    const double u2 = std::fmod(static_cast<double>((static_cast<long long>(i) * g) % n) / n + s2, 1.0);
    // 1 - u1 is in (0, 1], so the radius is finite.
    const double r = std::sqrt(-2.0 * std::log(1.0 - u1));
    const double a = 2.0 * std::numbers::pi * u2;
    out.push_back({{r * std::cos(a), r * std::sin(a)}, w});
  }
  return out;
}

std::vector<QuadratureNode> smi_expectation_rule(int lattice_points, std::uint64_t lattice_shift,
                                                 int quadrature_order) {
  if (lattice_points != 0) return fibonacci_lattice_normal_2d(lattice_points, lattice_shift);
  return gauss_hermite_normal_2d(quadrature_order);
}

}  // namespace covernet::core
