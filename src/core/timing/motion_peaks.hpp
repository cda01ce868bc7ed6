// The peaks a result claims, computed once from the duration profile of its path.
#pragma once

#include "core/timing/grid_scan.hpp"
#include "core/timing/time_scaling.hpp"
#include "heptaplan/result.hpp"

namespace heptaplan {

// Without the dense grid (TorqueChecks::samples_only), torque peaks are sought on this many
// evenly spaced points of r, the least that result.json's peak.torque allows.
inline constexpr int kPeakGrid = 1001;

// Exact for velocity, acceleration and jerk. Torque: at the largest of the kTorqueGrid points
// of the profile (or, without them, of kPeakGrid points), refined to the local maximum around it.
Peaks motion_peaks(const Robot& robot, const DurationProfile& profile, double duration);

// The largest |torque_k| over the kPeakGrid points r_j = j / (kPeakGrid - 1) of `path` timed to
// `duration`, and the first r_j that has it (grid_scan.hpp; GridScan::pruned skips the points an
// interval enclosure of dtau/dr rules out).
GridMaxima torque_grid_maxima(const Robot& robot, const JointPath& path, double duration,
                              GridScan scan = GridScan::pruned);

}  // namespace heptaplan
