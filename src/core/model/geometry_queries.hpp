// Distance and intersection queries on the plane's shapes, which the collision checks are
// built from, and the one axis-aligned box every bounding computation uses.
#pragma once

#include "heptaplan/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

namespace heptaplan {

// z-component of the 3-D cross product of two plane vectors.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// An axis-aligned box. No default member initialisers: the collision checks keep arrays of
// them on the stack, which must cost nothing to make; start from Box::empty().
struct Box {
  double xlo, xhi, ylo, yhi;

  static Box empty() {
    constexpr double inf = std::numeric_limits<double>::infinity();
    return {inf, -inf, inf, -inf};
  }
  // Grows the box to hold the disc of `radius` about p.
  void add(const Vec2& p, double radius = 0.0) {
    xlo = std::min(xlo, p.x() - radius);
    xhi = std::max(xhi, p.x() + radius);
    ylo = std::min(ylo, p.y() - radius);
    yhi = std::max(yhi, p.y() + radius);
  }
  bool has(const Vec2& v) const { return xlo <= v.x() && v.x() <= xhi && ylo <= v.y() && v.y() <= yhi; }
  double width() const { return xhi - xlo; }
  double height() const { return yhi - ylo; }
  // A lower bound on the squared distance between the contents of two boxes.
  double gap2(const Box& o) const {
    const double dx = std::max({0.0, o.xlo - xhi, xlo - o.xhi});
    const double dy = std::max({0.0, o.ylo - yhi, ylo - o.yhi});
    return dx * dx + dy * dy;
  }
};

Box bounding_box(const Polygon& polygon);

// Squared distance from p to s; one division at most, as this sits in the collision loop and
// the search's broad phase.
inline double distance2(const Vec2& p, const Segment& s) {
  const Vec2 d = s.b - s.a;
  const Vec2 w = p - s.a;
  const double t = w.dot(d);
  if (t <= 0) return w.squaredNorm();
  const double len2 = d.squaredNorm();
  if (t >= len2) return (p - s.b).squaredNorm();
  const double c = cross(d, w);
  return c * c / len2;
}

// Euclidean distance from a point to a segment: the square root of distance2.
double distance(const Vec2& p, const Segment& s);
// Distance between two segments (0 when they touch or cross).
double distance(const Segment& s, const Segment& t);
// Distance from a segment to a solid disc (0 when the segment touches or enters it).
double distance(const Segment& s, const Circle& c);
// Distance from a segment to a solid polygon (0 when it touches, crosses or lies inside it).
double distance(const Segment& s, const Polygon& p);

// Signed distances, for measuring how badly a link collides: the minimum over the segment's
// points of the point's signed distance (its distance to the boundary, negative inside). So
// it is the distance when apart, 0 when touching, and minus the depth of the segment's
// deepest point when they overlap.
// A disc: exact.
double signed_distance(const Segment& s, const Circle& c);
// A convex polygon (either winding; repeated or collinear vertices allowed): exact.
double signed_distance_convex(const Segment& s, const Polygon& convex);
// A simple polygon given as convex pieces that tile it (e.g. its triangulation): the minimum
// over the pieces. Exact when apart or touching; when overlapping, minus the deepest
// penetration into any one piece, which is at most the true depth (equal for one piece).
double signed_distance(const Segment& s, std::span<const Polygon> pieces);

// Triangles (counter-clockwise) that tile a simple polygon, by ear clipping after dropping
// repeated and collinear vertices: n - 2 triangles for n remaining vertices.
std::vector<Polygon> triangulate(const Polygon& polygon);

// True when p lies in the interior or on the boundary of the polygon.
bool contains(const Polygon& polygon, const Vec2& p);
// Signed area: positive for counter-clockwise vertices.
double signed_area(const Polygon& polygon);

}  // namespace heptaplan
