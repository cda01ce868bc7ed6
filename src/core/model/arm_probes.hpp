// The pieces every arm-versus-world query is made of: the links at a pose as segments with
// boxes, and the per-obstacle steps of each query, written once over a range of obstacle
// indices so that the full scan (world.cpp) and the broad phase (world_index.cpp) run the same
// arithmetic in the same order on the obstacles they both look at.
#pragma once

#include "core/model/geometry_queries.hpp"
#include "core/model/world_queries.hpp"
#include "heptaplan/world.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <vector>

namespace heptaplan::probes {

inline constexpr double inf = std::numeric_limits<double>::infinity();

inline Box bounds_of(const Vec2& a, const Vec2& b) {
  return {std::min(a.x(), b.x()), std::max(a.x(), b.x()), std::min(a.y(), b.y()), std::max(a.y(), b.y())};
}

inline Box bounds_of(const Polygon& p) {
  Box box = Box::empty();
  for (const Vec2& v : p.vertices) box.add(v);
  return box;
}

// A link segment with its box.
struct Probe {
  Segment s;
  Box box;
};

inline Probe probe(const Segment& s) { return {s, bounds_of(s.a, s.b)}; }

// min(best, distance from the probe to polygon p with box pbox). Whatever a box shows to be
// farther than best is skipped; a link that reaches inside crosses an edge or starts inside.
inline double polygon_distance(const Probe& l, const Polygon& p, const Box& pbox, double best) {
  if (l.box.gap2(pbox) > best * best) return best;
  const auto& v = p.vertices;
  for (std::size_t i = 0, n = v.size(); i < n && best > 0; ++i) {
    const Vec2& q = v[(i + 1) % n];
    if (l.box.gap2(bounds_of(v[i], q)) <= best * best) best = std::min(best, distance(l.s, Segment{v[i], q}));
  }
  return best > 0 && pbox.has(l.s.a) && contains(p, l.s.a) ? 0.0 : best;
}

// Whether the probe comes within distance r of polygon p (touching counts).
inline bool polygon_within(const Probe& l, const Polygon& p, const Box& pbox, double r) {
  if (l.box.gap2(pbox) > r * r) return false;
  const auto& v = p.vertices;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) {
    const Vec2& q = v[(i + 1) % n];
    if (l.box.gap2(bounds_of(v[i], q)) <= r * r && distance(l.s, Segment{v[i], q}) <= r) return true;
  }
  return pbox.has(l.s.a) && contains(p, l.s.a);
}

// The links at theta (p_0 = base, p_k = p_{k-1} + l_k e(phi_k)), on the stack up to 64 links:
// the queries are the searches' inner loop and must not allocate.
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

// The per-obstacle steps below take the obstacles as ascending indices into world.circles and
// world.polygons (`Ids`: any range of std::size_t), and a polygon's box as box_of(i).

template <class Ids, class BoxOf>
bool collides_with(const Robot& robot, const World& world, std::span<const Probe> links, const Ids& circles,
                   const Ids& polygons, const BoxOf& box_of) {
  for (std::size_t i : circles)
    for (std::size_t k = 0; k < links.size(); ++k)
      if (distance(links[k].s, world.circles[i]) <= robot.links[k].radius) return true;
  for (std::size_t i : polygons) {
    const Box pbox = box_of(i);
    for (std::size_t k = 0; k < links.size(); ++k)
      if (polygon_within(links[k], world.polygons[i], pbox, robot.links[k].radius)) return true;
  }
  return false;
}

// Obstacles left out must add exactly 0 to the deficit: farther than radius + margin from every link.
template <class Ids, class BoxOf>
ArmDeficit deficit_of(const Robot& robot, const World& world, std::span<const std::vector<Polygon>> pieces,
                      std::span<const Probe> links, double margin, const Ids& circles, const Ids& polygons,
                      const BoxOf& box_of) {
  ArmDeficit out;
  auto add = [&](double signed_clearance) { out.deficit += std::max(0.0, margin - signed_clearance); };
  for (std::size_t i : circles)
    for (std::size_t k = 0; k < links.size(); ++k) {
      // One distance serves both: distance(link, disc) = max(0, signed) and radius >= 0.
      const double signed_clearance = signed_distance(links[k].s, world.circles[i]) - robot.links[k].radius;
      out.collides = out.collides || signed_clearance <= 0;
      add(signed_clearance);
    }
  for (std::size_t i : polygons) {
    const Polygon& p = world.polygons[i];
    const Box pbox = box_of(i);
    for (std::size_t k = 0; k < links.size(); ++k) {
      // The boxes first: a link farther than radius + margin adds nothing.
      const double r = robot.links[k].radius;
      const bool touches = polygon_within(links[k], p, pbox, r);
      out.collides = out.collides || touches;
      if (touches || (margin > 0 && polygon_within(links[k], p, pbox, r + margin)))
        add(signed_distance(links[k].s, pieces[i]) - r);
    }
  }
  return out;
}

// The polygons' part of arm_clearance after the circles gave `clearance`: each polygon is asked
// only for what is nearer than the current minimum (plus the link's radius), in order, as the
// minimum it returns depends on that order to the last bit.
template <class BoxOf>
double polygon_clearance(const Robot& robot, const World& world, std::span<const Probe> links, double clearance,
                         const BoxOf& box_of) {
  for (std::size_t i = 0; i < world.polygons.size(); ++i) {
    const Box pbox = box_of(i);
    for (std::size_t k = 0; k < links.size(); ++k) {
      const double r = robot.links[k].radius;
      clearance = std::min(clearance, polygon_distance(links[k], world.polygons[i], pbox, clearance + r) - r);
    }
  }
  return clearance;
}

}  // namespace heptaplan::probes
