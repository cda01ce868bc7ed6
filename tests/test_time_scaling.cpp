// Step 2: the exact duration solver against closed forms, against bisection, against the
// paper's GA, and every returned T re-checked with inverse dynamics directly.
#include "core/certify/torque_certificate.hpp"
#include "core/model/dynamics.hpp"
#include "core/timing/time_scaling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace heptaplan;

namespace {

Robot paper_robot(Vec2 gravity = Vec2::Zero()) {
  Robot r;
  r.gravity = gravity;
  const double jerk[3] = {10, 15, 20}, torque[3] = {30, 25, 25}, length[3] = {0.3, 0.3, 0.2}, mass[3] = {3, 3, 2};
  for (int k = 0; k < 3; ++k) {
    Link l;
    l.length = length[k];
    l.mass = mass[k];
    l.inertia = mass[k] * length[k] * length[k] / 12;
    l.max_velocity = 3;
    l.max_acceleration = 8;
    l.max_jerk = jerk[k];
    l.max_torque = torque[k];
    r.links.push_back(l);
  }
  return r;
}

JointPath random_path(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> gene(-60.0, 60.0), angle(0.5, 5.5);
  std::vector<double> start(3), goal(3), genes(6);
  for (double& x : start) x = angle(rng);
  for (double& x : goal) x = angle(rng);
  for (double& x : genes) x = gene(rng);
  return JointPath::from_genes(start, goal, genes);
}

// Torques of the path timed to T at r, straight from the inverse dynamics.
std::vector<double> torque_at(const Robot& robot, const JointPath& p, double r, double t) {
  std::vector<double> q(3), qd(3), qdd(3), tau(3);
  p.evaluate(r, 0, q);
  p.evaluate(r, 1, qd);
  p.evaluate(r, 2, qdd);
  for (int k = 0; k < 3; ++k) qd[k] /= t, qdd[k] /= t * t;
  inverse_dynamics(robot, q, qd, qdd, robot.gravity, tau);
  return tau;
}

// Every limit at T, checked from scratch: exact kinematic peaks, torque on a fine grid.
bool feasible(const Robot& robot, const JointPath& p, double t, double slack = 1e-12) {
  for (int k = 0; k < 3; ++k) {
    const Link& l = robot.links[static_cast<std::size_t>(k)];
    if (p.peak(k, 1) / t > l.max_velocity * (1 + slack) || p.peak(k, 2) / (t * t) > l.max_acceleration * (1 + slack) ||
        p.peak(k, 3) / (t * t * t) > l.max_jerk * (1 + slack))
      return false;
  }
  for (int i = 0; i < kTorqueGrid; ++i) {
    const std::vector<double> tau = torque_at(robot, p, i / double(kTorqueGrid - 1), t);
    for (int k = 0; k < 3; ++k)
      if (std::abs(tau[k]) > robot.links[k].max_torque * (1 + slack)) return false;
  }
  return true;
}

// The shortest feasible T by bisection on the independent check.
double bisect_shortest(const Robot& robot, const JointPath& p, double lo, double hi) {
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (feasible(robot, p, mid) ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace

TEST(TimeScaling, TorqueSplitsIntoInertialOverTSquaredPlusGravity) {
  std::mt19937_64 rng(1);
  const Robot robot = paper_robot(Vec2(0, -9.81));
  const JointPath p = random_path(rng);
  const DurationProfile prof = duration_profile(robot, p, 101);
  const double t = 3.7;
  const int j = 4321;
  const std::vector<double> tau = torque_at(robot, p, j / double(kTorqueGrid - 1), t);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(tau[k], prof.check_inertial[j * 3 + k] / (t * t) + prof.check_gravity[j * 3 + k], 1e-10);
}

TEST(TimeScaling, ShortestTIsTheBisectionOptimumForTimeOnlyWeight) {
  std::mt19937_64 rng(2);
  for (const Vec2& g : {Vec2(0, 0), Vec2(0, -9.81)}) {
    Robot robot = paper_robot(g);
    for (Link& l : robot.links) l.max_torque *= 3;  // statically feasible in a vertical plane
    Options o;
    o.duration.torque_weight = 1.0;
    for (int trial = 0; trial < 5; ++trial) {
      const JointPath p = random_path(rng);
      const DurationResult d = exact_duration(robot, duration_profile(robot, p, 101), o);
      ASSERT_TRUE(d.found);
      EXPECT_TRUE(feasible(robot, p, d.duration, 0.0)) << "returned T violates a limit";
      const double shortest = bisect_shortest(robot, p, 1e-3, 100.0);
      EXPECT_NEAR(d.duration, shortest, 1e-6 * shortest);
      EXPECT_FALSE(feasible(robot, p, d.duration * (1 - 1e-6))) << "a smaller T is feasible";
      EXPECT_DOUBLE_EQ(d.duration, d.feasible_min);
    }
  }
}

TEST(TimeScaling, MatchesTheClosedFormWithoutGravity) {
  // Without gravity S(T) = c / T^2, so a T + (1 - a) c / T^2 is least at T = (2 (1 - a) c / a)^(1/3).
  std::mt19937_64 rng(3);
  Robot robot = paper_robot();
  for (Link& l : robot.links) l.max_velocity = l.max_acceleration = l.max_jerk = l.max_torque = 1e6;
  Options o;
  for (double a : {0.05, 0.3, 0.9}) {
    o.duration.torque_weight = a;
    const JointPath p = random_path(rng);
    const DurationProfile prof = duration_profile(robot, p, 101);
    double c = 0.0;
    for (int j = 0; j < 101; ++j)
      c += std::hypot(prof.cost_inertial[j * 3], prof.cost_inertial[j * 3 + 1], prof.cost_inertial[j * 3 + 2]);
    c /= 101;
    const double expected = std::cbrt(2 * (1 - a) * c / a);
    const DurationResult d = exact_duration(robot, prof, o);
    ASSERT_TRUE(d.found);
    EXPECT_NEAR(d.duration, std::clamp(expected, d.feasible_min, d.feasible_max), 1e-6 * expected);
    EXPECT_NEAR(d.fitness, 1 / duration_cost(prof, d.duration, a), 1e-12);
  }
}

TEST(TimeScaling, ExactIsNeverWorseThanThePapersGa) {
  std::mt19937_64 rng(4);
  for (const Vec2& g : {Vec2(0, 0), Vec2(0, -9.81)}) {
    Robot robot = paper_robot(g);
    for (Link& l : robot.links) l.max_torque *= 3;
    for (int trial = 0; trial < 4; ++trial) {
      const JointPath p = random_path(rng);
      const DurationProfile prof = duration_profile(robot, p, 101);
      Options o;
      o.seed = static_cast<std::uint64_t>(trial + 1);
      const DurationResult exact = exact_duration(robot, prof, o);
      const DurationResult ga = ga_duration(robot, prof, o);
      ASSERT_TRUE(exact.found);
      EXPECT_TRUE(feasible(robot, p, exact.duration, 0.0));
      if (ga.found) {
        EXPECT_TRUE(feasible(robot, p, ga.duration, 0.0)) << "the GA returned an infeasible T";
        EXPECT_GE(exact.fitness, ga.fitness * (1 - 1e-12));
      }
    }
  }
}

TEST(TimeScaling, TorqueCanSetTheShortestDuration) {
  // A heavy arm in a vertical plane whose torque limits sit just above the static load.
  std::mt19937_64 rng(5);
  Robot robot = paper_robot(Vec2(0, -9.81));
  for (Link& l : robot.links) l.max_velocity = l.max_acceleration = l.max_jerk = 1e3;
  const JointPath p = random_path(rng);
  const DurationProfile prof = duration_profile(robot, p, 101);
  double static_peak[3] = {0, 0, 0};
  for (std::size_t j = 0; j < prof.check_gravity.size(); ++j)
    static_peak[j % 3] = std::max(static_peak[j % 3], std::abs(prof.check_gravity[j]));
  for (int k = 0; k < 3; ++k) robot.links[k].max_torque = 1.2 * static_peak[k] + 0.5;
  Options o;
  o.duration.torque_weight = 1.0;
  const DurationResult d = exact_duration(robot, prof, o);
  ASSERT_TRUE(d.found);
  EXPECT_EQ(d.binding.rfind("torque", 0), 0u) << d.binding;
  EXPECT_NEAR(torque_ratio(robot, prof, d.duration), 1.0, 1e-6);
  EXPECT_TRUE(feasible(robot, p, d.duration, 0.0));
  EXPECT_FALSE(feasible(robot, p, d.duration * (1 - 1e-6)));
}

TEST(TimeScaling, EveryReturnedDurationIsTorqueCertifiedBetweenGridPoints) {
  // The grid alone lets torque through between its points; the cutting planes must not.
  std::mt19937_64 rng(8);
  int points_added = 0;
  for (int trial = 0; trial < 12; ++trial) {
    Robot robot = paper_robot(trial % 2 ? Vec2(0, -9.81) : Vec2::Zero());
    for (Link& l : robot.links) l.max_velocity = l.max_acceleration = l.max_jerk = 1e9;  // torque binds
    if (trial % 2)
      for (Link& l : robot.links) l.max_torque *= 3;
    const JointPath p = random_path(rng);
    const DurationProfile prof = duration_profile(robot, p, 101);
    Options o;
    o.duration.torque_weight = 1.0;
    const DurationResult d = exact_duration(robot, prof, o);
    ASSERT_TRUE(d.found);
    EXPECT_TRUE(d.torque_certified);
    points_added += d.torque_points_added;
    for (double t : {d.feasible_min, d.duration, d.feasible_max})
      EXPECT_EQ(certify_torque(robot, p, t, 0.0).verdict, Verdict::proven) << "trial " << trial << " T " << t;
    EXPECT_GT(torque_ratio(robot, prof, d.duration), 1 - 1e-6) << "the torque limit should bind";
  }
  EXPECT_GT(points_added, 0) << "no grid violation was ever found: the test proves nothing";
}

TEST(TimeScaling, NoDurationWhenGravityAloneExceedsATorqueLimit) {
  std::mt19937_64 rng(6);
  Robot robot = paper_robot(Vec2(0, -9.81));
  robot.links[0].max_torque = 1.0;
  const JointPath p = random_path(rng);
  const DurationProfile prof = duration_profile(robot, p, 101);
  EXPECT_FALSE(exact_duration(robot, prof, Options{}).found);
  EXPECT_FALSE(ga_duration(robot, prof, Options{}).found);
}

TEST(TimeScaling, DurationRangeIsRespected) {
  std::mt19937_64 rng(7);
  const Robot robot = paper_robot();
  const JointPath p = random_path(rng);
  const DurationProfile prof = duration_profile(robot, p, 101);
  Options o;
  o.duration.torque_weight = 1.0;
  const double shortest = exact_duration(robot, prof, o).duration;
  o.duration.range.min = shortest * 1.5;
  o.duration.range.max = shortest * 2.0;
  const DurationResult d = exact_duration(robot, prof, o);
  ASSERT_TRUE(d.found);
  EXPECT_NEAR(d.duration, o.duration.range.min, 1e-9 * shortest);
  o.duration.range.min = 0.0;
  o.duration.range.max = shortest * 0.9;
  EXPECT_FALSE(exact_duration(robot, prof, o).found);
}
