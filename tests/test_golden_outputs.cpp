// Every bundled scene, seeds 1-20, both duration searches and every optimizer: result.json
// (timings aside) and trajectory.csv must stay byte-identical to the recorded outputs, so a
// change of the code's shape cannot change what users get. Each output is pinned by a 64-bit
// FNV-1a hash of its bytes. Regenerate (only on purpose, and say why in the commit) with
// HEPTAPLAN_WRITE_GOLDEN=1 build/tests/test_golden_outputs.
#include "heptaplan/io/result.hpp"
#include "heptaplan/io/scene.hpp"
#include "heptaplan/plan.hpp"
#include "heptaplan/report/report.hpp"
#include "report/figures.hpp"

#include <gtest/gtest.h>
#include <tbb/parallel_for.h>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "sweep.hpp"

using namespace heptaplan;

namespace {

const std::string kGolden = std::string(HEPTAPLAN_SOURCE_DIR) + "/tests/golden/outputs.tsv";
const char* const kScenes[] = {"paper_case_1", "paper_case_2",   "paper_case_3",
                               "free_space",   "vertical_plane", "five_links"};
const Optimizer kOptimizers[] = {Optimizer::paper_ga, Optimizer::cmaes, Optimizer::sade,
                                 Optimizer::de,       Optimizer::pso,   Optimizer::structured};
const DurationSearch kDurations[] = {DurationSearch::ga, DurationSearch::exact};
constexpr int kSeeds = 20;

std::string hex(std::uint64_t h) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(h));
  return buffer;
}

std::string fnv1a(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ull;
  return hex(h);
}

struct Case {
  std::string scene;
  Optimizer optimizer;
  DurationSearch duration;
  std::uint64_t seed;
  Objective objective = Objective::length;
  std::string key() const {  // objective: time is marked on the optimizer's column
    return scene + "\t" + to_string(optimizer) + (objective == Objective::time ? "+time" : "") + "\t" +
           (duration == DurationSearch::ga ? "ga" : "exact") + "\t" + std::to_string(seed);
  }
};

std::vector<Case> cases() {
  std::vector<Case> out;
  // Under the sanitizers one seed per mode reaches every code path at a twentieth of the cost; the
  // normal build pins the bits of all twenty.
  const int seeds = kSanitized ? 1 : kSeeds;
  for (const char* scene : kScenes)
    for (Optimizer optimizer : kOptimizers)
      for (DurationSearch duration : kDurations)
        for (int seed = 1; seed <= seeds; ++seed) out.push_back({scene, optimizer, duration, std::uint64_t(seed)});
  for (const char* scene : kScenes)  // objective: time, on the default searches
    for (int seed = 1; seed <= seeds; ++seed)
      out.push_back({scene, Optimizer::structured, DurationSearch::exact, std::uint64_t(seed), Objective::time});
  return out;
}

// "RESULT_HASH\tCSV_HASH" of one plan; the CSV hash is "-" without a trajectory.
std::string outputs(const Case& c) {
  Scene scene = load_scene(std::string(HEPTAPLAN_SOURCE_DIR) + "/examples/" + c.scene + ".yaml");
  scene.options.seed = c.seed;
  scene.options.path.optimizer = c.optimizer;
  scene.options.duration.search = c.duration;
  scene.options.objective = c.objective;
  scene.options.path.family = PathFamily::single;  // what was recorded: one polynomial per joint
  const Result result = plan(scene.problem, scene.options);
  nlohmann::json j = nlohmann::json::parse(to_json(result));
  j.erase("timing");
  j["settings"].erase("path");  // a key newer than the recording
  j.erase("obstruction");       // failures only, added after these were recorded: test_obstruction.cpp checks it
  const std::string csv = result.trajectory ? fnv1a(trajectory_csv(*result.trajectory)) : std::string("-");
  return fnv1a(j.dump(2)) + "\t" + csv;
}

std::map<std::string, std::string> read_golden() {
  std::map<std::string, std::string> golden;
  std::ifstream in(kGolden);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    // scene, optimizer, duration, seed, then the two hashes
    std::size_t tab = 0;
    for (int i = 0; i < 4 && tab != std::string::npos; ++i) tab = line.find('\t', tab + 1);
    if (tab == std::string::npos) continue;
    golden[line.substr(0, tab)] = line.substr(tab + 1);
  }
  return golden;
}

// What is drawn of a plan: the figures and report.html, in report.tsv's column order.
struct Drawn {
  std::string motion, search, report, joints;  // joints: "" without a trajectory
};

Drawn draw(const Problem& problem, const Result& result) {
  return {to_svg(motion_figure(problem, result)), to_svg(search_figure(result)), report_html(problem, result),
          result.trajectory ? to_svg(joints_figure(problem, result)) : std::string()};
}

// Each bundled scene with its own settings, and a scene where no path exists.
std::vector<std::string> report_scenes() {
  std::vector<std::string> files;
  for (const char* name : kScenes) files.push_back(std::string(HEPTAPLAN_SOURCE_DIR) + "/examples/" + name + ".yaml");
  files.push_back(std::string(HEPTAPLAN_SOURCE_DIR) + "/tests/scenes/blocked.yaml");
  return files;
}

// The plan of a scene file with its timings zeroed, so that its figures do not depend on the clock.
Result planned(const Scene& scene) {
  Result r = plan(scene.problem, scene.options);
  r.timing = {};
  // Drawn after these were recorded (failures only): test_obstruction.cpp checks the drawing.
  r.path.obstruction.reset();
  return r;
}

}  // namespace

TEST(GoldenOutputs, ByteIdenticalToTheRecordedOutputs) {
  const std::vector<Case> all = cases();
  std::vector<std::string> got(all.size());
  tbb::parallel_for(std::size_t(0), all.size(), [&](std::size_t i) { got[i] = outputs(all[i]); });

  if (std::getenv("HEPTAPLAN_WRITE_GOLDEN")) {
    std::ofstream out(kGolden);
    out << "# scene\toptimizer\tduration_search\tseed\tresult.json (timing removed)\ttrajectory.csv\n";
    for (std::size_t i = 0; i < all.size(); ++i) out << all[i].key() << "\t" << got[i] << "\n";
    GTEST_SKIP() << "wrote " << kGolden;
  }
  const auto golden = read_golden();
  ASSERT_EQ(golden.size(),
            std::size_t(std::size(kScenes) * (std::size(kOptimizers) * std::size(kDurations) + 1) * kSeeds))
      << kGolden;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const auto it = golden.find(all[i].key());
    ASSERT_NE(it, golden.end()) << all[i].key();
    EXPECT_EQ(got[i], it->second) << all[i].key();
  }
}

// The figures and report.html of each of report_scenes(), drawn from the Result itself
// (timings zeroed): pinned the same way in tests/golden/report.tsv.
TEST(GoldenOutputs, FiguresAndReportByteIdentical) {
  const std::string golden_file = std::string(HEPTAPLAN_SOURCE_DIR) + "/tests/golden/report.tsv";
  const std::vector<std::string> files = report_scenes();
  std::vector<std::string> lines(files.size());
  tbb::parallel_for(std::size_t(0), files.size(), [&](std::size_t i) {
    const Scene scene = load_scene(files[i]);
    const Drawn d = draw(scene.problem, planned(scene));
    lines[i] = scene.problem.name + "\t" + fnv1a(d.motion) + "\t" + fnv1a(d.search) + "\t" + fnv1a(d.report) + "\t" +
               (d.joints.empty() ? std::string("-") : fnv1a(d.joints));
  });
  if (std::getenv("HEPTAPLAN_WRITE_GOLDEN")) {
    std::ofstream out(golden_file);
    out << "# scene\tmotion.svg\tsearch.svg\treport.html\tjoints.svg\n";
    for (const std::string& line : lines) out << line << "\n";
    GTEST_SKIP() << "wrote " << golden_file;
  }
  std::ifstream in(golden_file);
  ASSERT_TRUE(in) << golden_file;
  std::vector<std::string> golden;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') golden.push_back(line);
  ASSERT_EQ(golden.size(), lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    // Under the sanitizers (~15x slower, beside other tests) the blocked scene's failing first
    // try can reach its half of the time limit (path.single_cut_short), which depends on the
    // machine by design; the normal build pins it.
    if (kSanitized && files[i].ends_with("/blocked.yaml")) continue;
    EXPECT_EQ(lines[i], golden[i]) << files[i];
  }
}

// What `heptaplan report` relies on: a Result read back from its result.json draws exactly what
// the Result itself drew, for every scene of the figure golden test.
TEST(GoldenOutputs, AResultReadBackDrawsByteIdenticalFiguresAndReport) {
  const std::vector<std::string> files = report_scenes();
  std::vector<std::pair<Drawn, Drawn>> drawn(files.size());  // from the Result, from its result.json
  tbb::parallel_for(std::size_t(0), files.size(), [&](std::size_t i) {
    const Scene scene = load_scene(files[i]);
    const Result r = planned(scene);
    drawn[i] = {draw(scene.problem, r), draw(scene.problem, from_json(to_json(r), scene.problem))};
  });
  for (std::size_t i = 0; i < files.size(); ++i) {
    const auto& [original, again] = drawn[i];
    EXPECT_EQ(again.motion, original.motion) << files[i] << ": motion.svg differs";
    EXPECT_EQ(again.search, original.search) << files[i] << ": search.svg differs";
    EXPECT_EQ(again.report, original.report) << files[i] << ": report.html differs";
    EXPECT_EQ(again.joints, original.joints) << files[i] << ": joints.svg differs";
  }
}
