// How far the arm reaches from its base: the scale the gradient searches measure their
// clearance margins and bands in.
#pragma once

#include "heptaplan/robot.hpp"

#include <algorithm>

namespace heptaplan {

// The sum of the link lengths (never 0, so that it can scale a margin).
inline double arm_reach(const Robot& robot) {
  double reach = 0.0;
  for (const Link& link : robot.links) reach += link.length;
  return std::max(reach, 1e-9);
}

}  // namespace heptaplan
