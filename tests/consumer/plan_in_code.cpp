// A problem built in code and planned through the public core API only, with the paper's GA
// (no pagmo) and with a pagmo optimizer (sade), which runs in the module heptaplan_pagmo: the
// module must come from the installed tree given as argv[1], and libpagmo must not be mapped
// before a pagmo optimizer is selected.
#include <heptaplan/heptaplan.hpp>

#include <cstdio>
#include <fstream>
#include <string>

namespace {

// The first file mapped into this process whose name contains `part`, or "".
std::string mapped(const std::string& part) {
  std::ifstream maps("/proc/self/maps");
  for (std::string line; std::getline(maps, line);)
    if (const auto slash = line.find('/'); slash != std::string::npos && line.find(part, slash) != std::string::npos)
      return line.substr(slash);
  return "";
}

heptaplan::Problem consumer_problem() {
  heptaplan::Problem problem;
  problem.name = "consumer";
  for (double length : {0.5, 0.4, 0.3}) {
    heptaplan::Link link;
    link.length = length;
    link.mass = 1.0;
    link.inertia = length * length / 12;
    link.max_velocity = 2.0;
    link.max_acceleration = 5.0;
    link.max_jerk = 20.0;
    link.max_torque = 40.0;
    problem.robot.links.push_back(link);
  }
  problem.world.circles.push_back({heptaplan::Vec2(0.9, 0.9), 0.1});  // in the way of the straight motion
  problem.start = {0.1, 0.2, 0.2};
  problem.goal = {1.4, 0.5, 0.4};
  return problem;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string prefix = argc > 1 ? argv[1] : "";
  const heptaplan::Problem problem = consumer_problem();

  heptaplan::Options paper;
  paper.path.optimizer = heptaplan::Optimizer::paper_ga;
  const heptaplan::Result without = heptaplan::plan(problem, paper);
  std::printf("%s, paper-ga: %s\n", problem.name.c_str(), heptaplan::to_string(without.status));
  if (!mapped("libpagmo").empty()) {
    std::printf("libpagmo is mapped although no pagmo optimizer was selected: %s\n", mapped("libpagmo").c_str());
    return 1;
  }

  heptaplan::Options options;
  options.path.optimizer = heptaplan::Optimizer::sade;
  const heptaplan::Result result = heptaplan::plan(problem, options);
  std::printf("%s, sade: %s\n", problem.name.c_str(), heptaplan::to_string(result.status));
  const std::string module = mapped("heptaplan_pagmo");
  std::printf("module: %s\n", module.c_str());
  if (module.rfind(prefix + "/", 0) != 0) {
    std::printf("the module is not the one installed in %s\n", prefix.c_str());
    return 1;
  }
  if (!result.success()) return 1;
  const heptaplan::State middle = result.trajectory->state(0.5 * result.trajectory->duration());
  std::printf("T = %.3f s; at T/2 the tip is at (%.3f, %.3f) m\n", result.trajectory->duration(), middle.tip.x(),
              middle.tip.y());
  return heptaplan::verify(problem, result).passed() ? 0 : 1;
}
