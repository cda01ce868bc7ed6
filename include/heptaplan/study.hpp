// The paper's Table 2 for many seeded runs: escape and evolved results of both searches.
#pragma once

#include "heptaplan/planner.hpp"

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
std::vector<StudyRun> run_study(const Scene& scene, int runs, std::uint64_t first_seed,
                                const std::function<void(const StudyRun&)>& on_run = {},
                                const std::function<bool()>& stop = {});

std::string study_csv_header(int dof);
std::string study_csv_row(const StudyRun& run);
// The median of `x` (the mean of the middle two for an even count), 0 when empty; the
// statistic of the study table, the benchmarks and the tests.
double median(std::vector<double> x);

// The terminal table: one row per run, then success rate and medians.
std::string study_table(const std::vector<StudyRun>& runs);

}  // namespace heptaplan
