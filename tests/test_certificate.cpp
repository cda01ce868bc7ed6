#include "core/certify/certificate.hpp"
#include "core/model/world_index.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

using namespace heptaplan;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
const std::vector<double> start{0.0, 0.3, 0.2}, goal{2.2, 0.1, 0.5}, genes{3, -2, 1, 4, -5, 2};

Robot arm(std::vector<double> lengths, double radius = 0.0) {
  Robot robot;
  for (double l : lengths) robot.links.push_back(Link{.length = l, .radius = radius});
  return robot;
}

double clearance_at(const Robot& robot, const World& world, const JointPath& path, double r) {
  std::vector<double> theta(path.dof());
  path.evaluate(r, 0, theta);
  return arm_clearance(robot, world, theta);
}

// Dense sampling, then a finer look around the lowest sample: the true minimum to ~1e-10.
std::pair<double, double> sampled_minimum(const Robot& robot, const World& world, const JointPath& path,
                                          int n = 100'000) {
  double best = inf, at = 0;
  auto look = [&](double r) {
    const double c = clearance_at(robot, world, path, r);
    if (c < best) best = c, at = r;
  };
  for (int i = 0; i <= n; ++i) look(double(i) / n);
  const double centre = at;
  for (int i = -1000; i <= 1000; ++i) look(std::clamp(centre + i * 1e-3 / n, 0.0, 1.0));
  return {best, at};
}

// A thin radial wall: a rectangle from radius `from` to `to` around direction `angle`.
Polygon wall(double angle, double width, double from = 0.5, double to = 0.9) {
  const Vec2 e(std::cos(angle), std::sin(angle)), n(-e.y(), e.x());
  return {{from * e - 0.5 * width * n, to * e - 0.5 * width * n, to * e + 0.5 * width * n, from * e + 0.5 * width * n}};
}

bool samples_collide(const Robot& robot, const World& world, const JointPath& path, int n) {
  std::vector<double> theta(path.dof());
  for (int i = 0; i <= n; ++i) {
    path.evaluate(double(i) / n, 0, theta);
    if (arm_collides(robot, world, theta)) return true;
  }
  return false;
}

}  // namespace

TEST(Certificate, EmptyWorldIsFree) {
  const JointPath path = JointPath::single({joint_polynomial(0.0, 3.0, 5.0, -2.0)});
  const Certificate c = certify_path(arm({1}), World{}, path);
  EXPECT_EQ(c.verdict, Verdict::proven);
  EXPECT_EQ(c.clearance_lower, inf);
  EXPECT_EQ(c.clearance_upper, inf);
}

TEST(Certificate, CatchesAThinWallSweptBetweenSamples) {
  // One link turning 3 rad, fastest at r = 0.5 (0.056 rad per 1/100 of r there). The wall
  // sits between the samples r = 0.50 and 0.51, and off the midpoint r = 0.505 as well.
  const Robot robot = arm({1});
  const JointPath path = JointPath::single({joint_polynomial(0.0, 3.0, 0.0, 0.0)});
  const World world{.polygons = {wall(path.value(0, 0.5025), 0.002)}, .circles = {}};
  ASSERT_FALSE(samples_collide(robot, world, path, 100));
  const Certificate c = certify_path(robot, world, path);
  EXPECT_EQ(c.verdict, Verdict::violated);
  EXPECT_GT(c.witness, 0.50);
  EXPECT_LT(c.witness, 0.505);
  const double theta = path.value(0, c.witness);
  EXPECT_TRUE(arm_collides(robot, world, std::span(&theta, 1)));
  EXPECT_LE(c.clearance_upper, 0.0);
  EXPECT_LE(c.clearance_lower, c.clearance_upper);
}

TEST(Certificate, LooseToleranceStillCatchesTheWall) {
  // With tolerance = inf nothing is refined once positive, so the motion bound must be sound,
  // and here it is nearly tight: on [0.50, 0.51] the tip of this straight arm turns 0.0281 rad
  // each side of r = 0.505, the bound V h allows 0.028125, and the wall's near face is 0.0255
  // rad ahead of the midpoint's pose, just inside the tip's reach (from radius 0.99), where
  // points move almost as fast as the tip. A bound 10% low misses the wall.
  // Link 2's bound must include link 1's rotation although its own joint is still.
  const Robot robot = arm({0.5, 0.5});
  const JointPath path =
      JointPath::single({joint_polynomial(0.0, 3.0, 0.0, 0.0), joint_polynomial(0.0, 0.0, 0.0, 0.0)});
  const World fast{.polygons = {wall(path.value(0, 0.505) + 0.026, 0.001, 0.99, 1.5)}, .circles = {}};
  ASSERT_FALSE(samples_collide(robot, fast, path, 100));
  EXPECT_EQ(certify_path(robot, fast, path, {.tolerance = inf}).verdict, Verdict::violated);
  // Near r = 0 the joint is slow and the Taylor bound from the midpoint applies: on [0, 0.01]
  // the tip turns 2.583e-5 rad beyond its pose at r = 0.005, the bound allows 2.597e-5 (2.259e-5
  // without the jerk term's 1/6), and the wall's near face is 2.43e-5 rad ahead.
  const World slow{.polygons = {wall(path.value(0, 0.005) + 2.45e-5, 4e-7, 0.99, 1.5)}, .circles = {}};
  ASSERT_FALSE(samples_collide(robot, slow, path, 100));
  EXPECT_EQ(certify_path(robot, slow, path, {.tolerance = inf}).verdict, Verdict::violated);
}

TEST(Certificate, FreePathClearanceIsTightAndSound) {
  const Robot robot = arm({0.5, 0.4, 0.3}, 0.02);
  // The arm sweeps the upper half plane; a disc near the start pose and one near the path.
  const World world{.polygons = {{{{0.6, -0.6}, {0.8, -0.6}, {0.8, -0.4}, {0.6, -0.4}}}},
                    .circles = {Circle{{1.15, 0.0}, 0.1}, Circle{{0.55, 1.2}, 0.1}}};
  const JointPath path = JointPath::from_genes(start, goal, genes);
  const Certificate c = certify_path(robot, world, path);
  ASSERT_EQ(c.verdict, Verdict::proven);
  const auto [truth, at] = sampled_minimum(robot, world, path);
  std::cout << "clearance " << truth << " at r = " << at << ", " << c.intervals << " intervals\n";
  EXPECT_GT(truth, 0.0);
  EXPECT_LE(c.clearance_lower, truth);
  EXPECT_LE(truth, c.clearance_lower + 1e-6 + 1e-9);
  EXPECT_LE(c.clearance_upper - c.clearance_lower, 1e-6);
  EXPECT_GE(c.clearance_upper, truth - 1e-9);  // a measured value cannot be below the minimum
  EXPECT_DOUBLE_EQ(clearance_at(robot, world, path, c.witness), c.clearance_upper);
}

TEST(Certificate, LooseToleranceNeedsFewerIntervals) {
  const Robot robot = arm({0.5, 0.4, 0.3});
  const World world{.polygons = {}, .circles = {Circle{{0.55, 1.2}, 0.1}}};
  const JointPath path = JointPath::from_genes(start, goal, genes);
  const Certificate tight = certify_path(robot, world, path);
  const Certificate loose = certify_path(robot, world, path, {.tolerance = inf});
  ASSERT_EQ(tight.verdict, Verdict::proven);
  ASSERT_EQ(loose.verdict, Verdict::proven);
  EXPECT_LT(loose.intervals, tight.intervals);
  EXPECT_LE(loose.clearance_lower, tight.clearance_lower);
  EXPECT_GT(loose.clearance_lower, 0.0);
}

// A relative tolerance stops once the bound is within that share of the smallest clearance
// measured, says so in `tolerance`, and stays a lower bound of the true minimum; an absolute
// tolerance above it wins.
TEST(Certificate, RelativeToleranceIsAShareOfTheClearance) {
  const Robot robot = arm({0.5, 0.4, 0.3}, 0.02);
  const World world{.polygons = {{{{0.6, -0.6}, {0.8, -0.6}, {0.8, -0.4}, {0.6, -0.4}}}},
                    .circles = {Circle{{1.15, 0.0}, 0.1}, Circle{{0.55, 1.2}, 0.1}}};
  const JointPath path = JointPath::from_genes(start, goal, genes);
  const auto [truth, at] = sampled_minimum(robot, world, path);
  const Certificate tight = certify_path(robot, world, path, {.tolerance = 1e-4});
  const Certificate share = certify_path(robot, world, path, {.tolerance = 1e-4, .relative_tolerance = 0.02});
  ASSERT_EQ(share.verdict, Verdict::proven);
  EXPECT_GT(0.02 * share.clearance_upper, 1e-4);  // the share is the looser of the two here
  EXPECT_EQ(share.tolerance, 0.02 * share.clearance_upper);
  EXPECT_LE(share.clearance_lower, truth);
  EXPECT_GE(share.clearance_lower, share.clearance_upper - share.tolerance);
  EXPECT_LT(share.intervals, tight.intervals);  // it did stop earlier
  EXPECT_EQ(tight.tolerance, 1e-4);
  const Certificate absolute = certify_path(robot, world, path, {.tolerance = 1.0, .relative_tolerance = 0.02});
  EXPECT_EQ(absolute.tolerance, 1.0);
}

TEST(Certificate, UndecidedWhenOutOfIntervals) {
  const Robot robot = arm({1});
  const JointPath path = JointPath::single({joint_polynomial(0.0, 3.0, 0.0, 0.0)});
  const World world{.polygons = {}, .circles = {Circle{{0.0, 2.0}, 0.9}}};  // 0.1 beyond the tip's circle
  const Certificate c = certify_path(robot, world, path, {.initial_intervals = 4, .max_intervals = 5});
  EXPECT_EQ(c.verdict, Verdict::undecided);
  EXPECT_LE(c.clearance_lower, c.clearance_upper);
}

namespace {

// Up to `count` small circles and triangles (two of three circles) in [-1.3, 1.3]^2, none
// within 0.3 of the base.
void scatter(World& world, int count, std::mt19937& rng) {
  std::uniform_real_distribution<double> coordinate(-1.3, 1.3), size(0.02, 0.15);
  for (int i = 0; i < count; ++i) {
    const Vec2 c(coordinate(rng), coordinate(rng));
    if (c.norm() < 0.3) continue;  // keep the base free
    if (i % 3)
      world.circles.push_back({c, 0.3 * size(rng)});
    else
      world.polygons.push_back({{c, c + Vec2(size(rng), 0), c + Vec2(0, size(rng))}});
  }
}

}  // namespace

// verdict_only measures a clearance only as far as its bound: the bisection must still split the
// same leaves in the same order, so the verdict and the intervals examined are the full
// certificate's, with or without a limit that leaves it undecided, scanned or indexed.
TEST(Certificate, VerdictOnlyDecidesTheSameLeavesInTheSameOrder) {
  const Robot robot = arm({0.5, 0.4, 0.3}, 0.01);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> gene(-20, 20);
  World sparse{
      .polygons = {{{{0.6, -0.6}, {0.8, -0.6}, {0.8, -0.4}, {0.6, -0.4}}}, {{{-0.3, -0.9}, {0.3, -0.9}, {0.0, -0.6}}}},
      .circles = {Circle{{1.15, 0.0}, 0.1}, Circle{{0.55, 1.2}, 0.1}}};
  World dense = sparse;  // indexed: more than WorldIndex::kMinIndexed obstacles
  scatter(dense, 120, rng);
  int counts[3] = {};
  for (const World* world : {&sparse, &dense}) {
    const WorldIndex index(*world);
    for (int trial = 0; trial < 150; ++trial) {
      std::vector<double> genes(6);
      for (double& g : genes) g = gene(rng);
      const JointPath path = JointPath::from_genes(start, goal, genes);
      for (const long limit : {2'000'000L, 101L}) {
        const CertificateOptions full{.tolerance = inf, .max_intervals = limit};
        // The default (finite) tolerance: verdict_only implies an infinite one.
        const CertificateOptions verdict{.max_intervals = limit, .verdict_only = true};
        const Certificate a = certify_path(robot, index, path, full), b = certify_path(robot, index, path, verdict);
        ASSERT_EQ(a.verdict, b.verdict) << trial << " " << limit;
        ASSERT_EQ(a.intervals, b.intervals) << trial << " " << limit;
        if (a.verdict == Verdict::violated) {
          ASSERT_EQ(a.witness, b.witness) << trial;
        }
        ++counts[static_cast<int>(a.verdict)];
      }
    }
  }
  std::cout << counts[0] << " proven, " << counts[1] << " violated, " << counts[2] << " undecided\n";
  for (int c : counts) EXPECT_GT(c, 5);  // each verdict met
}

// A verdict is the path's: any first partition ends in it, as the bisection splits every leaf
// whose bound reaches an obstacle (the waypoint search's motion checks start from 4 leaves).
// Random straight segments in joint space, as RRTConnect's motions are, and random polynomials.
TEST(Certificate, AVerdictDoesNotDependOnTheFirstPartition) {
  const Robot robot = arm({0.5, 0.4, 0.3}, 0.01);
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> angle(0.0, 2 * std::numbers::pi), step(-0.6, 0.6), gene(-5, 5);
  World world{.polygons = {{{{0.6, -0.6}, {0.8, -0.6}, {0.8, -0.4}, {0.6, -0.4}}}}, .circles = {}};
  scatter(world, 24, rng);
  const WorldIndex index(world);
  int counts[3] = {};
  long fine = 0, coarse = 0;
  for (int trial = 0; trial < 400; ++trial) {
    JointPath path;
    if (trial % 2) {
      std::vector<double> genes(6);
      for (double& g : genes) g = gene(rng);
      path = JointPath::from_genes(start, goal, genes);
    } else {
      std::vector<Coefficients> rows;
      for (int k = 0; k < 3; ++k) rows.push_back({angle(rng), step(rng), 0, 0, 0, 0, 0, 0});
      path = JointPath::single(std::move(rows));
    }
    const Certificate a = certify_path(robot, index, path, {.verdict_only = true});
    for (const int first : {1, 4, 13}) {
      const Certificate b = certify_path(robot, index, path, {.initial_intervals = first, .verdict_only = true});
      ASSERT_EQ(a.verdict, b.verdict) << trial << " from " << first;
      if (first == 4) fine += a.intervals, coarse += b.intervals;
    }
    ++counts[static_cast<int>(a.verdict)];
  }
  std::cout << counts[0] << " proven, " << counts[1] << " violated, " << counts[2] << " undecided; " << fine
            << " leaves from 100, " << coarse << " from 4\n";
  EXPECT_GT(counts[0], 50);
  EXPECT_GT(counts[1], 50);
  EXPECT_EQ(counts[2], 0);
  EXPECT_LT(coarse, fine / 2);
}

TEST(Certificate, VerdictsAgreeWithDenseSamplingOnRandomPaths) {
  const Robot robot = arm({0.5, 0.4, 0.3}, 0.01);
  const World world{
      .polygons = {{{{0.6, -0.6}, {0.8, -0.6}, {0.8, -0.4}, {0.6, -0.4}}}, {{{-0.3, -0.9}, {0.3, -0.9}, {0.0, -0.6}}}},
      .circles = {Circle{{1.15, 0.0}, 0.1}, Circle{{0.55, 1.2}, 0.1}}};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> gene(-20, 20);
  int free = 0, collision = 0;
  long intervals = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<double> genes(6);
    for (double& g : genes) g = gene(rng);
    const JointPath path = JointPath::from_genes(start, goal, genes);
    const Certificate c = certify_path(robot, world, path);
    const Certificate loose = certify_path(robot, world, path, {.tolerance = inf});
    ASSERT_NE(c.verdict, Verdict::undecided) << trial;
    EXPECT_EQ(loose.verdict, c.verdict) << trial;
    if (c.verdict == Verdict::proven) {
      ++free;
      intervals += c.intervals;
      const double truth = sampled_minimum(robot, world, path, 20'000).first;
      EXPECT_LE(c.clearance_lower, truth) << trial;
      EXPECT_LE(truth, c.clearance_lower + 1e-6 + 1e-9) << trial;
      EXPECT_LE(loose.clearance_lower, truth) << trial;
    } else {
      ++collision;
      EXPECT_LE(clearance_at(robot, world, path, c.witness), 0.0) << trial;
    }
  }
  std::cout << free << " free (mean " << (free ? intervals / free : 0) << " intervals), " << collision << " collide\n";
  EXPECT_GT(free, 3);
  EXPECT_GT(collision, 3);
}
