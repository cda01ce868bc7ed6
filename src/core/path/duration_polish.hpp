// planner.objective: time. From a certified path, a local search over the genes and T for the
// least duration at which every limit holds: minimise T subject to step 2's limits
// (limit_constraints.hpp), the joint ranges and the clearance at the checked points of r, with
// NLopt's SLSQP on exact gradients. The answer is kept only if it is certified (joint ranges
// exact, continuous collision certificate) and its exact least duration (step 2's feasible
// set) is shorter than the path's it started from.
#pragma once

#include "core/deadline.hpp"
#include "core/path/path_search.hpp"
#include "heptaplan/options.hpp"
#include "heptaplan/problem.hpp"

#include <span>
#include <vector>

namespace heptaplan {

struct DurationPolish {
  bool improved = false;
  std::vector<double> genes;  // the shorter path's (when improved)
  double duration = 0.0;      // its exact least duration (when improved), else the start's
  double start_duration = 0.0;
  long evaluations = 0;  // objective and constraint evaluations of the solver
};

// `genes` is a certified path's chromosome; the limits and the clearance are kept at
// options.samples evenly spaced points of r, and at each r where the certificate found contact.
DurationPolish polish_duration(const Problem& problem, const Options& options, std::span<const double> genes,
                               const Deadline& deadline = {});

}  // namespace heptaplan
