// Example 2: a robot and its obstacles built in code, planned with heptaplan's core alone (no
// file formats, no figures), and the motion read at any time.
#include <heptaplan/heptaplan.hpp>

#include <cstdio>

int main() {
  using namespace heptaplan;
  Problem problem;
  problem.name = "two-links-in-code";
  for (double length : {0.4, 0.3}) {
    Link link;
    link.length = length;
    link.mass = 2.0;
    link.inertia = link.mass * length * length / 12;  // a uniform rod
    link.max_velocity = 2.0;
    link.max_acceleration = 5.0;
    link.max_jerk = 20.0;
    link.max_torque = 40.0;
    problem.robot.links.push_back(link);
  }
  problem.robot.gravity = Vec2(0.0, -9.81);  // a vertical plane
  problem.world.circles.push_back({Vec2(0.05, 0.66), 0.05});
  problem.world.polygons.push_back({{Vec2(0.45, 0.45), Vec2(0.6, 0.45), Vec2(0.6, 0.6)}});
  problem.start = {0.2, 0.6};
  problem.goal = {2.4, 0.5};

  Options options;
  options.seed = 3;
  options.duration.torque_weight = 0.9;

  const Result result = plan(problem, options);
  std::printf("%s: %s\n", problem.name.c_str(), to_string(result.status));
  if (!result.success()) return 1;

  const Trajectory& trajectory = *result.trajectory;
  for (double t : {0.0, 0.25 * trajectory.duration(), 0.5 * trajectory.duration(), trajectory.duration()}) {
    const State s = trajectory.state(t);
    std::printf(
        "t = %.3f s: theta = (%.3f, %.3f) rad, velocity = (%.3f, %.3f) rad/s, torque = (%.2f, %.2f) N m, "
        "tip at (%.3f, %.3f) m\n",
        s.time, s.angle[0], s.angle[1], s.velocity[0], s.velocity[1], s.torque[0], s.torque[1], s.tip.x(), s.tip.y());
  }
  std::printf("T = %.4f s is the exact optimum of Eq. 11 on [%.4f, %.4f] s (limited by %s)\n", trajectory.duration(),
              result.duration.feasible.min, result.duration.feasible.max, result.duration.binding.c_str());
  return verify(problem, result).passed() ? 0 : 1;
}
