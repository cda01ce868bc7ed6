// The whole method: scene -> joint path (step 1) -> duration (step 2) -> a result whose
// every claim has been checked.
#pragma once

#include "heptaplan/joint_path.hpp"
#include "core/path/path_search.hpp"
#include "heptaplan/io/scene.hpp"
#include "core/timing/time_scaling.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace heptaplan {

enum class Status { success, no_collision_free_path, no_feasible_duration };
const char* to_string(Status status);

struct Peaks {  // largest |value| over the whole motion, per joint
  std::vector<double> velocity, acceleration, jerk, torque;
};

struct Result {
  std::string scene;
  Status status = Status::no_collision_free_path;
  std::uint64_t seed = 0;
  PlannerOptions settings;

  // Step 1.
  std::optional<JointPath> path;       // present unless no path was found
  double path_fitness = 0.0;
  std::vector<double> joint_distance;
  std::vector<double> path_history;
  std::optional<GaIndividual> path_escape;   // the first best with non-zero fitness
  std::optional<GaIndividual> path_evolved;  // the final best, and the generation it appeared
  long path_evaluations = 0;
  long path_rejected = 0;
  int path_restarts = 0;         // pagmo optimizers: fresh populations after a stall
  int path_samples_added = 0;    // pagmo optimizers: points of r added where contact was found
  std::optional<double> path_violation;  // pagmo optimizers: feasibility.hpp's violation of the best (0 on success)

  // Step 2.
  std::optional<double> duration;
  double trajectory_fitness = 0.0;
  std::optional<Peaks> peak;
  std::vector<double> duration_history;
  std::optional<GaIndividual> duration_escape;   // the paper's GA only
  std::optional<GaIndividual> duration_evolved;
  double feasible_min = 0.0, feasible_max = 0.0;
  std::string binding;
  bool torque_certified = false;   // torque within its limit for all r, not just on the grid
  int torque_points_added = 0;

  // Certificate.
  std::optional<double> clearance;     // certified lower bound, within 1e-6 m, >= min_clearance; none without obstacles
  long certificate_intervals = 0;

  double path_seconds = 0.0, duration_seconds = 0.0, total_seconds = 0.0;
  bool time_limit_reached = false;  // planner.time_limit cut a search short (a success is still certified)

  bool success() const { return status == Status::success; }
  // The first generation (1-based) whose best fitness is non-zero.
  std::optional<int> escape_generation() const {
    return path_escape ? std::optional<int>(path_escape->generation) : std::nullopt;
  }
};

// Stops within about one GA generation of planner.time_limit (deadline.hpp).
Result plan(const Scene& scene);

// Peaks of a time-scaled path: exact for velocity, acceleration and jerk; torque at the largest
// of the kTorqueGrid points, refined to the local maximum around it.
Peaks motion_peaks(const Robot& robot, const DurationProfile& profile, double duration);

}  // namespace heptaplan
