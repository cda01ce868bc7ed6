// fastest_knots against the optimum known in closed form: a chain at rest at every knot is a
// 7th-degree smoothstep per piece, piece p running for L_p T, so T = max_p D_p / L_p is least at
// L_p proportional to D_p, where T = sum_p D_p, D_p the piece's own least duration (the peaks of
// a smoothstep of move m are 35/16 m, 7.5132 m and 52.5 m in slope, acceleration and jerk).
#include "core/pieces/fastest_knots.hpp"
#include "core/pieces/hermite_path.hpp"
#include "core/timing/time_scaling.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <vector>

using namespace heptaplan;

namespace {

Robot arm() {
  Robot r;
  r.gravity = Vec2(0, 0);
  for (int k = 0; k < 2; ++k)
    r.links.push_back(Link{.length = 0.3,
                           .mass = 2.0,
                           .max_velocity = 3.0,
                           .max_acceleration = 10.0,
                           .max_jerk = 100.0,
                           .max_torque = 1e6,  // only the kinematic limits bind
                           .inertia = 0.015,
                           .joint_min = -10.0,
                           .joint_max = 10.0});
  return r;
}

// Joint 1 moves 0.2, 1.0 and 0.5 rad, joint 2 half as far.
const std::vector<std::vector<double>> kPoints{{0.0, 0.0}, {0.2, 0.1}, {1.2, 0.6}, {1.7, 0.85}};

std::optional<JointPath> at_rest(const std::vector<double>& r) {
  std::vector<Knot> knots;
  for (std::size_t i = 0; i < r.size(); ++i)
    knots.push_back({r[i], {{kPoints[i][0], 0, 0, 0}, {kPoints[i][1], 0, 0, 0}}});
  return hermite_path(knots);
}

double rest_to_rest(const Robot& robot, double move) {
  const Link& l = robot.links[0];  // joint 1 moves farthest and both have the same limits
  return std::max({35.0 / 16 * move / l.max_velocity, std::sqrt(7.5132 * move / l.max_acceleration),
                   std::cbrt(52.5 * move / l.max_jerk)});
}

}  // namespace

TEST(FastestKnots, FindsTheSpacingOfTheLeastTimeAtRest) {
  const Robot robot = arm();
  const Options options;
  const double optimum = rest_to_rest(robot, 0.2) + rest_to_rest(robot, 1.0) + rest_to_rest(robot, 0.5);
  const std::vector<double> even{0.0, 1.0 / 3, 2.0 / 3, 1.0};
  const double given = least_duration(robot, *at_rest(even), options);
  EXPECT_NEAR(given, 3 * rest_to_rest(robot, 1.0), 1e-3);  // the long middle piece binds

  const KnotMove move = fastest_knots(at_rest, even, robot, options);
  std::cout << "T " << given << " -> " << move.duration << " s (optimum " << optimum << ") in " << move.chains
            << " chains\n";
  EXPECT_NEAR(move.duration, least_duration(robot, *at_rest(move.r), options), 1e-12);
  EXPECT_GE(move.duration, optimum * (1 - 1e-4));  // none can beat the optimum
  EXPECT_LE(move.duration, optimum * 1.005);
  EXPECT_LE(move.chains, kKnotEvaluations);
  ASSERT_EQ(move.r.size(), even.size());
  EXPECT_EQ(move.r.front(), 0.0);
  EXPECT_EQ(move.r.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(move.r.begin(), move.r.end()));
}

TEST(FastestKnots, KeepsTheGivenKnotsWhereNothingCanMove) {
  const Robot robot = arm();
  const std::vector<double> one{0.0, 1.0};
  const ChainAt straight = [](const std::vector<double>& r) -> std::optional<JointPath> {
    return hermite_path(
        std::vector<Knot>{{r[0], {{0.0, 0, 0, 0}, {0.0, 0, 0, 0}}}, {r[1], {{1.0, 0, 0, 0}, {0.5, 0, 0, 0}}}});
  };
  const KnotMove single = fastest_knots(straight, one, robot, Options{});
  EXPECT_EQ(single.r, one);
  EXPECT_EQ(single.chains, 1);
  EXPECT_NEAR(single.duration, rest_to_rest(robot, 1.0), 1e-3);
  // No chain at the given knots: nothing to time.
  const KnotMove none = fastest_knots([](const std::vector<double>&) { return std::optional<JointPath>{}; },
                                      {0.0, 0.5, 1.0}, robot, Options{});
  EXPECT_TRUE(std::isinf(none.duration));
  EXPECT_EQ(none.chains, 0);
}
