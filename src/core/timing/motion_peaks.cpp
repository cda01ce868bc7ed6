#include "core/timing/motion_peaks.hpp"

#include "core/certify/torque_certificate.hpp"
#include "core/certify/torque_enclosure.hpp"

#include "heptaplan/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace heptaplan {
namespace {

using interval::Interval;

constexpr int kStride = 10;  // the points scanned first: every kStride-th
constexpr int kBlock = 100;  // points under one enclosure of the torques' rate

// The grid scan (grid_scan.hpp) of |tau_k|: the inverse dynamics at a point, and an interval
// enclosure of dtau_k/dr over a block of kBlock points (one enclosure costs about as much as nine
// points; blocks of 50 or 250 took 5-30% more instructions on the bundled scenes), which may not
// straddle a knot (the encloser expands one piece's polynomial).
class TorqueSource {
 public:
  TorqueSource(const Robot& robot, const JointPath& path, double duration)
      : path_(path),
        trajectory_(robot, path, duration),
        encloser_(robot, path, duration),
        n_(static_cast<std::size_t>(robot.dof())),
        mid_(n_),
        rate_(n_),
        value_(n_) {}

  GridMaxima scan(GridScan scan) {
    GridSource source;
    source.functions = n_;
    source.values = [this](double r, std::span<double> out) {
      trajectory_.dynamics_at(r, state_);
      std::copy(state_.torque.begin(), state_.torque.end(), out.begin());
    };
    source.rate_bounds = [this](double a, double b, std::span<double> out) {
      encloser_.enclose(a, b, mid_, rate_, value_);
      for (std::size_t k = 0; k < n_; ++k) out[k] = rate_[k].mag();
    };
    source.one_block = [this](double a, double b) { return path_.piece_at(a) == path_.piece_at(b); };
    return scan_grid(source, kPeakGrid, scan, kStride, kBlock);
  }

 private:
  const JointPath& path_;
  Trajectory trajectory_;
  TorqueEncloser encloser_;
  std::size_t n_;
  State state_;
  std::vector<Interval> mid_, rate_, value_;
};

// Largest |torque_k| at kPeakGrid evenly spaced points of r, each refined to the local maximum
// around its grid point (never below the grid's value).
std::vector<double> torque_peaks_on_grid(const Robot& robot, const JointPath& path, double t) {
  const GridMaxima grid = torque_grid_maxima(robot, path, t);
  std::vector<double> peak(grid.value.size());
  for (std::size_t k = 0; k < peak.size(); ++k)
    peak[k] = local_torque_peak(robot, path, t, static_cast<int>(k), grid.at[k], 1.0 / (kPeakGrid - 1));
  return peak;
}

}  // namespace

GridMaxima torque_grid_maxima(const Robot& robot, const JointPath& path, double duration, GridScan scan) {
  return TorqueSource(robot, path, duration).scan(scan);
}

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
