// The baseline a user would pick instead of heptaplan: OMPL's RRTConnect in the joint space,
// then OMPL's path simplifier. Plain structs in and out; OMPL stays inside ompl_baseline.cpp.
#pragma once

#include "heptaplan/problem.hpp"
#include "retime.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace heptaplan::bench {

struct OmplOptions {
  double time_limit = 1.0;  // s for RRTConnect's solve()
  // DiscreteMotionValidator step as a fraction of the joint box's diagonal (OMPL's default).
  double resolution = 0.01;
  double range = 0.0;      // RRTConnect's range (rad); 0 keeps OMPL's default (0.2 of the diagonal)
  std::uint32_t seed = 1;  // passed to ompl::RNG::setSeed before the run; must be > 0
};

struct OmplRun {
  int status = 0;       // ompl::base::PlannerStatus::StatusType
  bool solved = false;  // an exact solution
  double solve_seconds = 0.0, simplify_seconds = 0.0;
  Waypoints raw, path;                    // RRTConnect's path, and after PathSimplifier::simplifyMax
  double raw_length = 0.0, length = 0.0;  // OMPL's length: sum of Euclidean segment lengths, rad
  double smoothness = 0.0;                // OMPL's smoothness of the simplified path (0 = straight)
  bool simplified_valid = false;          // OMPL's own check of the simplified path (discrete)
  long validity_checks = 0;               // state validity checks in solve + simplify
  long graph_states = 0;                  // vertices of RRTConnect's two trees
};

// Joint space: RealVectorStateSpace with the joint limits as bounds. A state is valid when
// heptaplan's arm_collides (world.hpp) finds no contact. OMPL's default DiscreteMotionValidator
// checks motions at options.resolution. Deterministic for a given seed: OMPL's seed is global
// to the process, so every call re-seeds it and builds every OMPL object afresh.
// Not thread-safe (OMPL's seed is global).
OmplRun plan_with_ompl(const Problem& problem, const OmplOptions& options);

// OMPL's planner status descriptions in enum order, as ompl::tools::Benchmark logs them.
std::vector<std::string> planner_status_names();
inline constexpr int kOmplExactSolution = 6;  // PlannerStatus::EXACT_SOLUTION (checked in the .cpp)

// "OMPL 1.5.2": the version the baseline was built against.
std::string ompl_version();

}  // namespace heptaplan::bench
