// The peaks a result claims, computed once from the duration profile of its path.
#pragma once

#include "core/timing/time_scaling.hpp"
#include "heptaplan/result.hpp"

namespace heptaplan {

// Exact for velocity, acceleration and jerk; torque at the largest of the kTorqueGrid points,
// refined to the local maximum around it.
Peaks motion_peaks(const Robot& robot, const DurationProfile& profile, double duration);

}  // namespace heptaplan
