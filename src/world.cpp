#include "heptaplan/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace heptaplan {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// A link segment with its bounding box, for cheap rejection of far obstacle edges.
struct Probe {
  Segment s;
  double xlo, xhi, ylo, yhi;

  explicit Probe(const Segment& seg)
      : s(seg),
        xlo(std::min(seg.a.x(), seg.b.x())),
        xhi(std::max(seg.a.x(), seg.b.x())),
        ylo(std::min(seg.a.y(), seg.b.y())),
        yhi(std::max(seg.a.y(), seg.b.y())) {}

  // Squared gap between the probe's box and the box of edge pq: a lower bound on the squared
  // distance between the link and the edge.
  double gap2(const Vec2& p, const Vec2& q) const {
    const double dx = std::max({0.0, std::min(p.x(), q.x()) - xhi, xlo - std::max(p.x(), q.x())});
    const double dy = std::max({0.0, std::min(p.y(), q.y()) - yhi, ylo - std::max(p.y(), q.y())});
    return dx * dx + dy * dy;
  }
};

// A bounding box grown vertex by vertex, to skip the containment scan for far points.
struct Bounds {
  double xlo = inf, xhi = -inf, ylo = inf, yhi = -inf;

  void add(const Vec2& v) {
    xlo = std::min(xlo, v.x());
    xhi = std::max(xhi, v.x());
    ylo = std::min(ylo, v.y());
    yhi = std::max(yhi, v.y());
  }
  bool has(const Vec2& v) const {
    return xlo <= v.x() && v.x() <= xhi && ylo <= v.y() && v.y() <= yhi;
  }
};

// min(best, distance from the probe to the polygon). Edges whose box is farther than best are
// skipped; a link that reaches inside either crosses an edge or starts inside.
double polygon_distance(const Probe& probe, const Polygon& p, double best) {
  const auto& v = p.vertices;
  Bounds bounds;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) {
    const Vec2& q = v[(i + 1) % n];
    bounds.add(q);
    if (probe.gap2(v[i], q) <= best * best) best = std::min(best, distance(probe.s, {v[i], q}));
  }
  return best > 0 && bounds.has(probe.s.a) && contains(p, probe.s.a) ? 0.0 : best;
}

// Whether the probe comes within distance r of the polygon (touching counts).
bool polygon_within(const Probe& probe, const Polygon& p, double r) {
  const auto& v = p.vertices;
  Bounds bounds;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) {
    const Vec2& q = v[(i + 1) % n];
    bounds.add(q);
    if (probe.gap2(v[i], q) <= r * r && distance(probe.s, {v[i], q}) <= r) return true;
  }
  return bounds.has(probe.s.a) && contains(p, probe.s.a);
}

// min(best, distance to the nearest obstacle); obstacles known to be farther than best are
// skipped, so a small best is cheap.
double nearest(const Segment& s, const World& world, double best) {
  for (const Circle& c : world.circles) best = std::min(best, distance(s, c));
  const Probe probe(s);
  for (const Polygon& p : world.polygons) {
    if (best <= 0) break;
    best = polygon_distance(probe, p, best);
  }
  return best;
}

// Whether some obstacle comes within distance r of the segment; stops at the first.
bool within(const Segment& s, const World& world, double r) {
  for (const Circle& c : world.circles)
    if (distance(s, c) <= r) return true;
  const Probe probe(s);
  return std::any_of(world.polygons.begin(), world.polygons.end(),
                     [&](const Polygon& p) { return polygon_within(probe, p, r); });
}

// Calls f(k, link segment) for each link in turn (forward kinematics without a buffer);
// stops when f returns false.
template <class F>
void for_each_link(const Robot& robot, std::span<const double> theta, F&& f) {
  Vec2 p = robot.base;
  double phi = 0.0;
  for (int k = 0; k < robot.dof(); ++k) {
    phi += theta[k];
    const Vec2 q = p + robot.links[k].length * Vec2(std::cos(phi), std::sin(phi));
    if (!f(k, Segment{p, q})) return;
    p = q;
  }
}

}  // namespace

double distance_to_world(const Segment& segment, const World& world) {
  return nearest(segment, world, inf);
}

void link_clearances(const Robot& robot, const World& world, std::span<const double> theta,
                     std::span<double> out) {
  for_each_link(robot, theta, [&](int k, const Segment& s) {
    out[k] = nearest(s, world, inf) - robot.links[k].radius;
    return true;
  });
}

double arm_clearance(const Robot& robot, const World& world, std::span<const double> theta) {
  double clearance = inf;
  for_each_link(robot, theta, [&](int k, const Segment& s) {
    // Only obstacles nearer than the current minimum (plus this link's radius) can matter.
    const double r = robot.links[k].radius;
    clearance = std::min(clearance, nearest(s, world, clearance + r) - r);
    return true;
  });
  return clearance;
}

bool arm_collides(const Robot& robot, const World& world, std::span<const double> theta) {
  bool hit = false;
  for_each_link(robot, theta, [&](int k, const Segment& s) {
    hit = within(s, world, robot.links[k].radius);
    return !hit;
  });
  return hit;
}

}  // namespace heptaplan
