// The motion in time: a joint path followed at constant speed along r = t / T. Everything a
// user, a checker or a figure asks of a plan at an instant is answered here.
#pragma once

#include "heptaplan/joint_path.hpp"
#include "heptaplan/robot.hpp"

#include <vector>

namespace heptaplan {

struct State {
  double time = 0.0;                 // s
  std::vector<double> angle;         // rad, relative joint angles
  std::vector<double> velocity;      // rad/s
  std::vector<double> acceleration;  // rad/s^2
  std::vector<double> jerk;          // rad/s^3
  std::vector<double> torque;        // N m, inverse dynamics with the robot's gravity
  Vec2 tip = Vec2::Zero();           // m, the end of the last link
};

class Trajectory {
 public:
  // Throws std::invalid_argument unless the path has one row per link and 0 < duration < inf.
  Trajectory(Robot robot, JointPath path, double duration);

  const Robot& robot() const { return robot_; }
  const JointPath& path() const { return path_; }
  double duration() const { return duration_; }
  int dof() const { return path_.dof(); }

  // The state at time t, clamped to [0, duration()].
  State state(double t) const;
  // The state at normalised time r in [0, 1] (t = r T) into `out`, reusing its storage.
  void state_at(double r, State& out) const;
  // The same but for jerk and tip, which it leaves as they were: what torque checks need.
  void dynamics_at(double r, State& out) const;

 private:
  Robot robot_;
  JointPath path_;
  double duration_;
};

}  // namespace heptaplan
