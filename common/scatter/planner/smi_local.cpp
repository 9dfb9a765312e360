#include "scatter/planner/smi_local.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

namespace covernet::core {

namespace {

// Batches this large (the first step's every node) are split over two threads.
constexpr std::size_t kParallelNodes = 20000;
// Below this many right-hand sides a column-by-column solve beats the
// blocked one, which packs the whole triangle on every call.
constexpr std::size_t kBlockedSolveFrom = 16;

void solve_lower(const IncrementalCholesky& l, Eigen::MatrixXd& b) {
  if (static_cast<std::size_t>(b.cols()) >= kBlockedSolveFrom || l.size() == 0) {
    l.solve_lower_in_place(b);
    return;
  }
  const auto tri = l.lower().triangularView<Eigen::Lower>();
  for (Eigen::Index j = 0; j < b.cols(); ++j) {
    auto col = b.col(j);
    tri.solveInPlace(col);
  }
}

// out(r, j) = K(from[ids[r]], to[j]) for j < count, by the vectorised exp.
template <class Point>
void fill_kernel(const RbfKernel& kernel, const std::vector<ScatterPoint>& from,
                 const std::vector<std::size_t>& ids, std::size_t count, const Point& to,
                 Eigen::MatrixXd& out) {
  const auto rows = static_cast<Eigen::Index>(ids.size());
  out.resize(rows, static_cast<Eigen::Index>(count));
  for (Eigen::Index j = 0; j < out.cols(); ++j) {
    const ScatterPoint& p = to(static_cast<std::size_t>(j));
    for (Eigen::Index r = 0; r < rows; ++r)
      out(r, j) = (from[ids[static_cast<std::size_t>(r)]] - p).squaredNorm();
  }
  out = (out.array() * (-0.5 / (kernel.gamma * kernel.gamma))).exp().max(kernel.floor).matrix();
}

}  // namespace

std::optional<std::string> smi_locality_problem(const SmiLocality& locality) {
  if (!(locality.tolerance >= 0.0 && locality.tolerance < 1.0)) {
    return "SMI tolerance must be a number in [0, 1) (0: exact)";
  }
  if (locality.from_candidates < 1) return "SMI local-from must be at least 1 candidate";
  return std::nullopt;
}

double smi_neighbourhood_radius(const RbfKernel& kernel, double tolerance) {
  if (!(tolerance > 0.0) || tolerance <= kernel.floor) return std::numeric_limits<double>::infinity();
  return kernel.gamma * std::sqrt(2.0 * std::log(1.0 / tolerance));
}

bool smi_is_local(const SmiLocality& locality, const RbfKernel& kernel, std::size_t candidates) {
  return candidates >= locality.from_candidates &&
         std::isfinite(smi_neighbourhood_radius(kernel, locality.tolerance));
}

LocalSmiVariances::LocalSmiVariances(const std::vector<ScatterPoint>& candidates, const RbfKernel& kernel,
                                     const std::vector<ScatterPoint>& nodes, double radius, double cell)
    : candidates_(candidates),
      kernel_(kernel),
      nodes_(&nodes),
      reach_(radius + cell * std::sqrt(0.5)),
      cell_(cell),
      buckets_(candidates, kernel.gamma),
      seen_taken_(candidates.size(), 0) {
  if (!(radius > 0.0) || !std::isfinite(radius)) throw std::invalid_argument("LocalSmiVariances: bad radius");
  if (!(cell > 0.0) || !std::isfinite(cell)) throw std::invalid_argument("LocalSmiVariances: bad cell side");
  if (nodes.empty()) throw std::invalid_argument("LocalSmiVariances: no nodes");
  double x1 = nodes.front().x(), y1 = nodes.front().y();
  x0_ = x1;
  y0_ = y1;
  for (const auto& p : nodes) {
    x0_ = std::min(x0_, p.x());
    y0_ = std::min(y0_, p.y());
    x1 = std::max(x1, p.x());
    y1 = std::max(y1, p.y());
  }
  nx_ = static_cast<long>((x1 - x0_) / cell_) + 1;
  ny_ = static_cast<long>((y1 - y0_) / cell_) + 1;
  cells_.resize(static_cast<std::size_t>(nx_ * ny_));
  node_cell_.reserve(nodes.size());
  node_placed_.assign(nodes.size(), 1.0);
  node_others_.assign(nodes.size(), 1.0);
  node_var_all_.assign(nodes.size(), 1.0);
  node_weight_.assign(nodes.size(), 0.0);
  node_nearest_.assign(nodes.size(), 0);
  node_u_version_.assign(nodes.size(), 0);
  node_a_version_.assign(nodes.size(), 0);
  for (const auto& p : nodes) {
    const long ix = std::min(nx_ - 1, static_cast<long>((p.x() - x0_) / cell_));
    const long iy = std::min(ny_ - 1, static_cast<long>((p.y() - y0_) / cell_));
    node_cell_.push_back(static_cast<std::size_t>(iy * nx_ + ix));
  }
}

ScatterPoint LocalSmiVariances::centre(std::size_t index) const {
  const auto i = static_cast<long>(index);
  return {x0_ + (static_cast<double>(i % nx_) + 0.5) * cell_,
          y0_ + (static_cast<double>(i / nx_) + 0.5) * cell_};
}

std::size_t LocalSmiVariances::nearest_unselected(const ScatterGp& gp, const ScatterPoint& p) const {
  const std::size_t c = buckets_.nearest(p, [&](std::size_t i) { return !gp.selected(i); });
  if (c == PointBuckets::npos) throw std::logic_error("LocalSmiVariances: every candidate is selected");
  return c;
}

void LocalSmiVariances::sync_taken(const ScatterGp& gp) {
  if (gp.candidates().size() != candidates_.size())
    throw std::logic_error("LocalSmiVariances: another candidate set");
  if (taken_.size() + gp.unselected().size() == candidates_.size()) return;
  // Candidates only ever leave U, so the log only grows; several taken since
  // the last call are logged in index order.
  for (std::size_t c = 0; c < candidates_.size(); ++c) {
    if (!seen_taken_[c] && gp.selected(c)) {
      seen_taken_[c] = 1;
      taken_.push_back(c);
    }
  }
}

void LocalSmiVariances::refresh(Cell& cell, std::size_t index, const ScatterGp& gp) {
  const ScatterPoint mid = centre(index);
  if (!cell.built) {
    std::vector<std::size_t> near;
    buckets_.within(mid, reach_, near);
    for (const std::size_t c : near) {
      if (!gp.selected(c)) cell.u_ids.push_back(c);
    }
    cell.u0_ids = cell.u_ids;
    for (std::size_t r = 0; r < cell.u0_ids.size(); ++r) {
      cell.u_pos0.push_back(r);
      cell.xs.push_back(candidates_[cell.u0_ids[r]].x());
      cell.ys.push_back(candidates_[cell.u0_ids[r]].y());
    }
    for (auto* values : {&cell.xs, &cell.ys}) {
      std::sort(values->begin(), values->end());
      values->erase(std::unique(values->begin(), values->end()), values->end());
    }
    for (const std::size_t c : cell.u0_ids) {
      const auto at = [](const std::vector<double>& v, double x) {
        return static_cast<std::uint32_t>(std::lower_bound(v.begin(), v.end(), x) - v.begin());
      };
      cell.xi.push_back(at(cell.xs, candidates_[c].x()));
      cell.yi.push_back(at(cell.ys, candidates_[c].y()));
    }
    Eigen::MatrixXd k;
    fill_kernel(
        kernel_, candidates_, cell.u_ids, cell.u_ids.size(),
        [&](std::size_t j) -> const ScatterPoint& { return candidates_[cell.u_ids[j]]; }, k);
    cell.u = IncrementalCholesky(std::move(k));
    cell.taken_seen = taken_.size();
    cell.built = true;
    ++cell.u_version;
    ++cell.a_version;
  }
  // U near the cell only loses members, A near it only gains them (in
  // landing order), which keeps every node's local delta non-increasing.
  for (; cell.taken_seen < taken_.size(); ++cell.taken_seen) {
    const std::size_t c = taken_[cell.taken_seen];
    const auto it = std::lower_bound(cell.u_ids.begin(), cell.u_ids.end(), c);
    if (it == cell.u_ids.end() || *it != c) continue;
    const auto slot = static_cast<Eigen::Index>(it - cell.u_ids.begin());
    const auto nu = static_cast<Eigen::Index>(cell.u_ids.size());
    // Row `slot` of K_uu^-1 = L^-T (L^-1 e_slot).
    const Eigen::VectorXd& v = unit_solve(cell, slot);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(nu);
    x.tail(nu - slot) = v;
    cell.u.lower().transpose().triangularView<Eigen::Upper>().solveInPlace(x);
    Eigen::VectorXd row = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(cell.u0_ids.size()));
    for (Eigen::Index k = 0; k < nu; ++k) {
      const auto at =
          std::lower_bound(cell.u0_ids.begin(), cell.u0_ids.end(), cell.u_ids[static_cast<std::size_t>(k)]);
      row(static_cast<Eigen::Index>(at - cell.u0_ids.begin())) = x(k);
    }
    cell.removal_pcc.push_back(v.squaredNorm());
    cell.removal_row.push_back(std::move(row));
    cell.u.remove(slot);
    cell.u_ids.erase(it);
    cell.u_pos0.erase(cell.u_pos0.begin() + slot);
    cell.unit_slot.clear();
    cell.unit_solve.clear();
    ++cell.u_version;
  }
  const auto& placed = gp.placed();
  const double reach2 = reach_ * reach_;
  for (; cell.placed_seen < placed.size(); ++cell.placed_seen) {
    const ScatterPoint& a = placed[cell.placed_seen];
    if ((a - mid).squaredNorm() > reach2) continue;
    Eigen::VectorXd cross(static_cast<Eigen::Index>(cell.a_ids.size()));
    for (std::size_t i = 0; i < cell.a_ids.size(); ++i)
      cross(static_cast<Eigen::Index>(i)) = kernel_(placed[cell.a_ids[i]], a);
    // Dependent here means dependent in A as well would have kept it out;
    // the same rule keeps this factor positive definite.
    if (cell.a.append_unless_dependent(cross, kernel_(a, a), kMinConditionalVariance)) {
      cell.a_ids.push_back(cell.placed_seen);
      ++cell.a_version;
    }
  }
}

void LocalSmiVariances::update_cell(std::size_t index, const ScatterGp& gp, const std::size_t* ids,
                                    std::size_t count, const std::size_t* positions) {
  Cell& cell = cells_[index];
  refresh(cell, index, gp);
  // A node's variances change only with its cell's sets or with its nearest
  // candidate, which changes only when that candidate is taken.
  // s2_{p|A_p} changes only with A near the cell.
  // A node computed before some removals from its cell catches up by their
  // rank-one steps, unless its nearest candidate was among them.
  std::vector<std::size_t> stale_others, behind, stale_placed;
  for (std::size_t j = 0; j < count; ++j) {
    const std::size_t id = ids[positions[j]];
    if (node_u_version_[id] == 0 || gp.selected(node_nearest_[id])) {
      stale_others.push_back(id);
    } else if (node_u_version_[id] != cell.u_version) {
      behind.push_back(id);
    }
    if (node_a_version_[id] != cell.a_version) stale_placed.push_back(id);
  }
  if (!stale_others.empty()) evaluate_others(cell, gp, stale_others);
  if (!behind.empty()) catch_up_others(cell, behind);
  if (!stale_placed.empty()) evaluate_placed(cell, gp, stale_placed);
  nodes_computed_ += stale_others.size();
  for (const std::size_t id : stale_others) node_u_version_[id] = cell.u_version;
  for (const std::size_t id : behind) node_u_version_[id] = cell.u_version;
  for (const std::size_t id : stale_placed) node_a_version_[id] = cell.a_version;
}

const Eigen::VectorXd& LocalSmiVariances::unit_solve(Cell& cell, Eigen::Index slot) {
  const auto found = std::find(cell.unit_slot.begin(), cell.unit_slot.end(), slot);
  if (found != cell.unit_slot.end())
    return cell.unit_solve[static_cast<std::size_t>(found - cell.unit_slot.begin())];
  // L^-1 e_slot is zero above slot, so only the trailing block takes part.
  const Eigen::Index m = cell.u.size() - slot;
  Eigen::VectorXd e = Eigen::VectorXd::Zero(m);
  e(0) = 1.0;
  cell.u.lower().block(slot, slot, m, m).triangularView<Eigen::Lower>().solveInPlace(e);
  cell.unit_slot.push_back(slot);
  cell.unit_solve.push_back(std::move(e));
  return cell.unit_solve.back();
}

double LocalSmiVariances::others_given(Cell& cell, std::size_t nearest, double var_all, double weight) {
  // s2_{p|N\c} = s2_{p|N} + s_c^2 / P_cc (P = K_NN^-1, s = P k_N(p)), and
  // N \ c = N when c is not near the cell.
  const auto it = std::lower_bound(cell.u_ids.begin(), cell.u_ids.end(), nearest);
  if (it == cell.u_ids.end() || *it != nearest) return std::max(var_all, kMinConditionalVariance);
  const Eigen::VectorXd& v = unit_solve(cell, static_cast<Eigen::Index>(it - cell.u_ids.begin()));
  return std::max(var_all + weight * weight / v.squaredNorm(), kMinConditionalVariance);
}

void LocalSmiVariances::kernel_to_u0(const Cell& cell, const std::vector<std::size_t>& nodes,
                                     Eigen::MatrixXd& out) const {
  const auto rows = static_cast<Eigen::Index>(cell.u0_ids.size());
  if (cell.xs.size() + cell.ys.size() >= cell.u0_ids.size()) {
    fill_kernel(
        kernel_, candidates_, cell.u0_ids, nodes.size(),
        [&](std::size_t j) -> const ScatterPoint& { return (*nodes_)[nodes[j]]; }, out);
    return;
  }
  // exp(-(dx^2 + dy^2) / 2g^2) = exp(-dx^2 / 2g^2) exp(-dy^2 / 2g^2).
  const double scale = -0.5 / (kernel_.gamma * kernel_.gamma);
  const auto nx = static_cast<Eigen::Index>(cell.xs.size()), ny = static_cast<Eigen::Index>(cell.ys.size());
  Eigen::ArrayXXd ex(nx, static_cast<Eigen::Index>(nodes.size())), ey(ny, ex.cols());
  for (Eigen::Index j = 0; j < ex.cols(); ++j) {
    const ScatterPoint& p = (*nodes_)[nodes[static_cast<std::size_t>(j)]];
    for (Eigen::Index i = 0; i < nx; ++i) {
      const double d = cell.xs[static_cast<std::size_t>(i)] - p.x();
      ex(i, j) = d * d;
    }
    for (Eigen::Index i = 0; i < ny; ++i) {
      const double d = cell.ys[static_cast<std::size_t>(i)] - p.y();
      ey(i, j) = d * d;
    }
  }
  ex = (ex * scale).exp();
  ey = (ey * scale).exp();
  out.resize(rows, ex.cols());
  for (Eigen::Index j = 0; j < ex.cols(); ++j) {
    for (Eigen::Index r = 0; r < rows; ++r) {
      const auto i = static_cast<std::size_t>(r);
      out(r, j) = std::max(ex(cell.xi[i], j) * ey(cell.yi[i], j), kernel_.floor);
    }
  }
}

void LocalSmiVariances::evaluate_others(Cell& cell, const ScatterGp& gp,
                                        const std::vector<std::size_t>& nodes) {
  const std::size_t count = nodes.size();
  const auto node = [&](std::size_t j) -> const ScatterPoint& { return (*nodes_)[nodes[j]]; };
  Eigen::MatrixXd k0, w;
  kernel_to_u0(cell, nodes, k0);
  if (cell.u_ids.size() == cell.u0_ids.size()) {
    w.swap(k0);
  } else {
    w.resize(static_cast<Eigen::Index>(cell.u_ids.size()), static_cast<Eigen::Index>(count));
    for (std::size_t r = 0; r < cell.u_ids.size(); ++r)
      w.row(static_cast<Eigen::Index>(r)) = k0.row(static_cast<Eigen::Index>(cell.u_pos0[r]));
  }
  solve_lower(cell.u, w);
  const auto nu = static_cast<Eigen::Index>(cell.u_ids.size());
  for (std::size_t j = 0; j < count; ++j) {
    const std::size_t id = nodes[j];
    const auto col = static_cast<Eigen::Index>(j);
    const double var_all = std::max(1.0 - w.col(col).squaredNorm(), 0.0);
    const std::size_t c = nearest_unselected(gp, node(j));
    double weight = 0.0;
    const auto it = std::lower_bound(cell.u_ids.begin(), cell.u_ids.end(), c);
    if (it != cell.u_ids.end() && *it == c) {
      // s_c = (L^-1 e_c) . (L^-1 k).
      const auto slot = static_cast<Eigen::Index>(it - cell.u_ids.begin());
      weight = unit_solve(cell, slot).dot(w.col(col).tail(nu - slot));
    }
    node_nearest_[id] = c;
    node_var_all_[id] = var_all;
    node_weight_[id] = weight;
    node_others_[id] = others_given(cell, c, var_all, weight);
  }
}

void LocalSmiVariances::catch_up_others(Cell& cell, const std::vector<std::size_t>& nodes) {
  // Removing c* from N: s2_{p|N\c*} = s2_{p|N} + s_c*^2 / P_c*c*, and the
  // nearest candidate's weight becomes s_c - P_cc* s_c* / P_c*c*, with
  // s_c* = (row c* of P) . k_N0(p).
  Eigen::MatrixXd k0;
  kernel_to_u0(cell, nodes, k0);
  for (std::size_t j = 0; j < nodes.size(); ++j) {
    const std::size_t id = nodes[j];
    const std::size_t c = node_nearest_[id];
    const auto at = std::lower_bound(cell.u0_ids.begin(), cell.u0_ids.end(), c);
    const bool near = at != cell.u0_ids.end() && *at == c;
    const auto slot0 = static_cast<Eigen::Index>(at - cell.u0_ids.begin());
    double var_all = node_var_all_[id], weight = node_weight_[id];
    for (std::size_t r = node_u_version_[id] - 1; r < cell.removal_row.size(); ++r) {
      const double s = cell.removal_row[r].dot(k0.col(static_cast<Eigen::Index>(j)));
      var_all += s * s / cell.removal_pcc[r];
      if (near) weight -= cell.removal_row[r](slot0) * s / cell.removal_pcc[r];
    }
    node_var_all_[id] = var_all;
    node_weight_[id] = weight;
    node_others_[id] = others_given(cell, c, var_all, weight);
  }
}

void LocalSmiVariances::evaluate_placed(Cell& cell, const ScatterGp& gp,
                                        const std::vector<std::size_t>& nodes) {
  const std::size_t count = nodes.size();
  const auto node = [&](std::size_t j) -> const ScatterPoint& { return (*nodes_)[nodes[j]]; };
  Eigen::MatrixXd w;
  fill_kernel(kernel_, gp.placed(), cell.a_ids, count, node, w);
  solve_lower(cell.a, w);
  for (std::size_t j = 0; j < count; ++j) {
    node_placed_[nodes[j]] =
        std::max(1.0 - w.col(static_cast<Eigen::Index>(j)).squaredNorm(), kMinConditionalVariance);
  }
}

void LocalSmiVariances::variances(const ScatterGp& gp, const std::vector<std::size_t>& ids,
                                  std::vector<double>& var_placed, std::vector<double>& var_others) {
  sync_taken(gp);
  var_placed.resize(ids.size());
  var_others.resize(ids.size());
  // Group the batch by cell (a counting sort, so each cell's nodes keep the batch order).
  std::vector<std::size_t> start(cells_.size() + 1, 0);
  for (const std::size_t id : ids) ++start[node_cell_.at(id) + 1];
  for (std::size_t c = 0; c < cells_.size(); ++c) start[c + 1] += start[c];
  std::vector<std::size_t> order(ids.size());
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < ids.size(); ++i) order[fill[node_cell_[ids[i]]]++] = i;
  }
  std::vector<std::size_t> busy;
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    if (start[c + 1] > start[c]) busy.push_back(c);
  }
  // Each cell is one thread's alone and writes only its nodes' entries, so
  // the values do not depend on how the cells are shared out.
  const auto run = [&](std::size_t first, std::size_t step) {
    for (std::size_t b = first; b < busy.size(); b += step) {
      const std::size_t c = busy[b];
      update_cell(c, gp, ids.data(), start[c + 1] - start[c], order.data() + start[c]);
    }
  };
  if (ids.size() >= kParallelNodes && std::thread::hardware_concurrency() > 1) {
    std::exception_ptr failure;
    std::thread helper([&] {
      try {
        run(1, 2);
      } catch (...) {
        failure = std::current_exception();
      }
    });
    try {
      run(0, 2);
    } catch (...) {
      helper.join();
      throw;
    }
    helper.join();
    if (failure) std::rethrow_exception(failure);
  } else {
    run(0, 1);
  }
  for (std::size_t i = 0; i < ids.size(); ++i) {
    var_placed[i] = node_placed_[ids[i]];
    var_others[i] = node_others_[ids[i]];
  }
}

std::size_t LocalSmiVariances::cells_built() const {
  std::size_t n = 0;
  for (const auto& c : cells_) n += c.built ? 1 : 0;
  return n;
}

std::size_t LocalSmiVariances::factor_doubles() const {
  std::size_t n = 0;
  for (const auto& c : cells_) {
    n += static_cast<std::size_t>(c.u.size() * c.u.size() + c.a.size() * c.a.size());
  }
  return n;
}

}  // namespace covernet::core
