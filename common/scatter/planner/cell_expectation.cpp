#include "scatter/planner/cell_expectation.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

namespace covernet::core {

namespace {
using Polygon = std::vector<Eigen::Vector2d>;

// Gauss-Legendre nodes and weights on [0, 1] (Newton on P_n from the
// Chebyshev guesses).
void gauss_legendre_unit(int n, std::vector<double>& x, std::vector<double>& w) {
  x.assign(static_cast<std::size_t>(n), 0.0);
  w.assign(static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i) {
    double t = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int iter = 0; iter < 100; ++iter) {
      double p0 = 1.0, p1 = t;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * t * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (t * p1 - p0) / (t * t - 1.0);
      const double step = p1 / dp;
      t -= step;
      if (std::abs(step) < 1e-16) break;
    }
    x[static_cast<std::size_t>(i)] = 0.5 * (1.0 - t);
    w[static_cast<std::size_t>(i)] = 1.0 / ((1.0 - t * t) * dp * dp);  // 2 / (...) on [-1, 1], halved
  }
}

// The part of `poly` with a . z <= b (Sutherland-Hodgman, one edge).
Polygon clip(const Polygon& poly, const Eigen::Vector2d& a, double b) {
  Polygon out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& p = poly[i];
    const Eigen::Vector2d& q = poly[(i + 1) % poly.size()];
    const double fp = a.dot(p) - b, fq = a.dot(q) - b;
    if (fp <= 0.0) out.push_back(p);
    if ((fp < 0.0 && fq > 0.0) || (fp > 0.0 && fq < 0.0)) out.push_back(p + (fp / (fp - fq)) * (q - p));
  }
  return out;
}

// Gauss-Legendre on [0, 1] (x, w), and the same graded towards 0 by u = s^3
// (for an integrand with a log singularity at u = 0).
struct GradedRule {
  std::vector<double> x, w;
};

double normal_density(const Eigen::Vector2d& z) {
  return std::exp(-0.5 * z.squaredNorm()) / (2.0 * std::numbers::pi);
}

// Integral of phi(z) g(z) over the triangle (v0, v0 + e1, v0 + e1 + e2), with
// (u, s) in the unit square mapped to v0 + u e1 + u s e2 (|J| = 2 area u);
// graded, u = r^3, when g is singular at v0.
template <class G>
double integrate_triangle(const Eigen::Vector2d& v0, const Eigen::Vector2d& e1, const Eigen::Vector2d& e2,
                          bool graded, const GradedRule& rule, const G& g) {
  const double twice_area = std::abs(e1.x() * e2.y() - e1.y() * e2.x());
  if (twice_area == 0.0) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < rule.x.size(); ++i) {
    const double r = rule.x[i];
    const double u = graded ? r * r * r : r;
    const double du = graded ? 3.0 * r * r : 1.0;
    for (std::size_t j = 0; j < rule.x.size(); ++j) {
      const Eigen::Vector2d z = v0 + u * e1 + u * rule.x[j] * e2;
      sum += rule.w[i] * rule.w[j] * du * u * normal_density(z) * g(z);
    }
  }
  return twice_area * sum;
}

bool inside(const Polygon& poly, const Eigen::Vector2d& z) {
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d e = poly[(i + 1) % poly.size()] - poly[i], d = z - poly[i];
    if (e.x() * d.y() - e.y() * d.x() < 0.0) return false;  // the pieces are counter-clockwise
  }
  return true;
}

// A convex piece (counter-clockwise): fanned from its first vertex, or, with
// placed sensors inside, split between them (bisectors) and each part fanned
// from its sensor with the rule graded there.
template <class G>
double integrate_piece(const Polygon& piece, const std::vector<Eigen::Vector2d>& sensors,
                       const GradedRule& rule, const G& g) {
  std::vector<Eigen::Vector2d> in;
  for (const auto& s : sensors) {
    if (inside(piece, s)) in.push_back(s);
  }
  double sum = 0.0;
  if (in.empty()) {
    for (std::size_t k = 1; k + 1 < piece.size(); ++k) {
      sum += integrate_triangle(piece[0], piece[k] - piece[0], piece[k + 1] - piece[k], false, rule, g);
    }
    return sum;
  }
  for (std::size_t a = 0; a < in.size(); ++a) {
    Polygon part = piece;
    for (std::size_t b = 0; b < in.size() && part.size() >= 3; ++b) {
      if (b == a || in[b] == in[a]) continue;
      // |z - s_a| <= |z - s_b|: 2 (s_b - s_a) . z <= |s_b|^2 - |s_a|^2.
      part = clip(part, 2.0 * (in[b] - in[a]), in[b].squaredNorm() - in[a].squaredNorm());
    }
    if (std::find(in.begin(), in.begin() + static_cast<std::ptrdiff_t>(a), in[a]) !=
        in.begin() + static_cast<std::ptrdiff_t>(a))
      continue;
    for (std::size_t k = 0; k < part.size() && part.size() >= 3; ++k) {
      const Eigen::Vector2d& p = part[k];
      const Eigen::Vector2d& q = part[(k + 1) % part.size()];
      sum += integrate_triangle(in[a], p - in[a], q - p, true, rule, g);
    }
  }
  return sum;
}
}  // namespace

double integrate_over_cells(const ScatterGp& gp, const LandingModel& landing, std::size_t target, int order,
                            double radius, const std::function<double(const ScatterPoint&, std::size_t)>& f) {
  if (order < 1 || order > 64) throw std::invalid_argument("integrate_over_cells: order must be in 1..64");
  if (!(radius > 0.0)) throw std::invalid_argument("integrate_over_cells: radius must be positive");
  const ScatterPoint& t = gp.candidates().at(target);
  const Eigen::Matrix2d l = landing.covariance_factor(t);
  // With alpha 0 the second pivot is zero up to rounding: no 2-D density.
  if (!(std::abs(l.determinant()) > 1e-6 * l.squaredNorm())) {
    throw std::invalid_argument("integrate_over_cells: the landing covariance is singular");
  }
  std::vector<double> x, w;
  gauss_legendre_unit(order, x, w);
  const auto& ids = gp.unselected();
  // Per candidate, its half-planes: |p - c|^2 <= |p - o|^2 with p = t + L z
  // reads 2 (o - c)^T L z <= |o|^2 - |c|^2 - 2 (o - c) . t.
  std::vector<std::vector<std::pair<Eigen::Vector2d, double>>> half_planes(ids.size());
  for (std::size_t a = 0; a < ids.size(); ++a) {
    const ScatterPoint& pc = gp.candidates()[ids[a]];
    for (const std::size_t o : ids) {
      if (o == ids[a]) continue;
      const ScatterPoint& po = gp.candidates()[o];
      const Eigen::Vector2d d = po - pc;
      half_planes[a].emplace_back(2.0 * l.transpose() * d,
                                  po.squaredNorm() - pc.squaredNorm() - 2.0 * d.dot(t));
    }
  }
  // The placed sensors in z: s2_{p|A} -> 0 there, so delta has a log
  // singularity at each, which a piece's rule is graded towards.
  std::vector<Eigen::Vector2d> sensors_z;
  const Eigen::Matrix2d l_inv = l.inverse();
  for (const ScatterPoint& s : gp.placed()) sensors_z.push_back(l_inv * (s - t));
  const GradedRule rule{x, w};
  // The box is cut into unit squares (the density's own scale) so that the
  // rule on each piece sees a density close to a low-degree polynomial.
  const int squares = static_cast<int>(std::ceil(2.0 * radius));
  const double side = 2.0 * radius / squares;
  double total = 0.0;
  for (int sx = 0; sx < squares; ++sx) {
    for (int sy = 0; sy < squares; ++sy) {
      const double x0 = -radius + sx * side, y0 = -radius + sy * side;
      const Polygon square{{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}};
      for (std::size_t a = 0; a < ids.size(); ++a) {
        Polygon piece = square;
        for (const auto& [normal, offset] : half_planes[a]) {
          piece = clip(piece, normal, offset);
          if (piece.size() < 3) break;
        }
        if (piece.size() >= 3)
          total += integrate_piece(piece, sensors_z, rule,
                                   [&](const Eigen::Vector2d& z) { return f(t + l * z, ids[a]); });
      }
    }
  }
  return total;
}

double cell_expected_gain(const ScatterGp& gp, const LandingModel& landing, std::size_t target,
                          SmiObjective objective, int order, double radius) {
  return integrate_over_cells(gp, landing, target, order, radius, [&](const ScatterPoint& p, std::size_t c) {
    const double ratio = gp.variance_given_placed(p) / gp.variance_given_others(p, c);
    return objective == SmiObjective::expected_delta ? 0.5 * std::log(ratio) : ratio;
  });
}

}  // namespace covernet::core
