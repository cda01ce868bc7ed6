// The plane: points, segments, circles and simple polygons. Plain data.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace heptaplan {

using Vec2 = Eigen::Vector2d;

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

// Why a polygon cannot be an obstacle (fewer than 3 distinct vertices, zero area, or a
// boundary that crosses or touches itself), or nullopt when it is a valid simple polygon.
// Repeated consecutive vertices and collinear vertices are fine.
std::optional<std::string> polygon_defect(const Polygon& polygon);

}  // namespace heptaplan
