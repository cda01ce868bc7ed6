// The figures and the animated page of a plan (the paper's Figs. 4-7), drawn from the problem
// and the result alone, so a result read back from result.json draws exactly the same.
#pragma once

#include "heptaplan/problem.hpp"
#include "heptaplan/result.hpp"
#include "heptaplan/study.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace heptaplan {

// motion.svg, joints.svg (when there is a trajectory; a stale one is removed), search.svg and
// report.html into `folder`, each written atomically; their PNGs (motion, joints, search) too
// when `png`. Everything is drawn before the first file is written. Returns the files written.
// Both this and report_html throw std::invalid_argument for a result of an arm with other joints.
std::vector<std::filesystem::path> write_report(const std::filesystem::path& folder, const Problem& problem,
                                                const Result& result, bool png = false);

// One self-contained page (no network, no other file): the animated arm, the figures, the numbers.
std::string report_html(const Problem& problem, const Result& result);

// study.svg: the escape generation and final fitness of each run of a study.
std::string study_svg(const std::vector<StudyRun>& runs);

}  // namespace heptaplan
