// Timings of a whole plan of paper case 1 (the paper's mode and the default) and of its parts.
// Run: make bench  (or build/bench/heptaplan_bench --benchmark_repetitions=10)
#include "core/certify/certificate.hpp"
#include "core/certify/torque_certificate.hpp"
#include "core/path/feasibility.hpp"
#include "core/path/path_search.hpp"
#include "core/path/travel_gradient.hpp"
#include "core/timing/motion_peaks.hpp"
#include "core/timing/time_scaling.hpp"
#include "heptaplan/io/scene.hpp"
#include "heptaplan/plan.hpp"
#include "heptaplan/verify.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

using namespace heptaplan;

namespace {

Scene paper_case(DurationSearch search = DurationSearch::ga, Optimizer optimizer = Optimizer::paper_ga) {
  Scene s = load_scene(HEPTAPLAN_SOURCE_DIR "/examples/paper_case_1.yaml");
  s.options.duration.search = search;
  s.options.path.optimizer = optimizer;
  return s;  // seed 7, as bundled: the path search escapes
}

const Result& solved() {
  static const Scene s = paper_case(DurationSearch::exact);
  static const Result r = plan(s.problem, s.options);
  return r;
}

// Paper case 1 with `count` small circles 5 m from the base, all out of reach: a broad phase
// must make them cost what they cost to skip.
Scene with_far_circles(int count) {
  Scene s = paper_case(DurationSearch::exact, Options{}.path.optimizer);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> angle(0.0, 2 * std::numbers::pi), spread(-0.5, 0.5);
  for (int i = 0; i < count; ++i) {
    const double a = angle(rng), d = 5.0 + spread(rng);
    s.problem.world.circles.push_back({Vec2(d * std::cos(a), d * std::sin(a)), 0.01});
  }
  return s;
}

// Paper case 1 with `count` tiny circles in reach, below the base where the motion (over the top)
// does not go: every query has near obstacles to look at.
Scene with_near_circles(int count) {
  Scene s = paper_case(DurationSearch::exact, Options{}.path.optimizer);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> angle(std::numbers::pi + 0.3, 2 * std::numbers::pi - 0.3), reach(0.1, 0.8);
  for (int i = 0; i < count; ++i) {
    const double a = angle(rng), d = reach(rng);
    s.problem.world.circles.push_back({Vec2(d * std::cos(a), d * std::sin(a)), 0.002});
  }
  return s;
}

void WholePlanFarCircles(benchmark::State& state) {  // the default plan, with state.range(0) far circles
  const Scene s = with_far_circles(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(plan(s.problem, s.options));
}
BENCHMARK(WholePlanFarCircles)->Arg(0)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

void WholePlanNearCircles(benchmark::State& state) {
  const Scene s = with_near_circles(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(plan(s.problem, s.options));
}
BENCHMARK(WholePlanNearCircles)->Arg(1000)->Unit(benchmark::kMillisecond);

void WholePlanPaperMode(benchmark::State& state) {
  const Scene s = paper_case();
  for (auto _ : state) benchmark::DoNotOptimize(plan(s.problem, s.options));
}
BENCHMARK(WholePlanPaperMode)->Unit(benchmark::kMillisecond);

void WholePlanExactDuration(benchmark::State& state) {
  const Scene s = paper_case(DurationSearch::exact);
  for (auto _ : state) benchmark::DoNotOptimize(plan(s.problem, s.options));
}
BENCHMARK(WholePlanExactDuration)->Unit(benchmark::kMillisecond);

void PathSearch(benchmark::State& state) {
  const Scene s = paper_case();
  for (auto _ : state) benchmark::DoNotOptimize(search_path(s.problem, s.options));
}
BENCHMARK(PathSearch)->Unit(benchmark::kMillisecond);

void WholePlanDefault(benchmark::State& state) {  // the default: structured + exact duration, one lane
  const Scene s = paper_case(DurationSearch::exact, Options{}.path.optimizer);
  for (auto _ : state) benchmark::DoNotOptimize(plan(s.problem, s.options));
}
BENCHMARK(WholePlanDefault)->Unit(benchmark::kMillisecond);

void WholePlanObjectiveTime(benchmark::State& state) {  // the default with objective: time (the path reshaped)
  Scene s = paper_case(DurationSearch::exact, Options{}.path.optimizer);
  s.options.objective = Objective::time;
  for (auto _ : state) benchmark::DoNotOptimize(plan(s.problem, s.options));
}
BENCHMARK(WholePlanObjectiveTime)->Unit(benchmark::kMillisecond);

void PathSearchOptimizer(benchmark::State& state) {  // the structured search and the pagmo ones
  const auto optimizer = static_cast<Optimizer>(state.range(0));
  state.SetLabel(to_string(optimizer));
  const Scene s = paper_case(DurationSearch::exact, optimizer);
  for (auto _ : state) benchmark::DoNotOptimize(search_path(s.problem, s.options));
}
BENCHMARK(PathSearchOptimizer)
    ->Arg(static_cast<int>(Optimizer::structured))
    ->Arg(static_cast<int>(Optimizer::sade))
    ->Arg(static_cast<int>(Optimizer::de))
    ->Arg(static_cast<int>(Optimizer::cmaes))
    ->Arg(static_cast<int>(Optimizer::pso))
    ->Unit(benchmark::kMillisecond);

void PathEvaluationOneChromosome(benchmark::State& state) {  // violation and fitness of a feasible one
  const Scene s = paper_case();
  const PathEvaluator evaluate(s.problem, s.options);
  std::vector<double> genes;
  for (const Coefficients& c : solved().path.path->joints()) genes.insert(genes.end(), {c[6], c[7]});
  for (auto _ : state) benchmark::DoNotOptimize(evaluate(genes));
}
BENCHMARK(PathEvaluationOneChromosome)->Unit(benchmark::kMicrosecond);

void PathFitnessOneChromosome(benchmark::State& state) {
  const Scene s = paper_case();
  const PathFitness fitness(s.problem, s.options);
  std::vector<double> genes;
  for (const Coefficients& c : solved().path.path->joints()) genes.insert(genes.end(), {c[6], c[7]});
  for (auto _ : state) benchmark::DoNotOptimize(fitness(genes));  // a feasible one: all samples checked
}
BENCHMARK(PathFitnessOneChromosome)->Unit(benchmark::kMicrosecond);

// Eq. 9 of one joint with its gradient, as the structured search takes it at every evaluation.
void TravelDistanceGradientOneJoint(benchmark::State& state) {
  const Coefficients c = solved().path.path->joints().front();
  const int intervals = simpson_intervals(paper_case().options.samples);
  for (auto _ : state) benchmark::DoNotOptimize(travel_distance_gradient(c, intervals));
}
BENCHMARK(TravelDistanceGradientOneJoint)->Unit(benchmark::kNanosecond);

void ContinuousCertificate(benchmark::State& state) {
  const Scene s = paper_case();
  for (auto _ : state) benchmark::DoNotOptimize(certify_path(s.problem.robot, s.problem.world, *solved().path.path));
}
BENCHMARK(ContinuousCertificate)->Unit(benchmark::kMicrosecond);

void DurationProfileOfPath(benchmark::State& state) {
  const Scene s = paper_case();
  for (auto _ : state)
    benchmark::DoNotOptimize(duration_profile(s.problem.robot, *solved().path.path, s.options.samples));
}
BENCHMARK(DurationProfileOfPath)->Unit(benchmark::kMicrosecond);

void DurationGa(benchmark::State& state) {
  const Scene s = paper_case();
  const DurationProfile p = duration_profile(s.problem.robot, *solved().path.path, s.options.samples);
  for (auto _ : state) benchmark::DoNotOptimize(ga_duration(s.problem.robot, p, s.options));
}
BENCHMARK(DurationGa)->Unit(benchmark::kMillisecond);

void DurationExact(benchmark::State& state) {
  const Scene s = paper_case();
  const DurationProfile p = duration_profile(s.problem.robot, *solved().path.path, s.options.samples);
  for (auto _ : state) benchmark::DoNotOptimize(exact_duration(s.problem.robot, p, s.options));
}
BENCHMARK(DurationExact)->Unit(benchmark::kMicrosecond);

// Step 2 as plan() runs it in the default mode (duration_search: exact): the profile of the
// path, the solver and the claimed peaks, on the path the scene's own default plan finds.
constexpr TorqueChecks kChecks = TorqueChecks::samples_only;  // as plan() profiles for the exact solver

void DurationStep(benchmark::State& state, const char* scene) {
  Scene s = load_scene(std::string(HEPTAPLAN_SOURCE_DIR "/examples/") + scene + ".yaml");
  s.options.duration.search = DurationSearch::exact;
  const Result r = plan(s.problem, s.options);
  if (!r.path.path) return state.SkipWithError("the scene's default plan found no path");
  const Robot& robot = s.problem.robot;
  for (auto _ : state) {
    const DurationProfile p = duration_profile(robot, *r.path.path, s.options.samples, kChecks);
    const DurationResult d = exact_duration(robot, p, s.options);
    benchmark::DoNotOptimize(motion_peaks(robot, p, d.duration));
  }
}
BENCHMARK_CAPTURE(DurationStep, paper_case_1, "paper_case_1")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(DurationStep, paper_case_2, "paper_case_2")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(DurationStep, paper_case_3, "paper_case_3")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(DurationStep, free_space, "free_space")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(DurationStep, vertical_plane, "vertical_plane")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(DurationStep, five_links, "five_links")->Unit(benchmark::kMicrosecond);

void TorqueCertificateAtSolvedDuration(benchmark::State& state) {
  const Scene s = paper_case();
  for (auto _ : state)
    benchmark::DoNotOptimize(
        certify_torque(s.problem.robot, *solved().path.path, solved().trajectory->duration(), 0.0));
}
BENCHMARK(TorqueCertificateAtSolvedDuration)->Unit(benchmark::kMicrosecond);

void Verify(benchmark::State& state) {
  const Scene s = paper_case();
  for (auto _ : state) benchmark::DoNotOptimize(verify(s.problem, solved()));
}
BENCHMARK(Verify)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
