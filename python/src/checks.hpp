// The checks a Problem, Options and Result get before C++ plans, verifies or draws with them.
#pragma once

#include <heptaplan/heptaplan.hpp>

namespace heptaplan::python {

// Throws std::invalid_argument (ValueError) naming the field, e.g. "Problem.start: expected 3
// joint angles (one per link), got 2"; the rules are the scene file's (docs/usage.md).
void check_problem(const Problem& problem);
void check_options(const Options& options);
// A result drawn or verified against `problem` must have its number of joints.
void check_fits(const Problem& problem, const Result& result);

}  // namespace heptaplan::python
