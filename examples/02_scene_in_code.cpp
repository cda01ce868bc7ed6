// Example 2: build a robot and its obstacles in code, plan with the exact duration solver,
// evaluate the motion at any time, and write result.json and trajectory.csv.
#include <heptaplan/kinematics.hpp>
#include <heptaplan/planner.hpp>
#include <heptaplan/io/result.hpp>

#include <cstdio>

int main() {
  using namespace heptaplan;
  Scene scene;
  scene.name = "two-links-in-code";
  for (double length : {0.4, 0.3}) {
    Link link;
    link.length = length;
    link.mass = 2.0;
    link.inertia = link.mass * length * length / 12;  // a uniform rod
    link.max_velocity = 2.0;
    link.max_acceleration = 5.0;
    link.max_jerk = 20.0;
    link.max_torque = 40.0;
    scene.robot.links.push_back(link);
  }
  scene.robot.gravity = Vec2(0.0, -9.81);  // a vertical plane
  scene.world.circles.push_back({Vec2(0.05, 0.66), 0.05});
  scene.world.polygons.push_back({{Vec2(0.45, 0.45), Vec2(0.6, 0.45), Vec2(0.6, 0.6)}});
  scene.start = {0.2, 0.6};
  scene.goal = {2.4, 0.5};
  scene.planner.duration_search = DurationSearch::exact;

  const Result result = plan(scene);
  std::printf("%s: %s\n", scene.name.c_str(), to_string(result.status));
  if (!result.success()) return 1;

  // The motion at t = T/2: angles from the path at r = t / T, velocities divided by T.
  const double t = 0.5 * *result.duration, r = t / *result.duration;
  std::vector<double> theta(2), velocity(2);
  result.path->evaluate(r, 0, theta);
  result.path->evaluate(r, 1, velocity);
  const Vec2 tip = joint_positions(scene.robot, theta).back();
  std::printf("at t = %.3f s: theta = (%.3f, %.3f) rad, speed = (%.3f, %.3f) rad/s, tip at (%.3f, %.3f) m\n", t,
              theta[0], theta[1], velocity[0] / *result.duration, velocity[1] / *result.duration, tip.x(), tip.y());
  std::printf("T = %.4f s is the exact optimum of Eq. 11 on [%.4f, %.4f] s (limited by %s)\n", *result.duration,
              result.feasible_min, result.feasible_max, result.binding.c_str());
  write_outputs("out/two-links-in-code", scene, result);
  return 0;
}
