// The paper's Table 2 for many seeded runs: escape and evolved results of both searches.
#pragma once

#include "heptaplan/plan.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace heptaplan {

struct StudyRun {
  std::uint64_t seed = 0;
  Result result;
};

// Runs `runs` plans with seeds first_seed, first_seed + 1, ...; `on_run` sees each as it ends.
// `stop`, asked before each run, ends the study early when it returns true.
std::vector<StudyRun> run_study(const Problem& problem, const Options& options, int runs, std::uint64_t first_seed,
                                const std::function<void(const StudyRun&)>& on_run = {},
                                const std::function<bool()>& stop = {});

std::string study_csv_header(int dof);
std::string study_csv_row(const StudyRun& run);

// The terminal table: one row per run, then success rate and medians.
std::string study_table(const std::vector<StudyRun>& runs);

}  // namespace heptaplan
