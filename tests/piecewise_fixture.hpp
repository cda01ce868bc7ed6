// Piecewise results for tests, made from planned one-piece ones: the path cut at knots into
// Hermite pieces (hermite_path). A 7th-degree polynomial is its own 7th-degree Hermite
// interpolant, so the cut path is the same motion to rounding and every claim of the result
// (peaks, clearance, fitness) still holds; `jerk_change` alters the jerk at the first knot,
// which gives another C3 motion.
#pragma once

#include "core/pieces/hermite_path.hpp"
#include "heptaplan/result.hpp"

#include <vector>

namespace heptaplan::test_paths {

inline JointPath cut_path(const JointPath& path, const std::vector<double>& at, double jerk_change = 0.0) {
  std::vector<double> rs{0.0};
  rs.insert(rs.end(), at.begin(), at.end());
  rs.push_back(1.0);
  std::vector<Knot> knots;
  for (double r : rs) {
    Knot k{r, {}};
    for (int j = 0; j < path.dof(); ++j)
      k.joints.push_back({path.value(j, r, 0), path.value(j, r, 1), path.value(j, r, 2), path.value(j, r, 3)});
    knots.push_back(k);
  }
  if (knots.size() > 2)
    for (KnotValue& v : knots[1].joints) v[3] += jerk_change;
  return hermite_path(knots);
}

// `result` with its path and trajectory cut at `at`.
inline Result cut_result(Result result, const std::vector<double>& at) {
  result.path.path = cut_path(*result.path.path, at);
  if (result.trajectory) {  // not emplace(), which would destroy the robot it is given before it reads it
    Trajectory cut(result.trajectory->robot(), *result.path.path, result.trajectory->duration());
    result.trajectory = std::move(cut);
  }
  return result;
}

}  // namespace heptaplan::test_paths
