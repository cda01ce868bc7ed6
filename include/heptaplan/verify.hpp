// An independent re-check of a result against its scene: dense samples, the continuous
// collision certificate, exact kinematic extrema, torque on a dense grid, and the result's
// own claims.
#pragma once

#include "heptaplan/io/result.hpp"
#include "heptaplan/io/scene.hpp"

#include <string>
#include <vector>

namespace heptaplan {

struct Check {
  std::string name;    // e.g. "velocity joint 2"
  double measured;     // what was measured
  double limit;        // what it is compared with
  const char* relation;  // what must hold: "<=", ">=" or ">" (measured relation limit)
  bool passed;
  std::string detail;
};

struct Verification {
  std::vector<Check> checks;
  bool passed() const;
};

Verification verify(const Scene& scene, const ResultFile& result);

}  // namespace heptaplan
