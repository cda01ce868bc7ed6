// The whole method: problem -> joint path (step 1) -> duration (step 2) -> a result whose
// every claim has been checked.
#pragma once

#include "heptaplan/options.hpp"
#include "heptaplan/problem.hpp"
#include "heptaplan/result.hpp"

namespace heptaplan {

// Plans `problem` under `options`; deterministic for a given options.seed. Stops within about
// one GA generation of options.time_limit. Throws std::invalid_argument when the start or goal
// does not have one angle per link.
Result plan(const Problem& problem, const Options& options = {});

}  // namespace heptaplan
