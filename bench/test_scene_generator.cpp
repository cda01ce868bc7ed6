// The benchmark scenes: valid input (what the loader reads back is exactly what was generated),
// the same from the same seed, and chosen by nothing but validity.
#include "scene_generator.hpp"
#include "scene_yaml.hpp"

#include "core/certify/certificate.hpp"
#include "heptaplan/io/scene.hpp"
#include "heptaplan/kinematics.hpp"
#include "heptaplan/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace heptaplan::bench {
namespace {

void expect_same(const Problem& a, const Problem& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.robot.base, b.robot.base);
  EXPECT_EQ(a.robot.gravity, b.robot.gravity);
  ASSERT_EQ(a.robot.dof(), b.robot.dof());
  for (std::size_t k = 0; k < a.robot.links.size(); ++k) {
    const Link &x = a.robot.links[k], &y = b.robot.links[k];
    EXPECT_EQ(x.length, y.length);
    EXPECT_EQ(x.mass, y.mass);
    EXPECT_EQ(x.max_velocity, y.max_velocity);
    EXPECT_EQ(x.max_acceleration, y.max_acceleration);
    EXPECT_EQ(x.max_jerk, y.max_jerk);
    EXPECT_EQ(x.max_torque, y.max_torque);
    EXPECT_EQ(x.com, y.com);
    EXPECT_EQ(x.inertia, y.inertia);
    EXPECT_EQ(x.joint_min, y.joint_min);
    EXPECT_EQ(x.joint_max, y.joint_max);
    EXPECT_EQ(x.radius, y.radius);
  }
  ASSERT_EQ(a.world.circles.size(), b.world.circles.size());
  for (std::size_t i = 0; i < a.world.circles.size(); ++i) {
    EXPECT_EQ(a.world.circles[i].center, b.world.circles[i].center);
    EXPECT_EQ(a.world.circles[i].radius, b.world.circles[i].radius);
  }
  ASSERT_EQ(a.world.polygons.size(), b.world.polygons.size());
  for (std::size_t i = 0; i < a.world.polygons.size(); ++i)
    EXPECT_EQ(a.world.polygons[i].vertices, b.world.polygons[i].vertices);
  EXPECT_EQ(a.start, b.start);
  EXPECT_EQ(a.goal, b.goal);
}

// The scene file the generator writes is refused by nothing and reads back as the same problem.
Problem round_trip(const GeneratedScene& s) {
  const Scene back = parse_scene(scene_yaml(s.problem, s.comment, 3), s.problem.name);
  expect_same(s.problem, back.problem);
  EXPECT_EQ(back.options.seed, 3u);
  return back.problem;
}

Verdict straight_verdict(const Problem& p) {
  CertificateOptions proof;
  proof.tolerance = std::numeric_limits<double>::infinity();
  return certify_path(p.robot, p.world, JointPath::from_genes(p.start, p.goal, std::vector<double>(2 * p.start.size())),
                      proof)
      .verdict;
}

std::uint64_t fnv1a(const std::string& text) {  // a hash whose value the standard does not leave open
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

TEST(SceneGenerator, RandomScenesAreValidInputWithEveryKindOfObstacle) {
  RandomSceneOptions o;
  int circles = 0, polygons = 0, vertical = 0, capsules = 0;
  for (int i = 0; i < 40; ++i) {
    const GeneratedScene s = random_scene(o, i);
    const Problem p = round_trip(s);
    EXPECT_GE(p.robot.dof(), 3);
    EXPECT_LE(p.robot.dof(), 10);
    const auto obstacles = p.world.circles.size() + p.world.polygons.size();
    EXPECT_GE(obstacles, 3u);
    EXPECT_LE(obstacles, 8u);
    for (const Polygon& poly : p.world.polygons) EXPECT_FALSE(polygon_defect(poly));
    circles += static_cast<int>(p.world.circles.size()), polygons += static_cast<int>(p.world.polygons.size());
    vertical += p.robot.gravity.y() < 0.0;
    capsules += p.robot.links.front().radius > 0.0;
    EXPECT_NE(s.comment.find("no filter"), std::string::npos);
  }
  EXPECT_GT(circles, 20);
  EXPECT_GT(polygons, 40);
  EXPECT_GT(vertical, 5);  // a third of 40, give or take
  EXPECT_LT(vertical, 25);
  EXPECT_GT(capsules, 3);
}

TEST(SceneGenerator, ConvexAndNonConvexPolygonsAreWhatTheyAreCalled) {
  auto convex = [](const Polygon& p) {  // every turn the same way
    double sign = 0.0;
    for (std::size_t i = 0, n = p.vertices.size(); i < n; ++i) {
      const Vec2 a = p.vertices[(i + 1) % n] - p.vertices[i], b = p.vertices[(i + 2) % n] - p.vertices[(i + 1) % n];
      const double c = a.x() * b.y() - a.y() * b.x();
      if (c * sign < 0.0) return false;
      if (c != 0.0) sign = c;
    }
    return true;
  };
  RandomSceneOptions only_convex, only_nonconvex;
  only_convex.circles = only_convex.nonconvex = false;
  only_nonconvex.circles = only_nonconvex.convex = false;
  for (int i = 0; i < 10; ++i) {
    const Problem a = random_scene(only_convex, i).problem, b = random_scene(only_nonconvex, i).problem;
    EXPECT_TRUE(a.world.circles.empty() && b.world.circles.empty());
    for (const Polygon& p : a.world.polygons) EXPECT_TRUE(convex(p));
    for (const Polygon& p : b.world.polygons) EXPECT_FALSE(convex(p));
  }
}

TEST(SceneGenerator, LongArmsForScaling) {
  RandomSceneOptions o;
  o.links = {50, 100};
  for (int i = 0; i < 3; ++i) {
    const Problem p = round_trip(random_scene(o, i));
    EXPECT_GE(p.robot.dof(), 50);
    EXPECT_LE(p.robot.dof(), 100);
  }
}

TEST(SceneGenerator, SameSeedSameScenesWhateverWasAskedBefore) {
  RandomSceneOptions o;
  o.seed = 17;
  const std::string seventh = scene_yaml(random_scene(o, 7).problem, random_scene(o, 7).comment);
  for (int i = 0; i < 7; ++i) random_scene(o, i);
  EXPECT_EQ(scene_yaml(random_scene(o, 7).problem, random_scene(o, 7).comment), seventh);
  o.seed = 18;
  EXPECT_NE(scene_yaml(random_scene(o, 7).problem, random_scene(o, 7).comment), seventh);
  // The stream itself is pinned: documented scene sets (seed, count) stay the same scenes.
  o.seed = 1;
  std::string all;
  for (int i = 0; i < 5; ++i) all += scene_yaml(random_scene(o, i).problem, "");
  EXPECT_EQ(fnv1a(all), 6771075908673476444u) << "re-pin only if the generator was changed on purpose";
}

// Nothing but validity decides which scenes are kept: in free space every first draw is kept,
// and among scenes with obstacles some have a straight quintic the certificate proves free and
// others one it proves colliding. With the option, only the colliding kind.
TEST(SceneGenerator, NoFilterBeyondValidity) {
  RandomSceneOptions free;
  free.obstacles = {0, 0};
  for (int i = 0; i < 10; ++i) EXPECT_NE(random_scene(free, i).comment.find("(draw 1)"), std::string::npos);
  RandomSceneOptions o;
  int proven_free = 0, proven_colliding = 0;
  for (int i = 0; i < 30; ++i) {
    const Verdict v = straight_verdict(random_scene(o, i).problem);
    proven_free += v == Verdict::proven, proven_colliding += v == Verdict::violated;
  }
  EXPECT_GT(proven_free, 2);
  EXPECT_GT(proven_colliding, 2);
  o.straight_collides = true;
  for (int i = 0; i < 10; ++i) {
    const GeneratedScene s = random_scene(o, i);
    EXPECT_EQ(straight_verdict(s.problem), Verdict::violated);
    EXPECT_NE(s.comment.find("straight quintic collides"), std::string::npos);
  }
}

// OMPL's demo problems: the demo's geometry, start straight along +x, the goal reaching the
// demo's goal position without touching anything or crossing itself.
void expect_demo_scene(const GeneratedScene& s, int links, const Vec2& target) {
  const Problem p = round_trip(s);
  ASSERT_EQ(p.robot.dof(), links);
  double reach = 0.0;
  for (const Link& l : p.robot.links) {
    reach += l.length;
    EXPECT_EQ(l.joint_min, -std::numbers::pi);
    EXPECT_EQ(l.joint_max, std::numbers::pi);
  }
  EXPECT_NEAR(reach, 1.0, 1e-12);
  EXPECT_EQ(p.start, std::vector<double>(static_cast<std::size_t>(links), 0.0));
  EXPECT_LT((joint_positions(p.robot, p.goal).back() - target).norm(), 1e-9);
  for (const Vec2& q : joint_positions(p.robot, p.goal)) {  // inside the demo's box
    EXPECT_GT(q.x(), -0.25 / links);
    EXPECT_LT(q.x(), 1.25);
    EXPECT_GT(q.y(), 0.0);
    EXPECT_LT(q.y(), 1.25);
  }
}

TEST(SceneGenerator, OmplCorridor) {
  for (int n : {7, 10, 20}) {
    const double gap = (1.1 * std::numbers::pi + std::log(n) / n) / n, w = 0.625 - gap;
    const GeneratedScene s = corridor_scene(n, 1);
    expect_demo_scene(s, n, Vec2((w + gap) * 0.95, std::min(4.0 * gap, 0.5)));
    EXPECT_EQ(s.problem.world.polygons.size(), 6u);  // two blocks and four walls
    EXPECT_NEAR((s.problem.robot.base - Vec2(0.0, gap / 2)).norm(), 0.0, 1e-15);
  }
  EXPECT_THROW(corridor_scene(6, 1), std::invalid_argument);
  EXPECT_NE(corridor_scene(10, 1).problem.goal, corridor_scene(10, 2).problem.goal);
}

TEST(SceneGenerator, OmplConstricted) {
  for (int n : {3, 5, 10, 20}) {
    const double gap = 2.0 * std::log10(n) / n;
    const GeneratedScene s = constricted_scene(n, 1);
    expect_demo_scene(s, n, Vec2(0.75, 0.5 + 1.5 * gap));
    EXPECT_EQ(s.problem.world.polygons.size(), 7u);
  }
  EXPECT_THROW(constricted_scene(2, 1), std::invalid_argument);
}

TEST(SceneGenerator, FreeSpaceAtAnyNumberOfLinks) {
  for (int n : {1, 2, 10, 100}) {
    const Problem p = round_trip(free_space_scene(n));
    EXPECT_TRUE(p.world.empty());
    EXPECT_EQ(p.start, std::vector<double>(static_cast<std::size_t>(n), 0.5));
    EXPECT_EQ(p.goal, std::vector<double>(static_cast<std::size_t>(n), 1.0));
  }
}

TEST(SceneGenerator, ManyCircles) {
  const Problem far = round_trip(many_circles_scene(10000, false, 1));
  EXPECT_EQ(far.world.circles.size(), 10000u);
  for (const Circle& c : far.world.circles) EXPECT_GE(c.center.norm(), 4.5 - 1e-4);
  const Problem near = round_trip(many_circles_scene(1000, true, 1));
  EXPECT_EQ(near.world.circles.size(), 1000u);
  for (const Circle& c : near.world.circles) EXPECT_LE(c.center.norm(), 0.8 + 1e-4);
  EXPECT_EQ(near.start, (std::vector<double>{0.3, 1.2, 0.8}));
}

// Table 1's joint 1 is what the torque sizing reproduces for the paper's arm (equal links here).
TEST(SceneGenerator, TorqueLimitsScaleWithTheLoad) {
  const Robot flat = scaled_robot(3, 0.8, false), upright = scaled_robot(3, 0.8, true);
  EXPECT_NEAR(flat.links[0].max_torque, 30.0, 5.0);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_GT(upright.links[k].max_torque, flat.links[k].max_torque);
  for (const Robot& r : {scaled_robot(100, 1.0, false), scaled_robot(10, 1.0, true)})  // none stronger than its carrier
    for (std::size_t k = 1; k < r.links.size(); ++k) EXPECT_LE(r.links[k].max_torque, r.links[k - 1].max_torque);
  EXPECT_GT(flat.links[0].max_torque, flat.links[1].max_torque);
  // Upright, each joint holds what it carries stretched out horizontally, with a margin.
  EXPECT_GT(upright.links[0].max_torque, 9.81 * (2.667 * (0.1333 + 0.4 + 0.6667)) * 1.2);
}

}  // namespace
}  // namespace heptaplan::bench
