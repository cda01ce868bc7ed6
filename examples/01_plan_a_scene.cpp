// Example 1: load a scene file, plan, print the motion's duration and peaks, and write
// result.json, trajectory.csv and the report.
//   build/examples/01_plan_a_scene examples/paper_case_1.yaml
#include <heptaplan/heptaplan.hpp>
#include <heptaplan/io/result.hpp>
#include <heptaplan/io/scene.hpp>
#include <heptaplan/report/report.hpp>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s SCENE.yaml\n", argv[0]);
    return 2;
  }
  try {
    const heptaplan::Scene scene = heptaplan::load_scene(argv[1]);
    const heptaplan::Result result = heptaplan::plan(scene.problem, scene.options);
    std::printf("%s: %s\n", scene.problem.name.c_str(), heptaplan::to_string(result.status));
    if (!result.success()) return 1;
    const heptaplan::Peaks& peak = *result.duration.peak;
    std::printf("T = %.4f s, path fitness %.5f, clearance %.4f m\n", result.trajectory->duration(), result.path.fitness,
                result.certificates.clearance.value_or(0.0));
    for (std::size_t k = 0; k < peak.velocity.size(); ++k)
      std::printf("joint %zu: peak velocity %.3f rad/s, jerk %.3f rad/s^3, torque %.3f N m\n", k + 1, peak.velocity[k],
                  peak.jerk[k], peak.torque[k]);
    heptaplan::write_outputs("out/example_01", result);
    heptaplan::write_report("out/example_01", scene.problem, result);
    std::printf("wrote out/example_01/{result.json,trajectory.csv,report.html}\n");
    return 0;
  } catch (const heptaplan::SceneError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
