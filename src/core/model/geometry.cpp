#include "core/model/geometry_queries.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

namespace heptaplan {

namespace {

// > 0 when c is left of the directed line a -> b, 0 when collinear.
double orient(const Vec2& a, const Vec2& b, const Vec2& c) { return cross(b - a, c - a); }

// For p known to be collinear with s: whether it lies within the segment.
bool within(const Segment& s, const Vec2& p) {
  return std::min(s.a.x(), s.b.x()) <= p.x() && p.x() <= std::max(s.a.x(), s.b.x()) &&
         std::min(s.a.y(), s.b.y()) <= p.y() && p.y() <= std::max(s.a.y(), s.b.y());
}

bool opposite(double u, double v) { return (u > 0 && v < 0) || (u < 0 && v > 0); }

// True when the closed segments share at least one point.
bool intersect(const Segment& s, const Segment& t) {
  const double d1 = orient(t.a, t.b, s.a), d2 = orient(t.a, t.b, s.b);
  const double d3 = orient(s.a, s.b, t.a), d4 = orient(s.a, s.b, t.b);
  if (opposite(d1, d2) && opposite(d3, d4)) return true;
  return (d1 == 0 && within(t, s.a)) || (d2 == 0 && within(t, s.b)) || (d3 == 0 && within(s, t.a)) ||
         (d4 == 0 && within(s, t.b));
}

bool on_boundary(const Segment& edge, const Vec2& p) { return orient(edge.a, edge.b, p) == 0 && within(edge, p); }

// Whether every vertex lies within tiny_area / |c0 cf| of the line through c0 and the vertex
// cf farthest from it.
bool flat(const std::vector<Vec2>& c, double tiny_area) {
  std::size_t far = 0;
  for (std::size_t i = 1; i < c.size(); ++i)
    if ((c[i] - c[0]).squaredNorm() > (c[far] - c[0]).squaredNorm()) far = i;
  for (const Vec2& p : c)
    if (std::abs(orient(c[0], c[far], p)) > tiny_area) return false;
  return true;
}

// The first pair of non-adjacent edges that cross or touch. Adjacent edges need no test: one
// that folds back over its neighbour (with n >= 4, as flat polygons are caught before) puts a
// vertex on a non-adjacent edge. Edge i joins c[i] and c[i + 1]; keep maps c's indices to the
// caller's, for the message.
std::optional<std::string> self_intersection(const std::vector<Vec2>& c, const std::vector<std::size_t>& keep) {
  const std::size_t n = c.size();
  auto edge = [&](std::size_t i) { return Segment{c[i], c[(i + 1) % n]}; };
  auto name = [&](std::size_t i) { return std::to_string(keep[i]) + "-" + std::to_string(keep[(i + 1) % n]); };
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing vertex
      if (intersect(edge(i), edge(j)))
        return "self-intersecting: edge " + name(i) + " crosses edge " + name(j) + " (0-based vertex indices)";
    }
  }
  return std::nullopt;
}

}  // namespace

double distance(const Vec2& p, const Segment& s) { return std::sqrt(distance2(p, s)); }

double distance(const Segment& s, const Segment& t) {
  if (intersect(s, t)) return 0.0;
  // Disjoint segments: the closest pair always involves an endpoint of one of them.
  return std::sqrt(std::min({distance2(s.a, t), distance2(s.b, t), distance2(t.a, s), distance2(t.b, s)}));
}

double distance(const Segment& s, const Circle& c) { return std::max(0.0, distance(c.center, s) - c.radius); }

double distance(const Segment& s, const Polygon& p) {
  // A segment that enters the polygon without an endpoint inside must cross an edge, and one
  // with an endpoint inside either crosses an edge or lies inside: one endpoint test suffices.
  if (contains(p, s.a)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = p.vertices.size();
  for (std::size_t i = 0; i < n && best > 0; ++i)
    best = std::min(best, distance(s, Segment{p.vertices[i], p.vertices[(i + 1) % n]}));
  return best;
}

double signed_distance(const Segment& s, const Circle& c) { return distance(c.center, s) - c.radius; }

double signed_distance_convex(const Segment& s, const Polygon& convex) {
  const double apart = distance(s, convex);
  if (apart > 0) return apart;
  // Overlapping: inside a convex polygon the signed distance is the largest signed distance to
  // an edge's line, so along the segment it is a maximum of lines in t, and its minimum over
  // [0, 1] lies at an end or where two lines cross. Outside, that maximum is positive, so the
  // minimum found is inside.
  // Lines as (value at t = 0, slope), on the stack: this sits in the search's inner loop.
  const auto& v = convex.vertices;
  const double turn = signed_area(convex) > 0 ? 1.0 : -1.0;
  constexpr std::size_t kStack = 16;
  std::array<std::pair<double, double>, kStack> small;
  std::vector<std::pair<double, double>> large(v.size() > kStack ? v.size() : 0);
  std::pair<double, double>* lines = v.size() > kStack ? large.data() : small.data();
  std::size_t count = 0;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) {
    const Vec2 e = v[(i + 1) % n] - v[i];
    const double length = e.norm();
    if (length == 0) continue;
    const Vec2 outward = turn * Vec2(e.y(), -e.x()) / length;
    lines[count++] = {outward.dot(s.a - v[i]), outward.dot(s.b - s.a)};
  }
  auto at = [&](double t) {
    double m = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < count; ++i) m = std::max(m, lines[i].first + t * lines[i].second);
    return m;
  };
  double best = std::min(at(0.0), at(1.0));
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t j = i + 1; j < count; ++j) {
      const double ds = lines[i].second - lines[j].second;
      if (ds == 0) continue;
      const double t = (lines[j].first - lines[i].first) / ds;
      if (t > 0 && t < 1) best = std::min(best, at(t));
    }
  return std::min(best, 0.0);
}

double signed_distance(const Segment& s, std::span<const Polygon> pieces) {
  double best = std::numeric_limits<double>::infinity();
  for (const Polygon& piece : pieces) best = std::min(best, signed_distance_convex(s, piece));
  return best;
}

std::vector<Polygon> triangulate(const Polygon& polygon) {
  // Counter-clockwise, without repeated or collinear vertices (they do not change the shape).
  std::vector<Vec2> v;
  for (const Vec2& p : polygon.vertices)
    if (v.empty() || p != v.back()) v.push_back(p);
  while (v.size() > 1 && v.back() == v.front()) v.pop_back();
  if (signed_area(Polygon{v}) < 0) std::reverse(v.begin(), v.end());
  for (std::size_t i = 0; v.size() > 3 && i < v.size();) {
    const std::size_t n = v.size();
    if (orient(v[(i + n - 1) % n], v[i], v[(i + 1) % n]) == 0)
      v.erase(v.begin() + static_cast<long>(i)), i = 0;
    else
      ++i;
  }
  std::vector<Polygon> out;
  while (v.size() > 3) {
    const std::size_t n = v.size();
    std::size_t ear = n;
    for (std::size_t i = 0; i < n && ear == n; ++i) {
      const Vec2 &a = v[(i + n - 1) % n], &b = v[i], &c = v[(i + 1) % n];
      if (orient(a, b, c) <= 0) continue;  // a reflex corner is no ear
      bool empty = true;                   // no other vertex inside or on the candidate triangle
      for (std::size_t j = 0; j < n && empty; ++j) {
        if (j == i || j == (i + 1) % n || j == (i + n - 1) % n) continue;
        empty = !(orient(a, b, v[j]) >= 0 && orient(b, c, v[j]) >= 0 && orient(c, a, v[j]) >= 0);
      }
      if (empty) ear = i;
    }
    if (ear == n) ear = 0;  // only for a polygon that is not simple (refused by polygon_defect)
    out.push_back(Polygon{{v[(ear + n - 1) % n], v[ear], v[(ear + 1) % n]}});
    v.erase(v.begin() + static_cast<long>(ear));
  }
  out.push_back(Polygon{v});
  return out;
}

bool contains(const Polygon& polygon, const Vec2& p) {
  // Winding number with orientation tests only (no division), boundary checked exactly first.
  const auto& v = polygon.vertices;
  int winding = 0;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % n];
    if (on_boundary({a, b}, p)) return true;
    if (a.y() <= p.y()) {
      if (b.y() > p.y() && orient(a, b, p) > 0) ++winding;
    } else if (b.y() <= p.y() && orient(a, b, p) < 0) {
      --winding;
    }
  }
  return winding != 0;
}

double signed_area(const Polygon& polygon) {
  const auto& v = polygon.vertices;
  double twice = 0.0;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) twice += cross(v[i], v[(i + 1) % n]);
  return 0.5 * twice;
}

Box bounding_box(const Polygon& polygon) {
  Box box = Box::empty();
  for (const Vec2& v : polygon.vertices) box.add(v);
  return box;
}

std::optional<std::string> polygon_defect(const Polygon& polygon) {
  // Drop repeated consecutive vertices (cyclically), remembering original indices for messages.
  const auto& v = polygon.vertices;
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (keep.empty() || v[i] != v[keep.back()]) keep.push_back(i);
  while (keep.size() > 1 && v[keep.back()] == v[keep.front()]) keep.pop_back();
  if (keep.size() < 3) return "fewer than 3 distinct vertices";

  Polygon clean;
  for (std::size_t i : keep) clean.vertices.push_back(v[i]);
  const Box box = bounding_box(clean);
  const double scale = std::max(box.width(), box.height());
  const double tiny_area = 1e-12 * scale * scale;
  // Flat first, for a clearer message than the fold-backs a flat polygon also has; a zero
  // signed area alone may be a bow-tie, reported as self-intersecting.
  if (flat(clean.vertices, tiny_area)) return "zero area";
  if (auto crossing = self_intersection(clean.vertices, keep)) return crossing;
  if (std::abs(signed_area(clean)) <= tiny_area) return "zero area";
  return std::nullopt;
}

}  // namespace heptaplan
