#pragma once
// SMI's per-node conditional variances at field scale: a landing node p is
// conditioned on the unselected candidates and the placed sensors near it
// (within the radius beyond which the RBF kernel is below a tolerance)
// instead of on all of them, which the kernel's decay makes accurate but not
// exact. Nodes are grouped in square cells; a cell's two neighbourhoods are
// factorised once and kept up to date as candidates leave U (a row removal)
// and sensors join A (a row append), so a node costs two small solves, and
// a node's variances are kept until its cell's sets or its nearest
// candidate change, so a drop costs only the nodes near it.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scatter/planner/incremental_cholesky.hpp"
#include "scatter/planner/point_buckets.hpp"
#include "scatter/planner/rbf_kernel.hpp"
#include "scatter/planner/scatter_gp.hpp"

namespace covernet::core {

// Chosen by the truncation study (docs/BENCHMARKS.md, "SMI at field scale"):
// the loosest tolerance whose mean per-target error stays inside the
// lattice's own shift noise.
inline constexpr double kDefaultSmiTolerance = 1e-5;
// Below this many candidates SMI conditions on every candidate (the exact
// path, and every published number); from it on, on the neighbourhoods.
inline constexpr std::size_t kDefaultSmiLocalFrom = 1000;

// The side of the cells nodes are grouped in, in kernel lengthscales: larger
// cells share a factor among more nodes but widen every node's neighbourhood.
inline constexpr double kSmiCellSide = 2.0;

struct SmiLocality {
  // Kernel values below this are left out of a node's conditioning sets; 0:
  // never (always exact). Must be in [0, 1).
  double tolerance = kDefaultSmiTolerance;
  // The local formulation applies from this many candidates on (>= 1).
  std::size_t from_candidates = kDefaultSmiLocalFrom;
};

// Why the settings are unusable, or nothing.
std::optional<std::string> smi_locality_problem(const SmiLocality& locality);

// R with K(R) = tolerance, gamma sqrt(2 ln(1 / tolerance)): every candidate
// or sensor farther than R from a node has a kernel value below the
// tolerance. Infinite (everything is near) when the tolerance is 0 or at
// most the kernel's floor, which no kernel value falls below.
double smi_neighbourhood_radius(const RbfKernel& kernel, double tolerance);

// Whether SMI takes the local formulation on this many candidates: from
// from_candidates on, and only with a finite radius.
bool smi_is_local(const SmiLocality& locality, const RbfKernel& kernel, std::size_t candidates);

// One run's local variances (the cells' factors follow that run's ScatterGp).
class LocalSmiVariances {
 public:
  // nodes: every landing node the planner may ask about; radius: R above;
  // cell: the side of the cells nodes are grouped in (every candidate within
  // R of a node is within R + cell / sqrt(2) of its cell's centre).
  LocalSmiVariances(const std::vector<ScatterPoint>& candidates, const RbfKernel& kernel,
                    const std::vector<ScatterPoint>& nodes, double radius, double cell);

  // For each node index in ids: s2_{p|A_p} and s2_{p|U_p \ c(p)}, with A_p
  // and U_p the placed sensors and unselected candidates near p's cell and
  // c(p) the unselected candidate nearest p, clamped up to
  // kMinConditionalVariance as the exact path does.
  void variances(const ScatterGp& gp, const std::vector<std::size_t>& ids, std::vector<double>& var_placed,
                 std::vector<double>& var_others);

  // The unselected candidate nearest p (lowest index on a tie), by the index:
  // what ScatterGp::nearest_unselected returns.
  std::size_t nearest_unselected(const ScatterGp& gp, const ScatterPoint& p) const;

  // Nodes whose variances were computed so far (kept ones not counted).
  std::size_t nodes_computed() const { return nodes_computed_; }
  // Cells whose factors exist, and the doubles they hold (memory).
  std::size_t cells_built() const;
  std::size_t factor_doubles() const;

 private:
  struct Cell {
    bool built = false;
    std::vector<std::size_t> u0_ids;  // unselected candidates near the cell when it was built, ascending
    std::vector<std::size_t> u_ids;   // those still unselected
    std::vector<std::size_t> u_pos0;  // where each of u_ids is in u0_ids
    // The distinct coordinates of u0_ids and each one's index into them: on
    // a grid a node's kernel row then takes a few dozen exps, not |u0|.
    std::vector<double> xs, ys;
    std::vector<std::uint32_t> xi, yi;
    IncrementalCholesky u;       // of K over u_ids
    std::size_t taken_seen = 0;  // taken_ entries applied to u
    // Per removal from u since the build: the removed candidate's row of
    // K_uu^-1 just before (over u0_ids, zero off the u of the time) and its
    // diagonal entry, so that a node kept from before catches up by rank-one
    // steps instead of a new solve.
    std::vector<Eigen::VectorXd> removal_row;
    std::vector<double> removal_pcc;
    std::vector<std::size_t> a_ids;  // indices into gp.placed() kept in a, landing order
    IncrementalCholesky a;
    std::size_t placed_seen = 0;  // gp.placed() entries considered for a
    std::uint32_t u_version = 0;  // 1 + removals so far, once built
    std::uint32_t a_version = 0;  // bumped whenever a_ids changes
    // L_u^-1 e_i (rows i.. only) for the slots i asked so far; cleared when u changes.
    std::vector<Eigen::Index> unit_slot;
    std::vector<Eigen::VectorXd> unit_solve;
  };

  void sync_taken(const ScatterGp& gp);
  void refresh(Cell& cell, std::size_t index, const ScatterGp& gp);
  // Brings the cell up to date and recomputes its nodes among ids[positions[..]]
  // whose kept variances are out of date.
  void update_cell(std::size_t index, const ScatterGp& gp, const std::size_t* ids, std::size_t count,
                   const std::size_t* positions);
  void evaluate_others(Cell& cell, const ScatterGp& gp, const std::vector<std::size_t>& nodes);
  // out(r, j) = K(u0_ids[r], nodes[j]).
  void kernel_to_u0(const Cell& cell, const std::vector<std::size_t>& nodes, Eigen::MatrixXd& out) const;
  void catch_up_others(Cell& cell, const std::vector<std::size_t>& nodes);
  const Eigen::VectorXd& unit_solve(Cell& cell, Eigen::Index slot);
  double others_given(Cell& cell, std::size_t nearest, double var_all, double weight);
  void evaluate_placed(Cell& cell, const ScatterGp& gp, const std::vector<std::size_t>& nodes);
  ScatterPoint centre(std::size_t index) const;

  std::vector<ScatterPoint> candidates_;
  RbfKernel kernel_;
  const std::vector<ScatterPoint>* nodes_;
  double reach_;  // R + cell / sqrt(2)
  double cell_;
  double x0_, y0_;
  long nx_, ny_;
  PointBuckets buckets_;
  std::vector<std::size_t> node_cell_;
  // Per node: its variances when last computed, s2_{p|U_p} and the kriging
  // weight of its nearest candidate then (0 if not in U_p), its nearest
  // candidate, and its cell's versions then (0: never computed).
  std::vector<double> node_placed_, node_others_, node_var_all_, node_weight_;
  std::vector<std::size_t> node_nearest_;
  std::vector<std::uint32_t> node_u_version_, node_a_version_;
  std::atomic<std::size_t> nodes_computed_{0};
  std::vector<Cell> cells_;
  std::vector<std::size_t> taken_;  // candidates in the order they were seen selected
  std::vector<char> seen_taken_;
};

}  // namespace covernet::core
