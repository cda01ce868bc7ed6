// The broad phase (core/model/world_index.hpp) against the full scan (world.hpp): the same bits
// on random arms and worlds, and far obstacles that change no plan.
#include "core/model/world_index.hpp"
#include "core/model/world_queries.hpp"
#include "heptaplan/io/result.hpp"
#include "heptaplan/io/scene.hpp"
#include "heptaplan/plan.hpp"
#include "heptaplan/world.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

using namespace heptaplan;

namespace {

constexpr double pi = std::numbers::pi;

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// A random obstacle around c: a disc, a square, a triangle or an L.
void add_obstacle(World& world, Vec2 c, double size, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.2, 1.0);
  switch (rng() % 4) {
    case 0: world.circles.push_back({c, size * u(rng)}); break;
    case 1: world.polygons.push_back({{c, c + Vec2(size, 0), c + Vec2(size, size), c + Vec2(0, size)}}); break;
    case 2:
      world.polygons.push_back({{c, c + Vec2(size * u(rng), 0.1 * size), c + Vec2(0.3 * size, size * u(rng))}});
      break;
    default:
      world.polygons.push_back({{c, c + Vec2(size, 0), c + Vec2(size, size / 2), c + Vec2(size / 2, size / 2),
                                 c + Vec2(size / 2, size), c + Vec2(0, size)}});
  }
}

// Obstacles near the arm's reach (some touching it) and far beyond it.
World random_world(std::mt19937& rng, double reach) {
  std::uniform_real_distribution<double> angle(0.0, 2 * pi), near(0.0, 1.2 * reach), far(2 * reach, 8 * reach),
      size(0.01, 0.3);
  World world;
  const int count = static_cast<int>(rng() % 150);
  for (int i = 0; i < count; ++i) {
    const double a = angle(rng), d = rng() % 3 ? far(rng) : near(rng);
    add_obstacle(world, Vec2(d * std::cos(a), d * std::sin(a)), size(rng) * reach, rng);
  }
  return world;
}

Robot random_arm(std::mt19937& rng) {
  std::uniform_real_distribution<double> length(0.05, 0.6), radius(0.0, 0.05);
  Robot robot;
  const int links = 1 + static_cast<int>(rng() % 6);
  const bool capsules = rng() % 2;
  for (int k = 0; k < links; ++k)
    robot.links.push_back(Link{.length = length(rng), .radius = capsules ? radius(rng) : 0.0});
  return robot;
}

double reach_of(const Robot& robot) {
  double reach = 0.0;
  for (const Link& l : robot.links) reach += l.length;
  return reach;
}

}  // namespace

TEST(WorldIndex, SmallWorldsAreScannedLargeOnesIndexed) {
  World world;
  for (int i = 0; i < 10; ++i) world.circles.push_back({Vec2(i, 0), 0.1});
  EXPECT_FALSE(WorldIndex(world).indexed());
  EXPECT_TRUE(WorldIndex(world, 10).indexed());
  EXPECT_FALSE(WorldIndex(World{}, 0).indexed());
}

TEST(WorldIndex, EveryQueryEqualsTheFullScanBitForBit) {
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> angle(0.0, 2 * pi);
  int collisions = 0, deficits = 0, poses = 0;
  for (int scene = 0; scene < 150; ++scene) {
    const Robot robot = random_arm(rng);
    const World world = random_world(rng, reach_of(robot));
    const WorldIndex index(world, 0);  // a tree for every world, however small
    // Obstacles beyond twice the reach in a second tree, built when a query needs it; in every
    // other scene the arm's base is moved, so that most of the world lies out of its reach.
    Robot based = robot;
    if (scene % 2) based.base = Vec2(angle(rng) - pi, angle(rng) - pi);
    const WorldIndex split(world, based, 0);
    const auto pieces = convex_pieces(world);
    const double margin = std::vector<double>{0.0, 0.02, 0.2}[rng() % 3];
    const auto n = static_cast<std::size_t>(robot.dof());
    std::vector<double> theta(n), scanned(n), indexed(n);
    for (int pose = 0; pose < 60; ++pose, ++poses) {
      for (double& t : theta) t = angle(rng);
      link_clearances(robot, world, theta, scanned);
      link_clearances(robot, index, theta, indexed);
      for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(bits(scanned[k]), bits(indexed[k])) << scene << " " << pose;
      ASSERT_EQ(bits(arm_clearance(robot, world, theta)), bits(arm_clearance(robot, index, theta)));
      const bool collides = arm_collides(robot, world, theta);
      ASSERT_EQ(collides, arm_collides(robot, index, theta));
      const ArmDeficit a = arm_deficit(robot, world, pieces, theta, margin);
      const ArmDeficit b = arm_deficit(robot, index, pieces, theta, margin);
      ASSERT_EQ(bits(a.deficit), bits(b.deficit));
      ASSERT_EQ(a.collides, b.collides);
      const Segment s{Vec2(angle(rng) - pi, angle(rng) - pi), Vec2(angle(rng) - pi, angle(rng) - pi)};
      ASSERT_EQ(bits(distance_to_world(s, world)), bits(distance_to_world(s, index)));
      // The split index, for the arm it was made for and for any segment.
      link_clearances(based, world, theta, scanned);
      link_clearances(based, split, theta, indexed);
      for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(bits(scanned[k]), bits(indexed[k])) << scene << " " << pose;
      ASSERT_EQ(bits(arm_clearance(based, world, theta)), bits(arm_clearance(based, split, theta)));
      ASSERT_EQ(arm_collides(based, world, theta), arm_collides(based, split, theta));
      const ArmDeficit c = arm_deficit(based, world, pieces, theta, margin);
      const ArmDeficit d = arm_deficit(based, split, pieces, theta, margin);
      ASSERT_EQ(bits(c.deficit), bits(d.deficit));
      ASSERT_EQ(c.collides, d.collides);
      ASSERT_EQ(bits(distance_to_world(s, world)), bits(distance_to_world(s, split)));
      collisions += collides;
      deficits += a.deficit > 0;
    }
  }
  // The random poses reach both sides of every cut-off.
  EXPECT_GT(collisions, poses / 20);
  EXPECT_LT(collisions, poses - poses / 20);
  EXPECT_GT(deficits, collisions);
}

// A world of nothing but obstacles out of reach: every query needs the far tree, built by the
// first query (here through a copy of the index) and used by the original too.
TEST(WorldIndex, AWorldOutOfReachIsIndexedWhenFirstNeeded) {
  Robot robot;
  robot.links = {Link{.length = 0.5}, Link{.length = 0.5}};
  World world;
  for (int i = 0; i < 200; ++i) world.circles.push_back({Vec2(3.0 + 0.01 * i, 2.0), 0.05});
  world.polygons.push_back({{Vec2(-4, -4), Vec2(-3, -4), Vec2(-3, -3)}});
  const WorldIndex split(world, robot, 0);
  const WorldIndex copy = split;
  const std::vector<double> theta{0.3, 0.4};
  std::vector<double> scanned(2), indexed(2);
  link_clearances(robot, world, theta, scanned);
  link_clearances(robot, copy, theta, indexed);
  for (std::size_t k = 0; k < 2; ++k) EXPECT_EQ(bits(scanned[k]), bits(indexed[k]));
  EXPECT_GT(indexed[0], 2.0);  // the far obstacles were looked at: the answer is finite
  EXPECT_EQ(bits(arm_clearance(robot, world, theta)), bits(arm_clearance(robot, split, theta)));
  EXPECT_FALSE(arm_collides(robot, split, theta));
}

// Nothing in reach and thousands of obstacles on a ring far out, as in docs/scaling.md: every
// nearest obstacle is a far one, and the hints hold one that was nearest to another pose, so a
// far tree skipped or searched too briefly returns a distance that is not the least.
// Rings of 200 and of 2,000: below and above the count from which the far tree is searched by
// its nearest boxes.
class FarRing : public ::testing::TestWithParam<int> {};

TEST_P(FarRing, EqualsTheFullScanBitForBit) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(0.0, 2 * pi), spread(-0.5, 0.5);
  Robot robot;
  robot.links = {Link{.length = 0.4, .radius = 0.02}, Link{.length = 0.4}};
  World world;
  for (int i = 0; i < GetParam(); ++i) {
    const double a = angle(rng), d = 5.0 + spread(rng);
    const Vec2 c(d * std::cos(a), d * std::sin(a));
    if (i % 10)
      world.circles.push_back({c, 0.01});
    else
      add_obstacle(world, c, 0.05, rng);
  }
  const WorldIndex split(world, robot);
  std::vector<double> theta(2), scanned(2), indexed(2);
  for (int pose = 0; pose < 100; ++pose) {
    for (double& t : theta) t = angle(rng);
    link_clearances(robot, world, theta, scanned);
    link_clearances(robot, split, theta, indexed);
    for (std::size_t k = 0; k < 2; ++k) ASSERT_EQ(bits(scanned[k]), bits(indexed[k])) << pose;
    ASSERT_EQ(bits(arm_clearance(robot, world, theta)), bits(arm_clearance(robot, split, theta))) << pose;
    const Segment s{Vec2(spread(rng), spread(rng)), Vec2(spread(rng), spread(rng))};
    ASSERT_EQ(bits(distance_to_world(s, world)), bits(distance_to_world(s, split))) << pose;
  }
}
INSTANTIATE_TEST_SUITE_P(WorldIndex, FarRing, ::testing::Values(200, 2000));

// A cap per link: the exact clearance, bit for bit, where it is below the cap, and the cap (to
// rounding) where it is not, whether the world is scanned, indexed or split.
TEST(WorldIndex, CappedClearancesAreExactBelowTheCapAndTheCapAbove) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> angle(0.0, 2 * pi), fraction(0.0, 1.5);
  int below = 0, above = 0;
  for (int scene = 0; scene < 100; ++scene) {
    const Robot robot = random_arm(rng);
    const World world = random_world(rng, reach_of(robot));
    const WorldIndex index(world, 0), split(world, robot, 0);
    const auto n = static_cast<std::size_t>(robot.dof());
    std::vector<double> theta(n), exact(n), caps(n), scanned(n), indexed(n), far(n);
    for (int pose = 0; pose < 30; ++pose) {
      for (double& t : theta) t = angle(rng);
      link_clearances(robot, world, theta, exact);
      for (std::size_t k = 0; k < n; ++k) caps[k] = std::isfinite(exact[k]) ? std::abs(exact[k]) * fraction(rng) : 1.0;
      link_clearances(robot, world, theta, scanned, caps);
      link_clearances(robot, index, theta, indexed, caps);
      link_clearances(robot, split, theta, far, caps);
      for (std::size_t k = 0; k < n; ++k)
        for (double got : {scanned[k], indexed[k], far[k]}) {
          if (exact[k] < caps[k]) {
            ++below;
            ASSERT_EQ(bits(got), bits(exact[k])) << scene << " " << pose << " " << k;
          } else {
            ++above;
            ASSERT_NEAR(got, caps[k], 1e-12 * (1 + caps[k])) << scene << " " << pose << " " << k;
          }
        }
    }
  }
  EXPECT_GT(below, 1000);
  EXPECT_GT(above, 1000);
}

TEST(WorldIndex, TenThousandFarCirclesChangeNoPlan) {
  Scene s = load_scene(HEPTAPLAN_SOURCE_DIR "/examples/paper_case_1.yaml");
  Result bare = plan(s.problem, s.options);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> angle(0.0, 2 * pi), spread(-0.5, 0.5);
  for (int i = 0; i < 10'000; ++i) {
    const double a = angle(rng), d = 5.0 + spread(rng);
    s.problem.world.circles.push_back({Vec2(d * std::cos(a), d * std::sin(a)), 0.01});
  }
  Result crowded = plan(s.problem, s.options);
  ASSERT_TRUE(crowded.success());
  EXPECT_FALSE(crowded.time_limit_reached);
  bare.timing = crowded.timing = {};
  bare.problem = crowded.problem;
  EXPECT_EQ(to_json(bare), to_json(crowded));
}
