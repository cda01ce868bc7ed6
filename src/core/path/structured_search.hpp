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
#include "core/path/path_search.hpp"

namespace heptaplan {

PathSearchResult structured_search(const Problem& problem, const Options& options, const Deadline& deadline = {});
// The same with the problem's world indexed once by the caller.
PathSearchResult structured_search(const Problem& problem, const WorldIndex& world, const Options& options,
                                   const Deadline& deadline = {});

}  // namespace heptaplan
