// The figures and the animated page of a plan (the paper's Figs. 4-7), built from the scene and
// the saved result alone, so `heptaplan plan` and `heptaplan report` draw exactly the same.
#pragma once

#include "report/figure.hpp"
#include "heptaplan/io/result.hpp"
#include "heptaplan/study.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace heptaplan {

// The workspace at equal aspect: obstacles, the arm at ten instants from start to goal, A and
// B, the end-effector trace, a scale bar.
Figure motion_figure(const Scene& scene, const ResultFile& result);
// Angle, velocity, acceleration, jerk and torque against time, one colour per joint, every
// limit dashed. Needs a duration.
Figure joints_figure(const Scene& scene, const ResultFile& result);
// Best fitness per generation of the path search and of the duration search, escapes marked.
Figure search_figure(const ResultFile& result);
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
std::vector<LimitShare> limit_shares(const Scene& scene, const ResultFile& result);

// One self-contained page (no network, no other file): the animated arm, the figures, the numbers.
std::string report_html(const Scene& scene, const ResultFile& result);

// Throws ResultError (naming `source` and the key) when the result does not fit the scene.
void check_fits(const Scene& scene, const ResultFile& result, const std::string& source);

// motion.svg, joints.svg (when there is a trajectory; a stale one is removed), search.svg and
// report.html into `folder`, each written atomically; their PNGs (motion, joints, search) too when
// `png`. Everything is drawn before the first file is written. Returns the files written.
std::vector<std::filesystem::path> write_report(const std::filesystem::path& folder, const Scene& scene,
                                                const ResultFile& result, bool png = false);

}  // namespace heptaplan
