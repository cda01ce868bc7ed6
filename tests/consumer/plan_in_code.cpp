// A problem built in code and planned through the public core API only.
#include <heptaplan/heptaplan.hpp>

#include <cstdio>

int main() {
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

  const heptaplan::Result result = heptaplan::plan(problem);
  std::printf("%s: %s\n", problem.name.c_str(), heptaplan::to_string(result.status));
  if (!result.success()) return 1;
  const heptaplan::State middle = result.trajectory->state(0.5 * result.trajectory->duration());
  std::printf("T = %.3f s; at T/2 the tip is at (%.3f, %.3f) m\n", result.trajectory->duration(), middle.tip.x(),
              middle.tip.y());
  return heptaplan::verify(problem, result).passed() ? 0 : 1;
}
