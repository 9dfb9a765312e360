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

// SMI's expectation rule unless configured (since issue 19's fourth round):
// the cheapest lattice whose Fig. 5 table is within the paired standard error
// of the 1,597-point lattice's in both paper settings, which the cell-by-cell
// expectation confirms as the most accurate rule (docs/reproduction.md).
inline constexpr int kDefaultSmiLatticePoints = 144;

// The rule SMI's expectation takes: the lattice of lattice_points (shift
// lattice_shift) or, with lattice_points 0, quadrature_order^2 Gauss-Hermite
// nodes. Throws std::invalid_argument for a bad size.
std::vector<QuadratureNode> smi_expectation_rule(int lattice_points, std::uint64_t lattice_shift,
                                                 int quadrature_order);

}  // namespace covernet::core
