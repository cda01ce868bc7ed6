#include "core/model/geometry_queries.hpp"
#include "heptaplan/kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <new>
#include <numbers>
#include <random>

#include "allocation_counter.hpp"

namespace heptaplan {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double two_pi = 2.0 * pi;

Robot arm(std::vector<double> lengths, Vec2 base = Vec2::Zero()) {
  Robot robot;
  robot.base = base;
  for (double l : lengths) robot.links.push_back(Link{.length = l});
  return robot;
}

Robot paper_robot() { return arm({0.3, 0.3, 0.2}); }

// Distance between two angles on the circle.
double angle_gap(double a, double b) { return std::abs(std::remainder(a - b, two_pi)); }

void expect_vec(const Vec2& actual, const Vec2& expected, double tol = 1e-12) {
  EXPECT_NEAR(actual.x(), expected.x(), tol);
  EXPECT_NEAR(actual.y(), expected.y(), tol);
}

// ---- forward kinematics ----

TEST(ForwardKinematics, OneLinkFromOffsetBase) {
  const std::vector<double> theta{pi / 2};
  const auto p = joint_positions(arm({2.0}, Vec2(1.0, -1.0)), theta);
  ASSERT_EQ(p.size(), 2u);
  expect_vec(p[0], Vec2(1.0, -1.0));
  expect_vec(p[1], Vec2(1.0, 1.0));
}

TEST(ForwardKinematics, AnglesAreRelative) {
  // Each joint turns a quarter left: the arm walks three sides of a unit square.
  const std::vector<double> left{0.0, pi / 2, pi / 2};
  auto p = joint_positions(arm({1, 1, 1}), left);
  expect_vec(p[1], Vec2(1, 0));
  expect_vec(p[2], Vec2(1, 1));
  expect_vec(p[3], Vec2(0, 1));
  // Up, then two quarter turns right (absolute angles pi/2, 0, -pi/2).
  const std::vector<double> right{pi / 2, -pi / 2, -pi / 2};
  p = joint_positions(arm({1, 2, 3}), right);
  expect_vec(p[1], Vec2(0, 1));
  expect_vec(p[2], Vec2(2, 1));
  expect_vec(p[3], Vec2(2, -2));
}

TEST(ForwardKinematics, TipWithinReachAndLinksKeepTheirLength) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-10.0, 10.0), length(0.05, 2.0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> lengths(1 + trial % 7), theta(lengths.size());
    for (auto& l : lengths) l = length(rng);
    for (auto& t : theta) t = angle(rng);
    const Robot robot = arm(lengths, Vec2(0.4, -0.7));
    const auto p = joint_positions(robot, theta);
    double reach = 0.0;
    for (std::size_t k = 0; k < lengths.size(); ++k) {
      EXPECT_NEAR((p[k + 1] - p[k]).norm(), lengths[k], 1e-12);
      reach += lengths[k];
    }
    EXPECT_LE((p.back() - robot.base).norm(), reach + 1e-12);
  }
}

TEST(ForwardKinematics, SpanOverloadMatchesAndDoesNotAllocate) {
  const Robot robot = paper_robot();
  const std::array<double, 3> theta{0.3, 1.2, 0.8};
  const auto expected = joint_positions(robot, theta);
  std::array<Vec2, 4> out;
  const std::size_t before = allocations;
  joint_positions(robot, theta, out);
  EXPECT_EQ(allocations, before);
  for (int k = 0; k < 4; ++k) expect_vec(out[k], expected[k], 0.0);
}

TEST(ForwardKinematics, WrongSizesThrow) {
  const Robot robot = paper_robot();
  const std::array<double, 2> short_theta{0.0, 0.0};
  const std::array<double, 3> theta{0.0, 0.0, 0.0};
  std::array<Vec2, 3> short_out;
  EXPECT_THROW(joint_positions(robot, short_theta), std::invalid_argument);
  EXPECT_THROW(joint_positions(robot, theta, short_out), std::invalid_argument);
}

// ---- shifting into joint limits ----

TEST(ShiftIntoLimits, InsideStaysOrShiftsByWholeTurns) {
  EXPECT_DOUBLE_EQ(*shift_into_limits(0.5, 0.0, two_pi), 0.5);
  EXPECT_NEAR(*shift_into_limits(0.5 + 2 * two_pi, 0.0, two_pi), 0.5, 1e-14);
  EXPECT_NEAR(*shift_into_limits(-0.5, 0.0, two_pi), two_pi - 0.5, 1e-14);
  EXPECT_NEAR(*shift_into_limits(-0.5 - 3 * two_pi, -pi, pi), -0.5, 1e-14);
}

TEST(ShiftIntoLimits, WideLimitsPickNearestTheMiddle) {
  // [-2 pi, 2 pi] holds two shifts of most angles: take the one nearer 0.
  EXPECT_DOUBLE_EQ(*shift_into_limits(3.0, -two_pi, two_pi), 3.0);
  EXPECT_NEAR(*shift_into_limits(3.5, -two_pi, two_pi), 3.5 - two_pi, 1e-14);
  EXPECT_NEAR(*shift_into_limits(-3.5, -two_pi, two_pi), two_pi - 3.5, 1e-14);
  // [0, 10] with middle 5: 1 and 1 + 2 pi = 7.28 are both inside; 7.28 is nearer.
  EXPECT_NEAR(*shift_into_limits(1.0, 0.0, 10.0), 1.0 + two_pi, 1e-14);
}

TEST(ShiftIntoLimits, TieGoesToTheLowerShift) {
  EXPECT_DOUBLE_EQ(*shift_into_limits(pi, -two_pi, two_pi), -pi);
  EXPECT_DOUBLE_EQ(*shift_into_limits(-pi, -two_pi, two_pi), -pi);
  EXPECT_DOUBLE_EQ(*shift_into_limits(0.0, 0.0, two_pi), 0.0);
  EXPECT_DOUBLE_EQ(*shift_into_limits(two_pi, 0.0, two_pi), 0.0);
  EXPECT_DOUBLE_EQ(*shift_into_limits(3 * two_pi, 0.0, two_pi), 0.0);
}

// A shift that should land on a limit: found, within rounding of it, and never outside.
void expect_on(std::optional<double> got, double expected, double lo, double hi) {
  ASSERT_TRUE(got);
  EXPECT_NEAR(*got, expected, 1e-14);
  EXPECT_GE(*got, lo);
  EXPECT_LE(*got, hi);
}

TEST(ShiftIntoLimits, AngleOnALimitIsAccepted) {
  EXPECT_EQ(*shift_into_limits(0.3, 0.3, 1.2), 0.3);
  EXPECT_EQ(*shift_into_limits(1.2, 0.3, 1.2), 1.2);
  // Shifts that land on a limit only up to rounding still count, clamped onto it.
  expect_on(shift_into_limits(0.3 + two_pi, 0.3, 1.2), 0.3, 0.3, 1.2);
  expect_on(shift_into_limits(1.2 - 3 * two_pi, 0.3, 1.2), 1.2, 0.3, 1.2);
  expect_on(shift_into_limits(-pi / 2 + two_pi, -pi / 2, 0.0), -pi / 2, -pi / 2, 0.0);
  expect_on(shift_into_limits(0.1 + 7 * two_pi, 0.1, 0.1), 0.1, 0.1, 0.1);  // a locked joint
  expect_on(shift_into_limits(-two_pi, 0.0, 1.0), 0.0, 0.0, 1.0);
}

TEST(ShiftIntoLimits, NoShiftFits) {
  EXPECT_FALSE(shift_into_limits(2.0, 0.3, 1.2));
  EXPECT_FALSE(shift_into_limits(0.3 - 1e-9, 0.3, 1.2));
  EXPECT_FALSE(shift_into_limits(0.5, 1.0, 0.0));  // empty limits
  EXPECT_FALSE(shift_into_limits(std::nan(""), 0.0, two_pi));
  EXPECT_FALSE(shift_into_limits(INFINITY, 0.0, two_pi));
}

TEST(ShiftIntoLimits, MatchesBruteForceOverTurns) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-20.0, 20.0), lo(-8.0, 8.0), width(0.0, 15.0);
  int found = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    const double a = angle(rng), l = lo(rng), h = l + width(rng), mid = (l + h) / 2;
    std::optional<double> best;
    for (int k = -20; k <= 20; ++k) {
      const double v = a + k * two_pi;
      if (v >= l && v <= h && (!best || std::abs(v - mid) < std::abs(*best - mid))) best = v;
    }
    const auto got = shift_into_limits(a, l, h);
    ASSERT_EQ(got.has_value(), best.has_value()) << a << " in [" << l << ", " << h << "]";
    if (!got) continue;
    ++found;
    EXPECT_GE(*got, l);
    EXPECT_LE(*got, h);
    EXPECT_NEAR(*got, *best, 1e-12);
  }
  EXPECT_GT(found, 3000);
}

// ---- inverse kinematics ----

struct Solved {
  Pose pose;
  std::array<double, 3> theta;
};

// A pose reached by `theta`, with the elbow named by the sign of sin(theta_2).
Solved pose_of(const Robot& robot, std::array<double, 3> theta) {
  const auto p = joint_positions(robot, theta);
  const Elbow elbow = std::sin(theta[1]) < 0 ? Elbow::up : Elbow::down;
  return {{p[3], theta[0] + theta[1] + theta[2], elbow}, theta};
}

TEST(InverseKinematics, RecoversRandomAnglesOfThePaperRobot) {
  const Robot robot = paper_robot();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(0.0, two_pi);
  int checked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const std::array<double, 3> theta{angle(rng), angle(rng), angle(rng)};
    if (std::abs(std::sin(theta[1])) < 1e-3) continue;  // near-singular: angles ill-conditioned
    const Solved s = pose_of(robot, theta);
    const auto ik = inverse_kinematics(robot, s.pose);
    ASSERT_TRUE(ik) << theta[0] << " " << theta[1] << " " << theta[2];
    for (int k = 0; k < 3; ++k) {
      EXPECT_LT(angle_gap((*ik)[k], theta[k]), 1e-9);
      EXPECT_GE((*ik)[k], 0.0);
      EXPECT_LE((*ik)[k], two_pi);
    }
    ++checked;
  }
  EXPECT_GT(checked, 1900);
}

TEST(InverseKinematics, HandSolvedPose) {
  // Unit links, wrist at (sqrt 2, 0), last link along +x: the first two links form a right
  // angle with the elbow at (sqrt2/2, +-sqrt2/2).
  const Robot robot = arm({1, 1, 1});
  const Vec2 tip(std::sqrt(2.0) + 1.0, 0.0);
  const auto up = inverse_kinematics(robot, {tip, 0.0, Elbow::up});
  ASSERT_TRUE(up);
  EXPECT_NEAR((*up)[0], pi / 4, 1e-12);
  EXPECT_NEAR((*up)[1], 3 * pi / 2, 1e-12);  // -pi/2 shifted into [0, 2 pi]
  EXPECT_NEAR((*up)[2], pi / 4, 1e-12);
  const auto down = inverse_kinematics(robot, {tip, 0.0, Elbow::down});
  ASSERT_TRUE(down);
  EXPECT_NEAR((*down)[0], 7 * pi / 4, 1e-12);
  EXPECT_NEAR((*down)[1], pi / 2, 1e-12);
  EXPECT_NEAR((*down)[2], 7 * pi / 4, 1e-12);
}

TEST(InverseKinematics, ElbowUpIsLeftOfBaseToWristLine) {
  Robot robot = paper_robot();
  robot.base = Vec2(0.25, -0.1);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(0.0, two_pi);
  for (int trial = 0; trial < 500; ++trial) {
    const std::array<double, 3> theta{angle(rng), angle(rng), angle(rng)};
    if (std::abs(std::sin(theta[1])) < 1e-3) continue;
    const Pose target = pose_of(robot, theta).pose;
    for (const Elbow elbow : {Elbow::up, Elbow::down}) {
      const auto ik = inverse_kinematics(robot, {target.position, target.orientation, elbow});
      ASSERT_TRUE(ik);
      const auto p = joint_positions(robot, *ik);
      expect_vec(p[3], target.position, 1e-12);
      EXPECT_LT(angle_gap((*ik)[0] + (*ik)[1] + (*ik)[2], target.orientation), 1e-12);
      const double side = cross(p[2] - robot.base, p[1] - robot.base);  // > 0: elbow on the left
      if (elbow == Elbow::up)
        EXPECT_GT(side, 0.0);
      else
        EXPECT_LT(side, 0.0);
    }
  }
}

TEST(InverseKinematics, UnreachablePoses) {
  const Robot robot = arm({0.3, 0.2, 0.2});
  // Wrist 0.6 from the base: beyond l1 + l2 = 0.5.
  EXPECT_FALSE(inverse_kinematics(robot, {Vec2(0.8, 0.0), 0.0, Elbow::up}));
  EXPECT_FALSE(inverse_kinematics(robot, {Vec2(0.8, 0.0), 0.0, Elbow::down}));
  // Wrist 0.05 from the base: inside |l1 - l2| = 0.1.
  EXPECT_FALSE(inverse_kinematics(robot, {Vec2(0.25, 0.0), 0.0, Elbow::up}));
  // The same tip is reachable with the last link pointing the other way (wrist at 0.45).
  EXPECT_TRUE(inverse_kinematics(robot, {Vec2(0.25, 0.0), pi, Elbow::up}));
}

TEST(InverseKinematics, StretchedAndFoldedAcceptEitherElbow) {
  const Robot robot = paper_robot();
  for (const Elbow elbow : {Elbow::up, Elbow::down}) {
    // Stretched along +x: wrist at (0.6, 0), exactly l1 + l2 away.
    const auto straight = inverse_kinematics(robot, {Vec2(0.8, 0.0), 0.0, elbow});
    ASSERT_TRUE(straight);
    for (double t : *straight) EXPECT_LT(angle_gap(t, 0.0), 1e-7);
    // Folded: wrist on the base (l1 == l2).
    const auto folded = inverse_kinematics(robot, {Vec2(0.0, 0.2), pi / 2, elbow});
    ASSERT_TRUE(folded);
    EXPECT_LT(angle_gap((*folded)[1], pi), 1e-12);
    expect_vec(joint_positions(robot, *folded)[3], Vec2(0.0, 0.2), 1e-12);
  }
}

TEST(InverseKinematics, NearlyStretchedCountsAsStretched) {
  // cos(theta_2) = 1 - 1e-13 is within the 1e-12 band: one solution serves both elbows.
  const Robot robot = paper_robot();
  const double r = std::sqrt(0.3 * 0.3 + 0.3 * 0.3 + 2 * 0.3 * 0.3 * (1 - 1e-13));
  const Pose up{Vec2(r + 0.2, 0.0), 0.0, Elbow::up};
  const Pose down{up.position, up.orientation, Elbow::down};
  const auto a = inverse_kinematics(robot, up);
  const auto b = inverse_kinematics(robot, down);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(*a, *b);
  EXPECT_LT(angle_gap((*a)[1], 0.0), 1e-15);
}

TEST(InverseKinematics, JointLimitsSelectAndRefuse) {
  Robot robot = arm({1, 1, 1});
  const Vec2 tip(std::sqrt(2.0) + 1.0, 0.0);
  robot.links[0].joint_min = -pi;  // theta_1 of the down branch is -pi/4 here, not 7 pi/4
  robot.links[0].joint_max = pi;
  robot.links[1].joint_min = 0.0;  // theta_2 in [0, pi]: the up branch (-pi/2) cannot fit
  robot.links[1].joint_max = pi;
  EXPECT_FALSE(inverse_kinematics(robot, {tip, 0.0, Elbow::up}));
  const auto down = inverse_kinematics(robot, {tip, 0.0, Elbow::down});
  ASSERT_TRUE(down);
  EXPECT_NEAR((*down)[0], -pi / 4, 1e-12);
  EXPECT_NEAR((*down)[1], pi / 2, 1e-12);
}

TEST(InverseKinematics, RequiresThreeLinks) {
  EXPECT_THROW(inverse_kinematics(arm({1, 1}), Pose{}), std::invalid_argument);
  EXPECT_THROW(inverse_kinematics(arm({1, 1, 1, 1}), Pose{}), std::invalid_argument);
}

}  // namespace
}  // namespace heptaplan
