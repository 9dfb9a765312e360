#pragma once
// A quasi-Monte Carlo rule for expectations under N(0, I_2): a Fibonacci
// lattice in the unit square, moved by a Cranley-Patterson shift and mapped
// to the plane by Box-Muller, every point weighted 1/N. Unlike Gauss-Hermite
// it assumes no smoothness, so it converges on the SMI integrand, which jumps
// where a landing's nearest candidate changes; other shifts give error bars.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scatter/planner/gauss_hermite.hpp"

namespace covernet::core {

// Why n cannot be a lattice size (it must be a Fibonacci number >= 13), or nothing.
std::optional<std::string> lattice_size_problem(int n);

// The n-point rule with shift number `shift` (0, 1, ...: independent shifts
// from a fixed generator). Throws std::invalid_argument for a bad n.
std::vector<QuadratureNode> fibonacci_lattice_normal_2d(int n, std::uint64_t shift = 0);

}  // namespace covernet::core
