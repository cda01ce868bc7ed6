// The way around the obstacles, from a sampling planner: OMPL's RRTConnect in joint space with
// heptaplan's own checks, whose waypoints become the via points of a piecewise path. OMPL runs
// in the module heptaplan_ompl (ompl_boundary.hpp), loaded on the first search, so that a
// process that never searches for waypoints never maps OMPL nor Boost's libraries.
#pragma once

#include "core/deadline.hpp"
#include "core/model/world_index.hpp"
#include "heptaplan/joint_path.hpp"
#include "heptaplan/problem.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace heptaplan {

struct WaypointSearch {
  bool found = false;
  std::vector<std::vector<double>> waypoints;  // start first, goal last (joint angles), simplified
  double seconds = 0.0;                        // wall time spent
  long motion_checks = 0;                      // segments certified for RRTConnect and the simplifier
  long raw_states = 0;                         // of RRTConnect's path before simplification
  long valid_checks = 0;                       // of the motion checks, those that found the motion valid
  std::string why;  // when not found: what happened (time out, invalid start, module missing...)
};

// OMPL's RRTConnect in joint space (bounds: each link's joint_min, joint_max) from `from` to `to`.
// A state is valid when the robot with its links grown by `margin` touches no obstacle; a motion
// (a straight segment in joint space) only when the continuous certificate proves it for that
// grown robot, so no segment cuts an obstacle between checks. The path is then simplified with
// the same checks, and every returned segment is certified again. The same inputs give the same
// waypoints (OMPL seeded from `seed`) unless the time runs out. Stops after `max_seconds` of
// search, after `max_checks` motion checks when it is positive (a bound that, unlike the time,
// gives the same result on every machine), or at the deadline. RRTConnect's range is
// `range_share` times OMPL's default (a fifth of the joint box's diagonal). Start and goal are
// checked first: an end the grown robot collides at is reported at once. Never throws for a
// missing module: `why` names where it looked.
WaypointSearch find_waypoints(const Problem& problem, std::span<const double> from, std::span<const double> to,
                              double margin, std::uint64_t seed, double max_seconds, const Deadline& deadline,
                              long max_checks = 0, double range_share = 1.0);
// The same with the problem's world indexed once by the caller.
WaypointSearch find_waypoints(const Problem& problem, const WorldIndex& world, std::span<const double> from,
                              std::span<const double> to, double margin, std::uint64_t seed, double max_seconds,
                              const Deadline& deadline, long max_checks = 0, double range_share = 1.0);

// Whether this process has loaded the OMPL module already (the first waypoint search loads it).
bool waypoint_module_loaded();

// The straight segment from a to b as a one-piece path (theta(r) = a + (b - a) r), as certified.
JointPath segment_path(std::span<const double> a, std::span<const double> b);

}  // namespace heptaplan
