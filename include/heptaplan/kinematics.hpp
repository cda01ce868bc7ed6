// Forward kinematics for any number of links; analytic inverse kinematics for 3 links.
// Joint angles are relative: the absolute angle of link k is theta_1 + ... + theta_k.
#pragma once

#include "heptaplan/robot.hpp"

#include <array>
#include <optional>
#include <span>
#include <vector>

namespace heptaplan {

// Joint positions p_0 (the base) .. p_N (the tip); out.size() must be dof() + 1.
void joint_positions(const Robot& robot, std::span<const double> theta, std::span<Vec2> out);
std::vector<Vec2> joint_positions(const Robot& robot, std::span<const double> theta);

enum class Elbow { up, down };

// A pose of a 3-link arm: the tip position, the absolute angle of link 3, the elbow branch.
// Elbow up: sin(theta_2) < 0 (the elbow left of the directed line base -> wrist).
struct Pose {
  Vec2 position = Vec2::Zero();
  double orientation = 0.0;
  Elbow elbow = Elbow::up;
};

// Relative joint angles reaching `pose`, each shifted by a multiple of 2 pi into its joint
// limits (nearest the middle of the limits, the lower on a tie). nullopt when the pose is out
// of reach or an angle has no shift inside its limits. Requires robot.dof() == 3.
std::optional<std::array<double, 3>> inverse_kinematics(const Robot& robot, const Pose& pose);

// `angle` + 2 pi k for the integer k that puts it in [lo, hi] nearest (lo + hi) / 2, the lower
// on a tie; nullopt when no k does.
std::optional<double> shift_into_limits(double angle, double lo, double hi);

}  // namespace heptaplan
