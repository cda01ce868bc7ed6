#include "heptaplan/planner.hpp"

#include "core/deadline.hpp"
#include "core/certify/torque_certificate.hpp"

#include <chrono>
#include <cmath>

namespace heptaplan {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

const char* to_string(Status status) {
  switch (status) {
    case Status::success: return "success";
    case Status::no_collision_free_path: return "no_collision_free_path";
    case Status::no_feasible_duration: return "no_feasible_duration";
  }
  return "unknown";
}

Peaks motion_peaks(const Robot& robot, const DurationProfile& p, double t) {
  Peaks peaks;
  for (int k = 0; k < p.dof; ++k) {
    const auto i = static_cast<std::size_t>(k);
    peaks.velocity.push_back(p.peak_velocity[i] / t);
    peaks.acceleration.push_back(p.peak_acceleration[i] / (t * t));
    peaks.jerk.push_back(p.peak_jerk[i] / (t * t * t));
  }
  const auto dof = static_cast<std::size_t>(p.dof);
  const double u = 1.0 / (t * t), spacing = 1.0 / (kTorqueGrid - 1);
  for (std::size_t k = 0; k < dof; ++k) {
    std::size_t best = 0;
    for (std::size_t j = 0; j < p.check_r.size(); ++j)
      if (std::abs(p.check_inertial[j * dof + k] * u + p.check_gravity[j * dof + k]) >
          std::abs(p.check_inertial[best * dof + k] * u + p.check_gravity[best * dof + k]))
        best = j;
    peaks.torque.push_back(local_torque_peak(robot, p.path, t, static_cast<int>(k), p.check_r[best], spacing));
  }
  return peaks;
}

Result plan(const Scene& scene) {
  const auto start = std::chrono::steady_clock::now();
  const Deadline deadline(scene.planner.time_limit);
  Result result;
  result.scene = scene.name;
  result.seed = scene.planner.seed;
  result.settings = scene.planner;

  const PathSearchResult step1 = search_path(scene, deadline);
  result.path_seconds = seconds_since(start);
  result.path_history = step1.ga.history;
  result.path_escape = step1.ga.escape;
  if (step1.found) result.path_evolved = step1.ga.best;
  result.path_evaluations = step1.ga.evaluations;
  result.path_rejected = step1.ga.rejected;
  result.path_restarts = step1.restarts;
  result.path_samples_added = step1.samples_added;
  if (step1.optimizer != Optimizer::paper_ga) result.path_violation = step1.violation;
  if (!step1.found) {
    result.status = Status::no_collision_free_path;
    result.time_limit_reached = deadline.reached();
    result.total_seconds = seconds_since(start);
    return result;
  }
  result.path = step1.path;
  result.path_fitness = step1.fitness;
  result.joint_distance = step1.joint_distance;
  // Certified with the links grown by min_clearance, so the arm's own clearance is that much more.
  if (!scene.world.empty()) result.clearance = step1.certificate.clearance_lower + scene.planner.min_clearance;
  result.certificate_intervals = step1.certificate.intervals;

  const auto step2_start = std::chrono::steady_clock::now();
  const DurationProfile profile = duration_profile(scene.robot, step1.path, scene.planner.samples);
  const DurationResult step2 = scene.planner.duration_search == DurationSearch::exact
                                   ? exact_duration(scene.robot, profile, scene.planner, deadline)
                                   : ga_duration(scene.robot, profile, scene.planner, deadline);
  result.duration_seconds = seconds_since(step2_start);
  if (step2.ga) {
    result.duration_history = step2.ga->history;
    result.duration_escape = step2.ga->escape;
    if (step2.found) result.duration_evolved = step2.ga->best;
  }
  result.feasible_min = step2.feasible_min;
  result.feasible_max = step2.feasible_max;
  result.binding = step2.binding;
  result.torque_certified = step2.torque_certified;
  result.torque_points_added = step2.torque_points_added;
  result.time_limit_reached = deadline.reached();
  if (!step2.found) {
    result.status = Status::no_feasible_duration;
    result.total_seconds = seconds_since(start);
    return result;
  }
  result.status = Status::success;
  result.duration = step2.duration;
  result.trajectory_fitness = step2.fitness;
  result.peak = motion_peaks(scene.robot, profile, step2.duration);
  result.total_seconds = seconds_since(start);
  return result;
}

}  // namespace heptaplan
