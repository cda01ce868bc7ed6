// The arm with a safety margin: certifying the grown arm proves the margin.
#pragma once

#include "heptaplan/robot.hpp"

namespace heptaplan {

// The robot with every link's radius grown by margin: its clearance is the original's minus
// margin, so a certificate that it is collision-free proves a clearance above margin.
inline Robot inflated(Robot robot, double margin) {
  for (Link& link : robot.links) link.radius += margin;
  return robot;
}

}  // namespace heptaplan
