// What a plan returns: its status, the certified trajectory, and the record of both searches
// and certificates. heptaplan/io/result.hpp reads and writes it as result.json.
#pragma once

#include "heptaplan/joint_path.hpp"
#include "heptaplan/options.hpp"
#include "heptaplan/trajectory.hpp"

#include <optional>
#include <string>
#include <vector>

namespace heptaplan {

enum class Status { success, no_collision_free_path, no_feasible_duration };
const char* to_string(Status status);

// A search's best individual and the step (1-based) in which it first was the best: the
// generation of a GA or pagmo optimizer, the start of a multi-start search (PathReport::history_unit).
struct Individual {
  std::vector<double> genes;
  double fitness = 0.0;
  int generation = 0;
};

// The largest |value| of each quantity over the whole motion, per joint.
struct Peaks {
  std::vector<double> velocity, acceleration, jerk, torque;
};

// What stood in the way of the closest candidate path a failed search saw (core/certify/obstruction.hpp).
// A link's deepest point inside, or within planner.min_clearance of, one obstacle.
struct Contact {
  int link = 0;         // 1-based
  int obstacle = 0;     // 0-based, in the order of the scene's `obstacles:` list
  bool circle = false;  // the obstacle is a circle (else a polygon)
  // m: how deep the link itself (its capsule, not grown by min_clearance) enters the obstacle;
  // <= 0 when it only comes within min_clearance (-depth is the clearance left).
  double depth = 0.0;
  double r = 0.0;  // where it is deepest, in [0, 1]
};

// A joint's worst point outside its range.
struct JointExcursion {
  int joint = 0;        // 1-based
  double excess = 0.0;  // rad beyond the limit, > 0
  bool above = true;    // beyond joint_max (else below joint_min)
  double r = 0.0;
};

struct Obstruction {
  std::optional<JointPath> closest;        // the candidate analysed; none when the search kept none
  std::vector<Contact> contacts;           // the deepest few, deepest first
  std::vector<JointExcursion> excursions;  // the worst few, worst first
  std::vector<std::string> advice;         // what to try next, most promising first
};

// "link 3 enters obstacles[2] (circle) by 12.0 mm at r = 0.410" (or "comes within 1.0 mm of ..."),
// "joint 2 leaves its range by 0.12 rad above joint_max at r = 0.600": for summaries and reports.
std::string describe(const Contact& contact);
std::string describe(const JointExcursion& excursion);

struct PathReport {                    // step 1
  std::optional<JointPath> path;       // the certified path, when one was found
  double fitness = 0.0;                // Eq. 8: 1 / (f_1 + ... + f_N)
  std::vector<double> joint_distance;  // f_k of Eq. 9
  std::vector<double> history;         // best fitness after each step of the search
  // What one step of `history` (and an Individual's `generation`) is: "generation" for the GA
  // and the pagmo optimizers; a multi-start search says "start". Tables and figures label
  // escapes with it.
  std::string history_unit = "generation";
  std::optional<Individual> escape;   // the first best with non-zero fitness
  std::optional<Individual> evolved;  // the final best
  long evaluations = 0;
  std::optional<long> escape_evaluations;  // evaluations spent up to the first certified path, where recorded
  long rejected = 0;                       // best candidates the continuous certificate refused
  int restarts = 0;                        // pagmo optimizers: fresh populations after a stall
  int samples_added = 0;                   // pagmo optimizers: points of r added where contact was found
  std::optional<double> violation;         // pagmo optimizers: the best's constraint violation
  // The family the result's path is of (planner.path; a path of pieces has a knot at each of
  // its waypoints), and why pieces found no path where they were tried.
  PathFamily family = PathFamily::single;
  std::string waypoint_failure;
  long single_evaluations = 0;             // planner.path auto: what the single polynomial's search spent first
  bool single_cut_short = false;           // ... and whether it stopped at its half of planner.time_limit
  std::optional<Obstruction> obstruction;  // status no_collision_free_path: what stood in the way

  // The first step (generation, start) whose best fitness is non-zero.
  std::optional<int> escape_generation() const {
    return escape ? std::optional<int>(escape->generation) : std::nullopt;
  }
};

struct DurationReport {         // step 2
  double fitness = 0.0;         // F2 of Eq. 11
  std::optional<Peaks> peak;    // of the trajectory, when there is one
  Range feasible;               // every T in it meets every limit (when a path was found)
  std::string binding;          // the limit that sets the shortest feasible T
  int torque_points_added = 0;  // local torque peaks added to the check grid
  std::vector<double> history;  // the paper's GA: best fitness of each generation
  std::optional<Individual> escape, evolved;
};

struct Certificates {
  std::optional<double> clearance;  // m, certified lower bound (within tolerance); none without obstacles
  double tolerance = 1e-6;          // m: the true clearance is at most this above `clearance`
  long intervals = 0;               // sub-intervals of r the collision certificate examined
  bool torque = false;              // torque proven within its limit for all r
};

struct Timings {
  double path_seconds = 0.0, duration_seconds = 0.0, total_seconds = 0.0;
  double waypoint_seconds = 0.0;  // of path_seconds: OMPL's search for a path of pieces' waypoints
};

struct Result {
  std::string problem;  // the problem's name
  Status status = Status::no_collision_free_path;
  Options options;                       // as used
  std::optional<Trajectory> trajectory;  // present exactly on success
  PathReport path;
  DurationReport duration;
  Certificates certificates;
  Timings timing;
  bool time_limit_reached = false;  // options.time_limit cut a search short

  bool success() const { return status == Status::success; }
};

}  // namespace heptaplan
