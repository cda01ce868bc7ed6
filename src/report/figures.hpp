// The figures of a plan, each built as plain data (figure.hpp) from the problem and the result.
#pragma once

#include "heptaplan/problem.hpp"
#include "heptaplan/result.hpp"
#include "heptaplan/study.hpp"
#include "report/figure.hpp"

#include <string>
#include <vector>

namespace heptaplan {

// The workspace at equal aspect: obstacles, the arm at ten instants from start to goal, A and
// B, the end-effector trace, a scale bar.
Figure motion_figure(const Problem& problem, const Result& result);
// Angle, velocity, acceleration, jerk and torque against time, one colour per joint, every
// limit dashed. Needs a trajectory.
Figure joints_figure(const Problem& problem, const Result& result);
// Best fitness per generation of the path search and of the duration search, escapes marked.
Figure search_figure(const Result& result);
// Escape generation and final fitness of each run of a study.
Figure study_figure(const std::vector<StudyRun>& runs);

// A peak of the motion against its limit, recomputed from the coefficients and T: exact for
// velocity, acceleration and jerk, torque refined to its local maximum.
struct LimitShare {
  std::string quantity;  // "velocity", "acceleration", "jerk", "torque"
  int joint = 0;         // 1-based
  double peak = 0, limit = 0;
  double share() const { return peak / limit; }
};
std::vector<LimitShare> limit_shares(const Problem& problem, const Result& result);

}  // namespace heptaplan
