// The checks a Problem, Options and Result get before C++ plans, verifies or draws with them.
#pragma once

#include <heptaplan/heptaplan.hpp>

namespace heptaplan::python {

// Throws std::invalid_argument (ValueError) naming the field, e.g. "Problem.start: expected 3
// joint angles (one per link), got 2"; the rules are the scene file's (docs/usage.md). Via
// points are checked as the start and goal, and for collisions as a scene file checks them.
void check_problem(const Problem& problem);
void check_options(const Options& options);
// Via points need a path of pieces: 'single', or 'paper-ga' under 'auto', plans one polynomial.
void check_family(const Problem& problem, const Options& options);
// A result drawn or verified against `problem` must have its number of joints.
void check_fits(const Problem& problem, const Result& result);

}  // namespace heptaplan::python
