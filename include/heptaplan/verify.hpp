// An independent re-check of a result against its problem: dense samples, the continuous
// collision certificate, exact kinematic extrema, torque on a dense grid, and the result's
// own claims.
#pragma once

#include "heptaplan/problem.hpp"
#include "heptaplan/result.hpp"

#include <string>
#include <vector>

namespace heptaplan {

struct Check {
  std::string name;             // e.g. "velocity joint 2"
  double measured = 0.0;        // what was measured
  double limit = 0.0;           // what it is compared with
  const char* relation = "<=";  // what must hold: "<=", ">=" or ">" (measured relation limit)
  bool passed = false;
  std::string detail;
};

struct Verification {
  std::vector<Check> checks;
  bool passed() const;
};

Verification verify(const Problem& problem, const Result& result);

}  // namespace heptaplan
