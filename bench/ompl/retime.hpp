// Time-parameterisations of a piecewise-linear joint path (what OMPL returns) under a scene's
// limits, and the measures the OMPL comparison reports. Every waypoint-to-waypoint segment is
// travelled rest-to-rest along its straight line, so the geometric path OMPL validated is kept.
#pragma once

#include "heptaplan/joint_path.hpp"
#include "heptaplan/robot.hpp"

#include <span>
#include <string>
#include <vector>

namespace heptaplan::bench {

using Waypoints = std::vector<std::vector<double>>;

enum class Retiming {
  trapezoid,  // bang-coast-bang: minimum time under velocity and acceleration limits; jerk unbounded
  smooth7,    // 7th-degree smoothstep: zero velocity, acceleration and jerk at both ends
};

// q(t) = from + (to - from) s(t / duration), s rising from 0 to 1, at rest at both ends.
struct TimedSegment {
  std::vector<double> from, to;
  double duration = 0.0;  // s
  double ramp = 0.0;      // trapezoid: length of each acceleration phase (duration / 2: triangular)
};

struct WaypointTrajectory {
  Retiming retiming = Retiming::trapezoid;
  std::vector<TimedSegment> segments;  // segments of zero length are left out

  double duration() const;
  // Angles, velocities and accelerations at time t in [0, duration()]. At a phase switch of a
  // trapezoid the acceleration is that of the later phase. Each span has dof elements.
  // Throws std::logic_error when there are no segments (start = goal).
  void state(double t, std::span<double> q, std::span<double> qd, std::span<double> qdd) const;
};

// Per segment the common path parameter s obeys |s'| <= min_k v_k / |d_k| and
// |s''| <= min_k a_k / |d_k| (d the segment's joint displacement), so every joint meets its
// limits; the least-time s under those bounds is a trapezoid (triangle when it never cruises).
WaypointTrajectory trapezoid_retime(const Robot& robot, const Waypoints& waypoints);

struct SmoothRetime {
  bool found = false;  // false when some segment has no feasible duration (e.g. gravity torque)
  std::string why;     // when not found
  WaypointTrajectory trajectory;
};

// Per segment s(u) = 35u^4 - 84u^5 + 70u^6 - 20u^7 with u = t / T, T the least duration meeting
// the velocity, acceleration, jerk AND torque limits: heptaplan's exact feasible interval of T
// (time_scaling.hpp), torque certified for all t, the same constraints heptaplan's own plans meet.
SmoothRetime smooth_retime(const Robot& robot, const Waypoints& waypoints);

// The smoothstep segment as a heptaplan joint path in r = t / T.
JointPath smoothstep_path(std::span<const double> from, std::span<const double> to);
// The straight segment, linear in r: what heptaplan's continuous collision certificate checks.
JointPath straight_path(std::span<const double> from, std::span<const double> to);

struct Measures {
  double duration = 0.0;      // s
  double joint_travel = 0.0;  // sum over joints of the total |angle| travelled, rad
  double eq9 = 0.0;           // sum over joints of the paper's Eq. 9 with r = t / duration
  // Largest |value| per joint over the motion. Jerk is +infinity for a trapezoid (its
  // acceleration jumps). Torque: exact-peak refinement for smooth7, a dense grid for trapezoid.
  std::vector<double> velocity, acceleration, jerk, torque;
};

Measures measure(const Robot& robot, const WaypointTrajectory& trajectory);

// Total |angle| travelled by each joint of a heptaplan path, summed (exact, from the roots of
// dtheta/dr), and Eq. 9 summed over the joints.
double joint_travel(const JointPath& path);
double eq9_length(const JointPath& path);
// The Euclidean arc length in joint space, integral of |dtheta/dr| (OMPL's path length measure).
double euclidean_length(const JointPath& path);

// Largest value / limit over the joints (limits from `robot`): the worst joint's share.
double worst_share(std::span<const double> peaks, const Robot& robot, double Link::*limit);

}  // namespace heptaplan::bench
