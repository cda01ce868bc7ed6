// find_waypoints (waypoint_search.hpp): the core's checks behind the module's C callbacks.
#include "core/pieces/waypoint_search.hpp"

#include "core/certify/certificate.hpp"
#include "core/model/inflated.hpp"
#include "core/model/world_index.hpp"
#include "core/modules/module_loader.hpp"
#include "core/pieces/ompl_boundary.hpp"

#include <atomic>
#include <chrono>

namespace heptaplan {
namespace {

constexpr const char* kFile = HEPTAPLAN_OMPL_FILE;  // heptaplan_ompl.so

std::atomic<bool> module_loaded{false};

// The module's entry, or null with where it was looked for in `why`. A failure is not kept.
const ompl_boundary::Entry* ompl_module(std::string& why) {
  std::string report;
  const auto* entry = module_loader::load_entry<ompl_boundary::Entry>(
      kFile, "HEPTAPLAN_OMPL_MODULE", "heptaplan_ompl_entry", ompl_boundary::kVersion, ompl_boundary::layout(), report);
  if (entry)
    module_loaded.store(true, std::memory_order_relaxed);
  else
    why = std::string("the waypoint search runs in heptaplan's OMPL module, which could not be loaded; looked for:") +
          report + "\nInstall " + kFile + " in one of these places or set HEPTAPLAN_OMPL_MODULE to its path";
  return entry;
}

// What the callbacks see.
struct Checks {
  const Robot& grown;
  const WorldIndex& world;
  const CertificateOptions& certify;
  const Deadline& deadline;
  int dof;
  std::vector<std::vector<double>>& waypoints;

  bool motion(const double* a, const double* b) const {
    const std::span<const double> from(a, static_cast<std::size_t>(dof)), to(b, static_cast<std::size_t>(dof));
    return certify_path(grown, world, segment_path(from, to), certify).verdict == Verdict::proven;
  }
};

int state_valid(const double* q, void* context) {
  const auto& c = *static_cast<const Checks*>(context);
  return !arm_collides(c.grown, c.world, std::span<const double>(q, static_cast<std::size_t>(c.dof)));
}
int motion_valid(const double* a, const double* b, void* context) {
  return static_cast<const Checks*>(context)->motion(a, b);
}
int stop(void* context) { return static_cast<const Checks*>(context)->deadline.expired(); }
void waypoint(const double* q, void* context) {
  const auto& c = *static_cast<const Checks*>(context);
  c.waypoints.emplace_back(q, q + c.dof);
}

std::string status_text(const ompl_boundary::Answer& answer, const Deadline& deadline) {
  switch (answer.status) {
    case ompl_boundary::invalid_start: return "the start is not valid: the grown robot touches an obstacle there";
    case ompl_boundary::invalid_goal: return "the goal is not valid: the grown robot touches an obstacle there";
    case ompl_boundary::timed_out:  // no seconds here: result.json's text must not depend on the machine
      return deadline.reached()
                 ? "the deadline passed before a path was found"
                 : "no path found in the time or motion checks given it (a larger planner.time_limit gives more)";
    default: return answer.message;
  }
}

// Why the waypoints are not a certified path within the bounds from `from` to `to` (empty when they are).
std::string defect(const Checks& checks, const Problem& problem, std::span<const double> from,
                   std::span<const double> to) {
  const auto& w = checks.waypoints;
  if (w.size() < 2 || w.front() != std::vector<double>(from.begin(), from.end()) ||
      w.back() != std::vector<double>(to.begin(), to.end()))
    return "OMPL's path does not run from the start to the goal";
  for (const auto& q : w)
    for (int k = 0; k < checks.dof; ++k) {
      const Link& link = problem.robot.links[static_cast<std::size_t>(k)];
      if (q[k] < link.joint_min || q[k] > link.joint_max) return "a waypoint is outside the joint limits";
    }
  for (std::size_t i = 0; i + 1 < w.size(); ++i)
    if (!checks.motion(w[i].data(), w[i + 1].data())) return "a segment of OMPL's path is not certified";
  return {};
}

}  // namespace

bool waypoint_module_loaded() { return module_loaded.load(std::memory_order_relaxed); }

JointPath segment_path(std::span<const double> a, std::span<const double> b) {
  std::vector<Coefficients> rows;
  for (std::size_t k = 0; k < a.size(); ++k) rows.push_back({a[k], b[k] - a[k], 0, 0, 0, 0, 0, 0});
  return JointPath::single(std::move(rows));
}

WaypointSearch find_waypoints(const Problem& problem, std::span<const double> from, std::span<const double> to,
                              double margin, std::uint64_t seed, double max_seconds, const Deadline& deadline,
                              long max_checks, double range_share) {
  return find_waypoints(problem, WorldIndex(problem.world), from, to, margin, seed, max_seconds, deadline, max_checks,
                        range_share);
}

WaypointSearch find_waypoints(const Problem& problem, const WorldIndex& world, std::span<const double> from,
                              std::span<const double> to, double margin, std::uint64_t seed, double max_seconds,
                              const Deadline& deadline, long max_checks, double range_share) {
  const auto begin = std::chrono::steady_clock::now();
  WaypointSearch out;
  const auto finish = [&] {
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    if (!out.found) out.waypoints.clear();
    return out;
  };
  const int dof = problem.robot.dof();
  if (from.size() != static_cast<std::size_t>(dof) || to.size() != static_cast<std::size_t>(dof)) {
    out.why = "the start and goal must have one angle per link";
    return finish();
  }
  const ompl_boundary::Entry* module = ompl_module(out.why);
  if (!module) return finish();

  const Robot grown = inflated(problem.robot, margin);
  const CertificateOptions certify = verdict_check(deadline);  // the grown robot's, so any positive clearance
  Checks checks{grown, world, certify, deadline, dof, out.waypoints};
  std::vector<double> low, high;
  for (const Link& link : problem.robot.links) {
    low.push_back(link.joint_min);
    high.push_back(link.joint_max);
  }
  // OMPL reports an invalid start at once, but spends its whole time waiting for a valid goal.
  const bool start_valid = state_valid(from.data(), &checks) != 0;
  if (!start_valid || !state_valid(to.data(), &checks)) {
    ompl_boundary::Answer invalid;
    invalid.status = start_valid ? ompl_boundary::invalid_goal : ompl_boundary::invalid_start;
    out.why = status_text(invalid, deadline);
    return finish();
  }
  ompl_boundary::Query query;
  query.dof = dof;
  query.low = low.data();
  query.high = high.data();
  query.from = from.data();
  query.to = to.data();
  query.seed = seed;
  query.max_seconds = max_seconds;
  query.max_checks = max_checks;
  query.range_share = range_share;
  query.context = &checks;
  query.state_valid = &state_valid;
  query.motion_valid = &motion_valid;
  query.stop = &stop;
  query.waypoint = &waypoint;
  ompl_boundary::Answer answer;
  module->find(query, answer);
  out.motion_checks = answer.motion_checks;
  out.raw_states = answer.raw_states;
  out.valid_checks = answer.valid_checks;
  if (answer.status != ompl_boundary::found) {
    out.why = status_text(answer, deadline);
    return finish();
  }
  out.why = defect(checks, problem, from, to);
  out.found = out.why.empty();
  return finish();
}

}  // namespace heptaplan
