// Step 1 with a path of pieces: the way around the obstacles from OMPL's RRTConnect in joint
// space (waypoint_search.hpp) through the problem's via points, made a C3 chain of 7th-degree
// pieces through those waypoints (hermite_path.hpp) and certified like any other path.
#pragma once

#include "core/deadline.hpp"
#include "core/path/path_search.hpp"
#include "heptaplan/options.hpp"
#include "heptaplan/problem.hpp"

namespace heptaplan {

// A chain with zero velocity at every waypoint follows the waypoints' straight segments
// exactly, so it is as collision-free as the segments OMPL's certified motion checks passed;
// the chains that keep moving through them (velocity at each waypoint from its neighbours,
// scaled by a blend from 1 down to 0) are certified in turn, and the best for options.objective
// (Eq. 9, or the least feasible T) is kept. Its waypoints' angles are then polished by the
// structured search's gradient solves, no slower and certified (structured_polish). Where no
// waypoint path is found, `found` is false and PathSearchResult::waypoint_failure says why.
PathSearchResult piecewise_search(const Problem& problem, const Options& options, const Deadline& deadline);

// The path family a plan uses first: planner.path when it names one; under auto, one polynomial,
// or pieces at once for a problem with via points (the paper's GA: always one polynomial).
PathFamily first_family(const Problem& problem, const Options& options);

}  // namespace heptaplan
