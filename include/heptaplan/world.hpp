// The obstacles, and what a user asks of the arm among them at one configuration.
#pragma once

#include "heptaplan/robot.hpp"

#include <span>
#include <vector>

namespace heptaplan {

struct World {
  std::vector<Polygon> polygons;
  std::vector<Circle> circles;

  bool empty() const { return polygons.empty() && circles.empty(); }
};

// Clearance of each link at joint angles theta: distance to the nearest obstacle minus the
// link's radius (<= 0 means collision; the obstacles' boundaries are solid).
// out.size() must be robot.dof().
void link_clearances(const Robot& robot, const World& world, std::span<const double> theta, std::span<double> out);

// Smallest link clearance at theta; +infinity when the world is empty.
double arm_clearance(const Robot& robot, const World& world, std::span<const double> theta);

// True when some link touches or enters an obstacle. Stops at the first hit.
bool arm_collides(const Robot& robot, const World& world, std::span<const double> theta);

}  // namespace heptaplan
