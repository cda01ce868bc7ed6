#include "core/timing/motion_peaks.hpp"

#include "core/certify/torque_certificate.hpp"

#include "heptaplan/trajectory.hpp"

#include <cmath>
#include <vector>

namespace heptaplan {
namespace {

// Largest |torque_k| at kPeakGrid evenly spaced points of r, each refined to the local maximum
// around its grid point (never below the grid's value).
std::vector<double> torque_peaks_on_grid(const Robot& robot, const JointPath& path, double t) {
  const auto dof = static_cast<std::size_t>(robot.dof());
  const Trajectory trajectory(robot, path, t);
  State state;
  std::vector<double> peak(dof, -1.0), at(dof, 0.0);
  for (int j = 0; j < kPeakGrid; ++j) {
    const double r = static_cast<double>(j) / (kPeakGrid - 1);
    trajectory.dynamics_at(r, state);
    for (std::size_t k = 0; k < dof; ++k)
      if (std::abs(state.torque[k]) > peak[k]) peak[k] = std::abs(state.torque[k]), at[k] = r;
  }
  for (std::size_t k = 0; k < dof; ++k)
    peak[k] = local_torque_peak(robot, path, t, static_cast<int>(k), at[k], 1.0 / (kPeakGrid - 1));
  return peak;
}

}  // namespace

Peaks motion_peaks(const Robot& robot, const DurationProfile& p, double t) {
  Peaks peaks;
  for (int k = 0; k < p.dof; ++k) {
    const auto i = static_cast<std::size_t>(k);
    peaks.velocity.push_back(p.peak_velocity[i] / t);
    peaks.acceleration.push_back(p.peak_acceleration[i] / (t * t));
    peaks.jerk.push_back(p.peak_jerk[i] / (t * t * t));
  }
  if (p.check_r.empty()) {
    peaks.torque = torque_peaks_on_grid(robot, p.path, t);
    return peaks;
  }
  const auto dof = static_cast<std::size_t>(p.dof);
  const double u = 1.0 / (t * t), spacing = 1.0 / (kTorqueGrid - 1);
  for (std::size_t k = 0; k < dof; ++k) {
    std::size_t best = 0;
    for (std::size_t j = 0; j < p.check_r.size(); ++j)
      if (std::abs(p.check_inertial[j * dof + k] * u + p.check_gravity[j * dof + k]) >
          std::abs(p.check_inertial[best * dof + k] * u + p.check_gravity[best * dof + k]))
        best = j;
    peaks.torque.push_back(local_torque_peak(robot, p.path, t, static_cast<int>(k), p.check_r[best], spacing));
  }
  return peaks;
}

}  // namespace heptaplan
