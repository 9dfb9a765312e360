#pragma once
// SMI's expectation integrated cell by cell: the realised delta of a landing
// p switches where p's nearest unselected candidate changes, so the landing
// plane (in the landing's standard-normal coordinates z, p = target + L z) is
// cut into those candidates' nearest-neighbour (Voronoi) cells, convex
// polygons clipped to |z_i| <= radius and cut by unit squares, and each piece
// is integrated by a Gauss-Legendre rule on its triangles (collapsed, Duffy).
// On a piece the integrand (the normal density times a smooth delta) is
// smooth, so the rule converges fast in its order; the box leaves out less
// than 4 Phi(-radius) of the mass (5e-12 at radius 7). A slow reference for
// the convergence study, not a planner rule: its nodes depend on the state.

#include <cstddef>
#include <functional>

#include "scatter/planner/landing_model.hpp"
#include "scatter/planner/scatter_gp.hpp"
#include "scatter/planner/smi_planner.hpp"

namespace covernet::core {

// sum over U's cells c of the integral of phi(z) f(target + L z, c) over the
// cell (within the box), order x order Gauss-Legendre nodes per triangle.
// Throws std::invalid_argument for a singular landing covariance (alpha 0),
// an order outside 1..64 or a radius that is not positive.
double integrate_over_cells(const ScatterGp& gp, const LandingModel& landing, std::size_t target, int order,
                            double radius, const std::function<double(const ScatterPoint&, std::size_t)>& f);

// E[gain] of a drop aimed at `target` (an unselected candidate), by integrate_over_cells.
double cell_expected_gain(const ScatterGp& gp, const LandingModel& landing, std::size_t target,
                          SmiObjective objective, int order, double radius = 7.0);

}  // namespace covernet::core
