#include "core/timing/motion_peaks.hpp"

#include "core/certify/torque_certificate.hpp"

#include <cmath>

namespace heptaplan {

Peaks motion_peaks(const Robot& robot, const DurationProfile& p, double t) {
  Peaks peaks;
  for (int k = 0; k < p.dof; ++k) {
    const auto i = static_cast<std::size_t>(k);
    peaks.velocity.push_back(p.peak_velocity[i] / t);
    peaks.acceleration.push_back(p.peak_acceleration[i] / (t * t));
    peaks.jerk.push_back(p.peak_jerk[i] / (t * t * t));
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
