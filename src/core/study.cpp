#include "heptaplan/study.hpp"

#include "core/math/statistics.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace heptaplan {
namespace {

// generation, fitness, genes (space-separated) of a GA individual; empty cells when absent.
std::string individual_cells(const std::optional<Individual>& i) {
  if (!i) return ",,";
  std::ostringstream out;
  out.precision(10);
  out << i->generation << ',' << i->fitness << ',';
  for (std::size_t k = 0; k < i->genes.size(); ++k) out << (k ? " " : "") << i->genes[k];
  return out.str();
}

// "(gen 12, 0.17341)" or "fail", the paper's Table 2 cell.
std::string table_cell(const std::optional<Individual>& i, bool with_duration) {
  if (!i) return "fail";
  char buffer[80];
  if (with_duration)
    std::snprintf(buffer, sizeof buffer, "(%d, %.5f) T=%.4f", i->generation, i->fitness, i->genes[0]);
  else
    std::snprintf(buffer, sizeof buffer, "(%d, %.5f)", i->generation, i->fitness);
  return buffer;
}

}  // namespace

std::vector<StudyRun> run_study(const Problem& problem, const Options& options, int runs, std::uint64_t first_seed,
                                const std::function<void(const StudyRun&)>& on_run, const std::function<bool()>& stop) {
  std::vector<StudyRun> out;
  Options o = options;
  for (int i = 0; i < runs && !(stop && stop()); ++i) {
    o.seed = first_seed + static_cast<std::uint64_t>(i);
    out.push_back({o.seed, plan(problem, o)});
    if (on_run) on_run(out.back());
  }
  return out;
}

std::string study_csv_header(int dof) {
  std::string genes;
  for (int k = 1; k <= dof; ++k) genes += "a6_" + std::to_string(k) + " a7_" + std::to_string(k) + (k < dof ? " " : "");
  std::string out = "seed,status";
  for (const char* step : {"path_escape", "path_evolved"})
    out += std::string(",") + step + "_generation," + step + "_fitness," + step + "_genes(" + genes + ")";
  for (const char* step : {"duration_escape", "duration_evolved"})
    out += std::string(",") + step + "_generation," + step + "_fitness," + step + "_T";
  return out + ",duration,path_seconds,duration_seconds,total_seconds\n";
}

std::string study_csv_row(const StudyRun& run) {
  const Result& r = run.result;
  std::ostringstream out;
  out.precision(10);
  out << run.seed << ',' << to_string(r.status);
  for (const auto* i : {&r.path.escape, &r.path.evolved, &r.duration.escape, &r.duration.evolved})
    out << ',' << individual_cells(*i);
  out << ',';
  if (r.trajectory) out << r.trajectory->duration();
  out << ',' << r.timing.path_seconds << ',' << r.timing.duration_seconds << ',' << r.timing.total_seconds << '\n';
  return out.str();
}

std::string study_table(const std::vector<StudyRun>& runs) {
  std::ostringstream out;
  char line[320];
  std::snprintf(line, sizeof line, "%6s  %-18s  %-18s  %-26s  %-26s  %9s\n", "seed", "path escape", "path evolved",
                "duration escape", "duration evolved", "time ms");
  out << line;
  std::vector<double> path_fitness, trajectory_fitness, seconds;
  int successes = 0;
  for (const StudyRun& run : runs) {
    const Result& r = run.result;
    std::snprintf(line, sizeof line, "%6llu  %-18s  %-18s  %-26s  %-26s  %9.2f\n",
                  static_cast<unsigned long long>(run.seed), table_cell(r.path.escape, false).c_str(),
                  table_cell(r.path.evolved, false).c_str(), table_cell(r.duration.escape, true).c_str(),
                  table_cell(r.duration.evolved, true).c_str(), 1e3 * r.timing.total_seconds);
    out << line;
    seconds.push_back(r.timing.total_seconds);
    if (r.success()) {
      ++successes;
      path_fitness.push_back(r.path.fitness);
      trajectory_fitness.push_back(r.duration.fitness);
    }
  }
  std::snprintf(
      line, sizeof line,
      "success %d/%zu (%.0f%%); median over successes: path fitness %.5f, F2 %.5f; median wall time %.2f ms\n",
      successes, runs.size(), runs.empty() ? 0.0 : 100.0 * successes / runs.size(), statistics::median(path_fitness),
      statistics::median(trajectory_fitness), 1e3 * statistics::median(seconds));
  out << line;
  return out.str();
}

}  // namespace heptaplan
