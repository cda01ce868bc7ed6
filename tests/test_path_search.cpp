// Step 1: Eq. 9 by Simpson's rule against a fine quadrature, Eq. 8's death penalty against a
// plain re-implementation, and the search's certification of what it returns.
#include "core/path/path_search.hpp"

#include "heptaplan/kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace heptaplan;

namespace {

Problem three_links(std::vector<Circle> circles = {}) {
  Problem s;
  s.name = "test";
  for (double length : {0.3, 0.3, 0.2}) {
    Link l;
    l.length = length;
    l.mass = 1.0;
    l.max_velocity = l.max_acceleration = l.max_jerk = l.max_torque = 10.0;
    s.robot.links.push_back(l);
  }
  s.world.circles = std::move(circles);
  s.start = {0.3, 1.2, 0.8};
  s.goal = {2.1, 0.6, 1.5};
  return s;
}

// Eq. 9 by the trapezoid rule on a million sub-intervals.
double fine_distance(const JointPath& p, int k) {
  const int n = 1'000'000;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double d = p.value(k, static_cast<double>(i) / n, 1);
    sum += (i == 0 || i == n ? 0.5 : 1.0) * std::sqrt(1 + d * d);
  }
  return sum / n;
}

// Eq. 8 written out plainly from the joint path and the world.
double plain_fitness(const Problem& s, const Options& o, std::span<const double> genes) {
  const JointPath p = JointPath::from_genes(s.start, s.goal, genes);
  std::vector<double> q(3);
  for (int i = 0; i < o.samples; ++i) {
    p.evaluate(static_cast<double>(i) / (o.samples - 1), 0, q);
    for (int k = 0; k < 3; ++k)
      if (q[k] < s.robot.links[k].joint_min || q[k] > s.robot.links[k].joint_max) return 0.0;
    if (arm_collides(s.robot, s.world, q)) return 0.0;
  }
  double total = 0.0;
  for (int k = 0; k < 3; ++k) total += fine_distance(p, k);
  return 1.0 / total;
}

}  // namespace

TEST(TravelDistance, SimpsonMatchesFineQuadrature) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> gene(-100.0, 100.0);
  for (int trial = 0; trial < 5; ++trial) {
    const JointPath p = JointPath::from_genes(std::vector<double>{1.0}, std::vector<double>{2.5},
                                              std::vector<double>{gene(rng), gene(rng)});
    const double fine = fine_distance(p, 0);
    EXPECT_NEAR(travel_distance(p.joints()[0], 100), fine, 1e-4 * fine);  // the paper's 101 points
    EXPECT_NEAR(travel_distance(p.joints()[0], 20000), fine, 1e-8 * fine);
    EXPECT_NE(travel_distance(p.joints()[0], 100), travel_distance(p.joints()[0], 20000));
  }
  // A joint that does not move travels exactly 1 (the integrand is 1).
  EXPECT_DOUBLE_EQ(travel_distance(joint_polynomial(1.0, 1.0, 0.0, 0.0), 10), 1.0);
}

TEST(TravelDistance, SimpsonIntervalsAreEven) {
  EXPECT_EQ(simpson_intervals(101), 100);
  EXPECT_EQ(simpson_intervals(100), 100);
  EXPECT_EQ(simpson_intervals(3), 2);
}

TEST(PathFitness, AgreesWithAPlainImplementationOfEq8) {
  const Problem s = three_links({{Vec2(0.05, 0.62), 0.06}});
  const Options o;
  const PathFitness fitness(s, o);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> gene(-100.0, 100.0);
  int feasible = 0, infeasible = 0;
  for (int trial = 0; trial < 3000 && feasible < 5; ++trial) {
    std::vector<double> genes(6);
    for (double& g : genes) g = gene(rng) / (trial % 2 ? 1.0 : 20.0);
    const double expected = plain_fitness(s, o, genes);
    (expected > 0 ? feasible : infeasible)++;
    EXPECT_NEAR(fitness(genes), expected, 1e-4 * expected) << "trial " << trial;
  }
  EXPECT_GT(feasible, 0);
  EXPECT_GT(infeasible, 0);
}

TEST(PathFitness, DeathPenaltyForCollisionAndForLeavingTheJointRange) {
  const std::vector<double> quintic(6, 0.0);
  const Options o;
  const Problem unobstructed = three_links();
  EXPECT_GT(PathFitness(unobstructed, o)(quintic), 0.0);
  // A disc on the quintic path's tip trace half-way: touching it is fatal.
  Problem s = three_links();
  const JointPath p = JointPath::from_genes(s.start, s.goal, quintic);
  std::vector<double> mid(3);
  p.evaluate(0.5, 0, mid);
  s.world.circles.push_back({joint_positions(s.robot, mid).back(), 0.01});
  EXPECT_EQ(PathFitness(s, o)(quintic), 0.0);
  // Narrow joint 2's range below its path's peak.
  Problem narrow = three_links();
  narrow.robot.links[1].joint_max = 1.1;
  narrow.goal[1] = 1.05;
  narrow.start[1] = 1.0;
  EXPECT_GT(PathFitness(narrow, o)(quintic), 0.0);
  EXPECT_EQ(PathFitness(narrow, o)(std::vector<double>{0, 0, 0, -100, 0, 0}), 0.0);
}

TEST(PathSearch, ReturnsOnlyCertifiedPathsEvenWithCoarseSamples) {
  // With 5 samples most paths the samples call free are not; the search must notice.
  const Problem s = three_links({{Vec2(0.05, 0.62), 0.06}});
  Options o;
  o.samples = 5;
  long rejected = 0;
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    o.seed = seed;
    const PathSearchResult r = search_path(s, o);
    rejected += r.ga.rejected;
    if (!r.found) continue;
    ++found;
    EXPECT_EQ(certify_path(s.robot, s.world, r.path).verdict, Verdict::proven);
    EXPECT_TRUE(within_joint_limits(s.robot, r.path));
    EXPECT_EQ(r.certificate.verdict, Verdict::proven);
    EXPECT_DOUBLE_EQ(r.fitness, r.ga.best.fitness);
  }
  EXPECT_GT(found, 0);
  EXPECT_GT(rejected, 0) << "no sampled-feasible path was rejected: the test proves nothing";
}

TEST(PathSearch, ExactJointRangeCheckCatchesWhatSamplesMiss) {
  // Put joint 3's lower limit between its exact minimum and its smallest sampled value: the
  // samples pass, the exact check must not.
  Problem s = three_links();
  const Options o;
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> gene(-5.0, 5.0);
  std::vector<double> genes;
  JointPath p;
  double sampled = 0.0, exact = 0.0;
  for (int trial = 0; trial < 1000 && !(exact < sampled - 1e-9); ++trial) {
    genes = {0, 0, 0, 0, gene(rng), gene(rng)};
    p = JointPath::from_genes(s.start, s.goal, genes);
    sampled = INFINITY;
    for (int i = 0; i < o.samples; ++i) sampled = std::min(sampled, p.value(2, i / 100.0));
    exact = p.range(2).first;
  }
  ASSERT_LT(exact, sampled - 1e-9) << "no genes whose minimum falls between samples";
  s.robot.links[2].joint_min = 0.5 * (exact + sampled);
  s.start[2] = std::max(s.start[2], s.robot.links[2].joint_min);
  EXPECT_GT(PathFitness(s, o)(genes), 0.0);
  EXPECT_FALSE(within_joint_limits(s.robot, p));
}
