// The Trajectory against independent derivations: its time derivatives against central
// differences of its own angles in time, its torques against inverse dynamics of those, its tip
// against forward kinematics, and the light dynamics_at against the full state_at.
#include "heptaplan/trajectory.hpp"

#include "core/model/dynamics.hpp"
#include "heptaplan/kinematics.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <stdexcept>

using namespace heptaplan;

namespace {

Robot three_links() {
  Robot robot;
  robot.gravity = Vec2(0.0, -9.81);
  for (double length : {0.3, 0.3, 0.2}) {
    Link link;
    link.length = length;
    link.mass = 2.0;
    link.inertia = link.mass * length * length / 12;
    robot.links.push_back(link);
  }
  return robot;
}

Trajectory random_trajectory(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(0.5, 2.5), gene(-20.0, 20.0), duration(0.5, 5.0);
  const std::vector<double> start = {angle(rng), angle(rng), angle(rng)}, goal = {angle(rng), angle(rng), angle(rng)};
  const std::vector<double> genes = {gene(rng), gene(rng), gene(rng), gene(rng), gene(rng), gene(rng)};
  return Trajectory(three_links(), JointPath::from_genes(start, goal, genes), duration(rng));
}

}  // namespace

TEST(Trajectory, DerivativesAreCentralDifferencesInTime) {
  std::mt19937_64 rng(5);
  for (int c = 0; c < 20; ++c) {
    const Trajectory tr = random_trajectory(rng);
    const double h = 1e-5 * tr.duration();
    for (double u : {0.1, 0.37, 0.5, 0.81}) {
      const double t = u * tr.duration();
      const State s = tr.state(t), before = tr.state(t - h), after = tr.state(t + h);
      for (std::size_t k = 0; k < 3; ++k) {
        const double scale = 1.0 + std::abs(s.velocity[k]) + std::abs(s.acceleration[k]) + std::abs(s.jerk[k]);
        EXPECT_NEAR(s.velocity[k], (after.angle[k] - before.angle[k]) / (2 * h), 1e-6 * scale);
        EXPECT_NEAR(s.acceleration[k], (after.velocity[k] - before.velocity[k]) / (2 * h), 1e-5 * scale);
        EXPECT_NEAR(s.jerk[k], (after.acceleration[k] - before.acceleration[k]) / (2 * h), 1e-4 * scale);
      }
    }
  }
}

TEST(Trajectory, TorquesAndTipFollowFromTheAngles) {
  std::mt19937_64 rng(6);
  const Trajectory tr = random_trajectory(rng);
  const State s = tr.state(0.3 * tr.duration());
  std::vector<double> tau(3);
  inverse_dynamics(tr.robot(), s.angle, s.velocity, s.acceleration, tr.robot().gravity, tau);
  EXPECT_EQ(s.torque, tau);
  EXPECT_EQ(s.tip, joint_positions(tr.robot(), s.angle).back());
  EXPECT_DOUBLE_EQ(s.time, 0.3 * tr.duration());
}

TEST(Trajectory, RestsAtBothEndsAndClampsTime) {
  std::mt19937_64 rng(7);
  const Trajectory tr = random_trajectory(rng);
  const State first = tr.state(-1.0), last = tr.state(tr.duration() + 1.0);
  EXPECT_EQ(first.time, 0.0);
  EXPECT_EQ(last.time, tr.duration());
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(first.angle[k], tr.path().value(static_cast<int>(k), 0.0), 1e-15);
    EXPECT_NEAR(first.velocity[k], 0.0, 1e-12);
    EXPECT_NEAR(last.velocity[k], 0.0, 1e-12);
    EXPECT_NEAR(last.acceleration[k], 0.0, 1e-12);
  }
}

TEST(Trajectory, DynamicsAtIsStateAtWithoutJerkAndTip) {
  std::mt19937_64 rng(8);
  const Trajectory tr = random_trajectory(rng);
  State full, light;
  for (double r : {0.0, 0.25, 0.6, 1.0}) {
    tr.state_at(r, full);
    tr.dynamics_at(r, light);
    EXPECT_EQ(light.angle, full.angle);
    EXPECT_EQ(light.velocity, full.velocity);
    EXPECT_EQ(light.acceleration, full.acceleration);
    EXPECT_EQ(light.torque, full.torque);
    EXPECT_EQ(light.time, full.time);
  }
}

TEST(Trajectory, RefusesAPathOfAnotherArmOrANonPositiveDuration) {
  const Robot robot = three_links();
  const JointPath two =
      JointPath::from_genes(std::vector<double>{1, 1}, std::vector<double>{2, 2}, std::vector<double>{0, 0, 0, 0});
  EXPECT_THROW(Trajectory(robot, two, 1.0), std::invalid_argument);
  const JointPath three = JointPath::from_genes(std::vector<double>{1, 1, 1}, std::vector<double>{2, 2, 2},
                                                std::vector<double>{0, 0, 0, 0, 0, 0});
  EXPECT_THROW(Trajectory(robot, three, 0.0), std::invalid_argument);
  EXPECT_THROW(Trajectory(robot, three, -1.0), std::invalid_argument);
  EXPECT_THROW(Trajectory(robot, three, std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_THROW(Trajectory(robot, three, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_NO_THROW(Trajectory(robot, three, 1.0));
}
