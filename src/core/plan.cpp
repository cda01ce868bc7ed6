#include "heptaplan/plan.hpp"

#include "core/certify/obstruction.hpp"
#include "core/certify/torque_certificate.hpp"
#include "core/deadline.hpp"
#include "core/path/duration_polish.hpp"
#include "core/path/pagmo_module.hpp"
#include "core/path/path_search.hpp"
#include "core/pieces/piecewise_search.hpp"
#include "core/pieces/waypoint_search.hpp"
#include "core/timing/motion_peaks.hpp"
#include "core/timing/time_scaling.hpp"

#include <tbb/global_control.h>
#include <tbb/task_group.h>

#include <atomic>
#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>

namespace heptaplan {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

void check_input(const Problem& problem, const Options& options) {
  const auto n = static_cast<std::size_t>(problem.robot.dof());
  if (problem.start.size() != n || problem.goal.size() != n)
    throw std::invalid_argument("plan: the start and the goal need one angle per link");
  if (options.objective == Objective::time && options.duration.search != DurationSearch::exact)
    throw std::invalid_argument("plan: objective time needs the exact duration search");
  for (std::size_t i = 0; i < problem.via.size(); ++i) {
    const auto& via = problem.via[i];
    const std::string which = "plan: via point " + std::to_string(i);
    if (via.size() != n) throw std::invalid_argument(which + " needs one angle per link");
    for (std::size_t k = 0; k < n; ++k)
      if (!(via[k] >= problem.robot.links[k].joint_min && via[k] <= problem.robot.links[k].joint_max))
        throw std::invalid_argument(which + ": joint " + std::to_string(k) + " is outside the joint limits");
    if (arm_collides(problem.robot, problem.world, via))
      throw std::invalid_argument(which + ": the arm collides with an obstacle there");
  }
  if (!problem.via.empty() && first_family(problem, options) == PathFamily::single)
    throw std::invalid_argument("plan: via points need a path of pieces (planner.path pieces or auto, not paper-ga)");
}

void record_path_search(const PathSearchResult& step1, const Options& options, PathReport& out) {
  out.history = step1.ga.history;
  out.escape = step1.ga.escape;
  if (step1.found) out.evolved = step1.ga.best;
  out.evaluations = step1.ga.evaluations;
  out.rejected = step1.ga.rejected;
  out.restarts = step1.restarts;
  out.samples_added = step1.samples_added;
  // The structured search's history has one entry per start, not per generation.
  if (options.path.optimizer == Optimizer::structured) out.history_unit = "start";
  out.escape_evaluations = step1.escape_evaluations;
  if (options.path.optimizer != Optimizer::paper_ga) out.violation = step1.violation;
  out.family = step1.family;
  out.single_evaluations = step1.single_evaluations;
  out.single_cut_short = step1.single_cut_short;
  out.waypoint_failure = step1.waypoint_failure;
  if (step1.family == PathFamily::pieces) out.history_unit = "candidate";
  if (!step1.found) return;
  out.path = step1.path;
  out.fitness = step1.fitness;
  out.joint_distance = step1.joint_distance;
}

void record_duration_search(const DurationResult& step2, DurationReport& out) {
  if (step2.ga) {
    out.history = step2.ga->history;
    out.escape = step2.ga->escape;
    if (step2.found) out.evolved = step2.ga->best;
  }
  out.feasible = {step2.feasible_min, step2.feasible_max};
  out.binding = step2.binding;
  out.torque_points_added = step2.torque_points_added;
}

// objective: time takes the least feasible T rather than Eq. 11's optimum (scene.cpp makes
// sure the exact solver computed the feasible set).
DurationResult least_duration(const DurationProfile& profile, const Options& options, DurationResult step2) {
  if (!step2.found) return step2;
  step2.duration = step2.feasible_min;
  step2.fitness = 1.0 / duration_cost(profile, step2.duration, options.duration.torque_weight);
  return step2;
}

// objective: time. The path search's shortest path, reshaped for the least duration; the
// polished path replaces it only when certified and faster (duration_polish.hpp).
PathSearchResult polish_for_time(const Problem& problem, const Options& options, PathSearchResult step1,
                                 const Deadline& deadline) {
  const DurationPolish polish = polish_duration(problem, options, step1.ga.best.genes, deadline);
  if (!polish.improved) return step1;
  PathSearchResult out = step1;
  out.path = JointPath::from_genes(problem.start, problem.goal, polish.genes);
  out.ga.best.genes = polish.genes;
  finish_path(problem, options, out, deadline);
  if (!out.found) return step1;
  double distance = 0.0;
  for (double f : out.joint_distance) distance += f;
  out.fitness = out.ga.best.fitness = 1.0 / distance;  // the final best is the polished path
  return out;
}

// The search for a path of pieces on a second thread, started beside the single polynomial's
// search instead of after it. It is the search it would be after it (the same problem, seed and
// deadline; the single search shares nothing with it), so the result does not depend on the
// threads; the plan takes about the longer of the two searches instead of their sum. It begins
// only once the first try has run kHeadStart, from that search's own deadline checks (an alarm):
// most first tries that succeed end sooner and cost nothing (begun at once, it cost free space
// 0.26 -> 0.38 ms). A begun search is cancelled where it is not needed, and always waited for:
// a plan leaves nothing running when it returns. Taken before it began, it runs on the taker.
// The first search for pieces in a process loads the OMPL module, ~5 ms that cannot be
// interrupted and that a first try which then succeeds waits for: before it is loaded the head
// start is kColdHeadStart (each `heptaplan plan` is such a process: with two threads paper
// case 3 took 12.5 ms against 7.5 with one; 7.8 ms with this; docs/method.md).
class PiecesBeside {
 public:
  static constexpr double kHeadStart = 0.005;      // s, with the module loaded
  static constexpr double kColdHeadStart = 0.015;  // s, before
  static double head_start() { return waypoint_module_loaded() ? kHeadStart : kColdHeadStart; }

  PiecesBeside(const Problem& problem, const Options& options, const Deadline& deadline)
      : problem_(problem), options_(options), deadline_(deadline.remaining()) {}
  ~PiecesBeside() {
    if (!begun_.load()) return;
    deadline_.cancel();  // a running search stops at its next check
    group_.cancel();     // one no worker has picked up yet does not start
    try {
      group_.wait();
    } catch (...) {  // what it threw matters only to a taker
    }
  }
  PiecesBeside(const PiecesBeside&) = delete;
  PiecesBeside& operator=(const PiecesBeside&) = delete;

  // Once, from any thread of the first try.
  void begin() {
    begun_.store(true);
    group_.run([this] { result_ = piecewise_search(problem_, options_, deadline_); });
  }
  // From the thread that made it, once the first try has ended.
  PathSearchResult take() {
    if (!begun_.load()) return piecewise_search(problem_, options_, deadline_);
    group_.wait();
    return std::move(result_);
  }

 private:
  const Problem& problem_;
  const Options& options_;
  Deadline deadline_;
  PathSearchResult result_;
  std::atomic<bool> begun_{false};
  tbb::task_group group_;
};

bool a_second_thread() { return tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism) > 1; }

// Step 1 in the family planner.path asks for: auto tries one polynomial first and turns to
// pieces only where that finds no path, so a scene one polynomial solves plans as with single.
// The first try may spend half of what is left of planner.time_limit: where it is that slow
// (ten links, a constricted scene), pieces still get their turn. With a second thread the
// pieces' search runs beside the first try (PiecesBeside), with the same result.
PathSearchResult search_path_of_family(const Problem& problem, const Options& options, const Deadline& deadline) {
  const PathFamily first = first_family(problem, options);
  if (first == PathFamily::pieces) return piecewise_search(problem, options, deadline);
  const bool pieces_may_follow =
      options.path.family == PathFamily::automatic && options.path.optimizer != Optimizer::paper_ga;
  std::optional<PiecesBeside> beside;
  if (pieces_may_follow && a_second_thread()) beside.emplace(problem, options, deadline);
  Deadline first_try = pieces_may_follow ? Deadline(deadline.remaining() / 2) : Deadline();
  if (beside) first_try.set_alarm(PiecesBeside::head_start(), [&beside] { beside->begin(); });
  PathSearchResult single = search_path(problem, options, pieces_may_follow ? first_try : deadline);
  single.single_cut_short = first_try.reached();  // also when it found a path: one it could not improve
  if (single.found || !pieces_may_follow || deadline.expired()) return single;
  PathSearchResult pieces = beside ? beside->take() : piecewise_search(problem, options, deadline);
  deadline.expired();   // a deadline the search beside ran into is this one's too
  if (!pieces.found) {  // the single search's record, and why pieces did not help
    single.waypoint_failure = "pieces: " + pieces.waypoint_failure;
    single.waypoint_seconds = pieces.waypoint_seconds;
    return single;
  }
  pieces.single_evaluations = single.ga.evaluations;
  pieces.single_cut_short = single.single_cut_short;
  return pieces;
}

}  // namespace

Result plan(const Problem& problem, const Options& options) {
  check_input(problem, options);
  // Loaded (once per process) before the clock starts: neither the plan's time nor its limit.
  if (runs_in_pagmo_module(options.path.optimizer)) pagmo_module(options.path.optimizer);
  const auto start = Clock::now();
  const Deadline deadline(options.time_limit);
  Result result;
  result.problem = problem.name;
  result.options = options;
  auto finish = [&](Status status) {
    result.status = status;
    result.time_limit_reached = deadline.reached();
    result.timing.total_seconds = seconds_since(start);
    return result;
  };

  PathSearchResult step1 = search_path_of_family(problem, options, deadline);
  if (step1.found && step1.family == PathFamily::single && options.objective == Objective::time)
    step1 = polish_for_time(problem, options, step1, deadline);
  result.timing.path_seconds = seconds_since(start);
  result.timing.waypoint_seconds = step1.waypoint_seconds;
  record_path_search(step1, options, result.path);
  if (!step1.found) {
    result.path.obstruction = explain_failure(problem, options, step1.closest, deadline.reached());
    return finish(Status::no_collision_free_path);
  }
  // Certified with the links grown by min_clearance, so the arm's own clearance is that much more.
  if (!problem.world.empty())
    result.certificates.clearance = step1.certificate.clearance_lower + options.path.min_clearance;
  result.certificates.intervals = step1.certificate.intervals;
  result.certificates.tolerance = step1.certificate.tolerance;

  const auto step2_start = Clock::now();
  // The paper's mode checks torque on the dense grid; the exact solver needs none.
  const TorqueChecks checks =
      options.duration.search == DurationSearch::ga ? TorqueChecks::dense_grid : TorqueChecks::samples_only;
  const DurationProfile profile = duration_profile(problem.robot, step1.path, options.samples, checks);
  const DurationResult step2 =
      options.duration.search == DurationSearch::ga ? ga_duration(problem.robot, profile, options, deadline)
      : options.objective == Objective::time
          ? least_duration(profile, options, feasible_durations(problem.robot, profile, options, deadline))
          : exact_duration(problem.robot, profile, options, deadline);
  result.timing.duration_seconds = seconds_since(step2_start);
  record_duration_search(step2, result.duration);
  result.certificates.torque = step2.torque_certified;
  if (!step2.found) return finish(Status::no_feasible_duration);
  result.duration.fitness = step2.fitness;
  result.duration.peak = motion_peaks(problem.robot, profile, step2.duration);
  result.trajectory.emplace(problem.robot, step1.path, step2.duration);
  return finish(Status::success);
}

}  // namespace heptaplan
