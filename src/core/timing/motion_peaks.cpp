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
// A point is skipped only this far below the best, relatively and absolutely (N m): torques at
// the level of rounding are never skipped.
constexpr double kSlack = 1e-9, kFloor = 1e-12;

double grid_r(int j) { return static_cast<double>(j) / (kPeakGrid - 1); }

// The scan: every kStride-th point first; then, per block of kBlock points (split at knots), an
// enclosure of each dtau_k/dr bounds every other point's |tau_k| from its nearest scanned
// neighbours, and only points whose bound reaches the largest |tau_k| scanned, for some k, are
// evaluated. A point it skips is below that value by kSlack (far more than the point
// evaluation's rounding), so the maxima and the first point that has each are those of all
// kPeakGrid points, to the bit (tests/test_time_scaling.cpp).
class GridScanner {
 public:
  GridScanner(const Robot& robot, const JointPath& path, double duration)
      : path_(path),
        trajectory_(robot, path, duration),
        encloser_(robot, path, duration),
        n_(static_cast<std::size_t>(robot.dof())),
        torque_(static_cast<std::size_t>(kPeakGrid) * n_, -1.0),
        best_(n_, -1.0),
        rate_bound_(n_),
        mid_(n_),
        rate_(n_),
        value_(n_) {}

  GridMaxima run(GridScan scan) {
    if (n_ == 0) return {};
    if (scan == GridScan::every_point) {
      for (int j = 0; j < kPeakGrid; ++j) evaluate(j);
      return maxima();
    }
    for (int j = 0; j < kPeakGrid; j += kStride) evaluate(j);
    if ((kPeakGrid - 1) % kStride != 0) evaluate(kPeakGrid - 1);
    for (int first = 0; first < kPeakGrid - 1;) {
      int last = std::min(first + kBlock, kPeakGrid - 1);
      // [r_first, r_last] within the piece that holds r_first.
      while (last > first + 1 && path_.piece_at(grid_r(last)) != path_.piece_at(grid_r(first))) --last;
      scan_block(first, last);
      first = last;
    }
    return maxima();
  }

 private:
  void evaluate(int j) {
    if (evaluated(j)) return;
    trajectory_.dynamics_at(grid_r(j), state_);
    ++points_;
    for (std::size_t k = 0; k < n_; ++k) {
      const double v = std::abs(state_.torque[k]);
      torque_[static_cast<std::size_t>(j) * n_ + k] = v;
      best_[k] = std::max(best_[k], v);
    }
  }
  bool evaluated(int j) const { return torque_[static_cast<std::size_t>(j) * n_] >= 0.0; }
  double torque(int j, std::size_t k) const { return torque_[static_cast<std::size_t>(j) * n_ + k]; }

  // The points of first .. last, the ends evaluated (a block after a knot may begin between
  // the first points scanned).
  void scan_block(int first, int last) {
    evaluate(first);
    evaluate(last);
    if (last - first < 2) return;
    encloser_.enclose(grid_r(first), grid_r(last), mid_, rate_, value_);
    for (std::size_t k = 0; k < n_; ++k) rate_bound_[k] = rate_[k].mag();
    int left = first;  // the nearest evaluated point at or before j
    for (int j = first + 1; j < last; ++j) {
      if (evaluated(j)) {
        left = j;
        continue;
      }
      int right = j + 1;
      while (right < last && !evaluated(right)) ++right;
      if (!skippable(j, left, right)) evaluate(j), left = j;
    }
  }

  // True when no joint's |tau| at point j can reach its best so far: |tau(r_j)| <=
  // |tau(r_n)| + |r_j - r_n| max |dtau/dr| from either neighbour n.
  bool skippable(int j, int left, int right) const {
    const double r = grid_r(j), dl = r - grid_r(left), dr = grid_r(right) - r;
    for (std::size_t k = 0; k < n_; ++k) {
      const double bound = std::min(torque(left, k) + rate_bound_[k] * dl, torque(right, k) + rate_bound_[k] * dr);
      if (!(bound * (1 + kSlack) < best_[k] * (1 - kSlack) - kFloor)) return false;
    }
    return true;
  }

  // The largest value and the first point that has it, over the points evaluated.
  GridMaxima maxima() const {
    GridMaxima out{std::vector<double>(n_, -1.0), std::vector<double>(n_, 0.0), points_};
    for (int j = 0; j < kPeakGrid; ++j)
      for (std::size_t k = 0; k < n_; ++k)
        if (const double v = torque_[static_cast<std::size_t>(j) * n_ + k]; v > out.value[k])
          out.value[k] = v, out.at[k] = grid_r(j);
    return out;
  }

  const JointPath& path_;
  Trajectory trajectory_;
  TorqueEncloser encloser_;
  std::size_t n_;
  State state_;
  std::vector<double> torque_;             // |torque_k| at point j, at j * n_ + k; -1 where not evaluated
  std::vector<double> best_, rate_bound_;  // max |dtau_k/dr| over the block
  std::vector<Interval> mid_, rate_, value_;
  int points_ = 0;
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
  return GridScanner(robot, path, duration).run(scan);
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
