// The boundary between the core and heptaplan_ompl, the module that runs OMPL's RRTConnect for
// the waypoint search (waypoint_search.hpp).
//
// libompl pulls in Boost's shared libraries and its static initialisers, so the core does not
// link it: the OMPL-using code (ompl_rrt.cpp) is a separately built shared module that the core
// loads with dlopen on the first waypoint search (waypoint_search.cpp). The module links OMPL
// alone, not the core: it knows the problem only through the plain C function pointers of a
// Query, which the core implements with its collision checks and continuous certificate. Both
// sides are built from this header by the same build: the loader takes a module whose entry
// has the core's build id, interface version and layout only.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace heptaplan::ompl_boundary {

// One search, from `from` to `to` in the box [low, high] of joint space (arrays of `dof`).
struct Query {
  int dof = 0;
  const double* low = nullptr;
  const double* high = nullptr;
  const double* from = nullptr;
  const double* to = nullptr;
  std::uint64_t seed = 0;    // the same seed and checks give the same waypoints
  double max_seconds = 0.0;  // for RRTConnect's search (the simplification is bounded in steps)
  long max_checks = 0;       // RRTConnect's search stops after this many motion checks (0: no bound)
  double range_share = 1.0;  // RRTConnect's range, as a share of OMPL's default for the box
  void* context = nullptr;   // handed back to every callback
  // Nonzero when the robot at q (dof angles) is collision-free.
  int (*state_valid)(const double* q, void* context) = nullptr;
  // Nonzero when the straight segment from a to b in joint space is proven collision-free.
  int (*motion_valid)(const double* a, const double* b, void* context) = nullptr;
  // Nonzero once the caller's deadline has passed: the search stops.
  int (*stop)(void* context) = nullptr;
  // Receives the waypoints in order, start first and goal last, once a path is found.
  void (*waypoint)(const double* q, void* context) = nullptr;
};

enum Status : int { found = 0, invalid_start, invalid_goal, timed_out, failed };

struct Answer {
  int status = failed;
  long raw_states = 0;     // of RRTConnect's path, before simplification
  long motion_checks = 0;  // motion_valid calls
  long valid_checks = 0;   // of which found the motion valid
  char message[256] = {};  // OMPL's status, when not found
};

using Find = void (*)(const Query&, Answer&);

// Bumped whenever anything in this header changes meaning.
inline constexpr int kVersion = 3;

// The layout both sides must agree on: the sizes of the types that cross.
using Layout = std::array<std::size_t, 2>;
inline constexpr Layout layout() { return {sizeof(Query), sizeof(Answer)}; }

struct Entry {
  int version;        // kVersion
  const char* build;  // HEPTAPLAN_BUILD_ID of the module's build
  Layout layout;
  Find find;
};

}  // namespace heptaplan::ompl_boundary

// The module's one exported symbol.
extern "C" const heptaplan::ompl_boundary::Entry* heptaplan_ompl_entry();
