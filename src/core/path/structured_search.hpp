// The structured path search (optimizer `structured`): gradient-based local solves from a few
// deterministic starts, on the exact gradients of the clearances, the joint angles and Eq. 9
// over the genes (gene_model.hpp), with NLopt's solvers:
//   phase 1, feasibility: L-BFGS on a smooth penalty of the clearance deficits and joint
//     excesses at the checked samples, stopped as soon as every one is met;
//   phase 2, the shortest path: SLSQP on Eq. 9's total distance subject to clearance >= margin +
//     delta and the joint ranges at the checked samples, over a working set of near-active
//     constraints grown until the solution violates none of the others;
//   the result is certified as the pagmo searches' are (certify_candidate); where the
//     certificate finds contact, that r is checked from then on and the phases run again.
// Starts: the straight quintic (genes 0) first, then seeded random genes at growing scales.
// Sequential and seeded from options.seed only: the same result on any number of threads.
#pragma once

#include "core/deadline.hpp"
#include "core/path/linear_family.hpp"
#include "core/path/path_search.hpp"

#include <array>
#include <memory>
#include <vector>

namespace heptaplan {

PathSearchResult structured_search(const Problem& problem, const Options& options, const Deadline& deadline = {});
// The same with the problem's world indexed once by the caller.
PathSearchResult structured_search(const Problem& problem, const WorldIndex& world, const Options& options,
                                   const Deadline& deadline = {});

// Per joint, caps on |d theta/dr|, |d2 theta/dr2| and |d3 theta/dr3| at the samples.
using DerivativeCaps = std::vector<std::array<double, 3>>;

// Phases 1 and 2 and certification over another path family, from its genes zero (the path it
// was built around) only, within one budget: the local polish of a path found otherwise, such
// as a chain of pieces through a sampling planner's waypoints (pieces/chain_family.hpp). Phase 2
// keeps the caps too, when given (one per joint). `found` when the polished path is certified;
// the caller compares it with where it started.
PathSearchResult structured_polish(const Problem& problem, const WorldIndex& world, const Options& options,
                                   std::shared_ptr<const LinearFamily> family, DerivativeCaps caps = {},
                                   const Deadline& deadline = {});

}  // namespace heptaplan
