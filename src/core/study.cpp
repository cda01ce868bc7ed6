#include "heptaplan/study.hpp"

#include "core/math/statistics.hpp"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <iomanip>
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

// "(12, 0.17341)" or "fail", the paper's Table 2 cell: the step (its unit named in the column's
// header) and fitness of the individual; a duration's with its T.
std::string table_cell(const std::optional<Individual>& i, bool with_duration) {
  if (!i) return "fail";
  char buffer[80];
  if (with_duration)
    std::snprintf(buffer, sizeof buffer, "(%d, %.5f) T=%.4f", i->generation, i->fitness, i->genes[0]);
  else
    std::snprintf(buffer, sizeof buffer, "(%d, %.5f)", i->generation, i->fitness);
  return buffer;
}

std::string number(const char* format, double x) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, format, x);
  return buffer;
}

// A duration search without generations (the exact solver) has no escape: its cell says how it ended.
std::string exact_cell(const Result& r) {
  if (!r.path.path) return "not reached";
  return r.trajectory ? "exact optimum" : "no feasible T";
}

std::string evaluations_cell(const PathReport& p) {
  if (!p.escape_evaluations) return std::to_string(p.evaluations);
  return std::to_string(*p.escape_evaluations) + " of " + std::to_string(p.evaluations);
}

struct Column {
  std::string header;
  std::function<std::string(const Result&)> cell;
};

// The columns a study's searches have: escape and evolved in the path search's own unit, the
// duration GA's (the paper's Table 2) or the exact solver's outcome, then T, F2, evaluations.
std::vector<Column> columns(const Result& first) {
  const std::string unit = " (" + first.path.history_unit + ")";
  std::vector<Column> out = {
      {"path escape" + unit, [](const Result& r) { return table_cell(r.path.escape, false); }},
      {"path evolved" + unit, [](const Result& r) { return table_cell(r.path.evolved, false); }}};
  if (first.options.duration.search == DurationSearch::ga) {
    out.push_back(
        {"duration escape (generation)", [](const Result& r) { return table_cell(r.duration.escape, true); }});
    out.push_back(
        {"duration evolved (generation)", [](const Result& r) { return table_cell(r.duration.evolved, true); }});
  } else {
    out.push_back({"duration", exact_cell});
  }
  out.push_back({"T s", [](const Result& r) { return r.trajectory ? number("%.4f", r.trajectory->duration()) : "-"; }});
  out.push_back({"F2", [](const Result& r) { return r.trajectory ? number("%.5f", r.duration.fitness) : "-"; }});
  out.push_back({"path evaluations", [](const Result& r) { return evaluations_cell(r.path); }});
  return out;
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
  // F2 and the evaluations for every search (the exact solver has no escape or evolved T);
  // path_escape_evaluations is empty where the search does not record it.
  return out + ",duration,trajectory_fitness,path_evaluations,path_escape_evaluations,path_seconds,duration_seconds," +
         "total_seconds\n";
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
  out << ',';
  if (r.trajectory) out << r.duration.fitness;
  out << ',' << r.path.evaluations << ',';
  if (r.path.escape_evaluations) out << *r.path.escape_evaluations;
  out << ',' << r.timing.path_seconds << ',' << r.timing.duration_seconds << ',' << r.timing.total_seconds << '\n';
  return out.str();
}

std::string study_table(const std::vector<StudyRun>& runs) {
  const std::vector<Column> cols = columns(runs.empty() ? Result{} : runs.front().result);
  std::vector<std::vector<std::string>> lines = {{"seed"}};
  for (const Column& c : cols) lines.front().push_back(c.header);
  lines.front().push_back("time ms");
  std::vector<double> path_fitness, trajectory_fitness, durations, seconds;
  int successes = 0;
  for (const StudyRun& run : runs) {
    const Result& r = run.result;
    lines.push_back({std::to_string(run.seed)});
    for (const Column& c : cols) lines.back().push_back(c.cell(r));
    lines.back().push_back(number("%.2f", 1e3 * r.timing.total_seconds));
    seconds.push_back(r.timing.total_seconds);
    if (r.success()) {
      ++successes;
      path_fitness.push_back(r.path.fitness);
      trajectory_fitness.push_back(r.duration.fitness);
      durations.push_back(r.trajectory->duration());
    }
  }
  std::vector<std::size_t> width(lines.front().size());
  for (const auto& line : lines)
    for (std::size_t c = 0; c < line.size(); ++c) width[c] = std::max(width[c], line[c].size());
  std::ostringstream out;
  for (const auto& line : lines) {  // the seed right-aligned, the rest left
    for (std::size_t c = 0; c < line.size(); ++c)
      out << (c ? "  " : "") << (c ? std::left : std::right)
          << std::setw(c + 1 < line.size() ? static_cast<int>(width[c]) : 0) << line[c];  // no trailing blanks
    out << '\n';
  }
  char summary[320];
  std::snprintf(summary, sizeof summary,
                "success %d/%zu (%.0f%%); median over successes: path fitness %.5f, F2 %.5f, T %.4f s; median wall "
                "time %.2f ms\n",
                successes, runs.size(), runs.empty() ? 0.0 : 100.0 * successes / runs.size(),
                statistics::median(path_fitness), statistics::median(trajectory_fitness), statistics::median(durations),
                1e3 * statistics::median(seconds));
  out << summary;
  return out.str();
}

}  // namespace heptaplan
