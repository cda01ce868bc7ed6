#include "core/model/geometry_queries.hpp"
#include "heptaplan/geometry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

using namespace heptaplan;

namespace {

Vec2 lerp(const Segment& s, double t) { return s.a + t * (s.b - s.a); }

// Independent references: dense sampling and the classic division-based ray test.
double sampled_distance(const Segment& s, const Segment& t, int n) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) best = std::min(best, (lerp(s, double(i) / n) - lerp(t, double(j) / n)).norm());
  return best;
}

bool ray_inside(const Polygon& poly, const Vec2& p) {
  bool inside = false;
  const auto& v = poly.vertices;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i].y() > p.y()) != (v[j].y() > p.y())) {
      const double x = v[j].x() + (p.y() - v[j].y()) * (v[i].x() - v[j].x()) / (v[i].y() - v[j].y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

double sampled_boundary_distance(const Polygon& poly, const Vec2& p, int n) {
  double best = std::numeric_limits<double>::infinity();
  const auto& v = poly.vertices;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Segment e{v[i], v[(i + 1) % v.size()]};
    for (int k = 0; k <= n; ++k) best = std::min(best, (lerp(e, double(k) / n) - p).norm());
  }
  return best;
}

Polygon l_shape() {  // non-convex, counter-clockwise, area 3
  return {{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}};
}

Polygon star() {  // non-convex, clockwise
  Polygon p;
  for (int i = 9; i >= 0; --i) {
    const double a = i * std::numbers::pi / 5, r = i % 2 ? 0.4 : 1.0;
    p.vertices.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return p;
}

}  // namespace

TEST(PointSegment, KnownCases) {
  const Segment s{{0, 0}, {2, 0}};
  EXPECT_DOUBLE_EQ(distance(Vec2(1, 3), s), 3.0);
  EXPECT_DOUBLE_EQ(distance(Vec2(-3, 4), s), 5.0);  // beyond the end: to the endpoint
  EXPECT_DOUBLE_EQ(distance(Vec2(1, 0), s), 0.0);
  EXPECT_DOUBLE_EQ(distance(Vec2(3, 4), Segment{{0, 0}, {0, 0}}), 5.0);  // degenerate
}

TEST(SegmentSegment, TouchingAndCollinear) {
  const Segment s{{0, 0}, {2, 0}};
  EXPECT_EQ(distance(s, Segment{{1, 0}, {1, 1}}), 0.0);             // T-junction
  EXPECT_EQ(distance(s, Segment{{2, 0}, {3, 5}}), 0.0);             // shared endpoint
  EXPECT_EQ(distance(s, Segment{{1, -1}, {1, 1}}), 0.0);            // crossing
  EXPECT_EQ(distance(s, Segment{{1, 0}, {5, 0}}), 0.0);             // collinear overlap
  EXPECT_DOUBLE_EQ(distance(s, Segment{{3, 0}, {5, 0}}), 1.0);      // collinear, apart
  EXPECT_DOUBLE_EQ(distance(s, Segment{{0, 1}, {2, 1}}), 1.0);      // parallel
  EXPECT_DOUBLE_EQ(distance(s, Segment{{1, 0.5}, {1, 0.5}}), 0.5);  // degenerate
}

TEST(SegmentSegment, MatchesDenseSampling) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  constexpr int n = 300;
  int crossings = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Segment s{{u(rng), u(rng)}, {u(rng), u(rng)}};
    const Segment t{{u(rng), u(rng)}, {u(rng), u(rng)}};
    const double exact = distance(s, t);
    const double sampled = sampled_distance(s, t, n);
    const double slack = ((s.b - s.a).norm() + (t.b - t.a).norm()) / n;
    EXPECT_LE(exact, sampled + 1e-12) << trial;
    EXPECT_LE(sampled, exact + slack) << trial;
    EXPECT_DOUBLE_EQ(exact, distance(t, s)) << trial;
    crossings += exact == 0.0;
  }
  EXPECT_GT(crossings, 20);  // the crossing branch was exercised
}

TEST(SegmentCircle, DistanceToDisc) {
  const Circle c{{0, 2}, 0.5};
  EXPECT_DOUBLE_EQ(distance(Segment{{-1, 0}, {1, 0}}, c), 1.5);
  EXPECT_EQ(distance(Segment{{-1, 1.5}, {1, 1.5}}, c), 0.0);  // tangent
  EXPECT_EQ(distance(Segment{{0, 1.9}, {0, 2.1}}, c), 0.0);   // inside the disc
  EXPECT_DOUBLE_EQ(distance(Segment{{3, 6}, {5, 6}}, c), 4.5);
}

TEST(Contains, MatchesRayTestOnNonConvexPolygons) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.2, 2.2);
  for (const Polygon& poly : {l_shape(), star()}) {
    int inside = 0;
    for (int trial = 0; trial < 5000; ++trial) {
      const Vec2 p(u(rng), u(rng));
      if (sampled_boundary_distance(poly, p, 200) < 1e-2) continue;  // ambiguous for the reference
      EXPECT_EQ(contains(poly, p), ray_inside(poly, p)) << p.transpose();
      inside += ray_inside(poly, p);
    }
    EXPECT_GT(inside, 100);
  }
}

TEST(Contains, BoundaryIsInside) {
  const Polygon l = l_shape();
  for (const Vec2& v : l.vertices) EXPECT_TRUE(contains(l, v));
  EXPECT_TRUE(contains(l, Vec2(1.5, 1)));     // on a horizontal edge
  EXPECT_TRUE(contains(l, Vec2(1, 1.5)));     // on a vertical edge of the notch
  EXPECT_TRUE(contains(l, Vec2(0, 0.5)));     // on the left edge
  EXPECT_FALSE(contains(l, Vec2(1.5, 1.5)));  // in the notch
  EXPECT_FALSE(contains(l, Vec2(2.5, 1)));    // on the line of an edge, beyond it
}

TEST(SegmentPolygon, InsideTouchingAndOutside) {
  const Polygon l = l_shape();
  EXPECT_EQ(distance(Segment{{0.2, 0.2}, {0.4, 0.3}}, l), 0.0);         // wholly inside
  EXPECT_EQ(distance(Segment{{1.5, 1.5}, {1, 1.5}}, l), 0.0);           // ends on the boundary
  EXPECT_EQ(distance(Segment{{1.5, 1.5}, {1, 1}}, l), 0.0);             // ends on the reflex vertex
  EXPECT_EQ(distance(Segment{{-1, 0.5}, {3, 0.5}}, l), 0.0);            // passes through
  EXPECT_DOUBLE_EQ(distance(Segment{{1.5, 1.5}, {1.5, 1.9}}, l), 0.5);  // in the notch
  EXPECT_DOUBLE_EQ(distance(Segment{{3, 0}, {3, 1}}, l), 1.0);
}

TEST(SegmentPolygon, MatchesDenseSampling) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.5, 2.5);
  constexpr int n = 200;
  for (const Polygon& poly : {l_shape(), star()}) {
    for (int trial = 0; trial < 200; ++trial) {
      const Segment s{{u(rng), u(rng)}, {u(rng), u(rng)}};
      double sampled = std::numeric_limits<double>::infinity();
      for (int i = 0; i <= n; ++i) {
        const Vec2 p = lerp(s, double(i) / n);
        sampled = std::min(sampled, ray_inside(poly, p) ? 0.0 : sampled_boundary_distance(poly, p, n));
      }
      const double exact = distance(s, poly);
      const double slack = (s.b - s.a).norm() / n + 4.0 / n;  // both samplings' spacing
      EXPECT_LE(exact, sampled + 1e-12) << trial;
      EXPECT_LE(sampled, exact + slack) << trial;
    }
  }
}

TEST(Polygon, SignedAreaAndBox) {
  EXPECT_DOUBLE_EQ(signed_area(l_shape()), 3.0);
  Polygon cw = l_shape();
  std::reverse(cw.vertices.begin(), cw.vertices.end());
  EXPECT_DOUBLE_EQ(signed_area(cw), -3.0);
  const Box b = bounding_box(star());
  EXPECT_DOUBLE_EQ(b.xhi, 1.0);
  EXPECT_NEAR(b.xlo, std::cos(4 * std::numbers::pi / 5), 1e-15);
  EXPECT_NEAR(b.yhi, std::sin(2 * std::numbers::pi / 5), 1e-15);
}

TEST(PolygonDefect, ValidPolygons) {
  EXPECT_EQ(polygon_defect(l_shape()), std::nullopt);
  EXPECT_EQ(polygon_defect(star()), std::nullopt);
  // Repeated consecutive vertices (also last == first) and a collinear vertex are fine.
  EXPECT_EQ(polygon_defect({{{0, 0}, {0, 0}, {1, 0}, {2, 0}, {2, 1}, {0, 1}, {0, 0}}}), std::nullopt);
}

TEST(PolygonDefect, RejectsDegenerateAndSelfIntersecting) {
  auto defect = [](Polygon p) { return polygon_defect(p).value_or("valid"); };
  EXPECT_EQ(defect({{{0, 0}, {1, 0}}}), "fewer than 3 distinct vertices");
  EXPECT_EQ(defect({{{0, 0}, {0, 0}, {1, 1}, {1, 1}, {0, 0}}}), "fewer than 3 distinct vertices");
  EXPECT_EQ(defect({{{0, 0}, {1, 1}, {2, 2}}}), "zero area");          // collinear
  EXPECT_EQ(defect({{{0, 0}, {1, 0}, {3, 0}, {2, 0}}}), "zero area");  // flat, folding back
  EXPECT_EQ(defect({{{0, 0}, {1, 0}, {1, 1e-13}}}), "zero area");
  // Bow-tie: edge 0-1 crosses edge 2-3.
  EXPECT_EQ(defect({{{0, 0}, {1, 1}, {1, 0}, {0, 1}}}),
            "self-intersecting: edge 0-1 crosses edge 2-3 (0-based vertex indices)");
  // A crossing with the closing edge.
  EXPECT_EQ(defect({{{0, 0}, {1, 0}, {0, 1}, {1, 1}}}),
            "self-intersecting: edge 1-2 crosses edge 3-0 (0-based vertex indices)");
  // A vertex touching a non-adjacent edge.
  EXPECT_NE(defect({{{0, 0}, {4, 0}, {4, 2}, {2, 0}, {0, 2}}}).find("self-intersecting"), std::string::npos);
  // A spike that folds back on itself.
  EXPECT_NE(defect({{{0, 0}, {2, 0}, {2, 1}, {3, 1}, {2, 1}, {0, 1}}}).find("self-intersecting"), std::string::npos);
  // The same vertex visited twice (figure eight through one point).
  EXPECT_NE(defect({{{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}, {0, 1}}}).find("self-intersecting"),
            std::string::npos);
}

// --- signed distances, against dense sampling of the point signed distance along the segment

namespace {

// The point's distance to the polygon's boundary by projection onto each edge (written here,
// not taken from the library), negative inside by the division-based ray test.
double reference_point_signed(const Polygon& poly, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  const auto& v = poly.vertices;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 a = v[i], d = v[(i + 1) % v.size()] - a;
    const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * d - p).norm());
  }
  return ray_inside(poly, p) ? -best : best;
}

constexpr int kAlong = 4000;  // points along the segment; the sampled minimum is within L / kAlong

template <class PointSigned>
double sampled_signed(const Segment& s, PointSigned f) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= kAlong; ++i) best = std::min(best, f(lerp(s, double(i) / kAlong)));
  return best;
}

Segment random_segment(std::mt19937_64& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  return {{u(rng), u(rng)}, {u(rng), u(rng)}};
}

}  // namespace

TEST(SignedDistance, DiscMatchesSampling) {
  std::mt19937_64 rng(3);
  const Circle c{{0.2, -0.1}, 0.7};
  int inside = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Segment s = random_segment(rng, -1.5, 1.5);
    const double sampled = sampled_signed(s, [&](const Vec2& p) { return (p - c.center).norm() - c.radius; });
    const double exact = signed_distance(s, c);
    EXPECT_LE(exact, sampled + 1e-12);
    EXPECT_GE(exact, sampled - (s.b - s.a).norm() / kAlong);
    EXPECT_NEAR(std::max(exact, 0.0), distance(s, c), 1e-12);
    inside += exact < 0;
  }
  EXPECT_GT(inside, 50);
}

TEST(SignedDistance, ConvexPolygonMatchesSampling) {
  std::mt19937_64 rng(5);
  Polygon pentagon;  // clockwise, with a repeated and a collinear vertex
  for (int i = 4; i >= 0; --i) pentagon.vertices.emplace_back(std::cos(i * 1.2566), 0.8 * std::sin(i * 1.2566));
  pentagon.vertices.insert(pentagon.vertices.begin() + 1, pentagon.vertices[1]);
  pentagon.vertices.insert(pentagon.vertices.begin() + 3, 0.5 * (pentagon.vertices[2] + pentagon.vertices[3]));
  const Polygon triangle{{{-0.3, -0.2}, {0.9, 0.1}, {0.1, 0.6}}};
  for (const Polygon* poly : std::initializer_list<const Polygon*>{&pentagon, &triangle}) {
    int inside = 0;
    for (int trial = 0; trial < 300; ++trial) {
      const Segment s = random_segment(rng, -1.5, 1.5);
      const double sampled = sampled_signed(s, [&](const Vec2& p) { return reference_point_signed(*poly, p); });
      const double exact = signed_distance_convex(s, *poly);
      EXPECT_LE(exact, sampled + 1e-12) << trial;
      EXPECT_GE(exact, sampled - (s.b - s.a).norm() / kAlong) << trial;
      inside += exact < 0;
    }
    EXPECT_GT(inside, 50);
  }
  // A segment through the middle of the unit square reaches depth 1/2.
  const Polygon square{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  EXPECT_NEAR(signed_distance_convex({{-1, 0.5}, {2, 0.5}}, square), -0.5, 1e-15);
  EXPECT_NEAR(signed_distance_convex({{0.25, 0.5}, {0.25, 0.6}}, square), -0.25, 1e-15);
  EXPECT_EQ(signed_distance_convex({{1, 0}, {2, 0}}, square), 0.0);  // touching
  EXPECT_NEAR(signed_distance_convex({{1.5, 0}, {2, 0}}, square), 0.5, 1e-15);
}

TEST(Triangulate, TilesTheNonConvexPolygons) {
  for (const Polygon& poly : {l_shape(), star()}) {
    const auto triangles = triangulate(poly);
    EXPECT_EQ(triangles.size(), poly.vertices.size() - 2);
    double area = 0.0;
    for (const Polygon& t : triangles) {
      ASSERT_EQ(t.vertices.size(), 3u);
      EXPECT_GT(signed_area(t), 0.0);
      area += signed_area(t);
      EXPECT_TRUE(ray_inside(poly, (t.vertices[0] + t.vertices[1] + t.vertices[2]) / 3.0));
    }
    EXPECT_NEAR(area, std::abs(signed_area(poly)), 1e-12);
  }
  // Collinear and repeated vertices are dropped: the square with extras is two triangles.
  EXPECT_EQ(triangulate(Polygon{{{0, 0}, {0.5, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}}}).size(), 2u);
}

TEST(SignedDistance, NonConvexByPiecesBoundsTheTrueDepth) {
  std::mt19937_64 rng(9);
  for (const Polygon& poly : {l_shape(), star()}) {
    const auto pieces = triangulate(poly);
    int overlapping = 0;
    for (int trial = 0; trial < 300; ++trial) {
      const Segment s = random_segment(rng, -1.2, 2.2);
      const double sampled = sampled_signed(s, [&](const Vec2& p) { return reference_point_signed(poly, p); });
      const double by_pieces = signed_distance(s, pieces);
      if (distance(s, poly) > 0) {
        EXPECT_NEAR(by_pieces, distance(s, poly), 1e-12);  // apart: exact
      } else {
        ++overlapping;
        EXPECT_LE(by_pieces, 0.0);
        EXPECT_GE(by_pieces, sampled - (s.b - s.a).norm() / kAlong);  // never deeper than the truth
      }
    }
    EXPECT_GT(overlapping, 50);
  }
  // A segment wholly inside, 0.1 from the boundary: negative, and no deeper than -0.1.
  const double inside = signed_distance(Segment{{0.1, 0.1}, {0.2, 0.1}}, triangulate(l_shape()));
  EXPECT_LT(inside, 0.0);
  EXPECT_GE(inside, -0.1 - 1e-15);
}
