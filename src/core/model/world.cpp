#include "heptaplan/world.hpp"

#include "core/model/geometry_queries.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace heptaplan {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// An axis-aligned box; gap2 is a lower bound on the squared distance between its contents.
// No default member initialisers: the stack buffer of 64 links below must cost nothing to make.
struct Bounds {
  double xlo, xhi, ylo, yhi;

  static Bounds empty() { return {inf, -inf, inf, -inf}; }

  void add(const Vec2& v) {
    xlo = std::min(xlo, v.x());
    xhi = std::max(xhi, v.x());
    ylo = std::min(ylo, v.y());
    yhi = std::max(yhi, v.y());
  }
  bool has(const Vec2& v) const {
    return xlo <= v.x() && v.x() <= xhi && ylo <= v.y() && v.y() <= yhi;
  }
  double gap2(const Bounds& o) const {
    const double dx = std::max({0.0, o.xlo - xhi, xlo - o.xhi});
    const double dy = std::max({0.0, o.ylo - yhi, ylo - o.yhi});
    return dx * dx + dy * dy;
  }
};

Bounds bounds_of(const Vec2& a, const Vec2& b) {
  return {std::min(a.x(), b.x()), std::max(a.x(), b.x()), std::min(a.y(), b.y()),
          std::max(a.y(), b.y())};
}

Bounds bounds_of(const Polygon& p) {
  Bounds box = Bounds::empty();
  for (const Vec2& v : p.vertices) box.add(v);
  return box;
}

// A link segment with its box.
struct Probe {
  Segment s;
  Bounds box;
};

Probe probe(const Segment& s) { return {s, bounds_of(s.a, s.b)}; }

// min(best, distance from the probe to polygon p with box pbox). Whatever a box shows to be
// farther than best is skipped; a link that reaches inside crosses an edge or starts inside.
double polygon_distance(const Probe& l, const Polygon& p, const Bounds& pbox, double best) {
  if (l.box.gap2(pbox) > best * best) return best;
  const auto& v = p.vertices;
  for (std::size_t i = 0, n = v.size(); i < n && best > 0; ++i) {
    const Vec2& q = v[(i + 1) % n];
    if (l.box.gap2(bounds_of(v[i], q)) <= best * best)
      best = std::min(best, distance(l.s, Segment{v[i], q}));
  }
  return best > 0 && pbox.has(l.s.a) && contains(p, l.s.a) ? 0.0 : best;
}

// Whether the probe comes within distance r of polygon p (touching counts).
bool polygon_within(const Probe& l, const Polygon& p, const Bounds& pbox, double r) {
  if (l.box.gap2(pbox) > r * r) return false;
  const auto& v = p.vertices;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) {
    const Vec2& q = v[(i + 1) % n];
    if (l.box.gap2(bounds_of(v[i], q)) <= r * r && distance(l.s, Segment{v[i], q}) <= r)
      return true;
  }
  return pbox.has(l.s.a) && contains(p, l.s.a);
}

// The links at theta (p_0 = base, p_k = p_{k-1} + l_k e(phi_k)), on the stack up to 64 links:
// the queries below are the searches' inner loop and must not allocate.
class Links {
 public:
  Links(const Robot& robot, std::span<const double> theta) : n_(robot.links.size()) {
    if (n_ > small_.size()) large_.resize(n_);
    Probe* out = data();
    Vec2 p = robot.base;
    double phi = 0.0;
    for (std::size_t k = 0; k < n_; ++k) {
      phi += theta[k];
      const Vec2 q = p + robot.links[k].length * Vec2(std::cos(phi), std::sin(phi));
      out[k] = probe({p, q});
      p = q;
    }
  }
  std::span<const Probe> probes() const { return {data(), n_}; }

 private:
  Probe* data() { return n_ > small_.size() ? large_.data() : small_.data(); }
  const Probe* data() const { return n_ > small_.size() ? large_.data() : small_.data(); }

  std::size_t n_;
  std::array<Probe, 64> small_;
  std::vector<Probe> large_;
};

}  // namespace

double distance_to_world(const Segment& segment, const World& world) {
  const Probe l = probe(segment);
  double best = inf;
  for (const Circle& c : world.circles) best = std::min(best, distance(segment, c));
  for (const Polygon& p : world.polygons) best = polygon_distance(l, p, bounds_of(p), best);
  return best;
}

// The loops run obstacle by obstacle so that each polygon's box is computed once per pose.

void link_clearances(const Robot& robot, const World& world, std::span<const double> theta,
                     std::span<double> out) {
  const auto links = Links(robot, theta);
  const auto probes = links.probes();
  std::fill(out.begin(), out.end(), inf);
  for (const Circle& c : world.circles)
    for (std::size_t k = 0; k < probes.size(); ++k)
      out[k] = std::min(out[k], distance(probes[k].s, c));
  for (const Polygon& p : world.polygons) {
    const Bounds pbox = bounds_of(p);
    for (std::size_t k = 0; k < probes.size(); ++k)
      out[k] = polygon_distance(probes[k], p, pbox, out[k]);
  }
  for (std::size_t k = 0; k < probes.size(); ++k) out[k] -= robot.links[k].radius;
}

double arm_clearance(const Robot& robot, const World& world, std::span<const double> theta) {
  const auto links = Links(robot, theta);
  const auto probes = links.probes();
  double clearance = inf;
  for (const Circle& c : world.circles)
    for (std::size_t k = 0; k < probes.size(); ++k)
      clearance = std::min(clearance, distance(probes[k].s, c) - robot.links[k].radius);
  for (const Polygon& p : world.polygons) {
    const Bounds pbox = bounds_of(p);
    for (std::size_t k = 0; k < probes.size(); ++k) {
      // Only what is nearer than the current minimum (plus this link's radius) can matter.
      const double r = robot.links[k].radius;
      clearance = std::min(clearance, polygon_distance(probes[k], p, pbox, clearance + r) - r);
    }
  }
  return clearance;
}

bool arm_collides(const Robot& robot, const World& world, std::span<const double> theta) {
  const auto links = Links(robot, theta);
  const auto probes = links.probes();
  for (const Circle& c : world.circles)
    for (std::size_t k = 0; k < probes.size(); ++k)
      if (distance(probes[k].s, c) <= robot.links[k].radius) return true;
  for (const Polygon& p : world.polygons) {
    const Bounds pbox = bounds_of(p);
    for (std::size_t k = 0; k < probes.size(); ++k)
      if (polygon_within(probes[k], p, pbox, robot.links[k].radius)) return true;
  }
  return false;
}

std::vector<std::vector<Polygon>> convex_pieces(const World& world) {
  std::vector<std::vector<Polygon>> out;
  for (const Polygon& p : world.polygons) out.push_back(triangulate(p));
  return out;
}

ArmDeficit arm_deficit(const Robot& robot, const World& world, std::span<const std::vector<Polygon>> pieces,
                       std::span<const double> theta, double margin) {
  const auto links = Links(robot, theta);
  const auto probes = links.probes();
  ArmDeficit out;
  auto add = [&](double signed_clearance) { out.deficit += std::max(0.0, margin - signed_clearance); };
  for (const Circle& c : world.circles)
    for (std::size_t k = 0; k < probes.size(); ++k) {
      // One distance serves both: distance(link, disc) = max(0, signed) and radius >= 0.
      const double signed_clearance = signed_distance(probes[k].s, c) - robot.links[k].radius;
      out.collides = out.collides || signed_clearance <= 0;
      add(signed_clearance);
    }
  for (std::size_t i = 0; i < world.polygons.size(); ++i) {
    const Polygon& p = world.polygons[i];
    const Bounds pbox = bounds_of(p);
    for (std::size_t k = 0; k < probes.size(); ++k) {
      // The boxes first: a link farther than radius + margin adds nothing.
      const double r = robot.links[k].radius;
      const bool touches = polygon_within(probes[k], p, pbox, r);
      out.collides = out.collides || touches;
      if (touches || (margin > 0 && polygon_within(probes[k], p, pbox, r + margin)))
        add(signed_distance(probes[k].s, pieces[i]) - r);
    }
  }
  return out;
}

}  // namespace heptaplan
