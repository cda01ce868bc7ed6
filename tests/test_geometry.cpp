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
    for (int j = 0; j <= n; ++j)
      best = std::min(best, (lerp(s, double(i) / n) - lerp(t, double(j) / n)).norm());
  return best;
}

bool ray_inside(const Polygon& poly, const Vec2& p) {
  bool inside = false;
  const auto& v = poly.vertices;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i].y() > p.y()) != (v[j].y() > p.y())) {
      const double x =
          v[j].x() + (p.y() - v[j].y()) * (v[i].x() - v[j].x()) / (v[i].y() - v[j].y());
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
        sampled =
            std::min(sampled, ray_inside(poly, p) ? 0.0 : sampled_boundary_distance(poly, p, n));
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
  EXPECT_DOUBLE_EQ(b.hi.x(), 1.0);
  EXPECT_NEAR(b.lo.x(), std::cos(4 * std::numbers::pi / 5), 1e-15);
  EXPECT_NEAR(b.hi.y(), std::sin(2 * std::numbers::pi / 5), 1e-15);
}

TEST(PolygonDefect, ValidPolygons) {
  EXPECT_EQ(polygon_defect(l_shape()), std::nullopt);
  EXPECT_EQ(polygon_defect(star()), std::nullopt);
  // Repeated consecutive vertices (also last == first) and a collinear vertex are fine.
  EXPECT_EQ(polygon_defect({{{0, 0}, {0, 0}, {1, 0}, {2, 0}, {2, 1}, {0, 1}, {0, 0}}}),
            std::nullopt);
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
  EXPECT_NE(defect({{{0, 0}, {4, 0}, {4, 2}, {2, 0}, {0, 2}}}).find("self-intersecting"),
            std::string::npos);
  // A spike that folds back on itself.
  EXPECT_NE(defect({{{0, 0}, {2, 0}, {2, 1}, {3, 1}, {2, 1}, {0, 1}}}).find("self-intersecting"),
            std::string::npos);
  // The same vertex visited twice (figure eight through one point).
  EXPECT_NE(defect({{{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}, {0, 1}}})
                .find("self-intersecting"),
            std::string::npos);
}
