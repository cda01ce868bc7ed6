// Timings of the figures and the report of paper case 1 (what `heptaplan plan` adds to a plan).
#include "heptaplan/io/result.hpp"
#include "heptaplan/io/scene.hpp"
#include "heptaplan/plan.hpp"
#include "heptaplan/report/report.hpp"
#include "report/figures.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>

using namespace heptaplan;

namespace {

struct Saved {
  Scene file = load_scene(HEPTAPLAN_SOURCE_DIR "/examples/paper_case_1.yaml");
  const Problem& scene = file.problem;
  std::string json = to_json(plan(file.problem, file.options));
  Result result = from_json(json, scene);
};
const Saved& saved() {
  static const Saved s;
  return s;
}

void ReadSavedResult(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(from_json(saved().json, saved().scene));
}
BENCHMARK(ReadSavedResult)->Unit(benchmark::kMicrosecond);

void MotionSvg(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(to_svg(motion_figure(saved().scene, saved().result)));
}
BENCHMARK(MotionSvg)->Unit(benchmark::kMicrosecond);

void JointsSvg(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(to_svg(joints_figure(saved().scene, saved().result)));
}
BENCHMARK(JointsSvg)->Unit(benchmark::kMicrosecond);

void ReportHtml(benchmark::State& state) {  // draws all three figures too
  for (auto _ : state) benchmark::DoNotOptimize(report_html(saved().scene, saved().result));
}
BENCHMARK(ReportHtml)->Unit(benchmark::kMicrosecond);

void JointsPng(benchmark::State& state) {
  const Figure f = joints_figure(saved().scene, saved().result);
  for (auto _ : state) benchmark::DoNotOptimize(to_png(f));
}
BENCHMARK(JointsPng)->Unit(benchmark::kMillisecond);

void WriteReport(benchmark::State& state) {  // four files, written atomically (not flushed to disk)
  const auto dir = std::filesystem::temp_directory_path() / "heptaplan_bench_report";
  for (auto _ : state) benchmark::DoNotOptimize(write_report(dir, saved().scene, saved().result));
  std::filesystem::remove_all(dir);
}
BENCHMARK(WriteReport)->Unit(benchmark::kMillisecond);

void TrajectoryCsvText(benchmark::State& state) {  // 1,001 rows, as one string
  for (auto _ : state) benchmark::DoNotOptimize(trajectory_csv(*saved().result.trajectory));
}
BENCHMARK(TrajectoryCsvText)->Unit(benchmark::kMillisecond);

void WriteOutputs(benchmark::State& state) {  // result.json and trajectory.csv, both fsynced
  const auto dir = std::filesystem::temp_directory_path() / "heptaplan_bench_outputs";
  for (auto _ : state) write_outputs(dir, saved().result);
  std::filesystem::remove_all(dir);
}
BENCHMARK(WriteOutputs)->Unit(benchmark::kMillisecond);

}  // namespace
