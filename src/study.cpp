#include "heptaplan/study.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace heptaplan {
namespace {

double median(std::vector<double> x) {
  if (x.empty()) return 0.0;
  std::sort(x.begin(), x.end());
  const std::size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

// The final path's genes (a6, a7 of each joint), read back from its coefficients.
std::vector<double> final_genes(const Result& r) {
  std::vector<double> genes;
  if (r.path)
    for (const Coefficients& c : r.path->joints) genes.insert(genes.end(), {c[6], c[7]});
  return genes;
}

std::string join(const std::vector<double>& x, const char* separator) {
  std::ostringstream out;
  out.precision(10);
  for (std::size_t i = 0; i < x.size(); ++i) out << (i ? separator : "") << x[i];
  return out.str();
}

std::string optional_int(const std::optional<GaIndividual>& i) {
  return i ? std::to_string(i->generation) : "";
}

std::string fixed(double x, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, x);
  return buffer;
}

}  // namespace

std::vector<StudyRun> run_study(const Scene& scene, int runs, std::uint64_t first_seed,
                                const std::function<void(const StudyRun&)>& on_run) {
  std::vector<StudyRun> out;
  for (int i = 0; i < runs; ++i) {
    Scene s = scene;
    s.planner.seed = first_seed + static_cast<std::uint64_t>(i);
    out.push_back({s.planner.seed, plan(s)});
    if (on_run) on_run(out.back());
  }
  return out;
}

std::string study_csv_header(int dof) {
  std::string genes;
  for (int k = 1; k <= dof; ++k) genes += "a6_" + std::to_string(k) + " a7_" + std::to_string(k) + (k < dof ? " " : "");
  return "seed,status,path_escape_generation,path_escape_fitness,path_escape_genes(" + genes +
         "),path_best_generation,path_fitness,path_genes(" + genes +
         "),duration_escape_generation,duration_escape_fitness,duration_escape_T,duration_fitness,duration,"
         "path_seconds,duration_seconds,total_seconds\n";
}

std::string study_csv_row(const StudyRun& run) {
  const Result& r = run.result;
  std::ostringstream out;
  out.precision(10);
  out << run.seed << ',' << to_string(r.status) << ',' << optional_int(r.path_escape) << ',';
  if (r.path_escape) out << r.path_escape->fitness;
  out << ',' << (r.path_escape ? join(r.path_escape->genes, " ") : "") << ',';
  out << (r.path ? std::to_string(r.settings.path_generations) : "") << ',' << r.path_fitness << ','
      << join(final_genes(r), " ") << ',' << optional_int(r.duration_escape) << ',';
  if (r.duration_escape) out << r.duration_escape->fitness << ',' << r.duration_escape->genes[0];
  else out << ',';
  out << ',' << r.trajectory_fitness << ',' << (r.duration ? std::to_string(*r.duration) : "") << ','
      << r.path_seconds << ',' << r.duration_seconds << ',' << r.total_seconds << '\n';
  return out.str();
}

std::string study_table(const std::vector<StudyRun>& runs) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "%6s  %-22s  %14s  %9s  %14s  %9s  %8s  %9s\n", "seed", "status",
                "path escape", "path F", "T escape", "T", "F2", "time ms");
  out << line;
  std::vector<double> path_fitness, trajectory_fitness, seconds;
  int successes = 0;
  for (const StudyRun& run : runs) {
    const Result& r = run.result;
    const std::string escape = r.path_escape ? "gen " + std::to_string(r.path_escape->generation) : "never";
    const std::string t_escape = r.duration_escape
                                     ? "gen " + std::to_string(r.duration_escape->generation) + " " +
                                           fixed(r.duration_escape->genes[0], 2) + "s"
                                     : "-";
    std::snprintf(line, sizeof line, "%6llu  %-22s  %14s  %9.5f  %14s  %9s  %8.5f  %9.2f\n",
                  static_cast<unsigned long long>(run.seed), to_string(r.status), escape.c_str(),
                  r.path_fitness, t_escape.c_str(), r.duration ? fixed(*r.duration, 4).c_str() : "-",
                  r.trajectory_fitness, 1e3 * r.total_seconds);
    out << line;
    seconds.push_back(r.total_seconds);
    if (r.success()) {
      ++successes;
      path_fitness.push_back(r.path_fitness);
      trajectory_fitness.push_back(r.trajectory_fitness);
    }
  }
  std::snprintf(line, sizeof line,
                "success %d/%zu (%.0f%%); median over successes: path fitness %.5f, F2 %.5f; median wall time %.2f ms\n",
                successes, runs.size(), runs.empty() ? 0.0 : 100.0 * successes / runs.size(),
                median(path_fitness), median(trajectory_fitness), 1e3 * median(seconds));
  out << line;
  return out.str();
}

}  // namespace heptaplan
