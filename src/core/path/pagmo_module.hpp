// Finding and loading heptaplan_pagmo, the module that runs pagmo2's optimizers (pagmo_lane.hpp).
#pragma once

#include "core/path/pagmo_lane.hpp"
#include "heptaplan/options.hpp"

namespace heptaplan {

// The module's entry, loaded on the first call and kept for the life of the process. The first
// file found that loads and comes from this very build (pagmo_lane.hpp) is taken, looking
//   1. at $HEPTAPLAN_PAGMO_MODULE when it is set, and nowhere else;
//   2. by name through the dynamic loader: the run path an installed heptaplan::core gives its
//      users (so that a relocated install finds its own module), LD_LIBRARY_PATH;
//   3. in <libdir>/heptaplan/ of the folder of the file that holds the core (the executable, or
//      the shared object the static core is linked into) and of each of its ancestors: the
//      build tree, and an installed tree wherever it was moved;
//   4. in <libdir>/heptaplan/ of the prefix this build was configured to install into.
// When none loads, throws std::runtime_error naming `optimizer`, every place looked in and why
// it failed; plan() lets it through, so the CLI exits 2 with that message and writes nothing.
const pagmo_lane::Entry& pagmo_module(Optimizer optimizer);

// Whether `optimizer` runs in the module (cmaes, sade, de, pso).
bool runs_in_pagmo_module(Optimizer optimizer);

}  // namespace heptaplan
