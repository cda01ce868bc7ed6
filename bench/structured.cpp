// The structured path search against today's default (sade), on one thread: every bundled scene
// (examples/*.yaml, tests/scenes/*.yaml) over seeds 1..S, free space with N links (every joint
// 0.5 -> 1.0 rad), and random scenes made up here (random arms, discs and triangles; only start
// and goal poses that touch nothing are kept, no solvability filter). Success rate, median path
// evaluations, median path-search, duration-step and whole-plan time, median path fitness, the
// worst joint's distance f_k (median over runs, and the largest of any run) and the median T.
// `--scenes DIR` (repeatable) runs every *.yaml of DIR in name order with its own planner settings,
// e.g. the scaling scenes of build/bench/heptaplan_scenes (docs/scaling.md).
//
//   build/bench/heptaplan_structured [--seeds 20] [--random 10] [--links 3,10,20,50,100] [--only structured]
//                                    [--evaluations N] [--bundled 0] [--scenes DIR]...
#include "core/math/statistics.hpp"
#include "heptaplan/io/scene.hpp"
#include "heptaplan/plan.hpp"
#include "heptaplan/world.hpp"

#include <tbb/global_control.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace heptaplan;

namespace {

struct Row {
  std::vector<double> evaluations, path_ms, duration_ms, plan_ms, fitness, per_joint, duration;
  int success = 0, runs = 0;
};

long g_evaluations = 0;  // --evaluations: the structured search's budget (0 = its default)

void run(const Scene& scene, Optimizer optimizer, std::uint64_t seed, Row& row) {
  Options o = scene.options;
  if (optimizer == Optimizer::structured) o.path.evaluations = g_evaluations;
  o.seed = seed;
  o.path.optimizer = optimizer;
  const Result r = plan(scene.problem, o);
  ++row.runs;
  row.evaluations.push_back(static_cast<double>(r.path.evaluations));
  row.path_ms.push_back(1e3 * r.timing.path_seconds);
  row.duration_ms.push_back(1e3 * r.timing.duration_seconds);
  row.plan_ms.push_back(1e3 * r.timing.total_seconds);
  if (!r.success()) return;
  ++row.success;
  row.duration.push_back(r.trajectory->duration());
  row.fitness.push_back(r.path.fitness);
  double worst = 0.0;
  for (double d : r.path.joint_distance) worst = std::max(worst, d);
  row.per_joint.push_back(worst);
}

void print(const std::string& name, Optimizer optimizer, const Row& r) {
  auto med = [](const std::vector<double>& x) { return x.empty() ? 0.0 : statistics::median(x); };
  const double worst = r.per_joint.empty() ? 0.0 : *std::max_element(r.per_joint.begin(), r.per_joint.end());
  std::printf("| %-22s | %-10s | %3d/%-3d | %7.0f | %8.2f | %8.3f | %8.2f | %.4f | %.4f | %.4f | %.3f |\n",
              name.c_str(), to_string(optimizer), r.success, r.runs, med(r.evaluations), med(r.path_ms),
              med(r.duration_ms), med(r.plan_ms), med(r.fitness), med(r.per_joint), worst, med(r.duration));
  std::fflush(stdout);
}

Scene free_space(int links) {
  Scene s;
  for (int k = 0; k < links; ++k) {
    Link l;
    l.length = 1.0 / links;
    l.mass = 1.0 / links;
    l.max_velocity = 3.0, l.max_acceleration = 8.0, l.max_jerk = 20.0, l.max_torque = 100.0;
    s.problem.robot.links.push_back(l);
    s.problem.start.push_back(0.5);
    s.problem.goal.push_back(1.0);
  }
  s.problem.name = "free-" + std::to_string(links);
  return s;
}

// A random arm of 3..6 links among random discs and triangles; start and goal poses that touch
// nothing (drawn until they do), whatever lies between them.
Scene random_scene(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Scene s;
  const int links = 3 + static_cast<int>(u(rng) * 4);
  for (int k = 0; k < links; ++k) {
    Link l;
    l.length = (0.2 + 0.2 * u(rng)) * 3.0 / links;
    l.mass = 1.0;
    l.max_velocity = 3.0, l.max_acceleration = 8.0, l.max_jerk = 20.0, l.max_torque = 100.0;
    s.problem.robot.links.push_back(l);
  }
  const int obstacles = 3 + static_cast<int>(u(rng) * 6);
  for (int i = 0; i < obstacles; ++i) {
    const double a = 2 * 3.14159265358979 * u(rng), d = 0.3 + 0.7 * u(rng);
    const Vec2 c(d * std::cos(a), d * std::sin(a));
    if (u(rng) < 0.5) {
      s.problem.world.circles.push_back({c, 0.02 + 0.06 * u(rng)});
    } else {
      Polygon p;
      for (int v = 0; v < 3; ++v) {
        const double b = 2 * 3.14159265358979 * (v + 0.5 * u(rng)) / 3;
        p.vertices.push_back(c + (0.03 + 0.07 * u(rng)) * Vec2(std::cos(b), std::sin(b)));
      }
      s.problem.world.polygons.push_back(p);
    }
  }
  auto pose = [&] {
    for (;;) {
      std::vector<double> q;
      for (int k = 0; k < links; ++k) q.push_back(k == 0 ? 6.283 * u(rng) : 0.3 + 2.0 * u(rng));
      if (!arm_collides(s.problem.robot, s.problem.world, q)) return q;
    }
  };
  s.problem.start = pose();
  s.problem.goal = pose();
  s.problem.name = "random-" + std::to_string(seed);
  return s;
}

std::vector<int> parse_list(const char* text) {
  std::vector<int> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(std::stoi(item));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 20, random_scenes = 10;
  std::vector<int> links = {3, 10, 20, 50, 100};
  std::vector<Optimizer> optimizers = {Optimizer::structured, Optimizer::sade};
  bool bundled = true;
  std::vector<std::filesystem::path> scene_dirs;
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
      std::printf(
          "usage: %s [--seeds 20] [--random 10] [--links 3,10,20,50,100] [--only structured] [--evaluations N]\n"
          "       [--bundled 0] [--scenes DIR]...   (see bench/structured.cpp)\n",
          argv[0]);
      return 0;
    }
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--seeds")) seeds = std::stoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--random")) random_scenes = std::stoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--links")) links = parse_list(argv[i + 1]);
    if (!std::strcmp(argv[i], "--only") && !std::strcmp(argv[i + 1], "structured"))
      optimizers = {Optimizer::structured};
    if (!std::strcmp(argv[i], "--evaluations")) g_evaluations = std::stol(argv[i + 1]);
    if (!std::strcmp(argv[i], "--bundled")) bundled = std::stoi(argv[i + 1]) != 0;
    if (!std::strcmp(argv[i], "--scenes")) scene_dirs.emplace_back(argv[i + 1]);
  }
  const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  std::printf(
      "| scene | optimizer | success | evaluations | path ms | duration ms | plan ms | fitness | max f_k | worst f_k | "
      "T s |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  std::vector<std::filesystem::path> files;
  for (const char* dir : {"/examples", "/tests/scenes"})
    for (const auto& e : std::filesystem::directory_iterator(std::string(HEPTAPLAN_SOURCE_DIR) + dir))
      if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (!bundled) files.clear();
  for (const auto& dir : scene_dirs) {
    std::vector<std::filesystem::path> found;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".yaml") found.push_back(e.path());
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
  }
  for (const auto& f : files) {
    const Scene scene = load_scene(f);
    for (Optimizer opt : optimizers) {
      Row row;
      for (int seed = 1; seed <= seeds; ++seed) run(scene, opt, static_cast<std::uint64_t>(seed), row);
      print(f.stem().string(), opt, row);
    }
  }
  for (int n : links) {
    const Scene scene = free_space(n);
    for (Optimizer opt : optimizers) {
      Row row;
      for (int seed = 1; seed <= std::min(seeds, n >= 50 ? 5 : seeds); ++seed)
        run(scene, opt, static_cast<std::uint64_t>(seed), row);
      print(scene.problem.name, opt, row);
    }
  }
  for (int i = 1; i <= random_scenes; ++i) {
    const Scene scene = random_scene(1000 + static_cast<std::uint64_t>(i));
    for (Optimizer opt : optimizers) {
      Row row;
      for (int seed = 1; seed <= seeds; ++seed) run(scene, opt, static_cast<std::uint64_t>(seed), row);
      print(scene.problem.name, opt, row);
    }
  }
}
