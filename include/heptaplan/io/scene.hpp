// The scene file: robot, obstacles, start, goal and planner settings. Loading validates
// everything and names the file, line and key of the first problem.
#pragma once

#include "heptaplan/robot.hpp"
#include "heptaplan/world.hpp"

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace heptaplan {

enum class DurationSearch { ga, exact };
// The path search: the paper's death-penalty GA, or a pagmo2 optimizer ranking by feasibility
// rules (path_search.hpp).
enum class Optimizer { paper_ga, cmaes, sade, de, pso };
const char* to_string(Optimizer optimizer);

// Every default of the paper's keys is the paper's value; the last block is heptaplan's own.
struct PlannerOptions {
  std::uint64_t seed = 1;
  int population = 20;
  int path_generations = 100;
  int trajectory_generations = 1000;
  double mutation_rate = 0.3;
  double selection_rate = 0.5;
  double coefficient_min = -100.0;  // range of a6 and a7 of every joint
  double coefficient_max = 100.0;
  double duration_min = 0.0;        // range searched for T (s); T itself must be > 0
  double duration_max = 100.0;
  double torque_weight = 0.9;       // the weighting factor a of Eq. 11
  int samples = 101;                // points of r checked along the path while searching
  // heptaplan's additions. optimizer: paper_ga with duration_search: ga is the paper's method.
  DurationSearch duration_search = DurationSearch::exact;
  Optimizer optimizer = Optimizer::sade;
  long evaluations = 0;            // path evaluations of a pagmo optimizer; 0 = its measured default
  int optimizer_population = 0;    // individuals of a pagmo optimizer; 0 = its default
  int lanes = 1;                   // independent restart chains sharing the evaluations, run in parallel
  double min_clearance = 0.0;      // m: the certified clearance a success must keep
  double time_limit = 10.0;        // s of wall time per plan (not in the paper; deadline.hpp)
};

struct Scene {
  std::string name;
  Robot robot;
  World world;
  std::vector<double> start;  // relative joint angles, rad
  std::vector<double> goal;
  PlannerOptions planner;
};

// A scene that cannot be used. what() is "FILE:LINE: KEY: problem" (the line where known).
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads and validates a scene (YAML, or JSON). Throws SceneError.
Scene load_scene(const std::filesystem::path& file);
// The same from text; `source` names it in messages and gives the default scene name.
Scene parse_scene(std::string_view text, const std::string& source);

}  // namespace heptaplan
