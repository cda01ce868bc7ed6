// Inverse dynamics of the planar arm: tau = M(theta) theta'' + C(theta, theta') theta' + G(theta).
#pragma once

#include "heptaplan/robot.hpp"

#include <span>

namespace heptaplan {

// Joint torques for joint angles q, velocities qd and accelerations qdd under `gravity`
// (pass Vec2::Zero() for the inertial part alone, zero qd/qdd for the gravity part alone).
// All spans have robot.dof() elements. Recursive Newton-Euler, O(N), no allocation.
void inverse_dynamics(const Robot& robot, std::span<const double> q, std::span<const double> qd,
                      std::span<const double> qdd, const Vec2& gravity, std::span<double> tau);

}  // namespace heptaplan
