// Step 2 of the paper: the total time T of the fixed path (Eqs. 1-4, 10, 11). With linear
// time scaling theta(t) = theta(t / T), velocity scales as 1/T, acceleration as 1/T^2, jerk as
// 1/T^3 and torque as A(r)/T^2 + G(r), A the inertial part at T = 1 and G gravity's part.
#pragma once

#include "core/deadline.hpp"
#include "core/path/genetic_algorithm.hpp"
#include "heptaplan/joint_path.hpp"
#include "heptaplan/options.hpp"
#include "heptaplan/robot.hpp"

#include <optional>
#include <string>
#include <vector>

namespace heptaplan {

// Torques are checked on this many evenly spaced points of r (a superset of 11, 101, 1001,
// 2001 and 5001 evenly spaced points) by the paper's mode.
inline constexpr int kTorqueGrid = 10001;

// Where the feasible interval of T starts its torque constraints: the paper's mode on the dense
// grid (as it always has); the exact solver on the `samples` points alone, the certificate's
// cutting planes adding the peaks between them, so that no grid is needed at all.
enum class TorqueChecks { dense_grid, samples_only };
// Limits are met with this relative margin, so a result survives rounding in any checker.
inline constexpr double kLimitMargin = 1e-9;

// What step 2 needs of the path, computed once.
struct DurationProfile {
  int dof = 0;
  JointPath path;
  std::vector<double> peak_velocity;      // exact max |dtheta_k/dr|
  std::vector<double> peak_acceleration;  // exact max |d2theta_k/dr2|
  std::vector<double> peak_jerk;          // exact max |d3theta_k/dr3|
  // Torque parts at points r_j, row-major [j * dof + k].
  std::vector<double> check_r, check_inertial, check_gravity;  // the kTorqueGrid points; empty: samples_only
  std::vector<double> cost_r, cost_inertial, cost_gravity;     // the `samples` points (Eq. 11)
};

DurationProfile duration_profile(const Robot& robot, const JointPath& path, int samples,
                                 TorqueChecks checks = TorqueChecks::dense_grid);

// Eq. 11's denominator a T + (1 - a) S(T), S the mean torque-vector norm over the samples.
double duration_cost(const DurationProfile& profile, double duration, double torque_weight);

// Largest |torque_k| / max_torque_k over the check grid (or the samples, samples_only) at duration T.
double torque_ratio(const Robot& robot, const DurationProfile& profile, double duration);

struct DurationResult {
  bool found = false;
  double duration = 0.0;                          // s
  double fitness = 0.0;                           // F2 = 1 / duration_cost
  double feasible_min = 0.0, feasible_max = 0.0;  // the feasible set of T (exact solver)
  std::string binding;                            // which limit sets feasible_min
  bool torque_certified = false;                  // torque proven within its limit for all r, all T in the interval
  int torque_points_added = 0;                    // local torque peaks added to the check grid
  int torque_certificates = 0;                    // torque certificates run (feasible_durations)
  std::optional<GaResult> ga;                     // the paper's GA, when it was used
};

// The exact feasible interval of T (feasible_min, feasible_max, binding; found false when
// empty): every kinematic limit exactly, duration_range, and torque on the check grid (or the
// samples) plus the local peaks between them that the torque certificate finds, until every T
// in the interval is certified for all r (torque_certified). Every solver here gives up, or keeps
// the best certified answer so far, once `deadline` expires.
DurationResult feasible_durations(const Robot& robot, const DurationProfile& profile, const Options& options,
                                  const Deadline& deadline = {});

// The least T at which `path` meets every limit, certified (feasible_durations' feasible_min from
// the samples alone); infinite when no T in duration_range is feasible.
double least_duration(const Robot& robot, const JointPath& path, const Options& options, const Deadline& deadline = {});

// feasible_durations' least T before the torque certificate's cuts: every kinematic limit
// exactly, torque at the profile's points only. A lower bound on the certified least T, equal to
// it wherever torque does not peak between the points; infinite when no T in duration_range is
// feasible. For estimates (a chain's knot spacing), never for a result.
double least_duration_at_points(const Robot& robot, const DurationProfile& profile, const Options& options);

// Global optimum of Eq. 11 over the exactly computed feasible interval of T: the cost is convex
// in u = 1/T^2, so the optimum is an end of the interval or the root of its slope (bisection).
DurationResult exact_duration(const Robot& robot, const DurationProfile& profile, const Options& options,
                              const Deadline& deadline = {});

// The paper's GA over T in duration_range with Eq. 10's death penalty (kinematic limits
// exact, torque at the samples); the best is re-checked on the full torque grid.
DurationResult ga_duration(const Robot& robot, const DurationProfile& profile, const Options& options,
                           const Deadline& deadline = {});

}  // namespace heptaplan
