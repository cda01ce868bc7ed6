// Every bundled scene, planned by the paper's mode and by every optimizer over many seeds, in
// one run and on one thread: success rate, planning time (median, 90th percentile), median path
// fitness and median duration T. Writes docs/benchmarks.md with --markdown: the table and its
// header are regenerated, the hand-written text below the marker line is kept.
//
//   build/bench/heptaplan_compare [--seeds 100] [--markdown docs/benchmarks.md]
//
// More rows (another planner) need only a Mode, or Run records from elsewhere fed to table().
#include "core/math/statistics.hpp"
#include "core/model/inflated.hpp"
#include "heptaplan/io/scene.hpp"
#include "heptaplan/plan.hpp"

#include <tbb/global_control.h>

#include <sys/utsname.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace heptaplan;

namespace {

// One planning run: a plain record, so that other planners can add their own.
struct Run {
  std::string scene, mode;
  std::uint64_t seed = 0;
  bool success = false;
  double seconds = 0.0;       // wall time of the whole plan
  double cpu_seconds = 0.0;   // CPU time of the whole plan (less sensitive to a busy machine)
  double path_fitness = 0.0;  // Eq. 8 (successes)
  double duration = 0.0;      // T, s (successes)
  long evaluations = 0;       // path evaluations
};

struct Mode {
  std::string name;
  std::function<void(Options&)> set;
};

const std::vector<Mode>& modes() {
  static const std::vector<Mode> m = {
      {"paper (paper-ga + ga)",
       [](Options& o) {
         o.path.optimizer = Optimizer::paper_ga;
         o.duration.search = DurationSearch::ga;
       }},
      {"paper-ga + exact",
       [](Options& o) {
         o.path.optimizer = Optimizer::paper_ga;
         o.duration.search = DurationSearch::exact;
       }},
      {"structured (default)", [](Options& o) { o.path.optimizer = Optimizer::structured; }},
      {"structured + objective: time",
       [](Options& o) {
         o.path.optimizer = Optimizer::structured;
         o.objective = Objective::time;
       }},
      {"sade", [](Options& o) { o.path.optimizer = Optimizer::sade; }},
      {"de", [](Options& o) { o.path.optimizer = Optimizer::de; }},
      {"cmaes", [](Options& o) { o.path.optimizer = Optimizer::cmaes; }},
      {"pso", [](Options& o) { o.path.optimizer = Optimizer::pso; }},
  };
  return m;
}

const char* const kScenes[] = {"paper_case_1", "paper_case_2",   "paper_case_3",
                               "free_space",   "vertical_plane", "five_links"};

Run run_once(const Scene& base, const std::string& scene, const Mode& mode, std::uint64_t seed) {
  Scene s = base;
  s.options.seed = seed;
  mode.set(s.options);
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu = std::clock();
  const Result r = plan(s.problem, s.options);
  Run out{scene, mode.name, seed};
  out.cpu_seconds = static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.success = r.success();
  out.evaluations = r.path.evaluations;
  if (r.success()) out.path_fitness = r.path.fitness, out.duration = r.trajectory->duration();
  return out;
}

double quantile(std::vector<double> x, double q) {  // nearest rank; 0 for no data
  if (x.empty()) return 0.0;
  std::sort(x.begin(), x.end());
  const auto i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(x.size()))) - (q > 0 ? 1 : 0);
  return x[std::min(i, x.size() - 1)];
}

// One row per (scene, mode), in the order first seen. Times over all runs, fitness and T over successes.
std::string table(const std::vector<Run>& runs) {
  std::vector<std::pair<std::string, std::string>> order;
  std::map<std::pair<std::string, std::string>, std::vector<const Run*>> groups;
  for (const Run& r : runs) {
    const auto key = std::make_pair(r.scene, r.mode);
    if (!groups.count(key)) order.push_back(key);
    groups[key].push_back(&r);
  }
  std::ostringstream out;
  out << "| scene | mode | success | median time | p90 time | median CPU | median fitness | median T | median "
         "evaluations |\n"
      << "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  char line[512];
  for (const auto& key : order) {
    std::vector<double> time, cpu, fitness, duration, evaluations;
    int ok = 0;
    for (const Run* r : groups[key]) {
      time.push_back(1e3 * r->seconds);
      cpu.push_back(1e3 * r->cpu_seconds);
      evaluations.push_back(static_cast<double>(r->evaluations));
      if (r->success) ++ok, fitness.push_back(r->path_fitness), duration.push_back(r->duration);
    }
    const auto n = groups[key].size();
    std::snprintf(line, sizeof line, "| %s | %s | %d/%zu (%.0f%%) | %.1f ms | %.1f ms | %.1f ms | %s | %s | %.0f |\n",
                  key.first.c_str(), key.second.c_str(), ok, n, 100.0 * ok / static_cast<double>(n),
                  statistics::median(time), quantile(time, 0.9), statistics::median(cpu),
                  ok ? std::to_string(statistics::median(fitness)).substr(0, 6).c_str() : "-",
                  ok ? (std::to_string(statistics::median(duration)).substr(0, 5) + " s").c_str() : "-",
                  statistics::median(evaluations));
    out << line;
  }
  return out.str();
}

std::string machine() {
  std::ifstream cpu("/proc/cpuinfo");
  std::string model = "unknown CPU";
  for (std::string l; std::getline(cpu, l);)
    if (l.rfind("model name", 0) == 0) {
      model = l.substr(l.find(':') + 2);
      break;
    }
  utsname u{};
  uname(&u);
  return model + ", " + u.sysname + " " + u.release + " " + u.machine;
}

// The page's text below this line is written by hand and kept when the table is regenerated.
const char* const kHandWritten = "<!-- heptaplan_compare: generated above, hand-written below -->";

std::string hand_written(const std::string& file) {
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = text.find(kHandWritten);
  if (at == std::string::npos) return "";
  std::size_t after = at + std::string(kHandWritten).size();
  if (after < text.size() && text[after] == '\n') ++after;
  return text.substr(after);
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 100;
  std::string markdown, only;
  std::string command = "build/bench/heptaplan_compare";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    command += " " + a;
    if (a == "--seeds" && i + 1 < argc)
      seeds = std::stoi(argv[++i]), command += std::string(" ") + argv[i];
    else if (a == "--markdown" && i + 1 < argc)
      markdown = argv[++i], command += std::string(" ") + argv[i];
    else if (a == "--scenes" && i + 1 < argc)
      only = argv[++i], command += std::string(" ") + argv[i];
    else {
      std::fprintf(stderr, "usage: heptaplan_compare [--seeds N] [--scenes a,b] [--markdown FILE]\n");
      return 2;
    }
  }
  const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  std::vector<Run> runs;
  for (const char* scene : kScenes) {
    if (!only.empty() && only.find(scene) == std::string::npos) continue;
    const Scene base = load_scene(std::string(HEPTAPLAN_SOURCE_DIR) + "/examples/" + scene + ".yaml");
    for (const Mode& mode : modes()) {
      for (int seed = 1; seed <= seeds; ++seed)
        runs.push_back(run_once(base, scene, mode, static_cast<std::uint64_t>(seed)));
      std::fprintf(stderr, "%s / %s done\n", scene, mode.name.c_str());
    }
  }
  const std::string t = table(runs);
  std::printf("%s", t.c_str());
  if (!markdown.empty()) {
    const std::time_t now = std::time(nullptr);
    char date[64];
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    std::ostringstream page;
    page << "# Benchmarks: the paper's mode and the optimizers, side by side\n\n"
         << "Every bundled scene (`examples/*.yaml`, with its own planner settings), seeds 1-" << seeds
         << ", one thread, in one run:\n\n```\n"
         << command << "\n```\n\n"
         << "Machine: " << machine() << "; " << date << ".\n\n"
         << "Time is the wall time of the whole plan (path search, duration, both certificates) over\n"
         << "all runs, CPU its processor time (a fairer figure on a busy machine); fitness (Eq. 8, higher is "
            "shorter) and T over the successes. Modes other than\n"
         << "\"paper\" use the exact duration solver (the default). The default path search is `structured`\n"
         << "(gradient-based local solves from a few starts); `objective: time` reshapes its path for the least T,\n"
         << "so its fitness (path length) is lower by design. \"evaluations\" are path evaluations (objective calls\n"
         << "of the path search; those of the time objective's reshaping are not counted).\n"
         << "On a shared machine wall times are inflated by other processes; quote timings from a quiet one.\n\n"
         << t << "\n"
         << kHandWritten << "\n";
    std::ofstream out(markdown + ".tmp");
    out << page.str() << hand_written(markdown);
    out.close();
    std::rename((markdown + ".tmp").c_str(), markdown.c_str());
  }
  return 0;
}
