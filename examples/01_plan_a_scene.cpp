// Example 1: load a scene file, plan, and print the motion's duration and peaks.
//   build/examples/01_plan_a_scene examples/paper_case_1.yaml
#include <heptaplan/planner.hpp>
#include <heptaplan/io/scene.hpp>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s SCENE.yaml\n", argv[0]);
    return 2;
  }
  try {
    const heptaplan::Scene scene = heptaplan::load_scene(argv[1]);
    const heptaplan::Result result = heptaplan::plan(scene);
    std::printf("%s: %s\n", scene.name.c_str(), heptaplan::to_string(result.status));
    if (!result.success()) return 1;
    std::printf("T = %.4f s, path fitness %.5f, clearance %.4f m\n", *result.duration, result.path_fitness,
                result.clearance.value_or(0.0));
    for (int k = 0; k < scene.robot.dof(); ++k)
      std::printf("joint %d: peak velocity %.3f rad/s, jerk %.3f rad/s^3, torque %.3f N m\n", k + 1,
                  result.peak->velocity[k], result.peak->jerk[k], result.peak->torque[k]);
    return 0;
  } catch (const heptaplan::SceneError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
