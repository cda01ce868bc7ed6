#include "core/path/gene_model.hpp"

#include "core/model/arm_jacobian.hpp"
#include "core/model/geometry_queries.hpp"
#include "core/model/world_queries.hpp"
#include "core/path/path_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace heptaplan {

namespace {

std::vector<std::vector<PreparedConvex>> prepared_pieces(const World& world) {
  std::vector<std::vector<PreparedConvex>> out;
  for (std::vector<Polygon>& pieces : convex_pieces(world)) {
    out.emplace_back();
    for (Polygon& piece : pieces) out.back().emplace_back(std::move(piece));
  }
  return out;
}

// distance(p, link) - bound - radius >= floor, decided as those operations round it: by squares
// where the two sides differ by more than a relative 1e-9, by the operations themselves (the
// square root of the same distance2) where they do not, so the decisions, and every result, are
// the same bits. The broad phase asks this of every link, obstacle and sample.
bool clear_by(const Vec2& p, const Segment& link, double bound, double radius, double floor) {
  const double d2 = distance2(p, link), reach = bound + radius + floor;
  if (reach > 0 && reach < std::numeric_limits<double>::infinity()) {
    const double r2 = reach * reach;
    if (d2 > r2 * (1 + 1e-9)) return true;
    if (d2 < r2 * (1 - 1e-9)) return false;
  }
  return std::sqrt(d2) - bound - radius >= floor;
}

// A disc that holds the polygon: its bounding box's centre, and a radius enlarged by 1e-12 so
// that rounding never puts a vertex outside it.
std::pair<Vec2, double> bounding_disc(const Polygon& polygon) {
  const Box box = bounding_box(polygon);
  const Vec2 centre(0.5 * (box.xlo + box.xhi), 0.5 * (box.ylo + box.yhi));
  double bound = 0.0;
  for (const Vec2& v : polygon.vertices) bound = std::max(bound, (v - centre).norm());
  return {centre, bound * (1 + 1e-12)};
}

}  // namespace

GeneModel::GeneModel(const Problem& problem, const Options& options, double reach_margin)
    : GeneModel(problem, options, reach_margin, chromosome_family(problem, options)) {}

GeneModel::GeneModel(const Problem& problem, const Options& options, double reach_margin,
                     std::shared_ptr<const LinearFamily> family, int derivatives)
    : problem_(problem),
      pieces_(prepared_pieces(problem.world)),
      family_(std::move(family)),
      per_joint_(family_->genes_per_joint()),
      orders_(static_cast<std::size_t>(std::clamp(derivatives, 0, 3)) + 1) {
  const Robot& robot = problem.robot;
  double reach = 0.0, widest = 0.0;
  for (const Link& link : robot.links) reach += link.length, widest = std::max(widest, link.radius);
  const double limit = reach + widest + reach_margin;
  auto keep = [&](Obstacle o) {
    if ((o.centre - robot.base).norm() - o.bound <= limit) obstacles_.push_back(o);
  };
  for (std::size_t i = 0; i < problem.world.circles.size(); ++i) {
    const Circle& c = problem.world.circles[i];
    keep({i, 0, true, c.center, c.radius});
  }
  for (std::size_t i = 0; i < problem.world.polygons.size(); ++i) {
    const auto [centre, bound] = bounding_disc(problem.world.polygons[i]);
    keep({0, i, false, centre, bound});
  }
  for (const auto& pieces : pieces_) {
    piece_discs_.emplace_back();
    for (const PreparedConvex& piece : pieces) {
      const auto [centre, bound] = bounding_disc(piece.polygon);
      piece_discs_.back().push_back({centre, bound});
    }
  }
  const int n = std::max(2, options.samples);
  for (int i = 0; i < n; ++i) add_sample(static_cast<double>(i) / (n - 1));
}

bool GeneModel::add_sample(double r) {
  if (std::find(r_.begin(), r_.end(), r) != r_.end()) return false;
  r_.push_back(r);
  const int orders = static_cast<int>(orders_);
  for (std::size_t k = 0; k < dof(); ++k)
    for (int d = 0; d < orders; ++d) base_.push_back(family_->base(k, r, d));
  for (int d = 0; d < orders; ++d) shapes_.push_back(family_->shapes(r, d));
  return true;
}

std::span<const double> GeneModel::theta_at(std::span<const double> genes, std::size_t sample,
                                            std::vector<double>& theta) const {
  theta.resize(dof());
  for (std::size_t k = 0; k < dof(); ++k) theta[k] = angle(genes, sample, k);
  return theta;
}

ClearanceGradient GeneModel::clearance_at(const Segment& link, double radius, const Obstacle& o, double cutoff) const {
  if (o.is_circle) return clearance_gradient(link, radius, problem_.world.circles[o.circle]);
  // The least over the pieces, skipping those whose disc shows them no nearer than the best so far.
  ClearanceGradient best{std::numeric_limits<double>::infinity(), Vec2::Zero(), Vec2::Zero()};
  const auto& pieces = pieces_[o.polygon];
  const auto& discs = piece_discs_[o.polygon];
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const double needed = std::min(cutoff, best.clearance);  // a piece at least this clear changes nothing
    if (clear_by(discs[i].centre, link, discs[i].bound, radius, needed)) continue;
    const ClearanceGradient g = clearance_gradient_convex(link, radius, pieces[i], needed);
    if (g.clearance < best.clearance) best = g;
  }
  return best;
}

void GeneModel::add_gradient(std::size_t sample, std::span<const Vec2> points, std::size_t k, const Vec2& da,
                             const Vec2& db, double weight, std::span<double> gradient) const {
  thread_local std::vector<double> by_angle;
  by_angle.resize(k);
  angle_gradient(points, k, da, db, by_angle);
  const ShapeRow& s = shapes(sample);
  for (std::size_t m = 0; m < k; ++m)
    for (std::size_t j = 0; j < s.count; ++j)
      gradient[m * per_joint_ + s.first + j] += weight * s.value[j] * by_angle[m];
}

void GeneModel::contacts(std::span<const double> genes, double cutoff, std::vector<Contact>& out) const {
  out.clear();
  if (obstacles_.empty()) return;
  thread_local std::vector<double> theta;
  thread_local std::vector<Vec2> points;
  points.resize(dof() + 1);
  for (std::size_t i = 0; i < samples(); ++i) {
    joint_points(problem_.robot, theta_at(genes, i, theta), points);
    for (std::size_t k = 1; k <= dof(); ++k) {
      const Segment link{points[k - 1], points[k]};
      const double radius = problem_.robot.links[k - 1].radius;
      for (std::size_t o = 0; o < obstacles_.size(); ++o) {
        if (clear_by(obstacles_[o].centre, link, obstacles_[o].bound, radius, cutoff)) continue;
        const double c = clearance_at(link, radius, obstacles_[o], cutoff).clearance;
        if (c < cutoff) out.push_back({{i, k, o}, c});
      }
    }
  }
}

double GeneModel::clearance(std::span<const double> genes, const Triple& t, std::span<double> gradient) const {
  double value = 0.0;
  clearances(genes, std::span<const Triple>(&t, 1), std::span<double>(&value, 1), gradient);
  return value;
}

void GeneModel::clearances(std::span<const double> genes, std::span<const Triple> triples, std::span<double> values,
                           std::span<double> gradients) const {
  thread_local std::vector<double> theta;
  thread_local std::vector<Vec2> points;  // the poses of the checked points used, (dof + 1) each
  thread_local std::vector<char> posed;
  const std::size_t n = dof() * per_joint_, stride = dof() + 1;
  points.resize(samples() * stride);
  posed.assign(samples(), 0);
  for (std::size_t row = 0; row < triples.size(); ++row) {
    const Triple& t = triples[row];
    const std::span<Vec2> pose(points.data() + t.sample * stride, stride);
    if (!posed[t.sample]) joint_points(problem_.robot, theta_at(genes, t.sample, theta), pose), posed[t.sample] = 1;
    const ClearanceGradient v = clearance_at({pose[t.link - 1], pose[t.link]}, problem_.robot.links[t.link - 1].radius,
                                             obstacles_[t.obstacle], std::numeric_limits<double>::infinity());
    values[row] = v.clearance;
    if (gradients.empty()) continue;
    const std::span<double> g = gradients.subspan(row * n, n);
    std::fill(g.begin(), g.end(), 0.0);
    add_gradient(t.sample, pose, t.link, v.da, v.db, 1.0, g);
  }
}

double GeneModel::penalty(std::span<const double> genes, double target, double level, double& worst,
                          std::span<double> gradient, double give_up) const {
  thread_local std::vector<double> theta;
  thread_local std::vector<Vec2> points;
  points.resize(dof() + 1);
  std::fill(gradient.begin(), gradient.end(), 0.0);
  const bool with_gradient = !gradient.empty();
  double total = 0.0;
  worst = 0.0;
  for (std::size_t i = 0; i < samples(); ++i) {
    if (total > give_up && !with_gradient) return total;  // every term is >= 0
    const auto angles = theta_at(genes, i, theta);
    for (std::size_t k = 0; k < dof(); ++k) {
      const Link& link = problem_.robot.links[k];
      const double above = angles[k] - link.joint_max, below = link.joint_min - angles[k];
      const double excess = above > 0 ? above : below > 0 ? -below : 0.0;  // signed: d(excess^2)/dtheta = 2 excess
      if (excess == 0.0) continue;
      total += excess * excess;
      worst = std::max(worst, std::abs(excess));
      if (with_gradient) {
        const ShapeRow& s = shapes(i);
        for (std::size_t j = 0; j < s.count; ++j) gradient[k * per_joint_ + s.first + j] += 2 * excess * s.value[j];
      }
    }
    if (obstacles_.empty()) continue;
    joint_points(problem_.robot, angles, points);
    for (std::size_t k = 1; k <= dof(); ++k) {
      const Segment link{points[k - 1], points[k]};
      const double radius = problem_.robot.links[k - 1].radius;
      for (const Obstacle& o : obstacles_) {
        if (clear_by(o.centre, link, o.bound, radius, target)) continue;
        const ClearanceGradient v = clearance_at(link, radius, o, std::max(target, level));
        if (v.clearance < level) worst = std::max(worst, level - v.clearance);
        const double deficit = target - v.clearance;
        if (deficit <= 0) continue;
        total += deficit * deficit;
        if (with_gradient) add_gradient(i, points, k, v.da, v.db, -2 * deficit, gradient);
      }
    }
  }
  return total;
}

}  // namespace heptaplan
