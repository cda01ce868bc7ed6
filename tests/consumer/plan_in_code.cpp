// A scene built in code and planned through the public core API only.
#include <heptaplan/planner.hpp>

#include <cstdio>

int main() {
  heptaplan::Scene scene;
  scene.name = "consumer";
  for (double length : {0.5, 0.4, 0.3}) {
    heptaplan::Link link;
    link.length = length;
    link.mass = 1.0;
    link.inertia = length * length / 12;
    link.max_velocity = 2.0;
    link.max_acceleration = 5.0;
    link.max_jerk = 20.0;
    link.max_torque = 40.0;
    scene.robot.links.push_back(link);
  }
  scene.world.circles.push_back({heptaplan::Vec2(0.9, 0.9), 0.1});  // in the way of the straight motion
  scene.start = {0.1, 0.2, 0.2};
  scene.goal = {1.4, 0.5, 0.4};

  const heptaplan::Result result = heptaplan::plan(scene);
  std::printf("%s: %s\n", scene.name.c_str(), heptaplan::to_string(result.status));
  return result.success() ? 0 : 1;
}
