// The obstacles, and what a user asks of the arm among them at one configuration.
#pragma once

#include "heptaplan/robot.hpp"

#include <span>
#include <vector>

namespace heptaplan {

struct World {
  std::vector<Polygon> polygons;
  std::vector<Circle> circles;
  // Each obstacle's place (0-based) in the scene's `obstacles:` list: the polygons' first, then
  // the circles'. The scene reader fills it; anything else may leave it empty (listed() then
  // counts the polygons first, then the circles).
  std::vector<int> order = {};  // (= {}: initialisers may leave it out without a warning)

  bool empty() const { return polygons.empty() && circles.empty(); }
  // The place in the scene's list of polygon i (circle == false) or circle i.
  int listed(bool circle, std::size_t i) const {
    const std::size_t at = circle ? polygons.size() + i : i;
    return order.size() == polygons.size() + circles.size() ? order[at] : static_cast<int>(at);
  }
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
