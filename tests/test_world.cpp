#include "core/model/geometry_queries.hpp"
#include "core/model/world_queries.hpp"
#include "heptaplan/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

using namespace heptaplan;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double pi = std::numbers::pi;

Robot arm(std::vector<double> lengths, double radius = 0.0) {
  Robot robot;
  for (double l : lengths) robot.links.push_back(Link{.length = l, .radius = radius});
  return robot;
}

Polygon square(Vec2 lo, double side) { return {{lo, lo + Vec2(side, 0), lo + Vec2(side, side), lo + Vec2(0, side)}}; }

// Reference clearances: forward kinematics written out, every obstacle tested, no pruning.
std::vector<double> reference_clearances(const Robot& robot, const World& world, const std::vector<double>& theta) {
  std::vector<double> out;
  Vec2 p = robot.base;
  double phi = 0;
  for (int k = 0; k < robot.dof(); ++k) {
    phi += theta[k];
    const Vec2 q = p + robot.links[k].length * Vec2(std::cos(phi), std::sin(phi));
    double d = inf;
    for (const Polygon& poly : world.polygons) d = std::min(d, distance(Segment{p, q}, poly));
    for (const Circle& c : world.circles) d = std::min(d, distance(Segment{p, q}, c));
    out.push_back(d - robot.links[k].radius);
    p = q;
  }
  return out;
}

}  // namespace

TEST(World, EmptyWorldIsFarFromEverything) {
  const Robot robot = arm({1, 1});
  const World world;
  const std::vector<double> theta{0.3, 0.4};
  std::vector<double> c(2);
  link_clearances(robot, world, theta, c);
  EXPECT_EQ(c[0], inf);
  EXPECT_EQ(c[1], inf);
  EXPECT_EQ(arm_clearance(robot, world, theta), inf);
  EXPECT_FALSE(arm_collides(robot, world, theta));
  EXPECT_EQ(distance_to_world(Segment{{0, 0}, {1, 0}}, world), inf);
}

TEST(World, RelativeAnglesAndBase) {
  // Link 1 from (1, 1) up to (1, 2); link 2 turns right to (2, 2).
  Robot robot = arm({1, 1});
  robot.base = Vec2(1, 1);
  const World world{.polygons = {}, .circles = {Circle{{1.5, 2.5}, 0.25}}};
  const std::vector<double> theta{pi / 2, -pi / 2};
  std::vector<double> c(2);
  link_clearances(robot, world, theta, c);
  EXPECT_NEAR(c[0], std::sqrt(0.5) - 0.25, 1e-12);
  EXPECT_NEAR(c[1], 0.25, 1e-12);
  EXPECT_NEAR(arm_clearance(robot, world, theta), 0.25, 1e-12);
}

TEST(World, LinkInsideObstacleCollides) {
  const Robot robot = arm({0.2});
  const World world{.polygons = {square({-1, -1}, 2)}, .circles = {}};  // the link never touches an edge
  const std::vector<double> theta{0.7};
  EXPECT_TRUE(arm_collides(robot, world, theta));
  EXPECT_EQ(arm_clearance(robot, world, theta), 0.0);
}

TEST(World, TouchingIsCollision) {
  const Robot robot = arm({1});
  const World world{.polygons = {square({1, -1}, 2)}, .circles = {}};  // the tip touches the left edge
  const std::vector<double> theta{0.0};
  EXPECT_TRUE(arm_collides(robot, world, theta));
  const std::vector<double> away{0.5};
  EXPECT_FALSE(arm_collides(robot, world, away));
}

TEST(World, CapsuleRadius) {
  const World world{.polygons = {}, .circles = {Circle{{0.5, 0.3}, 0.1}}};  // 0.2 from the link's axis
  const std::vector<double> theta{0.0};
  EXPECT_NEAR(arm_clearance(arm({1}, 0.05), world, theta), 0.15, 1e-12);
  EXPECT_FALSE(arm_collides(arm({1}, 0.05), world, theta));
  EXPECT_FALSE(arm_collides(arm({1}, 0.1999), world, theta));
  EXPECT_TRUE(arm_collides(arm({1}, 0.2), world, theta));  // clearance 0 is a collision
  EXPECT_TRUE(arm_collides(arm({1}, 0.25), world, theta));
  EXPECT_NEAR(arm_clearance(arm({1}, 0.25), world, theta), -0.05, 1e-12);
}

TEST(World, MatchesUnprunedReferenceOnRandomScenes) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-2.0, 2.0), angle(0.0, 2 * pi), size(0.05, 0.6);
  int collisions = 0;
  for (int scene = 0; scene < 50; ++scene) {
    World world;
    for (int i = 0; i < 4; ++i) world.polygons.push_back(square({u(rng), u(rng)}, size(rng)));
    world.polygons.push_back({{{u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}}});
    for (int i = 0; i < 3; ++i) world.circles.push_back({{u(rng), u(rng)}, size(rng) / 2});
    const Robot robot = arm({0.6, 0.5, 0.4}, scene % 2 ? 0.03 : 0.0);
    for (int pose = 0; pose < 40; ++pose) {
      const std::vector<double> theta{angle(rng), angle(rng), angle(rng)};
      const std::vector<double> ref = reference_clearances(robot, world, theta);
      std::vector<double> c(3);
      link_clearances(robot, world, theta, c);
      double min = inf;
      for (int k = 0; k < 3; ++k) {
        EXPECT_DOUBLE_EQ(c[k], ref[k]);
        min = std::min(min, ref[k]);
      }
      EXPECT_DOUBLE_EQ(arm_clearance(robot, world, theta), min);
      EXPECT_EQ(arm_collides(robot, world, theta), min <= 0);
      collisions += min <= 0;
    }
  }
  EXPECT_GT(collisions, 100);  // both outcomes occur
  EXPECT_LT(collisions, 1900);
}

TEST(World, MoreThan64Links) {
  const Robot robot = arm(std::vector<double>(70, 0.02));  // past the stack buffer
  const World world{.polygons = {square({0.9, -0.5}, 1)}, .circles = {Circle{{0.5, 0.5}, 0.1}}};
  std::vector<double> theta(70, 0.0);
  std::vector<double> c(70);
  link_clearances(robot, world, theta, c);  // straight along +x, the tip 0.5 inside the square
  EXPECT_EQ(c, reference_clearances(robot, world, theta));
  EXPECT_TRUE(arm_collides(robot, world, theta));
  EXPECT_EQ(arm_clearance(robot, world, theta), 0.0);
  theta[0] = 0.6;  // the arm now ends near (1.16, 0.79), clear of both
  EXPECT_FALSE(arm_collides(robot, world, theta));
  EXPECT_GT(arm_clearance(robot, world, theta), 0.0);
}

TEST(World, DeficitMatchesUnprunedSignedDistances) {
  // Reference: every link against every obstacle through the geometry's signed distances,
  // with the forward kinematics written out and no box pruning.
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1.5, 1.5), angle(0.0, 2 * pi), size(0.05, 0.6);
  int positive = 0, zero = 0;
  for (int scene = 0; scene < 40; ++scene) {
    World world;
    for (int i = 0; i < 3; ++i) world.polygons.push_back(square({u(rng), u(rng)}, size(rng)));
    world.polygons.push_back({{{0, 0}, {0.4, 0}, {0.4, 0.2}, {0.2, 0.2}, {0.2, 0.4}, {0, 0.4}}});  // an L
    for (int i = 0; i < 2; ++i) world.circles.push_back({{u(rng), u(rng)}, size(rng) / 2});
    const auto pieces = convex_pieces(world);
    const Robot robot = arm({0.6, 0.5, 0.4}, scene % 2 ? 0.03 : 0.0);
    const double margin = scene % 3 ? 0.0 : 0.05;
    for (int pose = 0; pose < 40; ++pose) {
      const std::vector<double> theta{angle(rng), angle(rng), angle(rng)};
      double ref = 0.0;
      Vec2 p = robot.base;
      double phi = 0;
      for (int k = 0; k < 3; ++k) {
        phi += theta[k];
        const Segment link{p, p + robot.links[k].length * Vec2(std::cos(phi), std::sin(phi))};
        for (std::size_t i = 0; i < world.polygons.size(); ++i)
          ref += std::max(0.0, margin - (signed_distance(link, pieces[i]) - robot.links[k].radius));
        for (const Circle& c : world.circles)
          ref += std::max(0.0, margin - (signed_distance(link, c) - robot.links[k].radius));
        p = link.b;
      }
      const ArmDeficit d = arm_deficit(robot, world, pieces, theta, margin);
      EXPECT_NEAR(d.deficit, ref, 1e-12);
      EXPECT_EQ(d.collides, arm_collides(robot, world, theta));
      if (d.collides && margin > 0) {
        EXPECT_GE(d.deficit, margin - 1e-12);  // a contact lacks the whole margin
      }
      (d.deficit > 0 ? positive : zero)++;
    }
  }
  EXPECT_GT(positive, 100);  // both outcomes occur
  EXPECT_GT(zero, 100);
}
