#include "heptaplan/trajectory.hpp"

#include "core/model/dynamics.hpp"
#include "heptaplan/kinematics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <stdexcept>
#include <utility>

namespace heptaplan {

Trajectory::Trajectory(Robot robot, JointPath path, double duration)
    : robot_(std::move(robot)), path_(std::move(path)), duration_(duration) {
  if (path_.dof() != robot_.dof()) throw std::invalid_argument("Trajectory: the path needs one row per link");
  if (!(duration_ > 0.0) || !std::isfinite(duration_))
    throw std::invalid_argument("Trajectory: the duration must be positive and finite");
}

State Trajectory::state(double t) const {
  State out;
  state_at(std::clamp(t / duration_, 0.0, 1.0), out);
  out.time = std::clamp(t, 0.0, duration_);
  return out;
}

// Time derivatives are the r-derivatives divided by T, T^2, T^3 (t = r T).
void Trajectory::dynamics_at(double r, State& out) const {
  const auto n = static_cast<std::size_t>(dof());
  for (auto* v : {&out.angle, &out.velocity, &out.acceleration, &out.torque}) v->resize(n);
  path_.evaluate(r, out.angle, out.velocity, out.acceleration);
  const double t = duration_;
  for (std::size_t k = 0; k < n; ++k) {
    out.velocity[k] /= t;
    out.acceleration[k] /= t * t;
  }
  inverse_dynamics(robot_, out.angle, out.velocity, out.acceleration, robot_.gravity, out.torque);
  out.time = r * t;
}

void Trajectory::state_at(double r, State& out) const {
  dynamics_at(r, out);
  const auto n = static_cast<std::size_t>(dof());
  out.jerk.resize(n);
  path_.evaluate(r, 3, out.jerk);
  for (double& jerk : out.jerk) jerk /= duration_ * duration_ * duration_;
  // The tip without a heap allocation for the common sizes (the CSV and figures call this in loops).
  constexpr std::size_t kStackLinks = 64;
  if (n <= kStackLinks) {
    std::array<Vec2, kStackLinks + 1> points;  // Eigen leaves them uninitialised: free to make
    joint_positions(robot_, out.angle, std::span(points).first(n + 1));
    out.tip = points[n];
  } else {
    out.tip = joint_positions(robot_, out.angle).back();
  }
}

}  // namespace heptaplan
