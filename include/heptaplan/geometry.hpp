// Planar geometry: segments, circles and simple polygons, with the distance and
// intersection queries the collision checks are built from.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace heptaplan {

using Vec2 = Eigen::Vector2d;

// z-component of the 3-D cross product of two plane vectors.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

struct Segment {
  Vec2 a;
  Vec2 b;
};

struct Circle {
  Vec2 center;
  double radius = 0.0;
};

// A simple polygon (convex or not, either winding). Its interior and boundary are solid.
struct Polygon {
  std::vector<Vec2> vertices;
};

struct Box {
  Vec2 lo;
  Vec2 hi;
};

// Euclidean distance from a point to a segment.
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
Box bounding_box(const Polygon& polygon);

// Why a polygon cannot be an obstacle (fewer than 3 distinct vertices, zero area, or a
// boundary that crosses or touches itself), or nullopt when it is a valid simple polygon.
// Repeated consecutive vertices and collinear vertices are fine.
std::optional<std::string> polygon_defect(const Polygon& polygon);

}  // namespace heptaplan
