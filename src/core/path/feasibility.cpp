#include "core/path/feasibility.hpp"

#include "core/model/geometry_queries.hpp"
#include "core/path/chromosome.hpp"
#include "core/path/path_search.hpp"
#include "heptaplan/world.hpp"

#include <algorithm>
#include <cmath>

namespace heptaplan {

bool better(const PathEvaluation& a, const PathEvaluation& b) {
  if (a.feasible != b.feasible) return a.feasible;
  if (a.feasible) return a.distance < b.distance;
  if (a.in_range != b.in_range) return a.in_range;
  if (a.fine != b.fine) return a.fine;
  return a.violation < b.violation;
}

namespace {

// An upper bound on f_1 + ... + f_N for genes within the coefficient range: Simpson's rule has
// positive weights, so f_k <= max sqrt(1 + theta'^2) <= 1 + max |theta'|, and
// |theta'| <= 3|a3| + 4|a4| + 5|a5| + 6|a6| + 7|a7| with a3..a5 from joint_polynomial.
double distance_bound(const Problem& s, const Options& o) {
  const double a = std::max(std::abs(o.path.coefficients.min), std::abs(o.path.coefficients.max));
  double total = 1.0;
  for (std::size_t k = 0; k < s.start.size(); ++k) {
    const double span = std::abs(s.goal[k] - s.start[k]);
    total += 1.0 + 3 * (10 * span + 4 * a) + 4 * (15 * span + 11 * a) + 5 * (6 * span + 9 * a) + 13 * a;
  }
  return total;
}

// An upper bound on the mean clearance deficit: a link's signed distance is at least minus its
// radius and the obstacle's diameter (no point of the link lies deeper than that).
double deficit_bound(const Problem& s, const Options& o) {
  double obstacles = 0.0;
  for (const Polygon& p : s.world.polygons) {
    const Box b = bounding_box(p);
    obstacles += Vec2(b.width(), b.height()).norm();
  }
  for (const Circle& c : s.world.circles) obstacles += 2 * c.radius;
  const auto count = static_cast<double>(s.world.polygons.size() + s.world.circles.size());
  double total = 1.0;
  for (const Link& link : s.robot.links) total += obstacles + count * (o.path.min_clearance + link.radius);
  return total;
}

}  // namespace

PathEvaluator::PathEvaluator(const Problem& problem, const Options& options)
    : problem_(problem),
      options_(options),
      samples_(static_cast<std::size_t>(std::max(2, options.samples))),
      index_(problem.world),
      pieces_(convex_pieces(problem.world)),
      intervals_(simpson_intervals(options.samples)),
      offset_(distance_bound(problem, options)),
      coarse_offset_(offset_ + deficit_bound(problem, options)),
      out_of_range_offset_(coarse_offset_ + deficit_bound(problem, options)) {
  const int n = std::max(2, options.samples);
  for (int i = 0; i < n; ++i) {
    r_.push_back(static_cast<double>(i) / (n - 1));
    basis_.push_back(chromosome::basis_at(r_.back()));
  }
}

bool PathEvaluator::add_sample(double r) {
  if (std::find(r_.begin(), r_.end(), r) != r_.end()) return false;
  r_.push_back(r);
  basis_.push_back(chromosome::basis_at(r));
  return true;
}

PathEvaluation PathEvaluator::operator()(std::span<const double> genes) const {
  const Robot& robot = problem_.robot;
  const auto n = static_cast<std::size_t>(robot.dof());
  const double margin = options_.path.min_clearance;
  thread_local std::vector<double> theta;  // the angles at every checked point, row by row
  theta.resize(n * basis_.size());
  PathEvaluation e;
  double excess = 0.0;
  for (std::size_t i = 0; i < basis_.size(); ++i) {
    for (std::size_t k = 0; k < n; ++k) {
      const double q = chromosome::angle(basis_[i], problem_, genes, k);
      const Link& link = robot.links[k];
      excess += std::max(0.0, link.joint_min - q) + std::max(0.0, q - link.joint_max);
      theta[i * n + k] = q;
    }
  }
  e.in_range = excess == 0.0;
  if (!e.in_range) {
    e.violation = excess / static_cast<double>(basis_.size());
    return e;
  }
  // Collisions coarse to fine: every kCoarse-th checked point first; a path that collides
  // there is ranked by that deficit alone (collision_level 0), which costs a fraction of the
  // full pass; only a path clear at the coarse points is measured at all of them.
  bool contact = false;
  double deficit = 0.0;
  std::size_t counted = 0;
  auto pass = [&](bool coarse) {
    for (std::size_t i = 0; i < basis_.size(); ++i) {
      if ((i % kCoarse == 0 && i < samples_) != coarse) continue;
      const ArmDeficit d =
          arm_deficit(robot, index_, pieces_, std::span<const double>(theta.data() + i * n, n), margin);
      deficit += d.deficit;
      contact = contact || d.collides;
      ++counted;
    }
  };
  if (!problem_.world.empty()) {
    pass(true);
    e.fine = !contact && deficit == 0.0;
    if (e.fine) pass(false);
  }
  e.violation = deficit / static_cast<double>(std::max<std::size_t>(counted, 1));
  e.feasible = deficit == 0.0 && !contact;
  if (e.feasible) {
    for (std::size_t k = 0; k < problem_.start.size(); ++k)
      e.distance += travel_distance(chromosome::row(problem_, genes, k), intervals_);
  }
  return e;
}

}  // namespace heptaplan
