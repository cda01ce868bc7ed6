// What to plan: an arm among obstacles, from one configuration to another. Plain data, built
// in code or read from a scene file (heptaplan/io/scene.hpp).
#pragma once

#include "heptaplan/robot.hpp"
#include "heptaplan/world.hpp"

#include <string>
#include <vector>

namespace heptaplan {

struct Problem {
  std::string name;  // shown in results and reports
  Robot robot;
  World world;
  std::vector<double> start;  // relative joint angles, rad, one per link
  std::vector<double> goal;
  // Configurations the arm passes through on its way, in order (each one angle per link).
  std::vector<std::vector<double>> via;
};

}  // namespace heptaplan
