// The planar serial arm: links, base and gravity. Plain data.
#pragma once

#include "heptaplan/geometry.hpp"

#include <numbers>
#include <vector>

namespace heptaplan {

struct Link {
  double length = 0.0;            // m
  double mass = 0.0;              // kg
  double max_velocity = 0.0;      // rad/s
  double max_acceleration = 0.0;  // rad/s^2
  double max_jerk = 0.0;          // rad/s^3
  double max_torque = 0.0;        // N m
  double com = 0.5;               // centre of mass, as a fraction of the length from the joint
  double inertia = 0.0;           // kg m^2 about the centre of mass
  double joint_min = 0.0;         // rad, relative joint angle
  double joint_max = 2.0 * std::numbers::pi;
  double radius = 0.0;  // m; 0 = a line segment, > 0 = a capsule
};

struct Robot {
  Vec2 base = Vec2::Zero();
  Vec2 gravity = Vec2::Zero();  // m/s^2; [0, -9.81] for an arm in a vertical plane
  std::vector<Link> links;      // base first

  int dof() const { return static_cast<int>(links.size()); }
};

}  // namespace heptaplan
